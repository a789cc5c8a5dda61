# Ablation of the detector's reach (does the object term find people sooner when the camera
# sees beyond the depth range?): ours and volumetric on the paper maze, 30 seeds, 15 minutes, with
# the ground-truth detector cut off at max_distance_m = 6 m (4 m: colour effectively ending where
# depth ends). The 10 m case is the default, i.e. paper_sweep.yaml's ours and volumetric runs.
scenarios: [../scenarios/paper_maze.yaml]
planners: [ours, volumetric]
seeds: {from: 1, count: 30}
mission_minutes: 15
overrides:
  detector:
    ground_truth: {max_distance_m: 6.0}
