# A generated warehouse (docs/worlds.md "Warehouses and yards"): 30 x 20 x 2.5 m without a roof, 5
# rows of shelf racks (2.0 - 2.4 m high) along x, 6 aisles 2.43 m clear and 29.6 m long, one cross
# aisle, pallets in the aisles: long sightlines. The start is in the clear band along the x = 0
# wall, facing down the aisles.
# People from `ooe place scenarios/long_sight/warehouse_a.yaml --people 4 --seed 3 --out FILE` (on
# the floor, reachable, none closing a passage, all 8 m or more from the start); camera, vehicle,
# mapper and planner as scenarios/paper_maze.yaml (the paper's Tables I-III, 2.25 m ceiling, 15
# min).
name: warehouse_a
classes: [person]
world:
  type: warehouse
  warehouse: {seed: 1}
objects:
  - {id: person_1, class: person, position_m: [7.875, 15.875, 0.0], yaw_deg: 42.9}
  - {id: person_2, class: person, position_m: [1.375, 18.625, 0.0], yaw_deg: 351.1}
  - {id: person_3, class: person, position_m: [24.125, 8.125, 0.0], yaw_deg: 150.2}
  - {id: person_4, class: person, position_m: [14.625, 18.375, 0.0], yaw_deg: 26.5}
bounds_min_m: [0.0, 0.0, 0.0]
bounds_max_m: [30.0, 20.0, 2.5]
start_m: [1.7, 10.0, 1.2]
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
