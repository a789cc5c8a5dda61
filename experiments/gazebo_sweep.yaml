# A Gazebo world end to end: ours and aeos in the SDF hall (scenarios/gazebo_hall.yaml), 2 seeds,
# 2 min missions (the test scenarios.cli.gazebo_sweep runs it).
scenarios: [../scenarios/gazebo_hall.yaml]
planners: [ours, aeos]
seeds: {from: 1, count: 2}
mission_minutes: 2
