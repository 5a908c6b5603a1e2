name: paper_true_maps
description: 'RaGNNarok vs Naive on the paper preset''s trials, localizing in true-pose
  reference maps (each environment''s mapping trial''s scans at its true poses): tracking
  (EKF + point-to-point ICP and KISS-ICP), kidnapped restarts and perturbed starts
  as in bench/paper.yaml.'
seed: 0
data_root: /work/main/work/data
cache_dir: /work/main/work/cache
maps_dir: /work/main/work/maps_true_poses_paper
results_dir: /work/main/work/results
datasets:
- name: paper
  kind: preset
  preset: paper
  path: null
  seed: 0
  groups:
    val: seen
    test: unseen
  group: real
  calibration: null
  odometry_drift: null
  map: reference
  map_resolution_m: 0.05
  frontends: null
  backends: null
  optional: false
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
frontends:
- params: {}
  sweep: {}
  name: naive
  label: null
  optional: false
- params: {}
  sweep: {}
  name: ragnnarok
  label: null
  optional: false
backends:
- params:
    icp:
      engine: p2p
  sweep: {}
  kind: ekf
  label: null
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    icp:
      engine: kiss
  sweep: {}
  kind: ekf
  label: null
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    icp:
      engine: p2p
      nn: grid
  sweep: {}
  kind: ekf
  label: null
  preset: null
  sequences: null
  protocol:
    magnitudes:
    - - 0.25
      - 5.0
    - - 0.5
      - 10.0
    - - 1.0
      - 20.0
    - - 1.5
      - 30.0
    - - 2.0
      - 40.0
    directions: 4
    window_s: 29.0
    seed: 0
    success:
      settle_s: 10.0
      lock_error_m: 0.3
      lock_heading_deg: 10.0
    start_sigma: magnitude
    kind: kidnapped
    restarts: 3
- params:
    icp:
      engine: kiss
  sweep: {}
  kind: ekf
  label: null
  preset: null
  sequences: null
  protocol:
    magnitudes:
    - - 0.5
      - 10.0
    - - 1.0
      - 20.0
    directions: 4
    window_s: 29.0
    seed: 0
    success:
      settle_s: 10.0
      lock_error_m: 0.3
      lock_heading_deg: 10.0
    start_sigma: magnitude
    kind: perturbed_start
latency:
  enabled: false
  frames: 200
  radcloud_runs: 30
  radarhd_runs: 5
