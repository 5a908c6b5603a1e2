# The plugin demo's matrix: both plugins beside built-ins on the quick preset (relative paths resolve
# against this file's folder).
name: plugin_demo
data_root: ../../work/data
cache_dir: ../../work/cache
maps_dir: ../../work/maps
results_dir: ../../work/results
datasets:
  - {name: quick, kind: preset, preset: quick}
frontends:
  - name: naive
  - name: snr_threshold
    sweep: {min_snr_db: [12.0, 18.0]}
backends:
  - kind: ekf
  - kind: offset_odometry
  - kind: dead_reckoning
