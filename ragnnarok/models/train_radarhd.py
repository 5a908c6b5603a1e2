"""Training RadarHD's UNet1 on the simulated training environment within a CPU budget.

Samples: every ``stride``-th frame of the training environment's 'train' trials (from frame
40 on, so each has its full 40-frame history; shorter trials start earlier, padded), validation on its 'val' trial. Inputs: the
front radar's rendered RadarHD cubes encoded as 8-bit polar images, the current one and the 40
before it ``(41, 256, 64)``; labels: the lidar scan of the same frame as a ``(256, 512)`` polar
image in the radar frame. RadarHD's loss (0.9 BCE + 0.1 Dice) and optimiser (Adam 1e-4,
weight decay 5e-4, batch 6). Its published model trained 120 epochs on a GPU; on this CPU the
wall-time budget decides, training resumes from ``train_state.pt``, and the summary states the
plateau verdict. Rendering the inputs costs most of the set-up time, so each trial's encoded
frames are cached once (``cache_dir/radarhd_frames/``, keyed by the trial's identity and the
rendering code) and reused by every later run.
"""

from __future__ import annotations

import hashlib
import json
import time
from pathlib import Path

from typing import Literal

import numpy as np
from pydantic import Field
from tqdm import tqdm

from ragnnarok.adc.render import RADARHD, render_cube
from ragnnarok.config import StrictConfig
from ragnnarok.hardware import resolve_bf16
from ragnnarok.data.atomic import atomic_write_bytes, atomic_write_text
from ragnnarok.data.sequence import Sequence
from ragnnarok.geometry import transform_points
from ragnnarok.models.image_training import BEST, dice_bce, export_fp16, fit, front_radar
from ragnnarok.models.radarhd import HISTORY, RadarHDUNet, encode_frame, encode_lidar, stack_history


class RadarHDTrainConfig(StrictConfig):
    epochs: int = Field(120, ge=1)
    batch: int = Field(6, ge=1)
    lr: float = Field(1e-4, gt=0)
    weight_decay: float = Field(5e-4, ge=0)
    bce_weight: float = Field(0.9, ge=0)
    dice_weight: float = Field(0.1, ge=0)
    stride: int = Field(20, ge=1)
    budget_s: float = Field(7200.0, gt=0)  # training wall time, after the samples are built
    plateau_share: float = Field(0.2, gt=0, lt=1)
    min_epochs: int = Field(5, ge=1)
    min_patience: int = Field(3, ge=1)  # a plateau needs at least this many epochs without improvement
    min_train_s: float = Field(0.0, ge=0)  # no plateau stop before this much training (s)
    seed: int = 0
    channels_last: bool = False  # 1.2x alone; bf16 autocast is faster (results/training_benchmark.md)
    bf16: bool | Literal["auto"] = "auto"  # bfloat16 autocast where the CPU has native bf16 (ragnnarok.hardware)
    # start the 1x1 output conv's bias at the logit of the labels' positive share (a standard
    # prior initialisation, not in RadarHD's code): with the original one, a CPU budget of a few
    # epochs ends before the output has learnt the background (every pixel stays above 2/255)
    prior_bias_init: bool = True


def _frames_key(s: Sequence, seed: int) -> str:
    from ragnnarok.codehash import code_digest

    ident = [s.meta.name, s.meta.seed, s.meta.generator_version, s.n_frames, seed,
             code_digest(render_cube, encode_frame)]
    return hashlib.sha256(json.dumps(ident, default=str).encode()).hexdigest()[:24]


def encoded_frames(s: Sequence, rng: np.random.Generator, seed: int, cache_dir: str | Path | None,
                   progress: bool = True) -> np.ndarray:
    """``(F, 256, 64)`` uint8 RadarHD images of every frame of ``s`` (cached where ``cache_dir``)."""
    r, _ = front_radar(s, "RadarHD")
    f = Path(cache_dir) / "radarhd_frames" / f"{s.meta.name}-{_frames_key(s, seed)}.npy" if cache_dir else None
    if f is not None and f.exists():
        return np.load(f)
    frames = np.stack([encode_frame(render_cube(r.paths[i], RADARHD, rng), RADARHD.range_res_m)
                       for i in tqdm(range(s.n_frames), desc=f"render {s.meta.name}", disable=not progress, leave=False)])
    if f is not None:
        import io

        buf = io.BytesIO()
        np.save(buf, frames)
        atomic_write_bytes(f, buf.getvalue())
    return frames


