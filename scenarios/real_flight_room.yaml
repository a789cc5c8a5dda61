# The paper's real-flight set-up (Sec. IV-B): a small room with obstacles and one person, the
# exploration bounds the room's 5.0 x 3.0 x 2.0 m; the vehicle the paper's 0.45 x 0.45 m quadrotor
# (0.3 m collision radius). The room is an SDF world of box and cylinder primitives
# (worlds/real_flight_room/room.world, with a ceiling at 2.5 m); the person from
# `ooe place scenarios/real_flight_room.yaml --people 1 --seed 1 --out FILE`.
name: real_flight_room
classes: [person]
world:
  type: sdf
  file: worlds/real_flight_room/room.world
objects:
  - {id: person_1, class: person, position_m: [4.125, 1.875, 0.0], yaw_deg: 95.1}
bounds_min_m: [0.0, 0.0, 0.0]
bounds_max_m: [5.0, 3.0, 2.0]
start_m: [0.6, 1.5, 1.0]
start_yaw_deg: 0.0
mission_s: 300.0
checkpoint_period_s: 30.0
vehicle: {collision_radius_m: 0.3}
