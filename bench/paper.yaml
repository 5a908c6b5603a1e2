# The paper's tables on the simulator's `paper` preset (33 trials, 57,641 frames; the 30 val + test trials evaluated):
# Table II (point-cloud quality); Table III under the tracking protocol (EKF + ICP from the true start, our
# point-to-point ICP and KISS-ICP, dead reckoning; Open3D ICP runs in the quick matrix only, for this run's
# time) and under the discriminating protocols (kidnapped restarts
# with a grid of initial errors: the convergence basin; perturbed starts with KISS-ICP); Figure 7 (radar SLAM
# maps vs the lidar map on one test trial); Table I. `ragnnarok reproduce --paper` runs it; wall time: README.
name: paper
description: >-
  The paper's tables on the simulator's `paper` preset (seed 0). Seen = env2_basement's validation
  trial; unseen = the 29 test trials of env1_office and env3_hall. Reference maps: lidar SLAM on one
  mapping trial per environment (furniture moved since). Table III under three protocols: tracking
  from the true start (the paper's protocol), kidnapped restarts from seeded wrong poses (3 per trial,
  5 initial-error levels x 4 directions, 29 s each) and perturbed starts (KISS-ICP, 2 levels x 4
  directions).
seed: 0
control: paper_true_maps  # bench/studies/paper_true_maps.yaml: the same trials in true-pose maps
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
  - name: radcloud      # shipped weights (fp16, 15 MB): ragnnarok/models/checkpoints/radcloud_sim_paper
  - name: radarhd       # shipped weights (fp16, 35 MB). UNet1 costs about 0.6 s per frame here: every 20th frame (1 Hz), stated in the report
    params: {infer_every: 20}
  - name: oracle        # a perfect ghost remover (truth labels): what removal alone can give
  - name: lidar
backends:
  - kind: ekf
    params: {icp: {engine: p2p}}
  - kind: ekf
    params: {icp: {engine: kiss}}
  - kind: ekf           # the convergence basin: kidnapped restarts, point-to-point ICP with grid lookups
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
  - kind: dead_reckoning
  - kind: rio           # radar-inertial odometry (Doppler speed + gyro) against the truth and the wheels
    params: {source: radar_imu}
  - kind: slam          # radar SLAM on the simulator (bench/presets/slam/radar_simulator.yaml)
    preset: radar_simulator
    sequences: ["env1_office_t00"]
  - kind: mapping
    sequences: ["env1_office_t00"]
latency:
  enabled: true
  frames: 200
  radcloud_runs: 30
  radarhd_runs: 5
