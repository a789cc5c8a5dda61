scenarios: [small_maze.yaml]
planners: [ours, aeos]
seeds: {from: 1, count: 4}
mission_minutes: 2
