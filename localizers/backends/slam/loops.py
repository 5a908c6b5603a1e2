"""Loop closures: candidates near the current estimate, verified by ICP, a chi-square gate on the
prediction and an aliasing test, with a correlative grid search where ICP cannot reach from the
prediction (m, rad; poses x, y, yaw)."""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy.stats import chi2

from localizers.backends.slam.config import LoopConfig
from localizers.backends.slam.factors import make_matcher, submap, with_covariance
from localizers.backends.slam.revisits import Closure, nearest_spread
from localizers.icp.correlative import CorrelativeGrid
from ragnnarok.geometry import relative, wrap_angle


def ambiguous(matcher, scan, r, cfg: LoopConfig) -> bool:
    """True when ICP started ``cfg.ambiguity_m`` to either side of the match ``r`` along its
    least-constrained direction lands on a different pose that fits about as well (aliasing).
    ``matcher``: the candidate's matcher, or a cheaper one on the same map (fewer iterations)."""
    T = np.asarray(r.T_world_base, float)
    c, s = np.cos(T[2]), np.sin(T[2])
    if r.covariance is not None:
        _, V = np.linalg.eigh(np.asarray(r.covariance)[:2, :2])
        axis_body = V[:, -1]
    else:
        axis_body = np.array([1.0, 0.0])
    axis = np.array([c * axis_body[0] - s * axis_body[1], s * axis_body[0] + c * axis_body[1]])
    d = cfg.ambiguity_m
    for sign in (1.0, -1.0):
        g = T.copy()
        g[:2] += sign * d * axis
        r2 = matcher.align(scan, g)
        if (r2.ok and r2.fitness >= r.fitness - cfg.ambiguity_fitness and r2.rmse <= cfg.max_rmse_m
                and float(np.hypot(*(np.asarray(r2.T_world_base)[:2] - T[:2]))) > 0.5 * d):
            return True
    return False


def candidates(P: NDArray[np.floating], path_len: NDArray[np.floating], k: int, cfg: LoopConfig) -> list[int]:
    """Keyframe ``k``'s candidates: keyframes at least ``min_gap`` back within ``radius_m`` + 3 sigma
    of the drift since them (at most ``search_max_m``) of the estimate ``P`` (world frame), the
    nearest ``candidates`` of them, ``candidate_gap`` apart. ``path_len``: metres driven to each keyframe."""
    old = np.arange(k - cfg.min_gap)
    dist_est = np.hypot(P[old, 0] - P[k, 0], P[old, 1] - P[k, 1])
    travelled = np.maximum(path_len[k] - path_len[old], 0.0)
    radius = np.minimum(cfg.radius_m + 3 * cfg.drift_per_sqrt_m[0] * np.sqrt(travelled), cfg.search_max_m)
    return nearest_spread(old[dist_est < radius], dist_est, cfg.candidate_gap, cfg.candidates)


@dataclass
class LoopSearch:
    """The loop search over one run's keyframe ``scans`` (base frame each), with its counts."""

    cfg: LoopConfig
    scans: list[NDArray[np.float64]]
    icp_kernel: str
    tested: int = 0
    ambiguous: int = 0
    correlative_searches: int = 0
    grids: dict[int, CorrelativeGrid] = field(default_factory=dict)  # built once per candidate keyframe

    def __post_init__(self) -> None:
        self.gate = float(chi2.ppf(self.cfg.chi2_p, 3))  # the prediction gate of every candidate

    def close(self, k: int, P: NDArray[np.floating], path_len: NDArray[np.floating]) -> list[Closure]:
        """Keyframe ``k``'s closures (at most ``max_per_keyframe``) against the estimate ``P``."""
        cfg, closed, searches = self.cfg, [], 0
        for c in candidates(P, path_len, k, cfg):
            if len(closed) >= cfg.max_per_keyframe:
                break
            self.tested += 1
            sub_pts = submap(P, self.scans, c, range(max(0, c - 2), min(k - cfg.min_gap, c + 3)))
            if len(sub_pts) < cfg.icp.min_pairs:
                continue
            pred = relative(P[c], P[k])
            s_grow = np.asarray(cfg.sigma) + np.asarray(cfg.drift_per_sqrt_m) * np.sqrt(max(path_len[k] - path_len[c], 0.0))
            check = _Verifier(self, c, k, sub_pts, pred, s_grow)
            found = check.first(check.starts())
            if found is None and cfg.correlative.half_width_m > 0 and searches < cfg.correlative.per_keyframe:
                ran, start = self._correlative_start(c, k, sub_pts, pred, s_grow)
                searches += ran
                if start is not None:
                    found = check.first([start])
            if found is not None:
                closed.append(found)
        return closed

    def _correlative_start(self, c: int, k: int, sub_pts, pred, s_grow) -> tuple[bool, NDArray[np.float64] | None]:
        """A correlative grid search over the prediction's 3-sigma window (at most
        ``correlative.half_width_m``): whether it ran (not where the window is within ICP's own
        reach) and the start it gives ICP (None: no pose scored ``min_overlap``)."""
        cfg = self.cfg
        half_xy = min(3 * float(max(s_grow[0], s_grow[1])), cfg.correlative.half_width_m)
        if half_xy <= cfg.icp.max_correspondence_m:
            return False, None
        if c not in self.grids:  # the candidate's submap in its own frame barely changes: built once
            self.grids[c] = CorrelativeGrid(sub_pts, resolution_m=0.1, hit_radius_m=cfg.correlative.step_m)
        # coarse: ICP refines from within its reach (max_correspondence_m, a few degrees)
        search = (functools.partial(self.grids[c].search_bnb, compiled=self.icp_kernel == "compiled")
                  if cfg.correlative.search == "bnb" else self.grids[c].search)
        cr = search(self.scans[k], pred, half_xy, min(3 * float(s_grow[2]), 0.5),
                    step_m=cfg.correlative.step_m, yaw_step_rad=0.05)
        self.correlative_searches += 1
        return True, (cr.T_map_base if cr.score >= cfg.min_overlap else None)


