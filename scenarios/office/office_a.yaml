# A generated office floor (docs/worlds.md "Office floors"): 20 x 15 x 2.5 m without a roof, a
# 1.8 m main corridor with one cross corridor, offices of 2.5 - 5.2 m with doors 0.8 - 1.0 m wide,
# desks (0.75 m), shelves (1.8 m), a counter (1.05 m) per office and rubble; 4 people.
# A small drone: 0.2 m collision radius, a 0.1 m map and a 0.05 m ESDF margin, so the planners
# need passages of 2 x (0.2 + 0.05 + 0.05) = 0.6 m (ooe validate) and fit through every door.
# People from `ooe place scenarios/office/office_a.yaml --people 4 --seed 1 --out FILE` (on the
# floor, reachable, none closing a passage); the start is in the main corridor by the entrance.
name: office_a
classes: [person]
world:
  type: building
  building: {seed: 1, corridor_width_m: 1.8, door_width_m: 0.8, door_width_max_m: 1.0,
             counters_per_room: 1, min_room_m: 2.5, max_room_m: 5.2, clearance_m: 0.35,
             door_clear_m: 0.6}
objects:
  - {id: person_1, class: person, position_m: [11.625, 1.375, 0.0], yaw_deg: 217.1}
  - {id: person_2, class: person, position_m: [11.625, 11.625, 0.0], yaw_deg: 157.5}
  - {id: person_3, class: person, position_m: [3.625, 10.625, 0.0], yaw_deg: 34.6}
  - {id: person_4, class: person, position_m: [15.125, 9.875, 0.0], yaw_deg: 22.4}
bounds_min_m: [0.0, 0.0, 0.0]
bounds_max_m: [20.0, 15.0, 2.5]
start_m: [1.5, 7.5, 1.2]
mission_s: 900.0
checkpoint_period_s: 30.0
vehicle:
  collision_radius_m: 0.2
mapper:
  voxel_size_m: 0.1
planner:
  esdf_margin_m: 0.05
  frontier:
    last_try_esdf_margin_m: 0.05
