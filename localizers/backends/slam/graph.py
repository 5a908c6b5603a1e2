"""The factor graph: odometry (with its bias state), scan and loop factors, iSAM2 or LM, and the
final GNC with the revisit pass (m, rad; poses x, y, yaw; sigmas ordered x, y, theta)."""

from __future__ import annotations

import functools
import time
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from localizers.backends.odometry_bias import corrected_increment, odometry_factor
from localizers.backends.slam.config import SLAMConfig
from localizers.backends.slam.factors import make_matcher, noise, pose2
from localizers.backends.slam.revisits import revisit_matches


def bkey(k: int) -> int:
    """The key of keyframe ``k``'s odometry bias."""
    import gtsam

    return gtsam.symbol("b", k)


def gnc(graph, initial, unknown: set[int]):
    """Graduated non-convexity (truncated least squares) on ``graph`` from ``initial``, every factor
    but those of index in ``unknown`` a known inlier: the estimate and every factor's weight (< 0.5: off)."""
    import gtsam

    gp = gtsam.GncLMParams()
    gp.setLossType(gtsam.GncLossType.TLS)
    gp.setKnownInliers([i for i in range(graph.size()) if i not in unknown])
    opt = gtsam.GncLMOptimizer(graph, initial, gp)
    result = opt.optimize()
    return result, np.asarray(opt.getWeights())


