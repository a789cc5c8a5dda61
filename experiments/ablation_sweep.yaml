# An ablation as one sweep file: the object term's weight (β of eq. 3, 0 = volumetric) against the
# detector's reach, 30 seeds of `ours` on the paper maze. Each combination is a variant of the
# sweep: trials/paper_maze/<variant>/ours/<seed>/, a `variant` column in summary.csv and
# time_to_k.csv, Mann-Whitney comparisons between the variants in stats.json, figures per variant
# in the report. 2 x 3 x 30 = 180 fifteen-minute trials (about 25 min on 16 cores).
scenarios: [../scenarios/paper_maze.yaml]
planners: [ours]
seeds: {from: 1, count: 30}
mission_minutes: 15
grid:
  planner.ours.object_gain_factor: [0, 3000]
  detector.ground_truth.max_distance_m: [4, 6, 10]
