# The control of the generalisation matrix's localization claims (issue 40): the same unseen floor
# plans, trials and protocols, for RaGNNarok and Naive, in reference maps built from the same mapping
# runs (the coverage route) at the true poses instead of lidar SLAM's (map_source: ground_truth). Where a verdict here
# differs from bench/generalisation.yaml's, the map pipeline made it.
#   ragnnarok bench bench/studies/generalisation_true_maps.yaml
# Relative paths resolve against this file's folder.
name: generalisation_true_maps
description: >-
  RaGNNarok vs Naive over the 36 unseen floor plans of the generalisation matrix x 2 trials, localizing
  in true-pose reference maps (the coverage mapping run's scans at its true poses): tracking, kidnapped
  restarts and perturbed starts as in bench/generalisation.yaml.
data_root: ../../work/data
cache_dir: ../../work/cache
maps_dir: ../../work/maps_true_poses_coverage  # beside the random-route true-pose maps, not over them
results_dir: ../../work/results
map_source: ground_truth
map_route: coverage
seed: 0
datasets:
  - name: generalisation
    kind: simulate
    environments: ["../plans/plan_*.yaml", "../plans/warehouses/warehouse_*.yaml", env1_office, env3_hall]
    trials: 2
    frames: 1200
    split: test
frontends:
  - name: naive
  - name: ragnnarok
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
