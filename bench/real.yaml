# Real data in ../shared/fixtures: the five Radish CARMEN laser logs (lidar front end; each scan's
# odometry, the pose its FLASER line carries, is already corrected, so seeded drift is re-integrated
# and reported) and the real TI radar bag
# (radar + IMU, no wheels, no ground truth: label-free metrics, radar-inertial odometry). Robustness (issue 13): every
# log with three drift seeds at the base drift (2 % scale, 0.01 rad/m) and at twice that; EKF + ICP in
# the corrected-pose map on the base drift, seed 0. The SLAM parameters were chosen on the Intel log only
# (the development log); the other four are held out.
name: real
description: >-
  Real laser logs (Radish, corrected poses as reference): GTSAM pose-graph SLAM from drifted odometry
  (three seeds x two drift strengths per log), EKF + ICP in the map built from the corrected poses, and
  the drifted odometry itself; the real TI mmWave ROS bag (radar + IMU, no ground truth) through
  the naive and RaGNNarok front ends and its ablations (motion from Doppler + gyro) and radar-inertial odometry, scored
  with the label-free metrics.
seed: 0
datasets:
  - {name: intel_s0, kind: carmen, path: ../shared/fixtures/real_lidar/intel-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 0}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", "ekf[p2p]", drifted_odometry, "external[kiss_slam]", "external[kiss_slam_odom]"], optional: true}
  - {name: intel_s1, kind: carmen, path: ../shared/fixtures/real_lidar/intel-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 1}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: intel_s2, kind: carmen, path: ../shared/fixtures/real_lidar/intel-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 2}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: intel_2x_s0, kind: carmen, path: ../shared/fixtures/real_lidar/intel-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 0}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: intel_2x_s1, kind: carmen, path: ../shared/fixtures/real_lidar/intel-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 1}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: intel_2x_s2, kind: carmen, path: ../shared/fixtures/real_lidar/intel-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 2}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: aces_s0, kind: carmen, path: ../shared/fixtures/real_lidar/aces-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 0}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", "ekf[p2p]", drifted_odometry, "external[kiss_slam]", "external[kiss_slam_odom]"], optional: true}
  - {name: aces_s1, kind: carmen, path: ../shared/fixtures/real_lidar/aces-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 1}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: aces_s2, kind: carmen, path: ../shared/fixtures/real_lidar/aces-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 2}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: aces_2x_s0, kind: carmen, path: ../shared/fixtures/real_lidar/aces-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 0}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: aces_2x_s1, kind: carmen, path: ../shared/fixtures/real_lidar/aces-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 1}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: aces_2x_s2, kind: carmen, path: ../shared/fixtures/real_lidar/aces-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 2}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: csail_s0, kind: carmen, path: ../shared/fixtures/real_lidar/csail-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 0}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", "ekf[p2p]", drifted_odometry, "external[kiss_slam]", "external[kiss_slam_odom]"], optional: true}
  - {name: csail_s1, kind: carmen, path: ../shared/fixtures/real_lidar/csail-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 1}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: csail_s2, kind: carmen, path: ../shared/fixtures/real_lidar/csail-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 2}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: csail_2x_s0, kind: carmen, path: ../shared/fixtures/real_lidar/csail-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 0}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: csail_2x_s1, kind: carmen, path: ../shared/fixtures/real_lidar/csail-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 1}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: csail_2x_s2, kind: carmen, path: ../shared/fixtures/real_lidar/csail-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 2}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: fhw_s0, kind: carmen, path: ../shared/fixtures/real_lidar/fhw-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 0}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", "ekf[p2p]", drifted_odometry, "external[kiss_slam]", "external[kiss_slam_odom]"], optional: true}
  - {name: fhw_s1, kind: carmen, path: ../shared/fixtures/real_lidar/fhw-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 1}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: fhw_s2, kind: carmen, path: ../shared/fixtures/real_lidar/fhw-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 2}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: fhw_2x_s0, kind: carmen, path: ../shared/fixtures/real_lidar/fhw-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 0}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: fhw_2x_s1, kind: carmen, path: ../shared/fixtures/real_lidar/fhw-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 1}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: fhw_2x_s2, kind: carmen, path: ../shared/fixtures/real_lidar/fhw-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 2}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: freiburg079_s0, kind: carmen, path: ../shared/fixtures/real_lidar/freiburg-079-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 0}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", "ekf[p2p]", drifted_odometry, "external[kiss_slam]", "external[kiss_slam_odom]"], optional: true}
  - {name: freiburg079_s1, kind: carmen, path: ../shared/fixtures/real_lidar/freiburg-079-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 1}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: freiburg079_s2, kind: carmen, path: ../shared/fixtures/real_lidar/freiburg-079-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.02, yaw_drift_rad_per_m: 0.01, seed: 2}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: freiburg079_2x_s0, kind: carmen, path: ../shared/fixtures/real_lidar/freiburg-079-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 0}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: freiburg079_2x_s1, kind: carmen, path: ../shared/fixtures/real_lidar/freiburg-079-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 1}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: freiburg079_2x_s2, kind: carmen, path: ../shared/fixtures/real_lidar/freiburg-079-corrected.log.gz, group: real,
     odometry_drift: {scale_error: 0.04, yaw_drift_rad_per_m: 0.02, seed: 2}, map: ground_truth,
     frontends: [lidar], backends: ["slam[isam2]", drifted_odometry, "external[kiss_slam_odom]"], optional: true}
  - {name: ti_radar_bag, kind: rosbag, path: ../shared/fixtures/real_radar/ti_mmwave_rospkg_demo.bag,
     calibration: ../shared/fixtures/real_radar/calib_ti_mmwave_rospkg_dataset.yaml, group: real,
     frontends: [naive, "ragnnarok[radar_doppler_3d]", "ragnnarok_velocity[radar_doppler_3d]",
                 "ragnnarok_grid[radar_doppler_3d]", "ragnnarok[radar_doppler_imu]"], backends: ["rio[3d]", "rio[planar]", "slam[rio]", "mapping[rio]"],
     optional: true}
