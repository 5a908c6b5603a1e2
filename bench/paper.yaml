# The paper's tables on the simulator's `paper` preset (33 trials, 57,641 frames; the 30 val + test trials evaluated):
# Table II (point-cloud quality), Table III (EKF + ICP with our point-to-point ICP and KISS-ICP,
# dead reckoning), Figure 7 (radar SLAM maps vs the lidar map on one test trial), Table I.
# `ragnnarok reproduce --paper` runs it; expected wall time on a 2-core machine in the README.
name: paper
description: >-
  The paper's tables on the simulator's `paper` preset (seed 0). Seen = env2_basement's validation
  trial; unseen = the 29 test trials of env1_office and env3_hall. RadCloud is not in this matrix:
  its U-Net costs about 50 ms per frame on this CPU (about 45 min for the test frames alone); it is
  in the quick matrix.
seed: 0
datasets:
  - name: paper
    kind: preset
    preset: paper
    seed: 0
frontends:
  - name: naive
  - name: ragnnarok_velocity
  - name: ragnnarok_grid
  - name: ragnnarok
  - name: ragnnarok
    label: ragnnarok[authors_final]
    params: {checkpoint: ../shared/fixtures/authors_checkpoints/RaGNNarok_final_RaGNNarok_ds.pth}
    optional: true
  - name: ragnnarok
    label: ragnnarok[authors_paper_era]
    params: {checkpoint: ../shared/fixtures/authors_checkpoints/Sage_10fp_20fh_0_50_th_5mRng_0_2_res.pth}
    optional: true
  - name: lidar
backends:
  - kind: ekf
    params: {icp: {engine: p2p}}
  - kind: ekf
    params: {icp: {engine: kiss}}
  - kind: dead_reckoning
  - kind: slam
    params: {keyframe_dist_m: 0.3, submap_keyframes: 10, loop_min_gap: 60}
    sequences: ["env1_office_t00"]
  - kind: mapping
    sequences: ["env1_office_t00"]
latency:
  enabled: true
  frames: 200
  radcloud_runs: 30
  radarhd_runs: 5
