"""Run a front end over a sequence and keep its per-frame outputs and timings."""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from tqdm import tqdm

from ragnnarok.data.sequence import Ragged, Sequence
from ragnnarok.frontends.base import FrontEnd


@dataclass
class FrontEndRun:
    """All frames of one front end on one sequence.

    ``clouds``: Ragged ``(N, 2)`` base-frame points per frame; ``keep``: per merged radar
    detection (all frames concatenated) whether the front end kept it, or None;
    ``latency_s``: per-frame wall time of ``process``; ``evaluated``: per frame, whether the front
    end produced an output there (False where it skips frames by design); None: every frame.
    """

    frontend: str
    sequence: str
    clouds: Ragged
    keep: NDArray[np.bool_] | None
    latency_s: NDArray[np.float64]
    evaluated: NDArray[np.bool_] | None = None

    def evaluated_mask(self) -> NDArray[np.bool_]:
        """Per frame, whether the front end produced an output there (all True where ``evaluated`` is None)."""
        return evaluated_mask(self.evaluated, self.clouds.n_frames)


def evaluated_mask(evaluated: NDArray[np.bool_] | None, n_frames: int) -> NDArray[np.bool_]:
    """``evaluated`` as a boolean mask of ``n_frames`` (None: every frame was evaluated)."""
    return np.ones(n_frames, bool) if evaluated is None else np.asarray(evaluated, bool)


def run_frontend(fe: FrontEnd, seq: Sequence, progress: bool = False) -> FrontEndRun:
    fe.reset(seq.meta)
    clouds, keeps, lat, ev = [], [], [], []
    has_keep = True
    for fr in tqdm(seq, total=seq.n_frames, desc=f"{fe.name} {seq.meta.name}", disable=not progress, leave=False):
        t0 = time.perf_counter()
        out = fe.process(fr)
        lat.append(time.perf_counter() - t0)
        pts = np.asarray(out.points_base, np.float32).reshape(-1, 2)
        if not np.isfinite(pts).all():
            raise ValueError(f"front end {fe.name!r} returned non-finite points at frame {fr.index} "
                             f"of {seq.meta.name}")
        clouds.append(pts)
        ev.append(bool(out.evaluated))
        if out.detection_keep is None:
            has_keep = False
        else:
            keeps.append(np.asarray(out.detection_keep, bool))
    evaluated = np.asarray(ev, bool)
    return FrontEndRun(fe.name, seq.meta.name, Ragged.from_list(clouds, 2, np.float32),
                       np.concatenate(keeps) if has_keep and keeps else None, np.asarray(lat),
                       None if evaluated.all() else evaluated)
