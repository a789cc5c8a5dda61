# The paper's experiment (§IV-A): 30 seeded 15-minute trials per planner on the 20 x 20 x 2.5 m
# maze with 4 people. Split over a cluster with `ooe sweep ... --shard I/N` and `ooe merge`.
scenarios: [../scenarios/paper_maze.yaml]
planners: [ours, aeos, volumetric]
seeds: {from: 1, count: 30}
mission_minutes: 15
