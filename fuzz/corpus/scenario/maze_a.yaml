# A maze of our own for results beyond the paper maze: `ooe maze --seed 11 --rows 6 --cols 6 --extra-openings 0.0 --people 4 --scenario-out`, then each person stood against the nearest wall of its cell, back to the wall (foot 0.33 m from its face, arms along it), so that no one closes a corridor for a vehicle with 0.6 m of clearance plus the 0.8 m kept from labelled people.
name: "maze_a"  # scenario name
classes: ["person"]  # object classes; ids are list indices
world:
  type: "maze"  # world source: maze | mesh
  mesh: ""  # mesh file for type mesh
  import:
    up_axis: "z"  # source up axis: z | y
    scale: 1.0  # coordinate scale to metres
  maze:
    seed: 11  # maze generator seed
    rows: 6  # cells along y
    cols: 6  # cells along x
    cell_m: 2.5  # cell pitch [m]
    wall_m: 0.2  # wall thickness [m]
    height_m: 2.5  # wall height [m]
    extra_openings: 0.0  # fraction of interior walls removed (loops)
    floor: true  # add a floor
  color_rgb: [0.75, 0.75, 0.72]  # world colour, RGB in [0, 1]
objects:
  - id: "person_1"  # unique object name
    class: "person"  # object class (one of classes)
    mesh: ""  # mesh file; empty for the default human figure
    import:
      up_axis: "z"  # source up axis: z | y
      scale: 1.0  # coordinate scale to metres
    height_m: 1.75  # scaled height [m]
    position_m: [11.348, 0.530, 0.0]  # foot 0.33 m from the nearest wall of its cell
    yaw_deg: 90.0  # back to that wall, arms along it
    color_rgb: [1.0, 0.45, 0.0]  # colour, RGB in [0, 1]
    gt_box_size_m: [1.0, 1.0, 2.0]  # ground-truth box size x, y, z [m]
  - id: "person_2"  # unique object name
    class: "person"  # object class (one of classes)
    mesh: ""  # mesh file; empty for the default human figure
    import:
      up_axis: "z"  # source up axis: z | y
      scale: 1.0  # coordinate scale to metres
    height_m: 1.75  # scaled height [m]
    position_m: [5.984, 9.570, 0.0]  # foot 0.33 m from the nearest wall of its cell
    yaw_deg: -90.0  # back to that wall, arms along it
    color_rgb: [1.0, 0.45, 0.0]  # colour, RGB in [0, 1]
    gt_box_size_m: [1.0, 1.0, 2.0]  # ground-truth box size x, y, z [m]
  - id: "person_3"  # unique object name
    class: "person"  # object class (one of classes)
    mesh: ""  # mesh file; empty for the default human figure
    import:
      up_axis: "z"  # source up axis: z | y
      scale: 1.0  # coordinate scale to metres
    height_m: 1.75  # scaled height [m]
    position_m: [11.492, 12.930, 0.0]  # foot 0.33 m from the nearest wall of its cell
    yaw_deg: 90.0  # back to that wall, arms along it
    color_rgb: [1.0, 0.45, 0.0]  # colour, RGB in [0, 1]
    gt_box_size_m: [1.0, 1.0, 2.0]  # ground-truth box size x, y, z [m]
  - id: "person_4"  # unique object name
    class: "person"  # object class (one of classes)
    mesh: ""  # mesh file; empty for the default human figure
    import:
      up_axis: "z"  # source up axis: z | y
      scale: 1.0  # coordinate scale to metres
    height_m: 1.75  # scaled height [m]
    position_m: [11.291, 9.570, 0.0]  # foot 0.33 m from the nearest wall of its cell
    yaw_deg: -90.0  # back to that wall, arms along it
    color_rgb: [1.0, 0.45, 0.0]  # colour, RGB in [0, 1]
    gt_box_size_m: [1.0, 1.0, 2.0]  # ground-truth box size x, y, z [m]
