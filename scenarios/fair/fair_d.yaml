# A fair maze for results beyond the paper maze (docs/results.md, "Beyond the paper maze"): made by
# `ooe maze --seed 24 --rows 8 --cols 6 --extra-openings 0.2 --people 4 --scenario-out FILE`
# (people placed by ooe place's rules: none closes a passage), written here with its keys only.
name: fair_d
classes: [person]
world:
  type: maze
  maze: {seed: 24, rows: 8, cols: 6, cell_m: 2.5, wall_m: 0.2, height_m: 2.5, extra_openings: 0.2}
objects:
  - {id: person_1, class: person, position_m: [0.875, 9.625, 0.0], yaw_deg: 210.8}
  - {id: person_2, class: person, position_m: [4.875, 18.625, 0.0], yaw_deg: 242.8}
  - {id: person_3, class: person, position_m: [13.125, 2.125, 0.0], yaw_deg: 123.0}
  - {id: person_4, class: person, position_m: [7.875, 12.625, 0.0], yaw_deg: 338.0}
bounds_min_m: [0.0, 0.0, 0.0]
bounds_max_m: [15.0, 20.0, 2.5]
start_m: [1.25, 1.25, 1.2]
start_yaw_deg: 0.0
mission_s: 900.0
checkpoint_period_s: 30.0
