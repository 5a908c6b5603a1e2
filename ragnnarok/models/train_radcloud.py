"""Training RadCloud on the simulated training environment within a CPU budget.

Data: the training environment's 'train' trials (every ``stride``-th frame) and its 'val'
trial; inputs are the front radar's rendered RadCloud cubes (:mod:`ragnnarok.adc.render`),
labels the lidar scan of the same frame in the radar frame. Loss BCEWithLogits + 0.1 Dice,
Adam 1e-3 (RadCloud's); the batch is smaller than the original 256 to fit this CPU. Training
stops at ``epochs`` or when ``budget_s`` is spent; the log says whether validation loss had
plateaued (no improvement over the last ``patience`` epochs) or not.
"""

from __future__ import annotations

import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from ragnnarok.adc.render import RADCLOUD, render_cube
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.data.sequence import Sequence
from ragnnarok.geometry import transform_points
from ragnnarok.models.image_training import dice_bce, fit, front_radar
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
        r, T = front_radar(s, "RadCloud")
        for i in range(0, s.n_frames, stride):
            xs.append(encode_cube(render_cube(r.paths[i], RADCLOUD, rng)).transpose(2, 0, 1))  # (40, 64, 48)
            ys.append(encode_lidar(transform_points(T, s.lidar[i]))[None])
    return np.stack(xs).astype(np.float32), np.stack(ys).astype(np.float32)


def train(train_seqs: list[Sequence], val_seqs: list[Sequence], out: str | Path,
          cfg: RadCloudTrainConfig = RadCloudTrainConfig(), progress: bool = True) -> dict:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    Xtr, Ytr = build_samples(train_seqs, cfg.stride, cfg.seed)
    Xva, Yva = build_samples(val_seqs, cfg.stride, cfg.seed + 1)
    facts = fit(RadCloudUNet(), (Xtr, Ytr), (Xva, Yva), dice_bce(1.0, cfg.dice_weight), out, epochs=cfg.epochs,
                batch=cfg.batch, lr=cfg.lr, budget_s=cfg.budget_s, patience=cfg.patience, seed=cfg.seed,
                desc="train radcloud", progress=progress, t0=t0)
    summary = {"config": asdict(cfg), "train_samples": len(Xtr), "val_samples": len(Xva), **facts,
               "train_trials": [s.meta.name for s in train_seqs], "val_trials": [s.meta.name for s in val_seqs]}
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=1))
    return summary
