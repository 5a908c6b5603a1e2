name: baselines
description: RadarHD at frame strides 1, 5 and 20 beside Naive, RadCloud and RaGNNarok
  on three test trials of the simulator's `paper` preset (env1_office t00 and t01,
  env3_hall t00; first 300 frames each), EKF + ICP and dead reckoning. Both baselines
  were trained on env2_basement only (see "Models").
seed: 0
data_root: work/data
cache_dir: work/cache
maps_dir: work/maps
results_dir: work/results
datasets:
- name: stride3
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
  max_frames: 300
  sequences:
  - env1_office_t00
  - env1_office_t01
  - env3_hall_t00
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
- params: {}
  sweep: {}
  name: radcloud
  label: null
  optional: false
- params: {}
  sweep:
    infer_every:
    - 1
    - 5
    - 20
  name: radarhd
  label: null
  optional: false
- params: {}
  sweep: {}
  name: lidar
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
- params: {}
  sweep: {}
  kind: dead_reckoning
  label: null
  preset: null
  sequences: null
  protocol:
    kind: tracking
latency:
  enabled: false
  frames: 200
  radcloud_runs: 30
  radarhd_runs: 5
figures: true
map_tolerance_m: 0.2
map_source: slam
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
  - label: radcloud
    name: radcloud
    params:
      checkpoint: null
      engine: onnx_int8
      threshold: 0.5
      radar: front
      seed: 0
      compensate_latency: true
    optional: false
    family: radcloud
  - label: radarhd[infer_every=1]
    name: radarhd
    params:
      checkpoint: null
      engine: onnx_int8
      infer_every: 1
      threshold: 2
      radar: front
      seed: 0
      compensate_latency: true
    optional: false
    family: radarhd
  - label: radarhd[infer_every=5]
    name: radarhd
    params:
      checkpoint: null
      engine: onnx_int8
      infer_every: 5
      threshold: 2
      radar: front
      seed: 0
      compensate_latency: true
    optional: false
    family: radarhd
  - label: radarhd[infer_every=20]
    name: radarhd
    params:
      checkpoint: null
      engine: onnx_int8
      infer_every: 20
      threshold: 2
      radar: front
      seed: 0
      compensate_latency: true
    optional: false
    family: radarhd
  - label: lidar
    name: lidar
    params: {}
    optional: false
    family: lidar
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
  - label: dead_reckoning
    kind: dead_reckoning
    sequences: null
    protocol:
      kind: tracking
    config:
      yaw_rate_source: gyro
      source: integrate
