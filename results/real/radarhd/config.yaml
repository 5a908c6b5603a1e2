fixtures: /work/shared/fixtures/real_radarhd
stride: 5
engine: onnx
sim_frames: 200
rows:
- lidar
- naive
- radarhd_ours
- radarhd_authors
output_threshold: 2
seen:
- '117'
- '124'
unseen:
- '227'
- '242'
