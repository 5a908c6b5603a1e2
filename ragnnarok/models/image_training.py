"""The training loop both image baselines share (RadCloud, RadarHD) within a wall-time budget.

Minibatch Adam on in-memory arrays, validation after every epoch, the best-validation model
saved atomically as ``model.pth``, ``training_log.csv`` rewritten each epoch. Training stops
after ``epochs`` or once ``budget_s`` is spent; the summary says whether validation loss had
plateaued (no improvement over the last ``patience`` epochs) or not, so an under-trained
baseline is reported as one.
"""

from __future__ import annotations

import csv
import io
import time
from typing import Callable

import numpy as np
import torch
from tqdm import tqdm

from ragnnarok.data.atomic import atomic_write_bytes


def front_radar(seq, model: str):
    """``(stream, T_radar_base)`` of a sequence's front radar, whose stored propagation paths the
    baselines render into raw cubes; a clear error where the sequence has none."""
    from ragnnarok.geometry import invert

    r = seq.radars["front"]
    if r.paths is None:
        raise ValueError(f"{seq.meta.name}: {model} training needs the front radar's propagation paths")
    return r, invert(r.T_base_radar)


def dice_bce(bce_weight: float, dice_weight: float) -> Callable[[torch.Tensor, torch.Tensor], torch.Tensor]:
    """``bce_weight * BCEWithLogits + dice_weight * (1 - soft Dice)`` (both baselines' loss form)."""

    def loss(logits: torch.Tensor, y: torch.Tensor) -> torch.Tensor:
        bce = torch.nn.functional.binary_cross_entropy_with_logits(logits, y)
        p = torch.sigmoid(logits)
        dice = 1 - (2 * (p * y).sum() + 1) / (p.sum() + y.sum() + 1)
        return bce_weight * bce + dice_weight * dice

    return loss


def fit(model: torch.nn.Module, train: tuple[np.ndarray, np.ndarray], val: tuple[np.ndarray, np.ndarray],
        loss_fn: Callable[[torch.Tensor, torch.Tensor], torch.Tensor], out, *, epochs: int, batch: int, lr: float,
        weight_decay: float = 0.0, budget_s: float = float("inf"), patience: int = 2, seed: int = 0,
        scale: float = 1.0, y_scale: float = 1.0, desc: str = "train", progress: bool = True, t0: float | None = None) -> dict:
    """Train ``model``; arrays are converted batch by batch (``x * scale``, ``y * y_scale``), so uint8
    images fit in memory.

    Returns the run's facts: epochs run, best epoch and loss, wall time, plateau verdict."""
    t0 = time.perf_counter() if t0 is None else t0
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    Xtr, Ytr = train
    Xva, Yva = val

    def tensors(X: np.ndarray, Y: np.ndarray, idx) -> tuple[torch.Tensor, torch.Tensor]:
        return (torch.from_numpy(X[idx].astype(np.float32) * scale),
                torch.from_numpy(Y[idx].astype(np.float32) * y_scale))

    opt = torch.optim.Adam(model.parameters(), lr=lr, weight_decay=weight_decay)
    log, best, best_epoch = [], np.inf, 0
    for epoch in tqdm(range(1, epochs + 1), desc=desc, disable=not progress):
        model.train()
        order = rng.permutation(len(Xtr))
        tl, seen = 0.0, 0
        for s in range(0, len(order), batch):
            b = order[s:s + batch]
            x, y = tensors(Xtr, Ytr, b)
            opt.zero_grad()
            loss = loss_fn(model(x), y)
            loss.backward()
            opt.step()
            tl += float(loss.detach()) * len(b)
            seen += len(b)
            if time.perf_counter() - t0 > budget_s:
                break
        model.eval()
        with torch.no_grad():
            vl = 0.0
            for s in range(0, len(Xva), 16):
                x, y = tensors(Xva, Yva, np.arange(s, min(s + 16, len(Xva))))
                vl += float(loss_fn(model(x), y)) * len(x)
            vl /= max(len(Xva), 1)
        log.append({"epoch": epoch, "samples_seen": seen, "train_loss": tl / max(seen, 1), "val_loss": vl,
                    "wall_s": time.perf_counter() - t0})
        if vl < best:
            best, best_epoch = vl, epoch
            buf = io.BytesIO()
            torch.save(model.state_dict(), buf)
            atomic_write_bytes(out / "model.pth", buf.getvalue())
        with open(out / "training_log.csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(log[0]))
            w.writeheader()
            w.writerows(log)
        if time.perf_counter() - t0 > budget_s:
            break
    plot_training_log(out / "training_log.csv", out / "training_curve.png")
    plateau = len(log) > patience and best_epoch <= len(log) - patience
    return {"epochs_run": len(log), "partial_last_epoch": bool(log and log[-1]["samples_seen"] < len(Xtr)),
            "best_epoch": best_epoch, "best_val_loss": best, "wall_s": time.perf_counter() - t0,
            "plateaued": bool(plateau),
            "budget_note": ("validation loss had plateaued" if plateau else
                            "validation loss had NOT plateaued when the budget ran out: an under-trained baseline")}


def plot_training_log(log_csv, png) -> None:
    """Train and validation loss per epoch from ``training_log.csv`` as a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import pandas as pd

    df = pd.read_csv(log_csv)
    fig, ax = plt.subplots(figsize=(5, 3.2))
    ax.plot(df["epoch"], df["train_loss"], "o-", label="train")
    ax.plot(df["epoch"], df["val_loss"], "s-", label="validation")
    ax.set_xlabel("epoch" + (" (last one partial)" if "samples_seen" in df and df["samples_seen"].iloc[-1]
                             < df["samples_seen"].max() else ""))
    ax.set_ylabel("loss")
    ax.legend()
    fig.savefig(png, dpi=110, bbox_inches="tight")
    plt.close(fig)
