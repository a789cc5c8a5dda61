# An open yard (docs/worlds.md "Warehouses and yards"): a generated yard as yard_a, with few blocks
# (containers and crates, 2.0 - 2.5 m high, over 2 - 4 % of the floor) and 20 low obstacles
# (0.3 - 1.0 m) inside 2.5 m perimeter walls, 30 x 30 m, no roof: from most of the floor a person
# is in view 10 m away (the detector's reach) long before the 4 m depth range reaches them. The
# start is in the clear 4 x 4 m corner.
# People from `ooe place scenarios/long_sight/open_yard_b.yaml --people 4 --seed 1 --out FILE` (on
# the floor, reachable, none closing a passage, all 8 m or more from the start); camera, vehicle,
# mapper and planner as scenarios/paper_maze.yaml (the paper's Tables I-III, 2.25 m ceiling, 15
# min).
name: open_yard_b
classes: [person]
world:
  type: yard
  yard: {seed: 12, cover_min: 0.02, cover_max: 0.04, low_obstacles: 20}
objects:
  - {id: person_1, class: person, position_m: [19.875, 23.125, 0.0], yaw_deg: 285.8}
  - {id: person_2, class: person, position_m: [8.125, 18.875, 0.0], yaw_deg: 59.8}
  - {id: person_3, class: person, position_m: [3.125, 11.625, 0.0], yaw_deg: 327.6}
  - {id: person_4, class: person, position_m: [10.375, 27.375, 0.0], yaw_deg: 60.2}
bounds_min_m: [0.0, 0.0, 0.0]
bounds_max_m: [30.0, 30.0, 2.5]
start_m: [2.0, 2.0, 1.2]
start_yaw_deg: 45.0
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
detector:                    # as the paper maze: ground truth, people detectable up to 10 m
  type: ground_truth
  ground_truth: {max_distance_m: 10.0}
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