def build_samples(seqs: list[Sequence], stride: int, seed: int = 0, progress: bool = True,
                  cache_dir: str | Path | None = None) -> tuple[np.ndarray, np.ndarray]:
    """uint8 inputs ``(S, 41, 256, 64)`` and uint8 labels ``(S, 1, 256, 512)`` (0/255)."""
    xs, ys = [], []
    for s in seqs:
        r, T = front_radar(s, "RadarHD")
        picks = list(range(min(HISTORY, s.n_frames - 1), s.n_frames, stride))  # full history where possible
        if not picks:
            continue
        frames = list(encoded_frames(s, np.random.default_rng([seed, s.meta.seed or 0]), seed, cache_dir, progress))
        for i in picks:
            xs.append(stack_history(frames, i))
            ys.append(encode_lidar(transform_points(T, s.lidar[i]))[None])
    return np.stack(xs), np.stack(ys)


def calibrate_threshold(model, X: np.ndarray, Y: np.ndarray) -> dict:
    """The output-image threshold (uint8, 1..255) with the best pixel F1 against the labels of
    validation samples ``X, Y`` (never test data). RadarHD's own evaluation uses 2 for its fully
    trained model; an under-trained model's background sits higher, so the front end can be
    given this validation-chosen value instead (a documented deviation)."""
    import torch

    from ragnnarok.models.radarhd import to_image

    model.eval()
    hist_pos = np.zeros(256)
    hist_neg = np.zeros(256)
    with torch.no_grad():
        for i in range(len(X)):
            img = to_image(model(torch.from_numpy(X[i:i + 1].astype(np.float32) / 255.0))[0, 0])
            pos = Y[i, 0] > 0
            hist_pos += np.bincount(img[pos].ravel(), minlength=256)
            hist_neg += np.bincount(img[~pos].ravel(), minlength=256)
    tp = hist_pos[::-1].cumsum()[::-1]  # pixels >= t that are lidar
    fp = hist_neg[::-1].cumsum()[::-1]
    fn = hist_pos.sum() - tp
    f1 = 2 * tp / np.maximum(2 * tp + fp + fn, 1)
    t = int(np.argmax(f1[1:]) + 1)
    return {"threshold": t, "val_pixel_f1": float(f1[t]), "val_pixel_f1_at_2": float(f1[2]),
            "val_points_per_frame_at_threshold": float((tp[t] + fp[t]) / max(len(X), 1)),
            "val_points_per_frame_at_2": float((tp[2] + fp[2]) / max(len(X), 1))}


def train(train_seqs: list[Sequence], val_seqs: list[Sequence], out: str | Path,
          cfg: RadarHDTrainConfig = RadarHDTrainConfig(), progress: bool = True, resume: bool = False,
          cache_dir: str | Path | None = None) -> dict:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t_build = time.perf_counter()
    Xtr, Ytr = build_samples(train_seqs, cfg.stride, cfg.seed, progress, cache_dir)
    Xva, Yva = build_samples(val_seqs, cfg.stride * 2, cfg.seed + 1, progress, cache_dir)
    build_s = time.perf_counter() - t_build
    model = RadarHDUNet()
    prior = float((Ytr > 0).mean())
    if cfg.prior_bias_init and 0 < prior < 1 and not (resume and (out / "train_state.pt").exists()):
        import torch

        with torch.no_grad():
            model.outc.bias.fill_(float(np.log(prior / (1 - prior))))
    facts = fit(model, (Xtr, Ytr), (Xva, Yva), dice_bce(cfg.bce_weight, cfg.dice_weight), out,
                epochs=cfg.epochs, batch=cfg.batch, lr=cfg.lr, weight_decay=cfg.weight_decay, budget_s=cfg.budget_s,
                plateau_share=cfg.plateau_share, min_epochs=cfg.min_epochs, min_patience=cfg.min_patience,
                min_train_s=cfg.min_train_s, seed=cfg.seed, scale=1 / 255,
                y_scale=1 / 255, desc="train radarhd", progress=progress, resume=resume, channels_last=cfg.channels_last, bf16=resolve_bf16(cfg.bf16))
    from ragnnarok.models.checkpoint import load_into

    calib = calibrate_threshold(load_into(RadarHDUNet(), out / BEST), Xva, Yva)
    shipped = export_fp16(RadarHDUNet(), out, cfg.seed, (HISTORY + 1, 256, 64))
    summary = {"config": cfg.model_dump(), "bf16_used": resolve_bf16(cfg.bf16), "train_samples": len(Xtr), "val_samples": len(Xva), "sample_build_s": build_s,
               "label_positive_share": prior, **facts, **shipped, "validation_threshold": calib,
               "train_trials": [s.meta.name for s in train_seqs], "val_trials": [s.meta.name for s in val_seqs]}
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=1))
    return summary


