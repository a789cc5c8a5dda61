# The demo (scripts/demo): our planner, AEOS and the volumetric baseline on the paper maze, a
# handful of seeds, full 15-minute missions. `ooe sweep experiments/paper_sweep.yaml` is the whole
# paper experiment (30 seeds per planner).
scenarios: [../scenarios/paper_maze.yaml]
planners: [ours, aeos, volumetric]
seeds: [1, 2, 3]
mission_minutes: 15
