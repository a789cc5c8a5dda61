# The paper's simulated experiment (§IV-A, Tables I-III): a 20.0 x 20.0 x 2.5 m maze without roof,
# 4 people in it, 15 min missions, flight ceiling 2.25 m, map checkpoints every 30 s, n_vox = 20.
# The maze is generated in memory from world.maze (deterministic in its seed). The people's positions
# were produced by `ooe maze --seed 7 --people 4 --scenario-out FILE` (distinct cells, away from the
# start cell). Every key not given here takes its documented default: `ooe validate` prints them all.
name: paper_maze
classes: [person]
world:
  type: maze
  maze:
    seed: 7
    rows: 8            # 8 x 8 cells of 2.5 m = 20 x 20 m
    cols: 8
    cell_m: 2.5
    wall_m: 0.2        # corridors 2.3 m (2.2 m along the outer walls)
    height_m: 2.5
    extra_openings: 0.1
    floor: true
objects:
  - {id: person_1, class: person, position_m: [13.698, 1.219, 0.0], yaw_deg: 71.0}
  - {id: person_2, class: person, position_m: [4.268, 8.366, 0.0], yaw_deg: 90.0}
  - {id: person_3, class: person, position_m: [8.722, 16.361, 0.0], yaw_deg: 92.7}
  - {id: person_4, class: person, position_m: [16.123, 13.577, 0.0], yaw_deg: 6.8}
bounds_min_m: [0.0, 0.0, 0.0]
bounds_max_m: [20.0, 20.0, 2.5]
start_m: [1.25, 1.25, 1.2]   # centre of cell (0, 0)
start_yaw_deg: 0.0
mission_s: 900.0             # 15 min
checkpoint_period_s: 30.0
stop_when_all_found: false   # the paper flies the full 15 min
found_min_voxels: 20         # n_vox
camera:                      # Table I
  h_fov_deg: 80.0
  v_fov_deg: 50.0
  range_m: 4.0
vehicle:                     # Table I
  v_max_m_s: 1.0
  a_max_m_s2: 1.0
  yaw_rate_max_rad_s: 1.6
  collision_radius_m: 0.4
  brake_on_blocked_path: false  # the paper's vehicle flies each planned segment to its end
mapper:
  voxel_size_m: 0.2          # Table I
  gradient_threshold: 0.4    # g_TH, Table II
  confidence_alpha: 0.4      # alpha, Table II
planner:
  ceiling_m: 2.25            # §IV-A: must not see over the 2.5 m walls
  camera_range_m: 4.0        # d_max^planner, Table I
  edge_length_m: 1.5         # l_max, Table I
  ray_subsampling: 3.0       # f_sub, Table III
  ours:
    local_sampling_count: 10   # n_local, Table III
    local_sampling_radius_m: 1.5  # r_local, Table III
    updating_radius_m: 3.0     # r_update, Table III
    discount_lambda: 3.0       # Table III (ours)
    object_gain_factor: 3000.0 # beta, Table III
  aeos:
    aeos_lambda: 0.5           # Table III (AEOS)
    aeos_gamma: 0.3
    aeos_tau: 1.0e5
