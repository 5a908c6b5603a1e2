"""Training RadCloud on the simulated training environment within a CPU budget.

Data: the training environment's 'train' trials (every ``stride``-th frame) and its 'val'
trial; inputs are the front radar's rendered RadCloud cubes (:mod:`ragnnarok.adc.render`),
labels the lidar scan of the same frame in the radar frame. Loss BCEWithLogits + 0.1 Dice,
Adam 1e-3 (RadCloud's); the batch is smaller than the original 256 to fit this CPU. Training
stops at ``epochs`` or when ``budget_s`` is spent; the log says whether validation loss had
plateaued (no improvement over the last ``patience`` epochs) or not.
"""

from __future__ import annotations

import csv
import io
import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from ragnnarok.adc.render import RADCLOUD, render_cube
from ragnnarok.data.atomic import atomic_write_bytes, atomic_write_text
from ragnnarok.data.sequence import Sequence
from ragnnarok.geometry import invert, transform_points
from ragnnarok.models.radcloud import RadCloudUNet, encode_cube, encode_lidar


@dataclass
class RadCloudTrainConfig:
    epochs: int = 10
    batch: int = 16
    lr: float = 1e-3
    dice_weight: float = 0.1
    stride: int = 6
    budget_s: float = 900.0
    patience: int = 2
    seed: int = 0


def build_samples(seqs: list[Sequence], stride: int, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    xs, ys = [], []
    for s in seqs:
        r = s.radars["front"]
        if r.paths is None:
            raise ValueError(f"{s.meta.name}: RadCloud training needs the front radar's propagation paths")
        T = invert(r.T_base_radar)
        for i in range(0, s.n_frames, stride):
            xs.append(encode_cube(render_cube(r.paths[i], RADCLOUD, rng)).transpose(2, 0, 1))  # (40, 64, 48)
            ys.append(encode_lidar(transform_points(T, s.lidar[i]))[None])
    return np.stack(xs).astype(np.float32), np.stack(ys).astype(np.float32)


def _loss(logits: torch.Tensor, y: torch.Tensor, dice_w: float) -> torch.Tensor:
    bce = torch.nn.functional.binary_cross_entropy_with_logits(logits, y)
    p = torch.sigmoid(logits)
    dice = 1 - (2 * (p * y).sum() + 1) / (p.sum() + y.sum() + 1)
    return bce + dice_w * dice


def train(train_seqs: list[Sequence], val_seqs: list[Sequence], out: str | Path,
          cfg: RadCloudTrainConfig = RadCloudTrainConfig(), progress: bool = True) -> dict:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    t0 = time.perf_counter()
    Xtr, Ytr = build_samples(train_seqs, cfg.stride, cfg.seed)
    Xva, Yva = build_samples(val_seqs, cfg.stride, cfg.seed + 1)
    model = RadCloudUNet()
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr)
    log, best, best_epoch = [], np.inf, 0
    for epoch in tqdm(range(1, cfg.epochs + 1), desc="train radcloud", disable=not progress):
        model.train()
        order = rng.permutation(len(Xtr))
        tl = 0.0
        for s in range(0, len(order), cfg.batch):
            b = order[s:s + cfg.batch]
            opt.zero_grad()
            loss = _loss(model(torch.from_numpy(Xtr[b])), torch.from_numpy(Ytr[b]), cfg.dice_weight)
            loss.backward()
            opt.step()
            tl += float(loss.detach()) * len(b)
        model.eval()
        with torch.no_grad():
            vl = sum(float(_loss(model(torch.from_numpy(Xva[s:s + 32])), torch.from_numpy(Yva[s:s + 32]),
                                 cfg.dice_weight)) * len(Xva[s:s + 32]) for s in range(0, len(Xva), 32)) / len(Xva)
        log.append({"epoch": epoch, "train_loss": tl / len(Xtr), "val_loss": vl, "wall_s": time.perf_counter() - t0})
        if vl < best:
            best, best_epoch = vl, epoch
            buf = io.BytesIO()
            torch.save(model.state_dict(), buf)
            atomic_write_bytes(out / "model.pth", buf.getvalue())
        with open(out / "training_log.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(log[0]))
            w.writeheader()
            w.writerows(log)
        if time.perf_counter() - t0 > cfg.budget_s:
            break
    plateau = len(log) > cfg.patience and best_epoch <= len(log) - cfg.patience
    summary = {"config": asdict(cfg), "train_samples": len(Xtr), "val_samples": len(Xva), "epochs_run": len(log),
               "best_epoch": best_epoch, "best_val_loss": best, "wall_s": time.perf_counter() - t0,
               "plateaued": bool(plateau),
               "budget_note": ("validation loss had plateaued" if plateau else
                               "validation loss had NOT plateaued when the budget ran out: an under-trained baseline"),
               "train_trials": [s.meta.name for s in train_seqs], "val_trials": [s.meta.name for s in val_seqs]}
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=1))
    return summary
