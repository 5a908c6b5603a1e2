"""Localization protocols: how a localizer is started and scored on a sequence.

- ``tracking``: one run over the whole sequence from the first ground-truth pose (plus the
  localizer's own ``init_perturbation``): today's Table III, kept for continuity.
- ``perturbed_start``: every run starts at frame 0 from a seeded wrong pose, one run per
  magnitude x direction, each over ``window_s`` seconds (or the whole sequence).
- ``kidnapped``: ``restarts`` seeded times per sequence; at each, the localizer is restarted
  from a seeded wrong pose (one run per magnitude x direction) and runs ``window_s`` seconds;
  the front end runs continuously (its clouds are those of the whole sequence).

A perturbation of magnitude ``(r m, h deg)`` in direction ``k`` of ``directions`` moves the
start position by ``r`` along the world angle ``2 pi k / directions + phi0`` (``phi0`` seeded
per sequence) and turns the heading by ``+h`` for even ``k`` and ``-h`` for odd ``k``. Seeds
derive from the protocol's seed and the sequence name only, so every front end and back end
gets the same restarts on a sequence: comparisons between them are paired.

Runs are scored by :mod:`localizers.core.relocalization`. A back end may implement
``run_windows(inputs, windows)`` to run many windows at once (the EKF batches them); any
other localizer is run window by window through ``run``.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from typing import Annotated, Literal, Union

import numpy as np
from numpy.typing import NDArray
from pydantic import Field

from localizers.backends.base import BackEnd, BackEndInputs, BackEndResult
from localizers.core.metrics import per_frame_errors
from localizers.core.relocalization import SuccessCriterion, locked_mask, score_window
from ragnnarok.config import NonNeg2, StrictConfig, tuple_of


class TrackingProtocol(StrictConfig):
    """One run from the first ground-truth pose over the whole sequence."""

    kind: Literal["tracking"] = "tracking"


class _Restarts(StrictConfig):
    # (metres, degrees) pairs; the default is the two levels
    magnitudes: tuple_of(NonNeg2) = Field(((0.5, 10.0), (1.0, 20.0)), min_length=1)
    directions: int = Field(4, ge=1)
    window_s: float | None = Field(29.0, gt=0)
    seed: int = 0
    success: SuccessCriterion = Field(default_factory=SuccessCriterion)
    # what the localizer is told about its start: 'magnitude' = the restart's own error as the
    # initial pose sigmas (r / sqrt 2 per axis, h), as a person giving a rough pose would;
    # 'filter' = the localizer's configured initial sigmas (it believes the start is right)
    start_sigma: Literal["magnitude", "filter"] = "magnitude"


class PerturbedStartProtocol(_Restarts):
    """Runs from frame 0, each from a seeded wrong pose."""

    kind: Literal["perturbed_start"] = "perturbed_start"


class KidnappedProtocol(_Restarts):
    """``restarts`` seeded restart times per sequence, each with every magnitude x direction."""

    kind: Literal["kidnapped"] = "kidnapped"
    restarts: int = Field(3, ge=1)


ProtocolConfig = Annotated[Union[TrackingProtocol, PerturbedStartProtocol, KidnappedProtocol],
                           Field(discriminator="kind")]


@dataclass(frozen=True)
class Window:
    """One run: frames ``[start, stop)`` from ``T_world_start``; ``magnitude``/``direction`` index the grid."""

    start: int
    stop: int
    T_world_start: NDArray[np.float64]
    magnitude: int
    direction: int
    restart: int


def _seed(protocol_seed: int, sequence: str) -> int:
    h = hashlib.sha256(f"protocol:{protocol_seed}:{sequence}".encode()).digest()
    return int.from_bytes(h[:8], "little")


def plan_windows(t: NDArray[np.floating], pose_gt: NDArray[np.floating], sequence: str,
                 protocol: PerturbedStartProtocol | KidnappedProtocol) -> list[Window]:
    """The runs of ``protocol`` on a sequence (timestamps ``t``, ground truth ``pose_gt``)."""
    t = np.asarray(t, float)
    gt = np.asarray(pose_gt, float)
    n = len(t)
    rng = np.random.default_rng(_seed(protocol.seed, sequence))
    phi0 = rng.uniform(0, 2 * np.pi)
    duration = t[-1] - t[0]
    window = protocol.window_s if protocol.window_s is not None else duration
    if window > duration + 1e-9:
        raise ValueError(f"{sequence}: the protocol's {window:.1f} s window is longer than the sequence "
                         f"({duration:.1f} s)")
    if window < protocol.success.settle_s:
        raise ValueError(f"window_s {window} is shorter than the success settle time {protocol.success.settle_s}")
    if isinstance(protocol, KidnappedProtocol):
        span = duration - window
        # restart k at a seeded time inside the k-th of `restarts` equal slots of the admissible span
        starts_t = [t[0] + span * (k + rng.uniform(0.1, 0.9)) / protocol.restarts for k in range(protocol.restarts)]
    else:
        starts_t = [t[0]]
    out = []
    for r, t0 in enumerate(starts_t):
        a = int(np.searchsorted(t, t0 - 1e-9))
        b = int(np.searchsorted(t, t[a] + window + 1e-9, side="right"))
        b = min(max(b, a + 2), n)
        for m, (dist, head_deg) in enumerate(protocol.magnitudes):
            for k in range(protocol.directions):
                ang = phi0 + 2 * np.pi * k / protocol.directions
                sign = 1.0 if k % 2 == 0 else -1.0
                start = gt[a] + np.array([dist * np.cos(ang), dist * np.sin(ang), sign * np.deg2rad(head_deg)])
                out.append(Window(a, b, start, m, k, r))
    return out


@dataclass
class ProtocolResult:
    """Every window of one protocol run, with per-window scores (arrays of one row per window)
    and pooled per-frame errors over all windows (and over the locked frames)."""

    windows: list[Window]
    arrays: dict[str, NDArray]
    metrics: dict[str, float]


def run_windows(backend: BackEnd, inputs: BackEndInputs, windows: list[Window],
                init_sigma: list[NDArray[np.float64]] | None = None) -> list[BackEndResult]:
    """Run ``backend`` on each window (batched where the back end offers ``run_windows``)."""
    batched = getattr(backend, "run_windows", None)
    if callable(batched):
        return batched(inputs, windows, init_sigma)
    out = []
    seq, clouds = inputs.seq, inputs.clouds
    for w in windows:
        sub = BackEndInputs(seq.frames(w.start, w.stop), None if clouds is None else clouds.slice(w.start, w.stop),
                            inputs.map_points_world, w.T_world_start, inputs.dataset)
        out.append(backend.run(sub))
    return out


def run_protocol(backend: BackEnd, inputs: BackEndInputs,
                 protocol: PerturbedStartProtocol | KidnappedProtocol) -> ProtocolResult:
    """Plan, run and score every window of ``protocol`` on ``inputs.seq`` (needs ground truth)."""
    seq = inputs.seq
    if seq.pose_gt is None:
        raise ValueError(f"{seq.meta.name}: the {protocol.kind} protocol needs ground truth to start from and score")
    windows = plan_windows(seq.t, seq.pose_gt, seq.meta.name, protocol)
    sig = None
    if protocol.start_sigma == "magnitude":
        sig = [np.array([max(protocol.magnitudes[w.magnitude][0] / np.sqrt(2), 0.05)] * 2
                        + [max(np.deg2rad(protocol.magnitudes[w.magnitude][1]), 0.02)]) for w in windows]
    results = run_windows(backend, inputs, windows, sig)
    crit = protocol.success
    rows: dict[str, list[float]] = {k: [] for k in (
        "start", "stop", "magnitude_m", "magnitude_deg", "direction", "restart", "success", "reacquire_s",
        "ate_all_m", "ate_locked_m", "locked_share", "final_error_m", "rte_all_m", "rte_locked_m", "lost_share",
        "frames", "locked_frames")}
    for w, res in zip(windows, results):
        t = np.asarray(seq.t[w.start:w.stop], float)
        gt = np.asarray(seq.pose_gt[w.start:w.stop], float)
        est = np.asarray(res.poses, float)
        if est.shape != gt.shape:
            raise ValueError(f"{seq.meta.name}: window [{w.start}, {w.stop}) returned {est.shape} poses for "
                             f"{gt.shape[0]} frames")
        s = score_window(t, est, gt, crit)
        err = per_frame_errors(est, gt)
        locked = locked_mask(est, gt, crit)
        lk = locked[1:] & locked[:-1]
        dist, head = protocol.magnitudes[w.magnitude]
        for k, v in (("start", w.start), ("stop", w.stop), ("magnitude_m", dist), ("magnitude_deg", head),
                     ("direction", w.direction), ("restart", w.restart), ("success", float(s.success)),
                     ("reacquire_s", s.reacquire_s), ("ate_all_m", s.ate_all_m), ("ate_locked_m", s.ate_locked_m),
                     ("locked_share", s.locked_share), ("final_error_m", s.final_error_m),
                     ("rte_all_m", float(err.rte_tr.mean()) if len(err.rte_tr) else float("nan")),
                     ("rte_locked_m", float(err.rte_tr[lk].mean()) if lk.any() else float("nan")),
                     ("lost_share", float(np.mean(res.lost)) if res.lost is not None else float("nan")),
                     ("frames", len(t)), ("locked_frames", int(locked.sum()))):
            rows[k].append(float(v))
    arrays = {k: np.asarray(v, float) for k, v in rows.items()}
    arrays["T_world_start"] = np.array([w.T_world_start for w in windows], float)
    return ProtocolResult(windows, arrays, summarise_windows(arrays))


def summarise_windows(a: dict[str, NDArray]) -> dict[str, float]:
    """Per-cell numbers from the window rows: success rate, median time to re-acquire (successes),
    frame-weighted ATE/RTE overall and while locked, lost share."""
    f, lf = a["frames"], a["locked_frames"]
    succ = a["success"] > 0.5

    def wmean(x: NDArray, w: NDArray) -> float:
        ok = np.isfinite(x) & (w > 0)
        return float(np.sum(x[ok] * w[ok]) / np.sum(w[ok])) if ok.any() else float("nan")

    return {"windows": float(len(f)), "success_rate": float(succ.mean()) if len(f) else float("nan"),
            "reacquire_s_median": float(np.median(a["reacquire_s"][succ])) if succ.any() else float("nan"),
            "ate_all_mean": wmean(a["ate_all_m"], f), "ate_locked_mean": wmean(a["ate_locked_m"], lf),
            "rte_all_mean": wmean(a["rte_all_m"], f - 1), "rte_locked_mean": wmean(a["rte_locked_m"], np.maximum(lf - 1, 0)),
            "locked_share": float(np.sum(lf) / np.sum(f)) if np.sum(f) else float("nan"),
            "lost_share": wmean(a["lost_share"], f)}
