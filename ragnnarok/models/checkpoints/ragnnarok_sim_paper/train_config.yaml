train:
  epochs: 50
  batch_graphs: 256
  lr: 0.001
  seed: 0
  yaw_aug_deg: 359.0
  prob_noise: 0.05
  prob_clip:
  - 0.05
  - 1.0
  pos_noise_m: 0.16
  graph_mode: knn
  graph_radius_m: 10.0
  max_neighbors: 32
  threshold: 0.5
summary:
  best_epoch: 50
  best_val_loss: 0.5545316775027529
  epochs: 50
  train_graphs: 5400
  val_graphs: 1801
  train_valid_share: 0.6127311760253464
  val_valid_share: 0.6399413800834459
  wall_s: 508.3805683740002
  final:
    epoch: 50
    train_loss: 0.5240593873871032
    val_loss: 0.5545316775027529
    val_precision: 0.7769231426642395
    val_recall: 0.7767970058447551
    val_f1: 0.7768600691343676
    val_accuracy: 0.7144302330032317
    wall_s: 508.37321636700017
dataset: data/paper
train_environments:
- env2_basement
label_agreement_with_truth:
  detections: 278025
  accuracy: 0.8448592752450319
  precision_vs_truth: 0.887754994852833
  recall_vs_truth: 0.8859356245446492
  lidar_valid_share: 0.6848161136588437
command: ragnnarok train --dataset data/paper --out ragnnarok/models/checkpoints/ragnnarok_sim_paper
  --epochs 50 --seed 0 --graph-mode knn
