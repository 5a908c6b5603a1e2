"""Training RadCloud on the simulated training environment until its validation loss plateaus.

Data: the training environment's 'train' trials (every ``stride``-th frame) and its 'val'
trial; inputs are the front radar's rendered RadCloud cubes (:mod:`ragnnarok.adc.render`),
labels the lidar scan of the same frame in the radar frame. Loss BCEWithLogits + 0.1 Dice,
Adam 1e-3 (RadCloud's); the batch is smaller than the original 256 to fit this CPU. Training
stops at a validation plateau (no improvement over the last 20 % of epochs), at ``epochs``
or when ``budget_s`` is spent, and resumes from ``train_state.pt`` (``resume=True``).
"""

from __future__ import annotations

import json
from pathlib import Path

from typing import Literal

import numpy as np
from pydantic import Field

from ragnnarok.adc.render import RADCLOUD, render_cube
from ragnnarok.config import StrictConfig
from ragnnarok.hardware import resolve_bf16
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.data.sequence import Sequence
from ragnnarok.geometry import transform_points
from ragnnarok.models.image_training import dice_bce, export_fp16, fit, front_radar
from ragnnarok.models.radcloud import RadCloudUNet, encode_cube, encode_lidar


class RadCloudTrainConfig(StrictConfig):
    epochs: int = Field(60, ge=1)
    batch: int = Field(16, ge=1)
    lr: float = Field(1e-3, gt=0)
    dice_weight: float = Field(0.1, ge=0)
    stride: int = Field(4, ge=1)
    budget_s: float = Field(3600.0, gt=0)
    plateau_share: float = Field(0.2, gt=0, lt=1)
    min_epochs: int = Field(5, ge=1)
    min_patience: int = Field(3, ge=1)  # a plateau needs at least this many epochs without improvement
    min_train_s: float = Field(0.0, ge=0)  # no plateau stop before this much training (s)
    seed: int = 0
    bf16: bool | Literal["auto"] = "auto"  # bfloat16 autocast where the CPU has native bf16 (ragnnarok.hardware)
    channels_last: bool = True  # NHWC activations: 2x faster fp32 steps here (docs/decisions/0015)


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
          cfg: RadCloudTrainConfig = RadCloudTrainConfig(), progress: bool = True, resume: bool = False) -> dict:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    Xtr, Ytr = build_samples(train_seqs, cfg.stride, cfg.seed)
    Xva, Yva = build_samples(val_seqs, cfg.stride, cfg.seed + 1)
    facts = fit(RadCloudUNet(), (Xtr, Ytr), (Xva, Yva), dice_bce(1.0, cfg.dice_weight), out, epochs=cfg.epochs,
                batch=cfg.batch, lr=cfg.lr, budget_s=cfg.budget_s, plateau_share=cfg.plateau_share,
                min_epochs=cfg.min_epochs, min_patience=cfg.min_patience, min_train_s=cfg.min_train_s,
                seed=cfg.seed, desc="train radcloud", progress=progress, resume=resume, bf16=resolve_bf16(cfg.bf16),
                channels_last=cfg.channels_last)
    shipped = export_fp16(RadCloudUNet(), out, cfg.seed, tuple(Xtr.shape[1:]))
    summary = {"config": cfg.model_dump(), "bf16_used": resolve_bf16(cfg.bf16), "train_samples": len(Xtr), "val_samples": len(Xva), **facts, **shipped,
               "train_trials": [s.meta.name for s in train_seqs], "val_trials": [s.meta.name for s in val_seqs]}
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=1))
    return summary