bounds_min_m: [0.0, 0.0, 0.0]  # exploration bounds min corner [m]
bounds_max_m: [15.0, 15.0, 2.5]  # exploration bounds max corner [m]
start_m: [1.25, 1.25, 1.2]  # start position [m]
start_yaw_deg: 0.0  # start heading [deg]
mission_s: 900.0  # mission length [s]
checkpoint_period_s: 30.0  # map checkpoint period [s]
stop_when_all_found: false  # end the trial when every object is found
found_min_voxels: 20  # n_vox: labelled voxels in the box to count as found
camera:
  h_fov_deg: 80.0  # horizontal field of view [deg]
  v_fov_deg: 50.0  # vertical field of view [deg]
  width_px: 320  # image width [px]
  height_px: 200  # image height [px]
  range_m: 4.0  # max depth; farther gives no return [m]
  visible_range_m: 0.0  # colour and instance ids see this far [m]; 0 = to the end of the world
  near_m: 0.1  # near clip plane [m]
  rate_hz: 10.0  # frame rate on simulated time [Hz]
  offset_x_m: 0.1  # camera position in body frame, forward [m]
  offset_y_m: 0.0  # camera position in body frame, left [m]
  offset_z_m: 0.0  # camera position in body frame, up [m]
  pitch_down_deg: 0.0  # downward tilt of the optical axis [deg]
depth_noise:
  enabled: false  # add seeded depth noise
  sigma_at_1m_m: 0.002  # depth noise sigma at 1 m; grows with z^2 [m]
  dropout_probability: 0.0  # probability a pixel returns no depth
renderer:
  llvmpipe_threads: 0  # llvmpipe worker threads (LP_NUM_THREADS)
  cull_objects_outside_view: true  # skip objects out of the frustum
  ambient: 0.5  # ambient share of Lambert shading, in [0, 1]
  object_lod_cell_m: 0.03  # objects drawn vertex-clustered at this cell size [m]; 0 = full mesh
  occlusion_queries: true  # skip objects whose bounding box is hidden
vehicle:
  v_max_m_s: 1.0  # max. velocity [m/s]
  a_max_m_s2: 1.0  # max. acceleration [m/s^2]
  yaw_rate_max_rad_s: 1.6  # max. yaw rate [rad/s]
  collision_radius_m: 0.4  # vehicle collision sphere radius [m]
  controller_rate_hz: 100.0  # trajectory sampling rate [Hz]
  trajectory: "trapezoidal"  # trajectory generator: trapezoidal | min_snap
detector:
  type: "ground_truth"  # detector: ground_truth | color | dnn
  ground_truth:
    noise: true  # enable the random parts of the noise model
    min_visible_px: 40  # min. visible pixels to be detectable
    max_distance_m: 10.0  # max. distance to be detectable [m]
    near_distance_m: 1.0  # distance of miss_probability_near [m]
    far_distance_m: 10.0  # distance of miss_probability_far [m]
    miss_probability_near: 0.05  # miss probability near, unoccluded
    miss_probability_far: 0.5  # miss probability at far_distance_m
    occlusion_miss_gain: 0.5  # extra miss probability per hidden fraction
    jitter_center_px: 2.0  # box centre jitter sigma [px]
    jitter_size_frac: 0.05  # box size jitter sigma [fraction]
    confidence_max: 0.95  # confidence of a near, fully visible object
    confidence_visibility_weight: 0.5  # share of confidence scaled by visible fraction
    confidence_distance_drop: 0.3  # fractional confidence drop from near to far distance
    false_positives_per_frame: 0.01  # expected false positives per frame
    false_positive_class: ""  # class of false positives (empty: first)
    false_positive_min_px: 8  # false-positive box side min. [px]
    false_positive_max_px: 48  # false-positive box side max. [px]
    false_positive_confidence_min: 0.25  # false-positive confidence min.
    false_positive_confidence_max: 0.5  # false-positive confidence max.
  color:
    classes:
      - class_name: "person"  # class reported for this colour
        hsv_min: [5.0, 150.0, 120.0]  # lower HSV bound [H 0-180, S, V 0-255]
        hsv_max: [20.0, 255.0, 255.0]  # upper HSV bound
    min_area_px: 30  # min. blob area [px]
    open_kernel_px: 3  # opening kernel size [px] (<= 1: off)
    close_kernel_px: 5  # closing kernel size [px] (<= 1: off)
    area_scale_px: 300.0  # confidence area scale [px]
  dnn:
    model_path: ""  # Darknet .weights or ONNX model file
    config_path: ""  # Darknet .cfg file (empty for ONNX)
    input_size_px: 416  # network input size [px]
    confidence_threshold: 0.25  # min. confidence
    nms_threshold: 0.45  # NMS IoU threshold
    class_names: ["person"]  # model class names kept (name or name:scenario_class)
    model_class_names: []  # model classes in output order (empty: COCO)
    normalized_boxes: true  # box outputs normalised to [0, 1] (Darknet)
    multiply_objectness: false  # multiply class scores by objectness
    opencv_threads: 1  # OpenCV inference threads (1 per trial; 0: all cores)
