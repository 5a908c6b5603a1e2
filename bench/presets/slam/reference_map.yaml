# The reference-map runs (bench/maps.py): lidar SLAM on each environment's mapping trial.
# The SLAM that holds up on the real laser logs, as it is: its defaults (odometry bias state,
# multi-start scan factors, aliasing test, correlative loop search, GNC, revisit factors).
# Chosen on the mapping trials of the built-in and generated plans, no test trial: decision record 0012.
description: lidar SLAM of the reference maps (the real-log SLAM defaults)
params: {}
