# The paper matrix (bench/paper.yaml) without the two deep-learning baselines, RadCloud and RadarHD: their
# inference on the paper preset's evaluated frames (RadCloud every frame, RadarHD every 20th) costs about
# 80 core-minutes here, which is the part of `reproduce --paper` that makes it long. Everything else is
# identical (same datasets, back ends, protocols and seeds; the cache is shared, so a later
# `ragnnarok bench paper` reuses every cell of this run and adds the baselines' rows).
name: paper_core
description: >-
  The paper matrix without RadCloud and RadarHD (their rows: `ragnnarok bench paper`). The paper's tables on the simulator's `paper` preset (seed 0). Seen = env2_basement's validation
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
