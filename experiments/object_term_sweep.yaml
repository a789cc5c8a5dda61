# Where the object term helps, part 1: the paper maze, 30 seeds. `ours` (the paper's eq. 4) and
# `ours_tracked` (g_obj on objects not yet localized, docs/planners.md), each with beta = 0 and the
# paper's 3000: a variant per beta, the same random stream for both (paired by seed). `volumetric`
# is `ours` at beta = 0 under its own name; `aeos` and `volumetric` are in paper_sweep.yaml.
# 2 x 2 x 30 = 120 fifteen-minute trials. Part 2: object_term_worlds_sweep.yaml.
scenarios: [../scenarios/paper_maze.yaml]
planners: [ours, ours_tracked]
seeds: {from: 1, count: 30}
mission_minutes: 15
grid:
  planner.ours.object_gain_factor: [0, 3000]
