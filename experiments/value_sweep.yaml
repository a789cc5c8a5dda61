# The measured comparison behind the default value computer of `ours` (PlannerConfig::value):
# the same 10 seeds as result_sweep.yaml with `exponential` (lambda = 3.0) instead of `relative`.
scenarios: [../scenarios/paper_maze.yaml]
planners: [ours]
seeds: {from: 1, count: 10}
mission_minutes: 15
overrides: {planner: {ours: {value: exponential}}}
