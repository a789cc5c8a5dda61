# Where the object term helps, part 4: three open yards (few blocks, people in view from afar,
# scenarios/long_sight/open_yard_*.yaml), ours and ours_tracked, beta = 0 and 3000 paired by seed,
# 20 seeds. 3 x 2 x 2 x 20 = 240 fifteen-minute trials (about 18 min on 2 cores).
# docs/object-term.md.
scenarios: [../scenarios/long_sight/open_yard_a.yaml, ../scenarios/long_sight/open_yard_b.yaml,
            ../scenarios/long_sight/open_yard_c.yaml]
planners: [ours_tracked, ours]
seeds: {from: 1, count: 20}
mission_minutes: 15
grid:
  planner.ours.object_gain_factor: [0, 3000]
