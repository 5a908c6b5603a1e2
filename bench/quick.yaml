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
  - kind: slam          # radar SLAM on the simulator (bench/presets/slam/radar_simulator.yaml)
    preset: radar_simulator
    sequences: ["env1_office_t00"]
  - kind: mapping
    sequences: ["env1_office_t00"]
latency:
  enabled: true
  frames: 200
  radcloud_runs: 10
  radarhd_runs: 3
