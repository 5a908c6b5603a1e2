name: paper
description: 'The paper''s tables on the simulator''s `paper` preset (seed 0). Seen
  = env2_basement''s validation trial; unseen = the 29 test trials of env1_office
  and env3_hall. Reference maps: lidar SLAM on one mapping trial per environment (furniture
  moved since). Table III under three protocols: tracking from the true start (the
  paper''s protocol), kidnapped restarts from seeded wrong poses (3 per trial, 5 initial-error
  levels x 4 directions, 29 s each) and perturbed starts (KISS-ICP, 2 levels x 4 directions).'
seed: 0
data_root: work/data
cache_dir: work/cache
maps_dir: work/maps
results_dir: work/results
datasets:
- name: paper
  kind: preset
  preset: paper
  path: null
  seed: 0
  groups:
    val: seen
    test: unseen
  group: real
  calibration: null
  odometry_drift: null
  map: reference
  map_resolution_m: 0.05
  frontends: null
  backends: null
  optional: false
  repair: null
  topics: null
  max_frames: null
  sequences: null
  environments: null
  trials: 1
  frames: 600
  people: 2
  split: test
frontends:
- params: {}
  sweep: {}
  name: naive
  label: null
  optional: false
- params: {}
  sweep: {}
  name: ragnnarok_velocity
  label: null
  optional: false
- params: {}
  sweep: {}
  name: ragnnarok_grid
  label: null
  optional: false
- params: {}
  sweep: {}
  name: ragnnarok
  label: null
  optional: false
- params:
    checkpoint: ../shared/fixtures/authors_checkpoints/RaGNNarok_final_RaGNNarok_ds.pth
  sweep: {}
  name: ragnnarok
  label: ragnnarok[authors_final]
  optional: true
- params:
    checkpoint: ../shared/fixtures/authors_checkpoints/Sage_10fp_20fh_0_50_th_5mRng_0_2_res.pth
  sweep: {}
  name: ragnnarok
  label: ragnnarok[authors_paper_era]
  optional: true
- params: {}
  sweep: {}
  name: radcloud
  label: null
  optional: false
- params:
    infer_every: 20
  sweep: {}
  name: radarhd
  label: null
  optional: false
- params: {}
  sweep: {}
  name: oracle
  label: null
  optional: false
- params: {}
  sweep: {}
  name: lidar
  label: null
  optional: false
backends:
- params:
    icp:
      engine: p2p
  sweep: {}
  kind: ekf
  label: null
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    icp:
      engine: kiss
  sweep: {}
  kind: ekf
  label: null
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    icp:
      engine: p2p
      nn: grid
  sweep: {}
  kind: ekf
  label: null
  preset: null
  sequences: null
  protocol:
    magnitudes:
    - - 0.25
      - 5.0
    - - 0.5
      - 10.0
    - - 1.0
      - 20.0
    - - 1.5
      - 30.0
    - - 2.0
      - 40.0
    directions: 4
    window_s: 29.0
    seed: 0
    success:
      settle_s: 10.0
      lock_error_m: 0.3
      lock_heading_deg: 10.0
    start_sigma: magnitude
    kind: kidnapped
    restarts: 3
- params:
    icp:
      engine: kiss
  sweep: {}
  kind: ekf
  label: null
  preset: null
  sequences: null
  protocol:
    magnitudes:
    - - 0.5
      - 10.0
    - - 1.0
      - 20.0
    directions: 4
    window_s: 29.0
    seed: 0
    success:
      settle_s: 10.0
      lock_error_m: 0.3
      lock_heading_deg: 10.0
    start_sigma: magnitude
    kind: perturbed_start
- params: {}
  sweep: {}
  kind: dead_reckoning
  label: null
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params:
    source: radar_imu
  sweep: {}
  kind: rio
  label: null
  preset: null
  sequences: null
  protocol:
    kind: tracking
- params: {}
  sweep: {}
  kind: slam
  label: null
  preset: radar_simulator
  sequences:
  - env1_office_t00
  protocol:
    kind: tracking
- params: {}
  sweep: {}
  kind: mapping
  label: null
  preset: null
  sequences:
  - env1_office_t00
  protocol:
    kind: tracking
latency:
  enabled: true
  frames: 200
  radcloud_runs: 30
  radarhd_runs: 5
