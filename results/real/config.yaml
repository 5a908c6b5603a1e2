name: real
description: 'Real laser logs (Radish, corrected poses as reference): GTSAM pose-graph
  SLAM from drifted odometry (three seeds x two drift strengths per log), EKF + ICP
  in the map built from the corrected poses, and the drifted odometry itself; the
  real TI mmWave ROS bag (radar + IMU, no ground truth) through the naive and RaGNNarok
  front ends and its ablations (motion from Doppler + gyro) and radar-inertial odometry,
  scored with the label-free metrics.'
seed: 0
data_root: work/data
cache_dir: work/cache
maps_dir: work/maps
results_dir: work/results
datasets:
- name: intel_s0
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
  backends:
  - slam[isam2]
  - ekf[p2p]
  - drifted_odometry
  - external[kiss_slam]
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: intel_s1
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
    seed: 1
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: intel_s2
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
    seed: 2
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: intel_2x_s0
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 0
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: intel_2x_s1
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 1
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: intel_2x_s2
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 2
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: aces_s0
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
  backends:
  - slam[isam2]
  - ekf[p2p]
  - drifted_odometry
  - external[kiss_slam]
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: aces_s1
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
    seed: 1
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: aces_s2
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
    seed: 2
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: aces_2x_s0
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 0
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: aces_2x_s1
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 1
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: aces_2x_s2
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 2
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: csail_s0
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
  backends:
  - slam[isam2]
  - ekf[p2p]
  - drifted_odometry
  - external[kiss_slam]
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: csail_s1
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
    seed: 1
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: csail_s2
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
    seed: 2
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: csail_2x_s0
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 0
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: csail_2x_s1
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 1
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: csail_2x_s2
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 2
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: fhw_s0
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
  backends:
  - slam[isam2]
  - ekf[p2p]
  - drifted_odometry
  - external[kiss_slam]
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: fhw_s1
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
    seed: 1
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: fhw_s2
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
    seed: 2
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: fhw_2x_s0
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 0
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: fhw_2x_s1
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 1
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: fhw_2x_s2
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 2
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: freiburg079_s0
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
  backends:
  - slam[isam2]
  - ekf[p2p]
  - drifted_odometry
  - external[kiss_slam]
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: freiburg079_s1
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
    seed: 1
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: freiburg079_s2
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
    seed: 2
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: freiburg079_2x_s0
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 0
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: freiburg079_2x_s1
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 1
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
- name: freiburg079_2x_s2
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
    scale_error: 0.04
    yaw_drift_rad_per_m: 0.02
    seed: 2
  map: ground_truth
  map_resolution_m: 0.05
  frontends:
  - lidar
  backends:
  - slam[isam2]
  - drifted_odometry
  - external[kiss_slam_odom]
  optional: true
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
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
  - ragnnarok[radar_doppler_3d]
  - ragnnarok_velocity[radar_doppler_3d]
  - ragnnarok_grid[radar_doppler_3d]
  - ragnnarok[radar_doppler_imu]
  backends:
  - rio[3d]
  - rio[planar]
  - slam[rio]
  - mapping[rio]
  optional: true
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
  name: lidar
  label: null
  optional: false
- params: {}
  sweep: {}
  name: naive
  label: null
  optional: false
- params:
    motion_source: radar_doppler_3d
  sweep: {}
  name: ragnnarok
  label: ragnnarok[radar_doppler_3d]
  optional: false
- params:
    motion_source: radar_doppler_3d
  sweep: {}
  name: ragnnarok_velocity
  label: ragnnarok_velocity[radar_doppler_3d]
  optional: false
- params:
    motion_source: radar_doppler_3d
  sweep: {}
  name: ragnnarok_grid
  label: ragnnarok_grid[radar_doppler_3d]
  optional: false
- params:
    motion_source: radar_doppler_imu
  sweep: {}
  name: ragnnarok
  label: ragnnarok[radar_doppler_imu]
  optional: false
