# The deep-learning baselines beside Naive and RaGNNarok on the paper preset's evaluated trials,
# first 100 frames of each (30 trials, 3,000 frames; RadarHD's UNet1 costs about 0.65 s per
# frame on this CPU, so the whole test set would take about 9 hours).
# RadCloud's and RadarHD's weights are not in git (31 MB / 70 MB): train them first (README);
# where absent, their rows are skipped with a note. RadarHD decodes at its own threshold (>= 2).
name: baselines
description: >-
  Naive, RaGNNarok, RadCloud and RadarHD on the simulator's `paper` preset (seed 0), first 100
  frames of each evaluated trial (seen: env2_basement t03; unseen: the 29 test trials of
  env1_office and env3_hall), EKF + ICP and dead reckoning. Both baselines were trained on
  env2_basement only within a CPU budget (see "Models" below): they are under-trained, and the
  report says so.
seed: 0
datasets:
  - name: paper100
    kind: preset
    preset: paper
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
