# Where the object term helps, part 2: worlds beyond the paper maze, 10 seeds each. The five fair
# mazes and the building floor of worlds_sweep.yaml, and five worlds with long sightlines
# (long_sight/: three warehouses of shelf aisles, two yards of scattered blocks; people 8 m or
# more from the start). `ours` and `ours_tracked`, beta = 0 and 3000 (a variant each, paired by
# seed). 11 x 2 x 2 x 10 = 440 fifteen-minute trials. Part 1: object_term_sweep.yaml.
scenarios: [../scenarios/fair/fair_a.yaml, ../scenarios/fair/fair_b.yaml, ../scenarios/fair/fair_c.yaml, ../scenarios/fair/fair_d.yaml,
            ../scenarios/fair/fair_e.yaml, ../scenarios/building_floor.yaml, ../scenarios/long_sight/warehouse_a.yaml,
            ../scenarios/long_sight/warehouse_b.yaml, ../scenarios/long_sight/warehouse_c.yaml, ../scenarios/long_sight/yard_a.yaml,
            ../scenarios/long_sight/yard_b.yaml]
planners: [ours, ours_tracked]
seeds: {from: 1, count: 10}
mission_minutes: 15
grid:
  planner.ours.object_gain_factor: [0, 3000]
