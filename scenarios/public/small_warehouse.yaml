# The AWS RoboMaker small warehouse without its roof (no_roof_small_warehouse.world as its authors
# ship it: shelves, desks, clutter, a pallet jack; 14 x 21 m inside walls about 10 m tall): source,
# commit and licence in public/NOTICE. People placed with
#   ooe place (this file without objects) --people 4 --seed 1
name: small_warehouse
classes: [person]
world:
  type: sdf
  file: small_warehouse/no_roof_small_warehouse.world
  model_path: [small_warehouse/models]
objects:
  - {id: person_1, class: person, position_m: [-2.375, -4.075, 0.0], yaw_deg: 182.0}
  - {id: person_2, class: person, position_m: [-2.875, -7.575, 0.0], yaw_deg: 93.0}
  - {id: person_3, class: person, position_m: [-5.875, 2.925, 0.0], yaw_deg: 308.5}
  - {id: person_4, class: person, position_m: [0.125, -4.075, 0.0], yaw_deg: 91.2}
bounds_min_m: [-7.0, -10.45, 0.0]
bounds_max_m: [7.0, 10.45, 2.5]
start_m: [0.0, 0.0, 1.2]
mission_s: 900.0
