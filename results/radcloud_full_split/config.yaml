name: radcloud_full_split
description: ''
seed: 0
data_root: /work/main/work/data
cache_dir: /work/main/work/cache
maps_dir: /work/main/work/maps
results_dir: /work/main/work/results
datasets:
- name: paper_val
  kind: preset
  preset: paper
  path: null
  seed: 0
  groups:
    val: seen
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
- params:
    checkpoint: /work/main/build/radcloud_stride4/model.pth
  sweep: {}
  name: radcloud
  label: radcloud[stride4]
  optional: false
- params:
    checkpoint: /work/main/build/radcloud_full/model.pth
  sweep: {}
  name: radcloud
  label: radcloud[full]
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
latency:
  enabled: false
  frames: 200
  radcloud_runs: 30
  radarhd_runs: 5
figures: true
map_tolerance_m: 0.2
base_dir: /work/main/bench/studies
expanded:
  frontends:
  - label: naive
    name: naive
    params:
      compensate_latency: true
      yaw_rate_source: gyro
    optional: false
    family: naive
  - label: radcloud[stride4]
    name: radcloud
    params:
      checkpoint: /work/main/build/radcloud_stride4/model.pth
      threshold: 0.5
      radar: front
      seed: 0
      compensate_latency: true
    optional: false
    family: radcloud[stride4]
  - label: radcloud[full]
    name: radcloud
    params:
      checkpoint: /work/main/build/radcloud_full/model.pth
      threshold: 0.5
      radar: front
      seed: 0
      compensate_latency: true
    optional: false
    family: radcloud[full]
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
