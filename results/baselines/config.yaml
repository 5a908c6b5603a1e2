name: baselines
description: 'Naive, RaGNNarok, RadCloud and RadarHD on the simulator''s `paper` preset
  (seed 0), first 100 frames of each evaluated trial (seen: env2_basement t03; unseen:
  the 29 test trials of env1_office and env3_hall), EKF + ICP and dead reckoning.
  Both baselines were trained on env2_basement only within a CPU budget (see "Models"
  below): they are under-trained, and the report says so.'
seed: 0
data_root: data
cache_dir: cache
maps_dir: maps
results_dir: results
datasets:
- name: paper100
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
  max_frames: 100
frontends:
- name: naive
  label: null
  params: {}
  sweep: {}
  optional: false
- name: ragnnarok
  label: null
  params: {}
  sweep: {}
  optional: false
- name: radcloud
  label: null
  params: {}
  sweep: {}
  optional: true
- name: radarhd
  label: null
  params: {}
  sweep: {}
  optional: true
- name: lidar
  label: null
  params: {}
  sweep: {}
  optional: false
backends:
- kind: ekf
  label: null
  params:
    icp:
      engine: p2p
  sweep: {}
  sequences: null
- kind: dead_reckoning
  label: null
  params: {}
  sweep: {}
  sequences: null
latency:
  enabled: false
  frames: 200
  radcloud_runs: 30
  radarhd_runs: 5
figures: true
expanded:
  frontends:
  - label: naive
    name: naive
    params: {}
    optional: false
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
    optional: false
  - label: radcloud
    name: radcloud
    params:
      checkpoint: null
      threshold: 0.5
      radar: front
      seed: 0
    optional: true
  - label: radarhd
    name: radarhd
    params:
      checkpoint: null
      threshold: 2
      radar: front
      seed: 0
    optional: true
  - label: lidar
    name: lidar
    params: {}
    optional: false
  backends:
  - label: ekf[p2p]
    kind: ekf
    sequences: null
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
    config:
      yaw_rate_source: gyro
      source: integrate