class PoseGraph:
    """The graph of one run, built keyframe by keyframe from the prior at ``T_world_start``.

    ``est``: the current estimate of each keyframe's pose; ``bias``: of its odometry bias (zeros
    without the bias state). Factors go to iSAM2 at each :meth:`update` (``isam2``), or are kept for
    one LM solve (``batch``). ``gauss`` holds the pose-to-pose factors without robust kernels, in
    order (the final GNC's graph and the g2o export, which rejects robust models): a factor, or
    ``(i, j, raw increment, sigmas)`` for an odometry factor with the bias, whose measurement is
    the increment corrected by the estimated bias; ``loop_ids`` and ``scan_ids``: the closures' and
    the scan factors' indices in it."""

    def __init__(self, cfg: SLAMConfig, T_world_start: NDArray[np.floating]) -> None:
        import gtsam

        self.cfg = cfg
        self.graph, self.values = gtsam.NonlinearFactorGraph(), gtsam.Values()  # not yet given to iSAM2
        self.all_graph = gtsam.NonlinearFactorGraph()  # every factor (batch mode)
        self.gauss: list = []
        self.loop_ids: list[int] = []
        self.scan_ids: list[int] = []
        prior = gtsam.PriorFactorPose2(0, pose2(T_world_start), gtsam.noiseModel.Diagonal.Sigmas(np.full(3, 1e-4)))
        self._add(prior, prior)
        self.est = [np.asarray(T_world_start, float)]
        self.values.insert(0, pose2(self.est[0]))
        self.bias = [np.zeros(3)]
        if cfg.odometry.bias:
            self._add(gtsam.PriorFactorVector(bkey(0), np.zeros(3), gtsam.noiseModel.Diagonal.Sigmas(
                np.asarray(cfg.odometry.bias_prior_sigma, float))))
            self.values.insert(bkey(0), np.zeros(3))
        self.isam = gtsam.ISAM2() if cfg.optimiser.mode == "isam2" else None
        self._flush()

    def _add(self, f, f_gauss=None) -> None:
        self.graph.add(f)
        self.all_graph.add(f)
        if f_gauss is not None:
            self.gauss.append(f_gauss)

    def _flush(self) -> None:
        import gtsam

        if self.isam is not None:
            self.isam.update(self.graph, self.values)
            self.graph, self.values = gtsam.NonlinearFactorGraph(), gtsam.Values()

    def between(self, i: int, j: int, T: NDArray[np.float64], sig, robust: str, cov: NDArray | None = None) -> None:
        """A ``BetweenFactorPose2`` from keyframe ``i`` to ``j`` measuring ``T`` (``robust`` kernel;
        its copy in ``gauss`` without)."""
        import gtsam

        self._add(gtsam.BetweenFactorPose2(i, j, pose2(T), noise(sig, robust, cov)),
                  gtsam.BetweenFactorPose2(i, j, pose2(T), noise(sig, "none", cov)))

    def odometry(self, k: int, d_odo: NDArray[np.float64]) -> NDArray[np.float64]:
        """The odometry factor from keyframe k-1 to ``k`` (raw increment ``d_odo``; with the bias
        state, its bias walk and k's bias value too). Returns the increment the current bias
        estimate corrects it to (the scan match's start and the guess without a scan factor)."""
        import gtsam

        o = self.cfg.odometry
        dist = float(np.hypot(d_odo[0], d_odo[1]))
        sig = np.asarray(o.sigma_base) + np.asarray(o.sigma_per_m) * (dist + abs(d_odo[2]))
        if not o.bias:
            self.between(k - 1, k, d_odo, sig, "none")
            return d_odo
        self._add(odometry_factor(k - 1, k, bkey(k - 1), d_odo, noise(sig, "none")), (k - 1, k, d_odo, sig))
        walk = np.asarray(o.bias_walk, float) * np.sqrt(max(dist, 1e-3))
        self._add(gtsam.BetweenFactorVector(bkey(k - 1), bkey(k), np.zeros(3), gtsam.noiseModel.Diagonal.Sigmas(walk)))
        self.values.insert(bkey(k), self.bias[-1])
        self.bias.append(self.bias[-1].copy())
        return corrected_increment(d_odo, self.bias[-1])

    def keyframe(self, k: int, guess: NDArray[np.float64]) -> None:
        """Keyframe ``k``'s initial estimate."""
        self.est.append(guess)
        self.values.insert(k, pose2(guess))

    def scan(self, k: int, T: NDArray[np.float64], cov: NDArray | None) -> None:
        """Keyframe ``k``'s scan factor from ``k - 1`` (its match ``T``; ``cov``: its covariance or None)."""
        self.between(k - 1, k, T, self.cfg.scan.sigma, self.cfg.optimiser.robust, cov)
        self.scan_ids.append(len(self.gauss) - 1)

    def loop(self, c: int, k: int, T_c_k: NDArray[np.float64]) -> None:
        """A loop-closure factor (an unknown of the final GNC)."""
        self.between(c, k, T_c_k, self.cfg.loops.sigma, self.cfg.optimiser.robust)
        self.loop_ids.append(len(self.gauss) - 1)

    def update(self, k: int, full: bool = True) -> None:
        """With iSAM2: add the new factors and take its estimate of keyframes 0..``k`` (``full``), or
        only of the last ``scan.submap_keyframes`` of them, the next scan factor's submap (the older
        entries of ``est`` then stay as of the last full update). iSAM2 computes the same update of
        every variable either way; only the reading of the untaken ones is skipped."""
        import gtsam

        if self.isam is None:
            return
        self._flush()
        if full:
            current = self.isam.calculateEstimate()
            self.est = list(gtsam.utilities.extractPose2(current))  # keys 0..k in order (the biases are not poses)
            if self.cfg.odometry.bias:
                self.bias[-1] = np.asarray(current.atVector(bkey(k)), float)
            return
        for j in range(max(0, k + 1 - self.cfg.scan.submap_keyframes), k + 1):
            p = self.isam.calculateEstimatePose2(j)
            self.est[j] = np.array([p.x(), p.y(), p.theta()])
        if self.cfg.odometry.bias:
            self.bias[-1] = np.asarray(self.isam.calculateEstimateVector(bkey(k)), float)

    def solve(self):
        """The estimate of every keyframe (and bias): iSAM2's, or LM over every factor from the chained one."""
        import gtsam

        if self.isam is not None:
            if self.graph.size():  # factors of keyframes since the last update (isam2_every > 1)
                self._flush()
            return self.isam.calculateEstimate()
        init = gtsam.Values()
        for j, T in enumerate(self.est):
            init.insert(j, pose2(T))
            if self.cfg.odometry.bias:
                init.insert(bkey(j), self.bias[j])
        params = gtsam.LevenbergMarquardtParams()
        params.setMaxIterations(100)
        return gtsam.LevenbergMarquardtOptimizer(self.all_graph, init, params).optimize()


@dataclass
class FinalStage:
    """What :func:`final_stage` returns: the final estimate (``gtsam.Values``, poses only), the pose
    graph (the g2o export), each keyframe's odometry bias (N, 3; zeros without the bias state), the
    counts and time (s) of the revisit pass, and the scan factors GNC switched off (with
    ``gnc_unknowns: loops_and_scans``; else 0)."""

    result: object
    pose_graph: object
    kf_bias: NDArray[np.float64]
    loops_rejected: int
    revisits: int
    revisits_rejected: int
    revisit_s: float
    scans_rejected: int = 0


