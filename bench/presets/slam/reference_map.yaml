# The reference-map runs (bench/maps.py): lidar SLAM on each environment's mapping trial.
# Decision records 0006 and 0012: why these settings, and how they were chosen.
description: lidar SLAM of the reference maps
extends: simulator                       # the simulator preset's params, then these
params:
  loop_max_per_keyframe: 3               # up to three closures per keyframe
  loop_ambiguity_m: 0.0                  # no aliasing test
  loop_correlative_m: 0.0                # no correlative loop search
  icp_kernel: numpy                      # the numpy ICP loops
  scan_start_yaw_offsets_rad: []         # one start per scan match
  odom_sigma_per_m: [0.05, 0.05, 0.03]   # wheel-heading sigma 0.03 rad/m
