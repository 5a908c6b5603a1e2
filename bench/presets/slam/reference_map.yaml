# The reference-map runs (bench/maps.py): lidar SLAM on each environment's mapping trial.
# The SLAM that holds up on the real laser logs (odometry bias state, multi-start scan factors,
# aliasing test, correlative loop search, GNC, revisit factors), chosen on the mapping trials of the
# built-in and generated plans, no test trial: decision record 0012. One exception: the scan factors
# stay known inliers of GNC, as when the maps were chosen; the real logs' change (decision 0004) was
# decided on Intel and has not been tried on the mapping trials.
description: lidar SLAM of the reference maps (the real-log SLAM, scan factors known inliers)
params:
  optimiser: {gnc_unknowns: loops}       # GNC may switch off closures only (decision 0004)