def final_stage(g: PoseGraph, result, scans: list[NDArray[np.float64]]) -> FinalStage:
    """From the iSAM2 / LM estimate ``result``: the pose graph of ``g.gauss`` with each odometry
    factor corrected by its keyframe's estimated bias, the final GNC over it (the closures its
    unknowns), and with ``revisits.enabled`` the revisit pass and the second GNC."""
    import gtsam

    cfg, n_kf = g.cfg, len(g.est)
    kf_bias = np.array([result.atVector(bkey(j)) for j in range(n_kf)]) if cfg.odometry.bias else np.zeros((n_kf, 3))
    pose_graph = gtsam.NonlinearFactorGraph()  # gauss, the odometry bias fixed at its estimate
    for f in g.gauss:
        if isinstance(f, tuple):
            i, j, d, sig = f
            f = gtsam.BetweenFactorPose2(i, j, pose2(corrected_increment(d, kf_bias[i])), noise(sig, "none"))
        pose_graph.add(f)
    if cfg.odometry.bias:  # the pose values only (GNC and g2o)
        poses_only = gtsam.Values()
        for j in range(n_kf):
            poses_only.insert(j, result.atPose2(j))
        result = poses_only
    scans_unknown = cfg.optimiser.gnc_unknowns == "loops_and_scans"
    unknown = set(g.loop_ids) | (set(g.scan_ids) if scans_unknown else set())
    loops_off: set[int] = set()  # indices in pose_graph of the closures GNC switched off
    scans_off: set[int] = set()  # and of the scan factors (where they are unknowns)
    if cfg.optimiser.final_gnc and unknown:
        result, w = gnc(pose_graph, result, unknown)
        loops_off = {i for i in g.loop_ids if w[i] < 0.5}
        scans_off = {i for i in g.scan_ids if w[i] < 0.5} if scans_unknown else set()
    stage = FinalStage(result, pose_graph, kf_bias, len(loops_off), 0, 0, 0.0, len(scans_off))
    if cfg.revisits.enabled:
        _revisit_pass(g, stage, scans, loops_off, scans_off)
    return stage


def _revisit_pass(g: PoseGraph, stage: FinalStage, scans: list[NDArray[np.float64]], loops_off: set[int],
                  scans_off: set[int]) -> None:
    """On the optimised map, every keyframe against the places it came back to; GNC again without
    the closures (and scan factors) it switched off (decided; their large residuals would only
    lengthen its schedule), the kept closures (and scan factors, where they are unknowns) and the
    revisit factors its unknowns. Updates ``stage``."""
    import gtsam

    cfg, lc, result = g.cfg, g.cfg.loops, stage.result
    tick = time.perf_counter()
    P = np.array([[result.atPose2(j).x(), result.atPose2(j).y(), result.atPose2(j).theta()] for j in range(len(g.est))])
    matches = revisit_matches(
        P, scans, functools.partial(make_matcher, lc.icp, icp_kernel=cfg.icp_kernel, covariance=False),
        radius_m=cfg.revisits.radius_m, min_gap=lc.candidate_gap, n_candidates=lc.candidates,
        min_fitness=lc.min_fitness, max_rmse_m=lc.max_rmse_m,
        max_correction=(cfg.revisits.max_shift_m, cfg.revisits.max_turn_rad), min_points=lc.icp.min_pairs)
    stage.revisit_s = time.perf_counter() - tick
    stage.revisits = len(matches)
    if not matches:
        return
    second = gtsam.NonlinearFactorGraph()
    unknown: list[int] = []
    scan_unknown: list[int] = []
    loops = set(g.loop_ids)
    scan_factors = set(g.scan_ids) if cfg.optimiser.gnc_unknowns == "loops_and_scans" else set()
    for i in range(stage.pose_graph.size()):
        if i in loops_off or i in scans_off:
            continue
        if i in loops:
            unknown.append(second.size())
        elif i in scan_factors:
            scan_unknown.append(second.size())
        second.add(stage.pose_graph.at(i))
    n_loops_kept = len(unknown)
    for m in matches:
        f = gtsam.BetweenFactorPose2(m.c, m.k, pose2(m.T_c_k), noise(lc.sigma, "none"))
        stage.pose_graph.add(f)  # the g2o export holds them too
        unknown.append(second.size())
        second.add(f)
    stage.result, w = gnc(second, result, set(unknown) | set(scan_unknown))
    stage.loops_rejected += int(np.sum(w[unknown[:n_loops_kept]] < 0.5))
    stage.scans_rejected += int(np.sum(w[scan_unknown] < 0.5))
    stage.revisits_rejected = int(np.sum(w[unknown[n_loops_kept:]] < 0.5))
