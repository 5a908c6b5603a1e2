# The control of the paper matrix's localization claims (issue 40): the same trials and protocols, for
# RaGNNarok and Naive, in reference maps built from the same mapping trials at the true poses instead of
# lidar SLAM's (map_source: ground_truth). The paper report's Summary shows each claim's verdict here
# beside its own (bench/paper.yaml: control: paper_true_maps). The front-end cells are the paper
# matrix's own (the same computation, shared through the cache).
#   ragnnarok bench bench/studies/paper_true_maps.yaml
# Relative paths resolve against this file's folder.
name: paper_true_maps
description: >-
  RaGNNarok vs Naive on the paper preset's trials, localizing in true-pose reference maps (each
  environment's mapping trial's scans at its true poses): tracking (EKF + point-to-point ICP and
  KISS-ICP), kidnapped restarts and perturbed starts as in bench/paper.yaml.
data_root: ../../work/data
cache_dir: ../../work/cache
maps_dir: ../../work/maps_true_poses_paper
results_dir: ../../work/results
map_source: ground_truth
seed: 0
datasets:
  - name: paper
    kind: preset
    preset: paper
    seed: 0
frontends:
  - name: naive
  - name: ragnnarok
backends:
  - kind: ekf
    params: {icp: {engine: p2p}}
  - kind: ekf
    params: {icp: {engine: kiss}}
  - kind: ekf
    params: {icp: {engine: p2p, nn: grid}}
    protocol:
      kind: kidnapped
      magnitudes: [[0.25, 5], [0.5, 10], [1.0, 20], [1.5, 30], [2.0, 40]]
      directions: 4
      restarts: 3
      window_s: 29.0
  - kind: ekf
    params: {icp: {engine: kiss}}
    protocol: {kind: perturbed_start, magnitudes: [[0.5, 10], [1.0, 20]], directions: 4, window_s: 29.0}
