# Beyond the paper maze: five mazes of our own (scenarios/mazes/, other seeds, 6x6 to 10x10 cells,
# loopiness 0-0.3, people against walls so that no one closes a corridor), 10 seeds per planner,
# 15-minute missions.
scenarios: [../scenarios/mazes/maze_a.yaml, ../scenarios/mazes/maze_b.yaml, ../scenarios/mazes/maze_c.yaml, ../scenarios/mazes/maze_d.yaml,
            ../scenarios/mazes/maze_e.yaml]
planners: [ours, volumetric, aeos]
seeds: {from: 1, count: 10}
mission_minutes: 15
