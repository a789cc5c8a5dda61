# A fair maze for results beyond the paper maze (docs/results.md, "Beyond the paper maze"): made by
# `ooe maze --seed 25 --rows 6 --cols 8 --extra-openings 0.05 --placement against_walls --people 4 --scenario-out FILE`
# (people placed by ooe place's rules: none closes a passage), written here with its keys only.
name: fair_e
classes: [person]
world:
  type: maze
  maze: {seed: 25, rows: 6, cols: 8, cell_m: 2.5, wall_m: 0.2, height_m: 2.5, extra_openings: 0.05}
objects:
  - {id: person_1, class: person, position_m: [19.375, 14.125, 0.0], yaw_deg: 19.7}
  - {id: person_2, class: person, position_m: [8.875, 10.625, 0.0], yaw_deg: 293.3}
  - {id: person_3, class: person, position_m: [2.875, 12.125, 0.0], yaw_deg: 18.9}
  - {id: person_4, class: person, position_m: [17.625, 2.125, 0.0], yaw_deg: 92.7}
bounds_min_m: [0.0, 0.0, 0.0]
bounds_max_m: [20.0, 15.0, 2.5]
start_m: [1.25, 1.25, 1.2]
start_yaw_deg: 0.0
mission_s: 900.0
checkpoint_period_s: 30.0