frontends:
  - name: lidar
  - name: naive
  - name: ragnnarok     # the platform's 3D motion from the radar's Doppler (REVE) and the gyro: a handheld rig
    label: ragnnarok[radar_doppler_3d]
    params: {motion_source: radar_doppler_3d}
  - name: ragnnarok_velocity   # the ablations, with the same motion source
    label: ragnnarok_velocity[radar_doppler_3d]
    params: {motion_source: radar_doppler_3d}
  - name: ragnnarok_grid
    label: ragnnarok_grid[radar_doppler_3d]
    params: {motion_source: radar_doppler_3d}
  - name: ragnnarok     # the planar motion of a wheeled robot (forward speed, gyro yaw rate), for comparison
    label: ragnnarok[radar_doppler_imu]
    params: {motion_source: radar_doppler_imu}
backends:
  - kind: slam
    params: {optimiser: {mode: isam2, robust: huber}}
  - kind: ekf
    label: ekf[p2p]
    preset: sparse_log  # one scan every ~3 s (bench/presets/ekf/sparse_log.yaml)
    params: {icp: {engine: p2p}}
  - kind: dead_reckoning
    label: drifted_odometry
    params: {source: odom_pose}
  # The radar bag is a handheld rig (it moves sideways as much as forwards): radar-inertial odometry
  # with REVE's 3D Doppler ego-velocity, a gravity-aided tilt, zero-velocity and gyro-bias updates
  # (decision 0021) ...
  - kind: rio
    label: rio[3d]
    params: {source: radar_imu, motion_model: body_3d}
  # ... beside the planar model of a wheeled robot (forward speed only), for comparison
  - kind: rio
    label: rio[planar]
    params: {source: radar_imu, motion_model: planar}
  - kind: slam          # radar SLAM on the radar bag, radar-inertial odometry as its odometry
    label: slam[rio]
    params: {odometry: {source: rio, rio: {source: radar_imu, motion_model: body_3d}}}
  - kind: mapping       # every front end's map at the same poses (rio[3d]) over the same frames
    label: mapping[rio]
    params: {poses: rio}
  # The peer: PRBonn's kiss-slam on the same scans, scored from its trajectory files
  # (scripts/peer_kiss_slam.py writes them, in its own environment: kiss-slam pins numpy < 2.3).
  # As it ships (no odometry: one run per log, scored under the base drift's seed-0 dataset) ...
  - kind: external
    params: {folder: results/real_peer/none, pattern: "{sequence}.tum", format: tum, name: kiss_slam,
             association: interpolate, max_diff_s: 0.05}
  # ... and with each dataset's drifted odometry as its per-scan motion prior
  - kind: external
    params: {folder: results/real_peer/odometry, pattern: "{dataset}.tum", format: tum, name: kiss_slam_odom,
             association: interpolate, max_diff_s: 0.05}
