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
  best_epoch: 49
  best_val_loss: 0.5550064684559913
  epochs: 50
  train_graphs: 5400
  val_graphs: 1801
  train_valid_share: 0.6120898059635934
  val_valid_share: 0.6398149110380624
  wall_s: 566.8638202770003
  final:
    epoch: 50
    train_loss: 0.5241516805908675
    val_loss: 0.5564684125261384
    val_precision: 0.7746417344080587
    val_recall: 0.7730855374514866
    val_f1: 0.7738628535732776
    val_accuracy: 0.7109188266760014
    wall_s: 566.8579193550004
dataset: data/paper
train_environments:
- env2_basement
label_agreement_with_truth:
  detections: 278027
  accuracy: 0.8447237138839033
  precision_vs_truth: 0.8876844134221984
  recall_vs_truth: 0.885818806930745
  lidar_valid_share: 0.6848291712675387
command: ragnnarok train --dataset data/paper --out ragnnarok/models/checkpoints/ragnnarok_sim_paper
  --epochs 50 --seed 0 --graph-mode knn
