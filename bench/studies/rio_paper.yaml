# Radar-inertial odometry on the simulator, where the truth is known: the Doppler ego-speed and the
# trajectory of rio (Doppler speed + gyro; Doppler speed + Doppler yaw rate) against wheel dead
# reckoning, on the paper preset's validation and test trials (issue: radar recordings without
# wheels or truth). Nothing here is tuned: RIOConfig's defaults.
#   ragnnarok bench bench/studies/rio_paper.yaml
# Relative paths resolve against this file's folder.
name: rio_paper
data_root: ../../work/data
cache_dir: ../../work/cache
maps_dir: ../../work/maps
results_dir: ../../work/results
seed: 0
datasets:
  - name: paper
    kind: preset
    preset: paper
    seed: 0
frontends:
  - name: naive
backends:
  - kind: dead_reckoning
  - kind: rio
    params: {source: radar_imu}
  - kind: rio
    params: {source: radar}
latency:
  enabled: false
