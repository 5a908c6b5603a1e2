# The CI slice of bench/generalisation.yaml: three procedural plans, one 30 s trial each, Naive, RaGNNarok
# and lidar, every protocol. `ragnnarok bench generalisation --quick`.
name: generalisation_quick
description: >-
  Three generated floor plans x one 30 s trial: Table II, tracking, kidnapped restarts and perturbed starts,
  tested over environments (too few for a significant verdict: a smoke test of the pipeline).
seed: 0
datasets:
  - name: generalisation
    kind: simulate
    environments: ["bench/plans/plan_00[0-2].yaml"]
    trials: 1
    frames: 600
    split: test
frontends:
  - name: naive
  - name: ragnnarok
  - name: lidar
backends:
  - kind: ekf
    params: {icp: {engine: p2p}}
  - kind: ekf
    params: {icp: {engine: p2p, nn: grid}}
    protocol: {kind: kidnapped, magnitudes: [[0.25, 5], [1.0, 20]], directions: 4, restarts: 1, window_s: 29.0}
  - kind: ekf
    params: {icp: {engine: kiss}}
    protocol: {kind: perturbed_start, magnitudes: [[0.5, 10]], directions: 4, window_s: 29.0}
