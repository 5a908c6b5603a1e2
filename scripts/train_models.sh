#!/usr/bin/env bash
# Retrain the shipped checkpoints on the paper split (work/data/paper: `ragnnarok simulate --preset paper`),
# one after the other on one core.
# Every step is resumable: run the script again after a kill and each model continues from its last epoch.
# Logs go to logs/train_<model>.log, one status line per model to logs/train_models.status.
# Measured on the 2-core dev machines: GNN ~8 min; RadCloud (every frame, fp32 without native bf16) ~9 min per
# epoch on two free cores, its one-hour budget before a plateau (docs/decisions/0015); RadarHD ~10 min/epoch.
set -u
cd "$(dirname "$0")/.."
export OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
RAG=${RAG:-.venv/bin/ragnnarok}
CK=ragnnarok/models/checkpoints
mkdir -p logs
date > logs/train_models.status
$RAG train --dataset work/data/paper --out $CK/ragnnarok_sim_paper --epochs 50 --seed 0 > logs/train_gnn.log 2>&1
echo "gnn rc=$? $(date)" >> logs/train_models.status
$RAG train --model radcloud --dataset work/data/paper --out $CK/radcloud_sim_paper --epochs 60 --budget-s 3600 --stride 1 --resume > logs/train_radcloud.log 2>&1
echo "radcloud rc=$? $(date)" >> logs/train_models.status
$RAG train --model radarhd --dataset work/data/paper --out $CK/radarhd_sim_paper --epochs 120 --budget-s 9000 --min-train-s 7200 --stride 20 --resume > logs/train_radarhd.log 2>&1
echo "radarhd rc=$? $(date)" >> logs/train_models.status
