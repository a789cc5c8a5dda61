# A small, quick scenario for tests and smoke runs: 3 x 3 cells of 2.5 m (7.5 x 7.5 x 2.5 m), 2 people,
# 2 min missions. People from `ooe maze --seed 3 --rows 3 --cols 3 --people 2 --scenario-out FILE`.
name: small_maze
classes: [person]
world:
  type: maze
  maze: {seed: 3, rows: 3, cols: 3, cell_m: 2.5, wall_m: 0.2, height_m: 2.5}
objects:
  - {id: person_1, class: person, position_m: [6.593, 4.230, 0.0], yaw_deg: 43.8}
  - {id: person_2, class: person, position_m: [1.079, 6.558, 0.0], yaw_deg: 52.7}
bounds_min_m: [0.0, 0.0, 0.0]
bounds_max_m: [7.5, 7.5, 2.5]
start_m: [1.25, 1.25, 1.2]
mission_s: 120.0
checkpoint_period_s: 30.0
