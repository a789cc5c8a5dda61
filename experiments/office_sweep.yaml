# The generated office floors (scenarios/office/: doors 0.8 - 1.0 m, a 0.2 m drone, 0.1 m map):
# ours, volumetric and frontier, 5 seeds, 15 min. 3 x 3 x 5 = 45 trials (about 8 min on 2 cores).
# docs/results.md "Office floors".
scenarios: [../scenarios/office/office_a.yaml, ../scenarios/office/office_b.yaml,
            ../scenarios/office/office_c.yaml]
planners: [ours, volumetric, frontier]
seeds: {from: 1, count: 5}
mission_minutes: 15
