# EKF + ICP on logs with one scan every ~3 s (the real CARMEN logs; bench/run/logs.py, `localize-log`).
description: EKF on sparse laser logs
params:
  icp: {max_correspondence_m: 0.5, trim_ratio: 0.8, min_pairs: 20, max_iterations: 20}  # more iterations than at 20 Hz
  yaw_rate_source: wheel                 # the log's odometry increments carry the turn
  q_motion: [0.2, 0.2]                   # motion-proportional process noise
  r_sigma: [0.1, 0.1, 0.05]              # ICP pose update sigma (m, m, rad)
  motion_model: odometry_increment       # odometry increments as the motion model
