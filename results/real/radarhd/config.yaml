fixtures: /work/shared/fixtures/real_radarhd
stride: 5
engine: onnx
sim_frames: 200
real_checkpoint: work/models/radarhd_real/best_fp32.pth
real_training:
  command: ragnnarok train --model radarhd_real --dataset ../shared/fixtures/real_radarhd
    --out work/models/radarhd_real --epochs 10 --budget-s 3300 --stride 16 --seed
    0
  init: /work/main/ragnnarok/models/checkpoints/radarhd_sim_paper/model.pth
  train_samples: 202
  val_samples: 23
  train_trajectories:
  - '112'
  - '113'
  - '114'
  - '115'
  val_trajectories:
  - '116'
  epochs_run: 4
  partial_last_epoch: true
  best_epoch: 4
  best_val_loss: 0.13129280572352203
  wall_s: 3339.155415582
  plateaued: false
  stopped_by: budget
  output_threshold: 17
rows:
- lidar
- naive
- radarhd_ours
- radarhd_ours_real
- radarhd_authors
output_threshold: 2
seen:
- '117'
- '124'
unseen:
- '227'
- '242'
