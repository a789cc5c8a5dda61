# Beyond the paper maze, with people placed by ooe place's rules: five fair mazes (scenarios/fair/,
# 6x6 to 8x8 cells, loopiness 0-0.3, two with people against walls) and a generated building
# floor, 10 seeds per planner, 15-minute missions (docs/results.md, "Beyond the paper maze").
scenarios: [../scenarios/fair/fair_a.yaml, ../scenarios/fair/fair_b.yaml, ../scenarios/fair/fair_c.yaml, ../scenarios/fair/fair_d.yaml,
            ../scenarios/fair/fair_e.yaml, ../scenarios/building_floor.yaml]
planners: [ours, volumetric, aeos]
seeds: {from: 1, count: 10}
mission_minutes: 15
