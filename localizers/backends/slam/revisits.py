"""Revisit factors: every keyframe's scan matched against the places it came back to, on the
optimised map.

The loop search of :mod:`localizers.backends.slam.loops` closes at most ``loops.max_per_keyframe``
loops per keyframe, while the map is still drifting, and only against keyframes at least
``loops.min_gap`` back. Once the graph is optimised the map is close to right, so a second,
cheap pass can tie every keyframe to each earlier place within ``radius_m`` of it: ICP of its
scan against the candidate's submap, started from the optimised relative pose, kept where the
fit is good and the correction it asks for is small (the map is already close; a large jump is
an alias or a wrong fit). These factors go to the final GNC as unknowns, like the loop closures,
so a wrong one is switched off. This is the dense "scan to every nearby submap" constraint set
of graph-mapping systems (e.g. Cartographer's global constraints), added once after the search.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from localizers.backends.slam.factors import submap
from ragnnarok.geometry import relative, wrap_angle


@dataclass(frozen=True)
class Closure:
    """A verified match between keyframes: ``k``'s pose in ``c``'s frame ``T_c_k`` (x, y, yaw; m, rad),
    its fit, and for a loop closure the heading offset of the ICP start that found it (rad, from the
    prediction; 0 for a revisit, which starts at the prediction)."""

    c: int
    k: int
    T_c_k: NDArray[np.float64]
    fitness: float
    rmse: float
    start_offset_rad: float = 0.0


def candidates(poses_kf: NDArray[np.floating], k: int, radius_m: float, min_gap: int, n_max: int) -> list[int]:
    """Earlier keyframes within ``radius_m`` of keyframe ``k`` (``poses_kf`` (N, 3), world frame),
    at least ``min_gap`` + 2 keyframes before it (so the candidate's submap of +/- 2 keyframes stays
    ``min_gap`` away), nearest first, each at least ``min_gap`` from the ones already picked (one per
    visit), at most ``n_max``."""
    P = np.asarray(poses_kf, float)
    old = np.arange(max(0, k - min_gap - 1))
    if len(old) == 0:
        return []
    d = np.hypot(P[old, 0] - P[k, 0], P[old, 1] - P[k, 1])
    return nearest_spread(old[d < radius_m], d, min_gap, n_max)


def nearest_spread(near: NDArray[np.integer], dist: NDArray[np.floating], gap: int, n_max: int) -> list[int]:
    """Of the keyframe indices ``near``, nearest first by ``dist`` (indexed by keyframe; ties in
    index order), each at least ``gap`` keyframes from those already picked (one per visit), at most
    ``n_max``: the candidates of the loop search and of the revisit pass."""
    picks: list[int] = []
    for c in near[np.argsort(dist[near], kind="stable")]:
        if all(abs(int(c) - q) >= gap for q in picks):
            picks.append(int(c))
            if len(picks) >= n_max:
                break
    return picks


def revisit_matches(poses_kf: NDArray[np.floating], scans: Sequence[NDArray[np.floating]],
                    make_matcher: Callable[[NDArray[np.float64]], object], *, radius_m: float, min_gap: int,
                    n_candidates: int, min_fitness: float, max_rmse_m: float,
                    max_correction: tuple[float, float], min_points: int) -> list[Closure]:
    """Every verified revisit of the keyframes at ``poses_kf`` (N, 3; world frame) with scans
    ``scans`` (N arrays (M, 2), base frame, m). ``make_matcher(points)`` builds a scan matcher
    (``align(points_base, T_init) -> ICPResult``) on a submap given in its candidate keyframe's
    frame; each candidate's submap (its keyframe +/- 2) is built once. A match is kept when ICP is
    ``ok``, its fitness is at least ``min_fitness``, its RMSE at most ``max_rmse_m``, and it moves
    the relative pose by at most ``max_correction`` (m, rad) from the optimised one."""
    P = np.asarray(poses_kf, float)
    matchers: dict[int, object | None] = {}
    out: list[Closure] = []
    for k in range(len(P)):
        for c in candidates(P, k, radius_m, min_gap, n_candidates):
            if c not in matchers:
                sub = submap(P, scans, c, range(max(0, c - 2), min(len(P), c + 3)))
                matchers[c] = make_matcher(sub) if len(sub) >= min_points else None
            m = matchers[c]
            if m is None or len(scans[k]) < min_points:
                continue
            pred = relative(P[c], P[k])
            r = m.align(np.asarray(scans[k], float), pred)
            if not (r.ok and r.fitness >= min_fitness and r.rmse <= max_rmse_m):
                continue
            T = np.asarray(r.T_world_base, float)
            if (float(np.hypot(T[0] - pred[0], T[1] - pred[1])) > max_correction[0]
                    or abs(float(wrap_angle(T[2] - pred[2]))) > max_correction[1]):
                continue
            out.append(Closure(c, k, T, float(r.fitness), float(r.rmse)))
    return out