mapper:
  voxel_size_m: 0.2  # voxel size r [m]
  voxels_per_side: 16  # block edge length in voxels (power of two)
  truncation_voxels: 3.0  # TSDF truncation distance [voxels]
  max_weight: 10000.0  # TSDF weight cap
  integrator: "projective"  # TSDF integrator: projective | fast | merged
  carve_no_return: true  # no-return pixels clear space up to range
  esdf_max_distance_m: 2.0  # ESDF propagation limit [m]
  gradient_threshold: 0.4  # g_TH, eq. (2)
  confidence_alpha: 0.4  # confidence update factor alpha
  weighting: "inverse_square"  # TSDF ray weight: inverse_square | constant
  max_ray_collisions: 2  # fast integrator: stop after N updated voxels in a row
  pixel_stride: 0  # ray casters: integrate every k-th pixel; 0 = auto
  esdf_fixed_band_voxels: 2.0  # ESDF fixed band half-width [voxels]
  esdf_min_diff_m: 0.01  # smallest TSDF change that updates the ESDF band [m]
  esdf_update: "on_demand"  # ESDF update: on_demand (at the next read) | every_frame
  gradient_test: "similar"  # eq. (2) test: similar | as_written
  frontier_projection_max_m: 10.0  # max projection distance of frontier labels [m]
  wavefront_max_voxels: 20000  # cap on voxels labelled per detection
planner:
  esdf_margin_m: 0.2  # extra ESDF clearance for discretisation [m]
  ceiling_m: 2.25  # flight ceiling [m]
  floor_m: 0.5  # lowest flight height [m]
  clearing_radius_m: 0.5  # unobserved counts as free this close to start [m]
  camera_range_m: 4.0  # planner camera range d_max [m]
  edge_length_m: 1.5  # max. tree edge length l_max [m]
  ray_subsampling: 3.0  # ray sub-sampling factor f_sub
  check_step_m: 0.05  # traversability check spacing [m]
  yaw_directions: 12  # candidate yaws per viewpoint
  object_clearance_m: 0.8  # distance kept from voxels labelled as objects [m]; 0 = off
  object_clearance_min_confidence: 0.5  # min. label confidence of the voxels kept clear of
  frontier_lattice_m: 0.4  # frontier search lattice spacing [m]
  frontier_view_distance_m: 3.0  # lattice points this close to a frontier (through free space) are goal candidates [m]
  frontier_max_candidates: 300  # candidate goals evaluated per search
  frontier_min_gain: 1.0  # min. gain of a frontier goal [voxels]
  frontier_blacklist_radius_m: 1.0  # goals without gain of their own are barred this far around [m]
  ours:
    samples_per_step: 30  # tree samples per planning step
    min_edge_length_m: 0.5  # min. tree edge length [m]
    crop_margin_m: 0.3  # crop blocked edges this far before the block [m]
    min_node_distance_m: 1.0  # min. distance between tree nodes [m]
    rewire_radius_m: 1.6  # RRT* neighbourhood radius [m]
    rewire_max_neighbours: 20  # RRT* neighbourhood size cap
    local_sampling_count: 10  # n_local
    local_sampling_radius_m: 1.5  # r_local [m]
    updating_radius_m: 3.0  # r_update [m]
    object_gain_factor: 3000.0  # beta, eq. (5)
    value: "exponential"  # value computer: relative | exponential
    discount_lambda: 3.0  # lambda for the exponential value
    dead_end: "frontier"  # no node of value left: frontier | backtrack
  aeos:
    aeos_lambda: 0.5  # AEOS distance discount lambda
    aeos_gamma: 0.3  # AEOS object term weight gamma
    aeos_tau: 1e+05  # AEOS resolution factor tau
    aeos_n_init: 15  # AEOS min. nodes per step
    aeos_n_max: 200  # AEOS max. nodes before no-gain
    aeos_max_samples: 2000  # AEOS sample cap per step