backends:
- params:
    optimiser:
      mode: isam2
      robust: huber
  sweep: {}
  kind: slam
  label: null
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    icp:
      engine: p2p
  sweep: {}
  kind: ekf
  label: ekf[p2p]
  preset: sparse_log
  sequences: null
  protocol:
    kind: tracking
- params:
    source: odom_pose
  sweep: {}
  kind: dead_reckoning
  label: drifted_odometry
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    source: radar_imu
    motion_model: body_3d
  sweep: {}
  kind: rio
  label: rio[3d]
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    source: radar_imu
    motion_model: planar
  sweep: {}
  kind: rio
  label: rio[planar]
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    odometry:
      source: rio
      rio:
        source: radar_imu
        motion_model: body_3d
  sweep: {}
  kind: slam
  label: slam[rio]
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    poses: rio
  sweep: {}
  kind: mapping
  label: mapping[rio]
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    folder: results/real_peer/none
    pattern: '{sequence}.tum'
    format: tum
    name: kiss_slam
    association: interpolate
    max_diff_s: 0.05
  sweep: {}
  kind: external
  label: null
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    folder: results/real_peer/odometry
    pattern: '{dataset}.tum'
    format: tum
    name: kiss_slam_odom
    association: interpolate
    max_diff_s: 0.05
  sweep: {}
  kind: external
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
base_dir: .
expanded:
  frontends:
  - label: lidar
    name: lidar
    params: {}
    optional: false
    family: lidar
  - label: naive
    name: naive
    params:
      compensate_latency: true
      yaw_rate_source: gyro
    optional: false
    family: naive
  - label: ragnnarok[radar_doppler_3d]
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
      motion_source: radar_doppler_3d
      kernels: compiled
    optional: false
    family: ragnnarok[radar_doppler_3d]
  - label: ragnnarok_velocity[radar_doppler_3d]
    name: ragnnarok_velocity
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
      stage: velocity
      grid_threshold: 0.5
      output_points: detections
      compensate_latency: true
      motion_source: radar_doppler_3d
      kernels: compiled
    optional: false
    family: ragnnarok_velocity[radar_doppler_3d]
  - label: ragnnarok_grid[radar_doppler_3d]
    name: ragnnarok_grid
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
      stage: grid
      grid_threshold: 0.5
      output_points: detections
      compensate_latency: true
      motion_source: radar_doppler_3d
      kernels: compiled
    optional: false
    family: ragnnarok_grid[radar_doppler_3d]
  - label: ragnnarok[radar_doppler_imu]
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
      motion_source: radar_doppler_imu
      kernels: compiled
    optional: false
    family: ragnnarok[radar_doppler_imu]
  backends:
  - label: slam[isam2]
    kind: slam
    sequences: null
    protocol:
      kind: tracking
    config:
      keyframes:
        dist_m: 0.5
        rot_rad: 0.35
      odometry:
        source: wheel
        rio:
          source: radar_imu
          accel_sigma_mps2: 1.0
          omega_sigma_radps2: 1.0
          gyro_sigma_radps: 0.01
          doppler_sigma_mps: 0.03
          doppler_omega_sigma_radps: 0.05
          gate_probability: 0.997
          restart_after_rejected: 3
          motion_model: planar
          doppler_threshold_mps: 0.1
          zero_velocity_mps: 0.05
          zero_velocity_sigma_mps: 0.01
          bias_sigma_radps: 0.02
          bias_walk_radps2: 0.0001
          zero_rate_updates: imu_rest
        sigma_base:
        - 0.01
        - 0.01
        - 0.002
        sigma_per_m:
        - 0.01
        - 0.01
        - 0.003
        bias: true
        bias_prior_sigma:
        - 0.05
        - 0.05
        - 0.05
        bias_walk:
        - 0.0005
        - 0.0005
        - 0.0005
      scan:
        icp:
          engine: p2l
          max_correspondence_m: 0.5
          trim_ratio: 0.9
          min_pairs: 20
          max_iterations: 30
          convergence_m: 0.001
          convergence_rad: 0.0001
          kiss_voxel_m: 0.1
          nn: kdtree
          nn_grid_m: 0.025
          nn_kernel: compiled
        submap_keyframes: 5
        sigma:
        - 0.03
        - 0.03
        - 0.01
        covariance: icp
        min_fitness: 0.5
        start_yaw_offsets_rad: []
        good_fitness: 0.0
        yaw_seeds_rad:
        - -0.35
        - -0.17
        - 0.17
        - 0.35
      loops:
        every: 2
        min_gap: 40
        radius_m: 3.0
        search_max_m: 15.0
        drift_per_sqrt_m:
        - 0.1
        - 0.1
        - 0.05
        candidates: 3
        candidate_gap: 10
        max_per_keyframe: 1
        min_overlap: 0.3
        icp:
          engine: p2l
          max_correspondence_m: 0.5
          trim_ratio: 0.9
          min_pairs: 30
          max_iterations: 40
          convergence_m: 0.001
          convergence_rad: 0.0001
          kiss_voxel_m: 0.1
          nn: kdtree
          nn_grid_m: 0.025
          nn_kernel: compiled
        yaw_seeds: 1
        min_fitness: 0.6
        max_rmse_m: 0.05
        chi2_p: 0.999
        sigma:
        - 0.05
        - 0.05
        - 0.02
        ambiguity_m: 1.0
        ambiguity_fitness: 0.05
        correlative:
          half_width_m: 6.0
          step_m: 0.3
          search: bnb
          per_keyframe: 1
      revisits:
        enabled: true
        radius_m: 3.0
        max_shift_m: 0.3
        max_turn_rad: 0.05
      optimiser:
        mode: isam2
        isam2_every: 1
        robust: huber
        final_gnc: true
        gnc_unknowns: loops_and_scans
      icp_kernel: compiled
      map:
        resolution: 0.1
        l_occ: 0.85
        l_free: -0.4
        l_min: -4.0
        l_max: 4.0
        max_range_m: 10.0
        margin_m: 1.0
  - label: ekf[p2p]
    kind: ekf
    sequences: null
    protocol:
      kind: tracking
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
        nn_kernel: compiled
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
    protocol:
      kind: tracking
    config:
      yaw_rate_source: gyro
      source: odom_pose
  - label: rio[3d]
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
      motion_model: body_3d
      doppler_threshold_mps: 0.1
      zero_velocity_mps: 0.05
      zero_velocity_sigma_mps: 0.01
      bias_sigma_radps: 0.02
      bias_walk_radps2: 0.0001
      zero_rate_updates: imu_rest
  - label: rio[planar]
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
      motion_model: planar
      doppler_threshold_mps: 0.1
      zero_velocity_mps: 0.05
      zero_velocity_sigma_mps: 0.01
      bias_sigma_radps: 0.02
      bias_walk_radps2: 0.0001
      zero_rate_updates: imu_rest
  - label: slam[rio]
    kind: slam
    sequences: null
    protocol:
      kind: tracking
    config:
      keyframes:
        dist_m: 0.5
        rot_rad: 0.35
      odometry:
        source: rio
        rio:
          source: radar_imu
          accel_sigma_mps2: 1.0
          omega_sigma_radps2: 1.0
          gyro_sigma_radps: 0.01
          doppler_sigma_mps: 0.03
          doppler_omega_sigma_radps: 0.05
          gate_probability: 0.997
          restart_after_rejected: 3
          motion_model: body_3d
          doppler_threshold_mps: 0.1
          zero_velocity_mps: 0.05
          zero_velocity_sigma_mps: 0.01
          bias_sigma_radps: 0.02
          bias_walk_radps2: 0.0001
          zero_rate_updates: imu_rest
        sigma_base:
        - 0.01
        - 0.01
        - 0.002
        sigma_per_m:
        - 0.01
        - 0.01
        - 0.003
        bias: false
        bias_prior_sigma:
        - 0.05
        - 0.05
        - 0.05
        bias_walk:
        - 0.0005
        - 0.0005
        - 0.0005
      scan:
        icp:
          engine: p2l
          max_correspondence_m: 0.5
          trim_ratio: 0.9
          min_pairs: 20
          max_iterations: 30
          convergence_m: 0.001
          convergence_rad: 0.0001
          kiss_voxel_m: 0.1
          nn: kdtree
          nn_grid_m: 0.025
          nn_kernel: compiled
        submap_keyframes: 5
        sigma:
        - 0.03
        - 0.03
        - 0.01
        covariance: icp
        min_fitness: 0.5
        start_yaw_offsets_rad: []
        good_fitness: 0.0
        yaw_seeds_rad:
        - -0.35
        - -0.17
        - 0.17
        - 0.35
      loops:
        every: 2
        min_gap: 40
        radius_m: 3.0
        search_max_m: 15.0
        drift_per_sqrt_m:
        - 0.1
        - 0.1
        - 0.05
        candidates: 3
        candidate_gap: 10
        max_per_keyframe: 1
        min_overlap: 0.3
        icp:
          engine: p2l
          max_correspondence_m: 0.5
          trim_ratio: 0.9
          min_pairs: 30
          max_iterations: 40
          convergence_m: 0.001
          convergence_rad: 0.0001
          kiss_voxel_m: 0.1
          nn: kdtree
          nn_grid_m: 0.025
          nn_kernel: compiled
        yaw_seeds: 1
        min_fitness: 0.6
        max_rmse_m: 0.05
        chi2_p: 0.999
        sigma:
        - 0.05
        - 0.05
        - 0.02
        ambiguity_m: 1.0
        ambiguity_fitness: 0.05
        correlative:
          half_width_m: 6.0
          step_m: 0.3
          search: bnb
          per_keyframe: 1
      revisits:
        enabled: true
        radius_m: 3.0
        max_shift_m: 0.3
        max_turn_rad: 0.05
      optimiser:
        mode: isam2
        isam2_every: 1
        robust: huber
        final_gnc: true
        gnc_unknowns: loops_and_scans
      icp_kernel: compiled
      map:
        resolution: 0.1
        l_occ: 0.85
        l_free: -0.4
        l_min: -4.0
        l_max: 4.0
        max_range_m: 10.0
        margin_m: 1.0
  - label: mapping[rio]
    kind: mapping
    sequences: null
    protocol:
      kind: tracking
    config:
      map:
        resolution: 0.1
        l_occ: 0.85
        l_free: -0.4
        l_min: -4.0
        l_max: 4.0
        max_range_m: 10.0
        margin_m: 1.0
      poses: rio
      rio:
        source: radar_imu
        accel_sigma_mps2: 1.0
        omega_sigma_radps2: 1.0
        gyro_sigma_radps: 0.01
        doppler_sigma_mps: 0.03
        doppler_omega_sigma_radps: 0.05
        gate_probability: 0.997
        restart_after_rejected: 3
        motion_model: body_3d
        doppler_threshold_mps: 0.1
        zero_velocity_mps: 0.05
        zero_velocity_sigma_mps: 0.01
        bias_sigma_radps: 0.02
        bias_walk_radps2: 0.0001
        zero_rate_updates: imu_rest
  - label: external[kiss_slam]
    kind: external
    sequences: null
    protocol:
      kind: tracking
    config:
      folder: results/real_peer/none
      pattern: '{sequence}.tum'
      format: tum
      name: kiss_slam
      association: interpolate
      max_diff_s: 0.05
      align: start
      plane: 3d
      allow_outside: false
  - label: external[kiss_slam_odom]
    kind: external
    sequences: null
    protocol:
      kind: tracking
    config:
      folder: results/real_peer/odometry
      pattern: '{dataset}.tum'
      format: tum
      name: kiss_slam_odom
      association: interpolate
      max_diff_s: 0.05
      align: start
      plane: 3d
      allow_outside: false
