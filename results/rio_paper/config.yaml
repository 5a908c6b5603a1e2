name: rio_paper
description: ''
seed: 0
data_root: /work/paper_run/work/data
cache_dir: /work/main/work/cache
maps_dir: /work/main/work/maps
results_dir: /work/main/results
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
backends:
- params: {}
  sweep: {}
  kind: dead_reckoning
  label: null
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    source: radar_imu
  sweep: {}
  kind: rio
  label: null
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    source: radar
  sweep: {}
  kind: rio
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
  backends:
  - label: dead_reckoning
    kind: dead_reckoning
    sequences: null
    protocol:
      kind: tracking
    config:
      yaw_rate_source: gyro
      source: integrate
  - label: rio[radar_imu]
    kind: rio
    sequences: null
    protocol:
      kind: tracking
    config:
      source: radar_imu
      accel_sigma_mps2: 1.0
      omega_sigma_radps2: 1.0
      gyro_sigma_radps: 0.01
      doppler_sigma_mps: 0.03
      doppler_omega_sigma_radps: 0.05
      gate_probability: 0.997
      restart_after_rejected: 3
  - label: rio[radar]
    kind: rio
    sequences: null
    protocol:
      kind: tracking
    config:
      source: radar
      accel_sigma_mps2: 1.0
      omega_sigma_radps2: 1.0
      gyro_sigma_radps: 0.01
      doppler_sigma_mps: 0.03
      doppler_omega_sigma_radps: 0.05
      gate_probability: 0.997
      restart_after_rejected: 3
