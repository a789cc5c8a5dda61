# A fair maze for results beyond the paper maze (docs/results.md, "Beyond the paper maze"): made by
# `ooe maze --seed 22 --rows 7 --cols 7 --extra-openings 0.3 --people 4 --scenario-out FILE`
# (people placed by ooe place's rules: none closes a passage), written here with its keys only.
name: fair_b
classes: [person]
world:
  type: maze
  maze: {seed: 22, rows: 7, cols: 7, cell_m: 2.5, wall_m: 0.2, height_m: 2.5, extra_openings: 0.3}
objects:
  - {id: person_1, class: person, position_m: [12.125, 3.625, 0.0], yaw_deg: 79.4}
  - {id: person_2, class: person, position_m: [14.625, 10.375, 0.0], yaw_deg: 260.1}
  - {id: person_3, class: person, position_m: [4.625, 3.875, 0.0], yaw_deg: 47.9}
  - {id: person_4, class: person, position_m: [4.625, 0.875, 0.0], yaw_deg: 299.9}
bounds_min_m: [0.0, 0.0, 0.0]
bounds_max_m: [17.5, 17.5, 2.5]
start_m: [1.25, 1.25, 1.2]
start_yaw_deg: 0.0
mission_s: 900.0
checkpoint_period_s: 30.0