figures: true
map_tolerance_m: 0.2
map_source: slam
map_route: random
control: paper_true_maps
base_dir: .
expanded:
  frontends:
  - label: naive
    name: naive
    params:
      compensate_latency: true
      yaw_rate_source: gyro
    optional: false
    family: naive
  - label: ragnnarok_velocity
    name: ragnnarok_velocity
    params:
      min_range_m: 1.5
      velocity_threshold_mps: 0.05
      velocity_test: abs
      yaw_rate_source: gyro
      grid_resolution_m: 0.2
      grid_half_extent_m: 5.0
      grid_frames: 20
      graph_mode: knn
      graph_radius_m: 10.0
      max_neighbors: 32
      threshold: 0.5
      history_frames: 10
      checkpoint: null
      engine: numpy
      stage: velocity
      grid_threshold: 0.5
      output_points: detections
      compensate_latency: true
      motion_source: wheel
      kernels: compiled
    optional: false
    family: ragnnarok_velocity
  - label: ragnnarok_grid
    name: ragnnarok_grid
    params:
      min_range_m: 1.5
      velocity_threshold_mps: 0.05
      velocity_test: abs
      yaw_rate_source: gyro
      grid_resolution_m: 0.2
      grid_half_extent_m: 5.0
      grid_frames: 20
      graph_mode: knn
      graph_radius_m: 10.0
      max_neighbors: 32
      threshold: 0.5
      history_frames: 10
      checkpoint: null
      engine: numpy
      stage: grid
      grid_threshold: 0.5
      output_points: detections
      compensate_latency: true
      motion_source: wheel
      kernels: compiled
    optional: false
    family: ragnnarok_grid
  - label: ragnnarok
    name: ragnnarok
    params:
      min_range_m: 1.5
      velocity_threshold_mps: 0.05
      velocity_test: abs
      yaw_rate_source: gyro
      grid_resolution_m: 0.2
      grid_half_extent_m: 5.0
      grid_frames: 20
      graph_mode: knn
      graph_radius_m: 10.0
      max_neighbors: 32
      threshold: 0.5
      history_frames: 10
      checkpoint: null
      engine: numpy
      stage: gnn
      grid_threshold: 0.5
      output_points: detections
      compensate_latency: true
      motion_source: wheel
      kernels: compiled
    optional: false
    family: ragnnarok
  - label: ragnnarok[authors_final]
    name: ragnnarok
    params:
      min_range_m: 1.5
      velocity_threshold_mps: 0.05
      velocity_test: abs
      yaw_rate_source: gyro
      grid_resolution_m: 0.2
      grid_half_extent_m: 5.0
      grid_frames: 20
      graph_mode: knn
      graph_radius_m: 10.0
      max_neighbors: 32
      threshold: 0.5
      history_frames: 10
      checkpoint: ../shared/fixtures/authors_checkpoints/RaGNNarok_final_RaGNNarok_ds.pth
      engine: numpy
      stage: gnn
      grid_threshold: 0.5
      output_points: detections
      compensate_latency: true
      motion_source: wheel
      kernels: compiled
    optional: true
    family: ragnnarok[authors_final]
  - label: ragnnarok[authors_paper_era]
    name: ragnnarok
    params:
      min_range_m: 1.5
      velocity_threshold_mps: 0.05
      velocity_test: abs
      yaw_rate_source: gyro
      grid_resolution_m: 0.2
      grid_half_extent_m: 5.0
      grid_frames: 20
      graph_mode: knn
      graph_radius_m: 10.0
      max_neighbors: 32
      threshold: 0.5
      history_frames: 10
      checkpoint: ../shared/fixtures/authors_checkpoints/Sage_10fp_20fh_0_50_th_5mRng_0_2_res.pth
      engine: numpy
      stage: gnn
      grid_threshold: 0.5
      output_points: detections
      compensate_latency: true
      motion_source: wheel
      kernels: compiled
    optional: true
    family: ragnnarok[authors_paper_era]
  - label: radcloud
    name: radcloud
    params:
      checkpoint: null
      engine: onnx_int8
      threshold: 0.5
      radar: front
      seed: 0
      compensate_latency: true
    optional: false
    family: radcloud
  - label: radarhd
    name: radarhd
    params:
      checkpoint: null
      engine: onnx_int8
      infer_every: 20
      threshold: 2
      radar: front
      seed: 0
      compensate_latency: true
    optional: false
    family: radarhd
  - label: oracle
    name: oracle
    params:
      compensate_latency: true
      yaw_rate_source: gyro
      keep: valid_static
    optional: false
    family: oracle
  - label: lidar
    name: lidar
    params: {}
    optional: false
    family: lidar
  backends:
  - label: ekf[p2p]
    kind: ekf
    sequences: null
    protocol:
      kind: tracking
    config:
      icp:
        engine: p2p
        max_correspondence_m: 0.5
        trim_ratio: 0.85
        min_pairs: 7
        max_iterations: 5
        convergence_m: 0.001
        convergence_rad: 0.0001
        kiss_voxel_m: 0.1
        nn: kdtree
        nn_grid_m: 0.025
        nn_kernel: compiled
      q_diag_per_s:
      - 0.001
      - 0.001
      - 0.005
      - 1.0e-05
      - 1.0e-05
      q_motion:
      - 0.0
      - 0.0
      r_sigma:
      - 0.5
      - 0.5
      - 0.25
      gate_probability: 0.95
      init_sigma:
      - 0.05
      - 0.05
      - 0.02
      init_perturbation:
      - 0.0
      - 0.0
      - 0.0
      lost_after_s: 5.0
      yaw_rate_source: gyro
      motion_model: velocity
  - label: ekf[kiss]
    kind: ekf
    sequences: null
    protocol:
      kind: tracking
    config:
      icp:
        engine: kiss
        max_correspondence_m: 0.5
        trim_ratio: 0.85
        min_pairs: 7
        max_iterations: 5
        convergence_m: 0.001
        convergence_rad: 0.0001
        kiss_voxel_m: 0.1
        nn: kdtree
        nn_grid_m: 0.025
        nn_kernel: compiled
      q_diag_per_s:
      - 0.001
      - 0.001
      - 0.005
      - 1.0e-05
      - 1.0e-05
      q_motion:
      - 0.0
      - 0.0
      r_sigma:
      - 0.5
      - 0.5
      - 0.25
      gate_probability: 0.95
      init_sigma:
      - 0.05
      - 0.05
      - 0.02
      init_perturbation:
      - 0.0
      - 0.0
      - 0.0
      lost_after_s: 5.0
      yaw_rate_source: gyro
      motion_model: velocity
  - label: ekf[p2p/grid]/kidnapped
    kind: ekf
    sequences: null
    protocol:
      magnitudes:
      - - 0.25
        - 5.0
      - - 0.5
        - 10.0
      - - 1.0
        - 20.0
      - - 1.5
        - 30.0
      - - 2.0
        - 40.0
      directions: 4
      window_s: 29.0
      seed: 0
      success:
        settle_s: 10.0
        lock_error_m: 0.3
        lock_heading_deg: 10.0
      start_sigma: magnitude
      kind: kidnapped
      restarts: 3
    config:
      icp:
        engine: p2p
        max_correspondence_m: 0.5
        trim_ratio: 0.85
        min_pairs: 7
        max_iterations: 5
        convergence_m: 0.001
        convergence_rad: 0.0001
        kiss_voxel_m: 0.1
        nn: grid
        nn_grid_m: 0.025
        nn_kernel: compiled
      q_diag_per_s:
      - 0.001
      - 0.001
      - 0.005
      - 1.0e-05
      - 1.0e-05
      q_motion:
      - 0.0
      - 0.0
      r_sigma:
      - 0.5
      - 0.5
      - 0.25
      gate_probability: 0.95
      init_sigma:
      - 0.05
      - 0.05
      - 0.02
      init_perturbation:
      - 0.0
      - 0.0
      - 0.0
      lost_after_s: 5.0
      yaw_rate_source: gyro
      motion_model: velocity
  - label: ekf[kiss]/perturbed_start
    kind: ekf
    sequences: null
    protocol:
      magnitudes:
      - - 0.5
        - 10.0
      - - 1.0
        - 20.0
      directions: 4
      window_s: 29.0
      seed: 0
      success:
        settle_s: 10.0
        lock_error_m: 0.3
        lock_heading_deg: 10.0
      start_sigma: magnitude
      kind: perturbed_start
    config:
      icp:
        engine: kiss
        max_correspondence_m: 0.5
        trim_ratio: 0.85
        min_pairs: 7
        max_iterations: 5
        convergence_m: 0.001
        convergence_rad: 0.0001
        kiss_voxel_m: 0.1
        nn: kdtree
        nn_grid_m: 0.025
        nn_kernel: compiled
      q_diag_per_s:
      - 0.001
      - 0.001
      - 0.005
      - 1.0e-05
      - 1.0e-05
      q_motion:
      - 0.0
      - 0.0
      r_sigma:
      - 0.5
      - 0.5
      - 0.25
      gate_probability: 0.95
      init_sigma:
      - 0.05
      - 0.05
      - 0.02
      init_perturbation:
      - 0.0
      - 0.0
      - 0.0
      lost_after_s: 5.0
      yaw_rate_source: gyro
      motion_model: velocity
  - label: dead_reckoning
    kind: dead_reckoning
    sequences: null
    protocol:
      kind: tracking
    config:
      yaw_rate_source: gyro
      source: integrate
  - label: rio[radar_imu]
    kind: rio
    sequences: null
    protocol:
      kind: tracking
    config:
      source: radar_imu
      accel_sigma_mps2: 1.0
      omega_sigma_radps2: 1.0
      gyro_sigma_radps: 0.01
      doppler_sigma_mps: 0.03
      doppler_omega_sigma_radps: 0.05
      gate_probability: 0.997
      restart_after_rejected: 3
      motion_model: planar
      doppler_threshold_mps: 0.1
      zero_velocity_mps: 0.05
      zero_velocity_sigma_mps: 0.01
      bias_sigma_radps: 0.02
      bias_walk_radps2: 0.0001
      zero_rate_updates: imu_rest
  - label: slam[isam2]
    kind: slam
    sequences:
    - env1_office_t00
    protocol:
      kind: tracking
    config:
      keyframes:
        dist_m: 0.3
        rot_rad: 0.35
      odometry:
        source: wheel
        rio:
          source: radar_imu
          accel_sigma_mps2: 1.0
          omega_sigma_radps2: 1.0
          gyro_sigma_radps: 0.01
          doppler_sigma_mps: 0.03
          doppler_omega_sigma_radps: 0.05
          gate_probability: 0.997
          restart_after_rejected: 3
          motion_model: planar
          doppler_threshold_mps: 0.1
          zero_velocity_mps: 0.05
          zero_velocity_sigma_mps: 0.01
          bias_sigma_radps: 0.02
          bias_walk_radps2: 0.0001
          zero_rate_updates: imu_rest
        sigma_base:
        - 0.02
        - 0.02
        - 0.01
        sigma_per_m:
        - 0.05
        - 0.05
        - 0.12
        bias: false
        bias_prior_sigma:
        - 0.05
        - 0.05
        - 0.05
        bias_walk:
        - 0.0005
        - 0.0005
        - 0.0005
      scan:
        icp:
          engine: p2l
          max_correspondence_m: 0.5
          trim_ratio: 0.9
          min_pairs: 20
          max_iterations: 30
          convergence_m: 0.001
          convergence_rad: 0.0001
          kiss_voxel_m: 0.1
          nn: kdtree
          nn_grid_m: 0.025
          nn_kernel: compiled
        submap_keyframes: 10
        sigma:
        - 0.03
        - 0.03
        - 0.01
        covariance: icp
        min_fitness: 0.5
        start_yaw_offsets_rad:
        - -0.035
        - -0.0175
        - 0.0175
        - 0.035
        good_fitness: 0.0
        yaw_seeds_rad:
        - -0.35
        - -0.17
        - 0.17
        - 0.35
      loops:
        every: 1
        min_gap: 60
        radius_m: 3.0
        search_max_m: 15.0
        drift_per_sqrt_m:
        - 0.1
        - 0.1
        - 0.05
        candidates: 3
        candidate_gap: 10
        max_per_keyframe: 3
        min_overlap: 0.3
        icp:
          engine: p2l
          max_correspondence_m: 0.5
          trim_ratio: 0.9
          min_pairs: 30
          max_iterations: 40
          convergence_m: 0.001
          convergence_rad: 0.0001
          kiss_voxel_m: 0.1
          nn: kdtree
          nn_grid_m: 0.025
          nn_kernel: compiled
        yaw_seeds: 1
        min_fitness: 0.6
        max_rmse_m: 0.05
        chi2_p: 0.999
        sigma:
        - 0.05
        - 0.05
        - 0.02
        ambiguity_m: 0.0
        ambiguity_fitness: 0.05
        correlative:
          half_width_m: 0.0
          step_m: 0.3
          search: bnb
          per_keyframe: 1
      revisits:
        enabled: false
        radius_m: 3.0
        max_shift_m: 0.3
        max_turn_rad: 0.05
      optimiser:
        mode: isam2
        isam2_every: 1
        robust: huber
        final_gnc: true
        gnc_unknowns: loops
      icp_kernel: compiled
      map:
        resolution: 0.1
        l_occ: 0.85
        l_free: -0.4
        l_min: -4.0
        l_max: 4.0
        max_range_m: 10.0
        margin_m: 1.0
  - label: mapping
    kind: mapping
    sequences:
    - env1_office_t00
    protocol:
      kind: tracking
    config:
      map:
        resolution: 0.1
        l_occ: 0.85
        l_free: -0.4
        l_min: -4.0
        l_max: 4.0
        max_range_m: 10.0
        margin_m: 1.0
      poses: ground_truth
      rio:
        source: radar_imu
        accel_sigma_mps2: 1.0
        omega_sigma_radps2: 1.0
        gyro_sigma_radps: 0.01
        doppler_sigma_mps: 0.03
        doppler_omega_sigma_radps: 0.05
        gate_probability: 0.997
        restart_after_rejected: 3
        motion_model: body_3d
        doppler_threshold_mps: 0.1
        zero_velocity_mps: 0.05
        zero_velocity_sigma_mps: 0.01
        bias_sigma_radps: 0.02
        bias_walk_radps2: 0.0001
        zero_rate_updates: imu_rest
