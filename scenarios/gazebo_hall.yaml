# A Gazebo world as it comes: scenarios/worlds/gazebo_hall/hall.world places its models (walls,
# crates as OBJ, tables as Collada, pillars as cylinders) by <include> and <model> poses, with
# model:// URIs looked up along model_path. 14 x 10 x 2.5 m, 3 people, 5 min missions. People from
# `ooe place scenarios/gazebo_hall.yaml --people 3 --seed 1 --out FILE` (moved here by hand).
name: gazebo_hall
classes: [person]
world:
  type: sdf
  file: worlds/gazebo_hall/hall.world
  model_path: [worlds/gazebo_hall/models]
objects:
  - {id: person_1, class: person, position_m: [13.625, 2.375, 0.0], yaw_deg: 160.2}
  - {id: person_2, class: person, position_m: [9.375, 1.375, 0.0], yaw_deg: 236.0}
  - {id: person_3, class: person, position_m: [3.625, 4.125, 0.0], yaw_deg: 355.0}
bounds_min_m: [0.0, 0.0, 0.0]
bounds_max_m: [14.0, 10.0, 2.5]
start_m: [1.2, 1.2, 1.2]
mission_s: 300.0
checkpoint_period_s: 30.0