figures: true
map_tolerance_m: 0.2
map_source: ground_truth
map_route: random
control: null
base_dir: .
expanded:
  frontends:
  - label: naive
    name: naive
    params:
      compensate_latency: true
      yaw_rate_source: gyro
    optional: false
    family: naive
  - label: ragnnarok
    name: ragnnarok
    params:
      min_range_m: 1.5
      velocity_threshold_mps: 0.05
      velocity_test: abs
      yaw_rate_source: gyro
      grid_resolution_m: 0.2
      grid_half_extent_m: 5.0
      grid_frames: 20
      graph_mode: knn
      graph_radius_m: 10.0
      max_neighbors: 32
      threshold: 0.5
      history_frames: 10
      checkpoint: null
      engine: numpy
      stage: gnn
      grid_threshold: 0.5
      output_points: detections
      compensate_latency: true
      motion_source: wheel
      kernels: compiled
    optional: false
    family: ragnnarok
  backends:
  - label: ekf[p2p]
    kind: ekf
    sequences: null
    protocol:
      kind: tracking
    config:
      icp:
        engine: p2p
        max_correspondence_m: 0.5
        trim_ratio: 0.85
        min_pairs: 7
        max_iterations: 5
        convergence_m: 0.001
        convergence_rad: 0.0001
        kiss_voxel_m: 0.1
        nn: kdtree
        nn_grid_m: 0.025
        nn_kernel: compiled
      q_diag_per_s:
      - 0.001
      - 0.001
      - 0.005
      - 1.0e-05
      - 1.0e-05
      q_motion:
      - 0.0
      - 0.0
      r_sigma:
      - 0.5
      - 0.5
      - 0.25
      gate_probability: 0.95
      init_sigma:
      - 0.05
      - 0.05
      - 0.02
      init_perturbation:
      - 0.0
      - 0.0
      - 0.0
      lost_after_s: 5.0
      yaw_rate_source: gyro
      motion_model: velocity
  - label: ekf[kiss]
    kind: ekf
    sequences: null
    protocol:
      kind: tracking
    config:
      icp:
        engine: kiss
        max_correspondence_m: 0.5
        trim_ratio: 0.85
        min_pairs: 7
        max_iterations: 5
        convergence_m: 0.001
        convergence_rad: 0.0001
        kiss_voxel_m: 0.1
        nn: kdtree
        nn_grid_m: 0.025
        nn_kernel: compiled
      q_diag_per_s:
      - 0.001
      - 0.001
      - 0.005
      - 1.0e-05
      - 1.0e-05
      q_motion:
      - 0.0
      - 0.0
      r_sigma:
      - 0.5
      - 0.5
      - 0.25
      gate_probability: 0.95
      init_sigma:
      - 0.05
      - 0.05
      - 0.02
      init_perturbation:
      - 0.0
      - 0.0
      - 0.0
      lost_after_s: 5.0
      yaw_rate_source: gyro
      motion_model: velocity
  - label: ekf[p2p/grid]/kidnapped
    kind: ekf
    sequences: null
    protocol:
      magnitudes:
      - - 0.25
        - 5.0
      - - 0.5
        - 10.0
      - - 1.0
        - 20.0
      - - 1.5
        - 30.0
      - - 2.0
        - 40.0
      directions: 4
      window_s: 29.0
      seed: 0
      success:
        settle_s: 10.0
        lock_error_m: 0.3
        lock_heading_deg: 10.0
      start_sigma: magnitude
      kind: kidnapped
      restarts: 3
    config:
      icp:
        engine: p2p
        max_correspondence_m: 0.5
        trim_ratio: 0.85
        min_pairs: 7
        max_iterations: 5
        convergence_m: 0.001
        convergence_rad: 0.0001
        kiss_voxel_m: 0.1
        nn: grid
        nn_grid_m: 0.025
        nn_kernel: compiled
      q_diag_per_s:
      - 0.001
      - 0.001
      - 0.005
      - 1.0e-05
      - 1.0e-05
      q_motion:
      - 0.0
      - 0.0
      r_sigma:
      - 0.5
      - 0.5
      - 0.25
      gate_probability: 0.95
      init_sigma:
      - 0.05
      - 0.05
      - 0.02
      init_perturbation:
      - 0.0
      - 0.0
      - 0.0
      lost_after_s: 5.0
      yaw_rate_source: gyro
      motion_model: velocity
  - label: ekf[kiss]/perturbed_start
    kind: ekf
    sequences: null
    protocol:
      magnitudes:
      - - 0.5
        - 10.0
      - - 1.0
        - 20.0
      directions: 4
      window_s: 29.0
      seed: 0
      success:
        settle_s: 10.0
        lock_error_m: 0.3
        lock_heading_deg: 10.0
      start_sigma: magnitude
      kind: perturbed_start
    config:
      icp:
        engine: kiss
        max_correspondence_m: 0.5
        trim_ratio: 0.85
        min_pairs: 7
        max_iterations: 5
        convergence_m: 0.001
        convergence_rad: 0.0001
        kiss_voxel_m: 0.1
        nn: kdtree
        nn_grid_m: 0.025
        nn_kernel: compiled
      q_diag_per_s:
      - 0.001
      - 0.001
      - 0.005
      - 1.0e-05
      - 1.0e-05
      q_motion:
      - 0.0
      - 0.0
      r_sigma:
      - 0.5
      - 0.5
      - 0.25
      gate_probability: 0.95
      init_sigma:
      - 0.05
      - 0.05
      - 0.02
      init_perturbation:
      - 0.0
      - 0.0
      - 0.0
      lost_after_s: 5.0
      yaw_rate_source: gyro
      motion_model: velocity
