# Where the object term helps, part 3: ours_tracked in the five long-sightline worlds at 20 seeds
# (part 2, object_term_worlds_sweep.yaml, has 10), beta = 0 and 3000 paired by seed.
# 5 x 2 x 20 = 200 fifteen-minute trials (about 13 min on 2 cores). docs/object-term.md.
scenarios: [../scenarios/long_sight/warehouse_a.yaml, ../scenarios/long_sight/warehouse_b.yaml, ../scenarios/long_sight/warehouse_c.yaml,
            ../scenarios/long_sight/yard_a.yaml, ../scenarios/long_sight/yard_b.yaml]
planners: [ours_tracked]
seeds: {from: 1, count: 20}
mission_minutes: 15
grid:
  planner.ours.object_gain_factor: [0, 3000]