@dataclass
class _Verifier:
    """One candidate ``c`` of keyframe ``k``: its matcher on the submap ``sub_pts`` (c's frame), the
    prediction ``pred`` of k in c's frame and its sigmas ``s_grow``."""

    search: LoopSearch
    c: int
    k: int
    sub_pts: NDArray[np.float64]
    pred: NDArray[np.float64]
    s_grow: NDArray[np.float64]

    def __post_init__(self) -> None:
        self.cfg = self.search.cfg
        # no covariance per fit: the aliasing test computes the one of the fit it tests
        self.matcher = make_matcher(self.cfg.icp, self.sub_pts, self.search.icp_kernel, covariance=False)
        self.probe = None  # the cheaper matcher of the aliasing test, built once per candidate

    def starts(self) -> list[NDArray[np.float64]]:
        """ICP's starts: the prediction, and headings spread over +/- 2 sigma with ``yaw_seeds`` > 1;
        none where the scan at the prediction overlaps the submap less than ``min_overlap``."""
        cfg, scan = self.cfg, self.search.scans[self.k]
        overlap = getattr(self.matcher, "overlap", None)
        if callable(overlap) and cfg.yaw_seeds == 1 and overlap(scan, self.pred) < cfg.min_overlap:
            return []
        spread = min(2 * self.s_grow[2], np.pi)
        offsets = [0.0]
        if spread > 0.15 and cfg.yaw_seeds > 1:
            offsets += sorted((o for o in np.linspace(-spread, spread, cfg.yaw_seeds) if abs(o) > 1e-9), key=abs)
        return [self.pred + np.array([0.0, 0.0, o]) for o in offsets]

    def first(self, starts: list[NDArray[np.float64]]) -> Closure | None:
        """The closure of the first start whose fit passes every check (None: none did, or the
        fit was an alias)."""
        cfg, scan = self.cfg, self.search.scans[self.k]
        for start in starts:
            r = self.matcher.align(scan, start)
            if not (r.ok and r.fitness >= cfg.min_fitness and r.rmse <= cfg.max_rmse_m):
                continue
            y = r.T_world_base - self.pred
            y[2] = wrap_angle(y[2])
            if float(np.sum((y / self.s_grow) ** 2)) > self.search.gate:
                continue
            if cfg.ambiguity_m > 0:
                if self.probe is None:
                    probe_cfg = cfg.icp.model_copy(update={"max_iterations": 12})
                    share = getattr(self.matcher, "with_config", None)  # same map: reuse its tree and normals
                    self.probe = (share(probe_cfg) if callable(share)
                                  else make_matcher(probe_cfg, self.sub_pts, self.search.icp_kernel))
                if ambiguous(self.probe, scan, with_covariance(self.matcher, r), cfg):
                    self.search.ambiguous += 1
                    return None
            return Closure(self.c, self.k, r.T_world_base, r.fitness, r.rmse, float(start[2] - self.pred[2]))
        return None
