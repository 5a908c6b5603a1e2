# The reference-map runs (bench/run/maps.py): lidar SLAM on each environment's mapping trial.
# The SLAM that holds up on the real laser logs (odometry bias state, multi-start scan factors,
# aliasing test, correlative loop search, GNC, revisit factors), chosen on the mapping trials of the
# built-in and generated plans, no test trial: decision record 0012. Two exceptions: the scan factors
# stay known inliers of GNC and start from five headings, as when the maps were chosen; the real logs'
# changes (decisions 0019, 0020) were decided on Intel and have not been tried on the mapping trials.
description: lidar SLAM of the reference maps (the real-log SLAM, scan factors known inliers)
params:
  optimiser: {gnc_unknowns: loops}       # GNC may switch off closures only (decision 0004)
  scan: {start_yaw_offsets_rad: [-0.035, -0.0175, 0.0175, 0.035]}  # five starts per scan factor (decision 0020)
