# The deep-learning baselines beside RaGNNarok on the quick preset's first 100 frames per
# evaluated trial (RadarHD's UNet1 costs about 2.4 s per frame on this CPU). RadCloud and
# RadarHD weights are not in git (31 MB / 70 MB): train them first (README, "Baselines");
# where they are absent their rows are skipped with a note.
name: baselines
description: >-
  Naive, RaGNNarok, RadCloud and RadarHD on the simulator's `quick` preset, first 100 frames of
  each evaluated trial (seen: env2_basement t03; unseen: env1_office t00, env3_hall t00), EKF + ICP
  and dead reckoning. Both baselines were trained on env2_basement only, within a CPU budget
  (see "Models" below): they are under-trained, and the report says by how much.
seed: 0
datasets:
  - name: quick100
    kind: preset
    preset: quick
    seed: 0
    max_frames: 100
frontends:
  - name: naive
  - name: ragnnarok
  - name: radcloud
    optional: true
  - name: radarhd
    optional: true
  - name: lidar
backends:
  - kind: ekf
    params: {icp: {engine: p2p}}
  - kind: dead_reckoning
