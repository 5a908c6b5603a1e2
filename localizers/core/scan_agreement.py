"""How a log's scans agree with its reference poses: the sideways move of scan matching.

A laser whose scans are turned by an angle ``d`` against the convention the reference poses were
made with (a beam-angle or mounting error in a reader) makes every scan match between two
reference poses come out turned by ``d`` about the first: the translation of a step of length
``s`` moves sideways by about ``d * s``. Averaged over many steps, the noise of single matches
goes and ``d`` stays, so the median sideways move per metre of step reads the angle directly.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import NDArray

from ragnnarok.geometry import relative


def turn_scans(scans: Sequence[NDArray[np.floating]], angle_rad: float) -> list[NDArray[np.float64]]:
    """Every scan (M, 2; its own base frame, m) turned by ``angle_rad`` about its origin."""
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    R_T = np.array([[c, s], [-s, c]])  # rows times R^T: each point turned by +angle
    return [np.asarray(p, float) @ R_T for p in scans]


def sideways_per_m(truth: NDArray[np.floating], matched: NDArray[np.floating], min_step_m: float = 0.3) -> float | None:
    """The sideways part of a match's correction to the reference relation ``truth`` (x, y, yaw of scan
    k in scan k-1's frame; m, rad), the matched relation ``matched`` minus it, per metre of step (rad);
    None where the reference step is shorter than ``min_step_m``."""
    t = np.asarray(truth, float)
    step = float(np.hypot(t[0], t[1]))
    if step < min_step_m:
        return None
    d = np.asarray(matched, float)[:2] - t[:2]
    return float(d @ np.array([-t[1], t[0]])) / step ** 2


def sideways_move_rad(poses: NDArray[np.floating], scans: Sequence[NDArray[np.floating]],
                      make_matcher: Callable[[NDArray[np.float64]], object], *, min_step_m: float = 0.3,
                      every: int = 1) -> float:
    """Median, over consecutive pairs (k-1, k) (every ``every``-th k) whose reference step is at least
    ``min_step_m``, of the sideways part of ICP's correction to the reference relation, per metre of
    step (rad). ``poses`` (N, 3): reference poses (world frame); ``scans``: N point sets in their base
    frames; ``make_matcher(points)``: a matcher on scan k-1 (``align(points_base, T_init)``), started
    at the reference relation. NaN when no pair qualifies."""
    P = np.asarray(poses, float)
    moves = []
    for k in range(1, len(P), every):
        truth = relative(P[k - 1], P[k])
        if float(np.hypot(truth[0], truth[1])) < min_step_m:
            continue  # no match needed
        r = make_matcher(np.asarray(scans[k - 1], float)).align(np.asarray(scans[k], float), truth)
        if r.ok:
            moves.append(sideways_per_m(truth, r.T_world_base, min_step_m))
    return float(np.median(moves)) if moves else float("nan")