def real_samples(archives: list[Path], stride: int) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Samples from the RadarHD authors' real archives (:mod:`ragnnarok.data.radarhd_archive`): every
    ``stride``-th frame with its full 40-frame history, inputs ``(S, 41, 256, 64)`` uint8 and labels
    ``(S, 1, 256, 512)`` (the lidar image, 0/255); and the trajectories used."""
    from ragnnarok.data.radarhd_archive import read_archive

    xs, ys, names = [], [], []
    for p in archives:
        tr = read_archive(p, predictions=False)
        pos = {int(i): k for k, i in enumerate(tr.index)}
        picks = [int(i) for i in tr.index if all(j in pos for j in range(int(i) - HISTORY, int(i) + 1))][::stride]
        for i in picks:
            xs.append(tr.radar[[pos[j] for j in range(i - HISTORY, i + 1)]])
            ys.append(np.where(tr.lidar[pos[i]] > 0, 255, 0).astype(np.uint8)[None])
        names.append(tr.trajectory)
    return np.stack(xs), np.stack(ys), names


def train_real(train_archives: list[Path], val_archives: list[Path], out: str | Path,
               cfg: RadarHDTrainConfig = RadarHDTrainConfig(), init: str | Path | None = None,
               progress: bool = True, resume: bool = False) -> dict:
    """UNet1 trained on the RadarHD authors' real training trajectories (validated on held-out
    training trajectories, never on the test archives), from ``init`` (a checkpoint: fine-tuning,
    e.g. the simulator-trained one) or from scratch; RadarHD's loss and optimiser, the CPU budget
    and resume of :func:`train`."""
    from ragnnarok.models.checkpoint import load_into

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    Xtr, Ytr, tr_names = real_samples(train_archives, cfg.stride)
    Xva, Yva, va_names = real_samples(val_archives, cfg.stride * 2)
    model = RadarHDUNet()
    if init is not None:
        model = load_into(model, Path(init))
    elif cfg.prior_bias_init:
        import torch

        prior = float((Ytr > 0).mean())
        with torch.no_grad():
            model.outc.bias.fill_(float(np.log(prior / (1 - prior))))
    facts = fit(model, (Xtr, Ytr), (Xva, Yva), dice_bce(cfg.bce_weight, cfg.dice_weight), out,
                epochs=cfg.epochs, batch=cfg.batch, lr=cfg.lr, weight_decay=cfg.weight_decay, budget_s=cfg.budget_s,
                plateau_share=cfg.plateau_share, min_epochs=cfg.min_epochs, min_patience=cfg.min_patience,
                min_train_s=cfg.min_train_s, seed=cfg.seed, scale=1 / 255, y_scale=1 / 255,
                desc="train radarhd (real)", progress=progress, resume=resume, channels_last=cfg.channels_last,
                bf16=resolve_bf16(cfg.bf16))
    calib = calibrate_threshold(load_into(RadarHDUNet(), out / BEST), Xva, Yva)
    summary = {"config": cfg.model_dump(), "init": str(init) if init else None, "train_samples": len(Xtr),
               "val_samples": len(Xva), "train_trajectories": tr_names, "val_trajectories": va_names,
               "label_positive_share": float((Ytr > 0).mean()), **facts, "validation_threshold": calib}
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=1))
    return summary
