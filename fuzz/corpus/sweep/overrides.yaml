scenarios: [small_maze.yaml]
planners: [ours]
seeds: [3, 5, 8]
overrides:
  planner: {ours: {object_gain_factor: 0}}
  mapper: {voxel_size_m: 0.25}
