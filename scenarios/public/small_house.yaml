# The AWS RoboMaker small house's outer walls (windows 0.5-2.2 m above the floor, wide openings
# under lintels, no furniture), a public Gazebo world as its authors ship it: source, commit and
# licence in public/NOTICE. People placed with
#   ooe place (this file without objects) --people 4 --seed 1
# Its window sills are what the fast ray-casting integrator carved at grazing angles
# (docs/results.md).
name: small_house
classes: [person]
world:
  type: sdf
  file: small_house/small_house_shell.world
  model_path: [small_house/models]
objects:
  - {id: person_1, class: person, position_m: [5.625, 5.875, 0.0], yaw_deg: 2.2}
  - {id: person_2, class: person, position_m: [7.625, 3.875, 0.0], yaw_deg: 332.8}
  - {id: person_3, class: person, position_m: [-8.125, -3.875, 0.0], yaw_deg: 156.5}
  - {id: person_4, class: person, position_m: [-7.875, 5.375, 0.0], yaw_deg: 283.1}
bounds_min_m: [-11.0, -7.0, 0.0]
bounds_max_m: [11.0, 7.0, 2.5]
start_m: [0.0, 0.0, 1.2]
mission_s: 900.0
