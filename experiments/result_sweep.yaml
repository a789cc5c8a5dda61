# An earlier sweep of docs/results.md: the paper maze, ours vs aeos, 10 seeds, 15-minute missions.
# (experiments/paper_sweep.yaml is the full experiment: 30 seeds per planner.)
scenarios: [../scenarios/paper_maze.yaml]
planners: [ours, aeos]
seeds: {from: 1, count: 10}
mission_minutes: 15
