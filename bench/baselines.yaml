# The deep-learning baselines beside Naive and RaGNNarok on the paper preset's evaluated trials,
# first 100 frames of each (30 trials, 3,000 frames; RadarHD's UNet1 costs about 0.65 s per
# frame on this CPU, so the whole test set would take about 9 hours).
# RadCloud's weights are not in git (31 MB): train it first (README); absent, its rows are
# skipped with a note. RadarHD is not in this matrix: after the CPU budget (1,523 s, 3.8 epochs
# of 264 samples) its output image is above threshold almost everywhere (all 131,072
# pixels >= 2; 131,068 of them >= 18, the validation-F1 choice), so its "cloud" would be the
# whole image.
# With weights trained to convergence, add:  - {name: radarhd, optional: true}
name: baselines
description: >-
  Naive, RaGNNarok and RadCloud on the simulator's `paper` preset (seed 0), first 100
  frames of each evaluated trial (seen: env2_basement t03; unseen: the 29 test trials of
  env1_office and env3_hall), EKF + ICP and dead reckoning. RadCloud was trained on
  env2_basement only within a CPU budget (see "Models" below): it is under-trained, and the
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
  - name: lidar
backends:
  - kind: ekf
    params: {icp: {engine: p2p}}
  - kind: dead_reckoning
