# CI regression sweep: the small maze, three planners, a few seeds, short missions (a few minutes of
# CPU in all). `ooe regress` compares its localisation times against a stored baseline.
scenarios: [../scenarios/small_maze.yaml]
planners: [ours, aeos, frontier]
seeds: {from: 1, count: 4}
mission_minutes: 2
