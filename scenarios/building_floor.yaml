# One generated building floor (docs/worlds.md "Building floors"): 20 x 15 x 2.5 m without a roof,
# a main corridor along x with one cross corridor, 9 rooms with furniture and rubble, 4 people.
# People from `ooe place scenarios/building_floor.yaml --people 4 --seed 2 --out FILE` (on the
# floor, reachable, none closing a passage); the start is in the main corridor by the entrance.
name: building_floor
classes: [person]
world:
  type: building
  building: {seed: 1}
objects:
  - {id: person_1, class: person, position_m: [3.625, 13.125, 0.0], yaw_deg: 355.6}
  - {id: person_2, class: person, position_m: [2.625, 2.375, 0.0], yaw_deg: 187.8}
  - {id: person_3, class: person, position_m: [18.375, 12.625, 0.0], yaw_deg: 285.8}
  - {id: person_4, class: person, position_m: [6.375, 5.375, 0.0], yaw_deg: 94.6}
bounds_min_m: [0.0, 0.0, 0.0]
bounds_max_m: [20.0, 15.0, 2.5]
start_m: [1.5, 7.5, 1.2]
mission_s: 900.0
checkpoint_period_s: 30.0
