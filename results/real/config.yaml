name: real
description: 'Real laser logs (Radish, corrected poses as reference): GTSAM pose-graph
  SLAM from drifted odometry, EKF + ICP in the map built from the corrected poses,
  and the drifted odometry itself; the real TI mmWave ROS bag through the naive radar
  front end.'
seed: 0
data_root: data
cache_dir: cache
maps_dir: maps
results_dir: results
datasets:
- name: intel
  kind: carmen
  preset: null
  path: ../shared/fixtures/real_lidar/intel-corrected.log.gz
  seed: 0
  groups:
    val: seen
    test: unseen
  group: real
  calibration: null
  odometry_drift:
    scale_error: 0.02
    yaw_drift_rad_per_m: 0.01
    seed: 0
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends: null
  optional: true
  max_frames: null
- name: aces
  kind: carmen
  preset: null
  path: ../shared/fixtures/real_lidar/aces-corrected.log.gz
  seed: 0
  groups:
    val: seen
    test: unseen
  group: real
  calibration: null
  odometry_drift:
    scale_error: 0.02
    yaw_drift_rad_per_m: 0.01
    seed: 0
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends: null
  optional: true
  max_frames: null
- name: csail
  kind: carmen
  preset: null
  path: ../shared/fixtures/real_lidar/csail-corrected.log.gz
  seed: 0
  groups:
    val: seen
    test: unseen
  group: real
  calibration: null
  odometry_drift:
    scale_error: 0.02
    yaw_drift_rad_per_m: 0.01
    seed: 0
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends: null
  optional: true
  max_frames: null
- name: fhw
  kind: carmen
  preset: null
  path: ../shared/fixtures/real_lidar/fhw-corrected.log.gz
  seed: 0
  groups:
    val: seen
    test: unseen
  group: real
  calibration: null
  odometry_drift:
    scale_error: 0.02
    yaw_drift_rad_per_m: 0.01
    seed: 0
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends: null
  optional: true
  max_frames: null
- name: freiburg079
  kind: carmen
  preset: null
  path: ../shared/fixtures/real_lidar/freiburg-079-corrected.log.gz
  seed: 0
  groups:
    val: seen
    test: unseen
  group: real
  calibration: null
  odometry_drift:
    scale_error: 0.02
    yaw_drift_rad_per_m: 0.01
    seed: 0
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends: null
  optional: true
  max_frames: null
- name: ti_radar_bag
  kind: rosbag
  preset: null
  path: ../shared/fixtures/real_radar/ti_mmwave_rospkg_demo.bag
  seed: 0
  groups:
    val: seen
    test: unseen
  group: real
  calibration: ../shared/fixtures/real_radar/calib_ti_mmwave_rospkg_dataset.yaml
  odometry_drift: null
  map: reference
  map_resolution_m: 0.05
  frontends:
  - naive
  backends: []
  optional: true
  max_frames: null
frontends:
- name: lidar
  label: null
  params: {}
  sweep: {}
  optional: false
- name: naive
  label: null
  params: {}
  sweep: {}
  optional: false
backends:
- kind: slam
  label: null
  params:
    mode: isam2
    robust: huber
  sweep: {}
  sequences: null
- kind: ekf
  label: ekf[p2p]
  params:
    icp:
      engine: p2p
      max_correspondence_m: 0.5
      trim_ratio: 0.8
      min_pairs: 20
      max_iterations: 20
    yaw_rate_source: wheel
    q_motion:
    - 0.2
    - 0.2
    r_sigma:
    - 0.1
    - 0.1
    - 0.05
    motion_model: odometry_increment
  sweep: {}
  sequences: null
- kind: dead_reckoning
  label: drifted_odometry
  params:
    source: odom_pose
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
  - label: lidar
    name: lidar
    params: {}
    optional: false
  - label: naive
    name: naive
    params: {}
    optional: false
  backends:
  - label: slam[isam2]
    kind: slam
    sequences: null
    config:
      keyframe_dist_m: 0.5
      keyframe_rot_rad: 0.35
      odom_sigma_base:
      - 0.02
      - 0.02
      - 0.01
      odom_sigma_per_m:
      - 0.05
      - 0.05
      - 0.03
      scan_icp:
        engine: p2p
        max_correspondence_m: 0.3
        trim_ratio: 0.9
        min_pairs: 20
        max_iterations: 30
        convergence_m: 0.001
        convergence_rad: 0.0001
        kiss_voxel_m: 0.1
        nn: kdtree
        nn_grid_m: 0.025
      scan_sigma:
      - 0.03
      - 0.03
      - 0.01
      scan_min_fitness: 0.5
      submap_keyframes: 5
      loop_radius_m: 3.0
      loop_min_gap: 40
      loop_icp:
        engine: p2p
        max_correspondence_m: 0.4
        trim_ratio: 0.9
        min_pairs: 30
        max_iterations: 40
        convergence_m: 0.001
        convergence_rad: 0.0001
        kiss_voxel_m: 0.1
        nn: kdtree
        nn_grid_m: 0.025
      loop_min_fitness: 0.6
      loop_max_rmse_m: 0.12
      loop_sigma:
      - 0.05
      - 0.05
      - 0.02
      loop_drift_per_sqrt_m:
      - 0.1
      - 0.1
      - 0.05
      loop_chi2_p: 0.999
      loop_every: 1
      robust: huber
      mode: isam2
  - label: ekf[p2p]
    kind: ekf
    sequences: null
    config:
      icp:
        engine: p2p
        max_correspondence_m: 0.5
        trim_ratio: 0.8
        min_pairs: 20
        max_iterations: 20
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
      - 0.2
      - 0.2
      r_sigma:
      - 0.1
      - 0.1
      - 0.05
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
      yaw_rate_source: wheel
      motion_model: odometry_increment
  - label: drifted_odometry
    kind: dead_reckoning
    sequences: null
    config:
      yaw_rate_source: gyro
      source: odom_pose
