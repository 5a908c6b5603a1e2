# Does each of the paper's claims hold on floor plans nobody tuned on? 30 procedural plans (bench/plans/,
# `ragnnarok generate-plans --n 30 --seed 0 --out bench/plans`), 4 generated warehouses with rack rows
# (bench/plans/warehouses/, `--n 4 --seed 7 --style warehouse --prefix warehouse`) and the two unseen
# built-ins, two trials each, against the training environment (env2_basement, reported apart as
# "seen"). The report tests every claim with the environment as the unit (bench/generalisation.py). `ragnnarok bench generalisation`;
# `--quick` runs bench/generalisation_quick.yaml (three plans, CI).
name: generalisation
description: >-
  The paper's protocols over 36 unseen floor plans (30 generated, 4 generated warehouses, env1_office,
  env3_hall) x 2 trials of 60 s, with the shipped models (trained on env2_basement only): Table II, tracking (EKF + point-to-point
  ICP), kidnapped restarts (2 per trial, 5 initial-error levels x 4 directions) and perturbed starts
  (KISS-ICP, 2 levels x 4 directions). Reference maps: lidar SLAM on one mapping run per plan along the
  coverage route (a tour of every reachable room and aisle, decision 0026), each scored against the map
  at true poses.
map_route: coverage
maps_dir: maps_coverage  # beside the paper's maps of the built-ins (random route), not over them
control: generalisation_true_maps  # bench/studies/generalisation_true_maps.yaml: the same trials in true-pose maps
seed: 0
datasets:
  - name: generalisation
    kind: simulate
    environments: ["bench/plans/plan_*.yaml", "bench/plans/warehouses/warehouse_*.yaml", env1_office, env3_hall]
    trials: 2
    frames: 1200
    split: test
  - name: training_env
    kind: simulate
    environments: [env2_basement]
    trials: 2
    frames: 1200
    split: val
frontends:
  - name: naive
  - name: ragnnarok_velocity
  - name: ragnnarok_grid
  - name: ragnnarok
  - name: oracle
  - name: lidar
backends:
  - kind: ekf
    params: {icp: {engine: p2p}}
  - kind: ekf
    params: {icp: {engine: p2p, nn: grid}}
    protocol:
      kind: kidnapped
      magnitudes: [[0.25, 5], [0.5, 10], [1.0, 20], [1.5, 30], [2.0, 40]]
      directions: 4
      restarts: 2
      window_s: 29.0
  - kind: ekf
    params: {icp: {engine: kiss}}
    protocol: {kind: perturbed_start, magnitudes: [[0.5, 10], [1.0, 20]], directions: 4, window_s: 29.0}
  - kind: dead_reckoning
