"""Point-cloud quality against the current lidar scan (pure maths, no I/O).

Conventions (stated in every table header): the one-way Chamfer distance of a frame is
the plain mean nearest-neighbour distance (m) from each output point to the lidar scan,
as in the authors' code (the paper's equation writes a 1/(2|S|) factor and a squared
norm); the one-way Hausdorff distance is the maximum of those distances. Both are
computed in the base frame; frames where the output or the scan is empty have no value
and are counted separately. Aggregates over frames: mean and 90th percentile ("90% tail").
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from ragnnarok.data.sequence import DetectionLabel, Sequence
from ragnnarok.frontends.run import FrontEndRun, evaluated_mask


def one_way_distances(points: NDArray[np.floating], reference: NDArray[np.floating]) -> NDArray[np.float64]:
    """Nearest-neighbour distance (m) from each of ``points`` to ``reference`` (both ``(N, 2)``)."""
    if len(points) == 0 or len(reference) == 0:
        return np.zeros(0)
    d, _ = cKDTree(np.asarray(reference, float)).query(np.asarray(points, float), k=1)
    return d


@dataclass
class FrameMetrics:
    n_points: NDArray[np.int64]
    chamfer: NDArray[np.float64]  # NaN where undefined
    hausdorff: NDArray[np.float64]
    evaluated: NDArray[np.bool_] | None = None  # frames the front end produced an output for (None: all)

    def mask(self) -> NDArray[np.bool_]:
        return evaluated_mask(self.evaluated, len(self.n_points))


def frame_metrics(run: FrontEndRun, seq: Sequence) -> FrameMetrics:
    n = run.clouds.counts()
    ch = np.full(seq.n_frames, np.nan)
    ha = np.full(seq.n_frames, np.nan)
    ev = run.evaluated
    for i in range(seq.n_frames):
        if ev is not None and not ev[i]:
            continue
        d = one_way_distances(run.clouds[i], seq.lidar[i])
        if len(d):
            ch[i], ha[i] = d.mean(), d.max()
    return FrameMetrics(n, ch, ha, None if ev is None else np.asarray(ev, bool))


@dataclass
class DetectionCounts:
    """Per-detection keep decisions against truth labels (positive class: valid static)."""

    tp: int = 0
    fp: int = 0
    fn: int = 0
    tn: int = 0
    multipath: int = 0
    multipath_kept: int = 0
    dynamic: int = 0
    dynamic_kept: int = 0

    def add(self, keep: NDArray[np.bool_], labels: NDArray[np.int8]) -> None:
        pos = labels == DetectionLabel.VALID_STATIC
        known = labels >= 0
        self.tp += int((keep & pos).sum())
        self.fp += int((keep & ~pos & known).sum())
        self.fn += int((~keep & pos).sum())
        self.tn += int((~keep & ~pos & known).sum())
        mp = labels == DetectionLabel.MULTIPATH
        self.multipath += int(mp.sum())
        self.multipath_kept += int((keep & mp).sum())
        dy = labels == DetectionLabel.VALID_DYNAMIC
        self.dynamic += int(dy.sum())
        self.dynamic_kept += int((keep & dy).sum())

    def summary(self) -> dict[str, float]:
        p = self.tp / max(self.tp + self.fp, 1)
        r = self.tp / max(self.tp + self.fn, 1)
        return {"det_precision": p, "det_recall": r, "det_f1": 2 * p * r / max(p + r, 1e-12),
                "ghosts_removed": 1 - self.multipath_kept / self.multipath if self.multipath else float("nan"),
                "dynamic_removed": 1 - self.dynamic_kept / self.dynamic if self.dynamic else float("nan")}


def detection_counts(run: FrontEndRun, seq: Sequence, counts: DetectionCounts | None = None) -> DetectionCounts | None:
    """Accumulate keep decisions against truth; None when the run or the data has no labels."""
    if run.keep is None:
        return counts
    labels = np.concatenate([np.asarray(seq.frame(i).radar_labels()) for i in range(seq.n_frames)]) \
        if seq.n_frames else np.zeros(0, np.int8)
    if len(labels) != len(run.keep) or not (labels >= 0).any():
        return counts
    counts = counts or DetectionCounts()
    counts.add(run.keep, labels)
    return counts


def summarise(metrics: list[FrameMetrics]) -> dict[str, float]:
    """Pool the evaluated frames: average points; Chamfer and Hausdorff mean and 90th percentile."""
    ev = np.concatenate([m.mask() for m in metrics])
    n = np.concatenate([m.n_points for m in metrics])[ev]
    ch = np.concatenate([m.chamfer for m in metrics])[ev]
    ha = np.concatenate([m.hausdorff for m in metrics])[ev]
    ok = np.isfinite(ch)
    return {"frames": int(len(n)), "empty_frames": int((~ok).sum()), "avg_points": float(n.mean()) if len(n) else 0.0,
            "chamfer_mean": float(ch[ok].mean()) if ok.any() else float("nan"),
            "chamfer_p90": float(np.percentile(ch[ok], 90)) if ok.any() else float("nan"),
            "hausdorff_mean": float(ha[ok].mean()) if ok.any() else float("nan"),
            "hausdorff_p90": float(np.percentile(ha[ok], 90)) if ok.any() else float("nan")}
