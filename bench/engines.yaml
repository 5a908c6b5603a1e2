# The baseline networks' inference engines compared on the validation split (issue 29): RadCloud and
# RadarHD in torch fp32 (the reference), in ONNX Runtime fp32 and int8 (decision 0027), on the paper preset's validation
# trial, with EKF + ICP tracking. `scripts/compare_engines.py` puts the differences beside the
# trial-to-trial spread of the same metrics in the committed paper matrix (docs/decisions/0018).
# Run it by name (`ragnnarok bench engines`), so its data and results go to the work folder.
name: engines
description: >-
  RadCloud and RadarHD (every 20th frame) run by torch fp32 and by ONNX Runtime fp32 and int8 on the paper
  preset's validation trial (env2_basement t03, 1,801 frames), point-cloud metrics and EKF + ICP
  tracking (point-to-point ICP and KISS-ICP) from the true start.
seed: 0
datasets:
  - name: paper
    kind: preset
    preset: paper
    seed: 0
    sequences: ["env2_basement_t03"]
frontends:
  - name: radcloud
    sweep: {engine: [torch, onnx, onnx_int8]}
  - name: radarhd
    params: {infer_every: 20}
    sweep: {engine: [torch, onnx, onnx_int8]}
backends:
  - kind: ekf
    params: {icp: {engine: p2p}}
  - kind: ekf
    params: {icp: {engine: kiss}}
