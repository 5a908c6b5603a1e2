# The quick matrix: CI and demo (the README's main job via `ragnnarok reproduce --quick`).
# 4 simulated trials of 300 frames; the 3 evaluated ones (env2 val = seen; env1, env3 test = unseen).
name: quick
description: >-
  Quick matrix on the simulator's `quick` preset (seed 0): every built-in front end (and the
  authors' checkpoints and RadCloud where present) x EKF + ICP, dead reckoning, pose-graph SLAM
  and occupancy mapping; Table I on this machine.
seed: 0
datasets:
  - name: quick
    kind: preset
    preset: quick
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
  - name: radcloud      # shipped weights (fp16, 15 MB): ragnnarok/models/checkpoints/radcloud_sim_paper
  - name: radarhd       # shipped weights (fp16, 35 MB). UNet1 costs about 0.6 s per frame here: run on every 20th frame (1 Hz), stated in the report
    params: {infer_every: 20}
  - name: oracle        # a perfect ghost remover (truth labels): the reference for what removal can give
  - name: lidar
backends:
  - kind: ekf
    params: {icp: {engine: p2p}}
  - kind: ekf
    params: {icp: {engine: open3d}}
  - kind: ekf           # the discriminating protocols (issue 10), small: 15 s trials
    params: {icp: {engine: p2p}}
    protocol: {kind: perturbed_start, magnitudes: [[0.5, 10], [1.0, 20]], directions: 4, window_s: null}
  - kind: ekf
    params: {icp: {engine: p2p}}
    protocol: {kind: kidnapped, magnitudes: [[0.5, 10], [1.0, 20]], directions: 4, restarts: 1, window_s: 12.0}
  - kind: dead_reckoning
  - kind: slam          # the loop settings of the reference maps (bench/maps.py REFERENCE_MAP_SLAM): the real-log
    # defaults (one closure per keyframe, aliasing test, correlative search) made the env2_basement mapping run worse
    # and the simulator's wheel odometry model: no bias state, (0.02, 0.02, 0.01) + (0.05, 0.05, 0.12) per
    # metre, the real-log defaults before the bias state (their tight sigmas are the real matrix's odometry);
    # no revisit factors and the loop search at every keyframe (both chosen on the real Intel log after
    # these matrices were built)
    params: {keyframe_dist_m: 0.3, submap_keyframes: 10, loop_min_gap: 60, loop_max_per_keyframe: 3,
             loop_ambiguity_m: 0.0, loop_correlative_m: 0.0, odom_bias: false, odom_sigma_base: [0.02, 0.02, 0.01],
             odom_sigma_per_m: [0.05, 0.05, 0.12], revisit_factors: false,
             loop_every: 1}
    sequences: ["env1_office_t00"]
  - kind: mapping
    sequences: ["env1_office_t00"]
latency:
  enabled: true
  frames: 200
  radcloud_runs: 10
  radarhd_runs: 3
