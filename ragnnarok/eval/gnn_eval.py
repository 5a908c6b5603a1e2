"""Node-level classification of GNN checkpoints on simulated data, and graph-mode sensitivity.

Targets are the lidar-derived node labels (the training labels' definition). For each
checkpoint and graph mode: precision, recall, F1, accuracy at the 0.5 threshold. The
sensitivity to the graph construction (nearest-32 vs full radius graph) is the share of
nodes whose decision flips and the mean absolute probability change.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from ragnnarok.models.gnn import DenseGNN, load_checkpoint
from ragnnarok.models.gnn_data import GraphSet
from ragnnarok.models.train_gnn import prf
from ragnnarok.pipeline.graph import neighbor_matrix


def predict(model: DenseGNN, graphs: GraphSet, mode: str) -> np.ndarray:
    return np.concatenate([model(x, neighbor_matrix(x[:, :2], 10.0, mode, 32)) for x in graphs.nodes])


def evaluate_checkpoints(checkpoints: dict[str, str | Path], graphs: GraphSet, threshold: float = 0.5) -> pd.DataFrame:
    y = np.concatenate(graphs.labels).astype(bool)
    rows = []
    for label, path in checkpoints.items():
        dense = DenseGNN(load_checkpoint(path))
        probs = {m: predict(dense, graphs, m) for m in ("knn", "full")}
        for m, p in probs.items():
            rows.append({"checkpoint": label, "graph": m, "nodes": int(len(y)), **prf(p > threshold, y),
                         "kept_share": float((p > threshold).mean())})
        flip = float(((probs["knn"] > threshold) != (probs["full"] > threshold)).mean())
        dp = float(np.abs(probs["knn"] - probs["full"]).mean())
        for r in rows[-2:]:
            r.update(decision_flip_knn_vs_full=flip, mean_abs_dp_knn_vs_full=dp)
    return pd.DataFrame(rows)
