"""Training the RaGNNarok GNN (reference.md s.2): BCE, Adam 1e-3, batches of 256 graphs,
augmentations (yaw U[0, 359] deg, probability noise N(0, 0.05) clipped to [0.05, 1],
position noise N(0, 0.16 m)), graphs rebuilt after augmentation, best-validation state
dict kept. Deterministic for a seed."""

from __future__ import annotations

import csv
import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
import yaml
from tqdm import tqdm

from ragnnarok.data.atomic import atomic_write_bytes, atomic_write_text
from ragnnarok.models.gnn import RaGNNarokGNN
from ragnnarok.models.gnn_data import GraphSet
from ragnnarok.pipeline.graph import edge_index_from_matrix, neighbor_matrix


@dataclass
class TrainConfig:
    epochs: int = 50
    batch_graphs: int = 256
    lr: float = 1e-3
    seed: int = 0
    yaw_aug_deg: float = 359.0
    prob_noise: float = 0.05
    prob_clip: tuple[float, float] = (0.05, 1.0)
    pos_noise_m: float = 0.16
    graph_mode: str = "knn"
    graph_radius_m: float = 10.0
    max_neighbors: int = 32
    threshold: float = 0.5


def augment(x: np.ndarray, rng: np.random.Generator, cfg: TrainConfig) -> np.ndarray:
    x = x.copy()
    th = np.deg2rad(rng.uniform(0.0, cfg.yaw_aug_deg))
    c, s = np.cos(th), np.sin(th)
    xy = x[:, :2] @ np.array([[c, s], [-s, c]], np.float32)
    x[:, :2] = xy + rng.normal(0.0, cfg.pos_noise_m, xy.shape)
    x[:, 3] = np.clip(x[:, 3] + rng.normal(0.0, cfg.prob_noise, len(x)), *cfg.prob_clip)
    return x


def batch(graphs: GraphSet, idx: np.ndarray, cfg: TrainConfig, rng: np.random.Generator | None):
    """Block-diagonal batch: ``(x, edge_index, y)`` torch tensors."""
    xs, es, ys, off = [], [], [], 0
    for k in idx:
        x = graphs.nodes[k]
        if rng is not None:
            x = augment(x, rng, cfg)
        A = neighbor_matrix(x[:, :2], cfg.graph_radius_m, cfg.graph_mode, cfg.max_neighbors)
        es.append(edge_index_from_matrix(A) + off)
        xs.append(x)
        ys.append(graphs.labels[k])
        off += len(x)
    return (torch.from_numpy(np.concatenate(xs).astype(np.float32)), torch.from_numpy(np.concatenate(es, 1)),
            torch.from_numpy(np.concatenate(ys).astype(np.float32)))


def prf(pred: np.ndarray, y: np.ndarray) -> dict[str, float]:
    tp = float((pred & y).sum())
    fp = float((pred & ~y).sum())
    fn = float((~pred & y).sum())
    p = tp / max(tp + fp, 1.0)
    r = tp / max(tp + fn, 1.0)
    return {"precision": p, "recall": r, "f1": 2 * p * r / max(p + r, 1e-12), "accuracy": float((pred == y).mean())}


@torch.no_grad()
def evaluate(model: RaGNNarokGNN, graphs: GraphSet, cfg: TrainConfig) -> dict[str, float]:
    model.eval()
    losses, preds, ys, n = [], [], [], 0
    for s in range(0, len(graphs), cfg.batch_graphs):
        x, ei, y = batch(graphs, np.arange(s, min(s + cfg.batch_graphs, len(graphs))), cfg, None)
        p = model(x, ei)
        losses.append(float(torch.nn.functional.binary_cross_entropy(p, y, reduction="sum")))
        n += len(y)
        preds.append(p.numpy() > cfg.threshold)
        ys.append(y.numpy() > 0.5)
    out = prf(np.concatenate(preds), np.concatenate(ys))
    out["loss"] = sum(losses) / max(n, 1)
    return out


def train(train_set: GraphSet, val_set: GraphSet, out_dir: str | Path, cfg: TrainConfig,
          extra_info: dict[str, Any] | None = None, progress: bool = True) -> dict[str, Any]:
    """Train and write ``model.pth`` (best validation loss), ``training_log.csv`` and
    ``train_config.yaml`` into ``out_dir``. Returns the summary."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    torch.set_num_threads(max(1, torch.get_num_threads()))
    model = RaGNNarokGNN()
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr)
    best, best_epoch, log = np.inf, -1, []
    t_start = time.perf_counter()
    bar = tqdm(range(cfg.epochs), desc="train gnn", disable=not progress)
    for epoch in bar:
        model.train()
        order = rng.permutation(len(train_set))
        tl, tn = 0.0, 0
        for s in range(0, len(order), cfg.batch_graphs):
            x, ei, y = batch(train_set, order[s:s + cfg.batch_graphs], cfg, rng)
            opt.zero_grad()
            p = model(x, ei)
            loss = torch.nn.functional.binary_cross_entropy(p, y)
            loss.backward()
            opt.step()
            tl += float(loss.detach()) * len(y)
            tn += len(y)
        val = evaluate(model, val_set, cfg)
        row = {"epoch": epoch + 1, "train_loss": tl / max(tn, 1), "val_loss": val["loss"],
               "val_precision": val["precision"], "val_recall": val["recall"], "val_f1": val["f1"],
               "val_accuracy": val["accuracy"], "wall_s": time.perf_counter() - t_start}
        log.append(row)
        if val["loss"] < best:
            best, best_epoch = val["loss"], epoch + 1
            import io

            buf = io.BytesIO()
            torch.save(model.state_dict(), buf)
            atomic_write_bytes(out_dir / "model.pth", buf.getvalue())
        bar.set_postfix(train=f"{row['train_loss']:.4f}", val=f"{val['loss']:.4f}", f1=f"{val['f1']:.3f}")
        with open(out_dir / "training_log.csv.tmp", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(log[0]))
            w.writeheader()
            w.writerows(log)
        (out_dir / "training_log.csv.tmp").replace(out_dir / "training_log.csv")
    summary = {"best_epoch": best_epoch, "best_val_loss": best, "epochs": cfg.epochs,
               "train_graphs": len(train_set), "val_graphs": len(val_set),
               "train_valid_share": train_set.valid_share(), "val_valid_share": val_set.valid_share(),
               "wall_s": time.perf_counter() - t_start, "final": log[-1] if log else None}
    atomic_write_text(out_dir / "train_config.yaml",
                      yaml.safe_dump({"train": asdict(cfg), "summary": summary, **(extra_info or {})}, sort_keys=False))
    atomic_write_text(out_dir / "summary.json", json.dumps(summary, indent=1))
    return summary
