# The warehouse case of issue 40 (decision 0026): four generated warehouse plans with rack rows
# (bench/plans/warehouses/), localized in reference maps whose mapping run took the coverage route.
# Run both studies and compare their map tables and rates:
#   ragnnarok bench bench/studies/warehouse_random_maps.yaml
#   ragnnarok bench bench/studies/warehouse_coverage_maps.yaml
# Relative paths resolve against this file's folder.
name: warehouse_coverage_maps
description: >-
  Naive, RaGNNarok and lidar over 4 generated warehouse plans x 2 trials of 60 s (the generalisation
  matrix's protocols: tracking, kidnapped restarts, perturbed starts) in reference maps from lidar SLAM on a
  mapping run on the coverage route (a tour through every aisle and back).
data_root: ../../work/data
cache_dir: ../../work/cache
maps_dir: ../../work/maps_warehouse_coverage
results_dir: ../../work/results
map_route: coverage
seed: 0
datasets:
  - name: warehouses
    kind: simulate
    environments: ["../plans/warehouses/warehouse_*.yaml"]
    trials: 2
    frames: 1200
    split: test
frontends:
  - name: naive
  - name: ragnnarok
  - name: lidar
backends:
  - kind: ekf
    params: {icp: {engine: p2p}}
  - kind: ekf
    params: {icp: {engine: p2p, nn: grid}}
    protocol:
      kind: kidnapped
      magnitudes: [[0.25, 5], [0.5, 10], [1.0, 20], [1.5, 30], [2.0, 40]]
      directions: 4
      restarts: 2
      window_s: 29.0
  - kind: ekf
    params: {icp: {engine: kiss}}
    protocol: {kind: perturbed_start, magnitudes: [[0.5, 10], [1.0, 20]], directions: 4, window_s: 29.0}
