"""Pose-graph SLAM on GTSAM from odometry and scans.

Keyframes are taken every ``keyframe_dist_m`` or ``keyframe_rot_rad`` of odometry motion.
Factors (``BetweenFactorPose2`` but for the bias-corrected odometry, measured in the frame of
the first pose, sigmas ordered x, y, theta):

- odometry between consecutive keyframes (from ``odom_pose``), sigmas growing with motion; with
  ``odom_bias`` each keyframe also has a bias state (scale error, heading drift per metre, turn
  scale error; a random walk, ``odometry_bias.py``) that corrects the increment, so the sigmas are
  the odometry's random noise and the graph estimates its systematic drift;
- scan matching: ICP of each keyframe's scan against a local submap of the previous
  keyframes (in the previous keyframe's frame), started from the odometry's guess and from it
  turned by a few degrees, the lowest-RMSE fit kept (one start would keep part of the
  odometry's heading error); kept when the fit is good;
- loop closures: keyframes within ``loop_radius_m`` of the current estimate and at least
  ``loop_min_gap`` keyframes apart, verified by ICP fitness/RMSE and a chi-square test of
  the ICP result against the current relative estimate (covariance growing with the path
  length between them); robust Huber or Cauchy kernels (or none).

``mode='isam2'`` updates an ``ISAM2`` estimate at every keyframe (closure candidates use
it); ``mode='batch'`` searches candidates on the chained odometry + scan-matching estimate
and solves once with Levenberg-Marquardt. A prior fixes the first keyframe at the start
pose. Per-frame poses between keyframes are the optimised keyframe pose composed with
the odometry increment (corrected by that keyframe's bias). The final GNC, and the g2o export,
hold the pose graph alone, each odometry factor's increment corrected by the bias estimated
before it (gtsam's GNC clones its factors, which a Python ``CustomFactor`` cannot be). With
``revisit_factors``, every keyframe is then matched against the earlier places it came back to on
the optimised map (``slam_revisits.py``), and GNC runs again with those factors.
"""

from __future__ import annotations

import functools
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

import numpy as np
from numpy.typing import NDArray
from pydantic import Field, model_validator
from scipy.stats import chi2

from localizers.backends.base import BackEndConfig, BackEndInputs, BackEndResult
from localizers.backends.odometry_bias import corrected_increment, odometry_factor
from localizers.backends.slam_revisits import nearest_spread, revisit_matches
from localizers.icp.base import ICPConfig
from localizers.icp.base import make_matcher as _make_matcher
from localizers.mapping.occupancy import MapperConfig, build_map
from ragnnarok.config import NonNeg3, Pos3, tuple_of
from ragnnarok.data.errors import MissingInput
from ragnnarok.data.sequence import Ragged, Sequence
from localizers.icp.correlative import CorrelativeGrid
from ragnnarok.geometry import compose, invert, relative, transform_points, wrap_angle


class SLAMConfig(BackEndConfig):
    """Pose-graph SLAM settings (m, rad; sigmas ordered x, y, theta)."""

    @model_validator(mode="after")
    def _revisits_need_gnc(self) -> "SLAMConfig":
        if self.revisit_factors and not self.final_gnc:
            raise ValueError("revisit_factors needs final_gnc (GNC is what switches a wrong revisit factor off)")
        return self

    keyframe_dist_m: float = Field(0.5, gt=0)
    keyframe_rot_rad: float = Field(0.35, gt=0)
    # the odometry factor's sigmas: base + per_m * (metres driven + rad turned) between keyframes. With
    # odom_bias the wheels' systematic drift is a state of the graph, so these are the odometry's
    # random noise only, and the wheels, locally far better than a scan match, weigh accordingly.
    # Chosen on the Intel log (development log; scripts/bench_slam.py --seed S --repeats 1 --drift D,
    # seeds 0-8) against no bias with (0.02, 0.02, 0.01) + (0.05, 0.05, 0.12), the defaults before:
    # mean ATE at the base drift 0.064 vs 0.096 m (better on all 9 seeds), twice it 0.064 vs 0.084 m,
    # four times 0.075 vs 0.110 m, eight times 0.070 vs 0.182 m. These sigmas without the bias state:
    # 0.103 m at the base drift but 0.208 m at twice it (the drift is then in the odometry factor)
    odom_sigma_base: Pos3 = (0.01, 0.01, 0.002)
    odom_sigma_per_m: NonNeg3 = (0.01, 0.01, 0.003)
    # the odometry's systematic error as a state of the graph (localizers/backends/odometry_bias.py):
    # per keyframe a bias (scale error, heading drift per metre, turn scale error; 1, rad/m, rad/rad)
    # that corrects the odometry factor's increment, a random walk over the path (odom_bias_walk:
    # sigma per sqrt(m) driven; 0.0005 on Intel 0.064 / 0.064 m at the base / twice the drift against
    # 0.070 / 0.069 m with 0.002) from a zero-mean prior (odom_bias_prior_sigma). False: raw increments
    odom_bias: bool = True
    odom_bias_prior_sigma: Pos3 = (0.05, 0.05, 0.05)
    odom_bias_walk: Pos3 = (0.0005, 0.0005, 0.0005)
    scan_icp: ICPConfig = Field(default_factory=lambda: ICPConfig(engine="p2l", max_correspondence_m=0.5,
                                                                  trim_ratio=0.9, min_pairs=20, max_iterations=30))
    scan_sigma: Pos3 = (0.03, 0.03, 0.01)  # with scan_covariance 'icp': the floor added to the ICP covariance
    # 'icp': scan factors carry the matcher's own covariance (large along a corridor, where a scan
    # cannot tell how far the robot moved, so the odometry decides there); 'fixed': scan_sigma only
    scan_covariance: Literal["icp", "fixed"] = "icp"
    scan_min_fitness: float = Field(0.5, ge=0, le=1)
    # below this fitness from the odometry guess, scan matching also tries the last matched motion
    # and the odometry with these heading offsets (rad), and keeps the best fit
    scan_good_fitness: float = Field(0.0, ge=0, le=1)  # 0 = off (on the Intel log the extra starts made worse factors)
    scan_yaw_seeds_rad: tuple_of(float) = (-0.35, -0.17, 0.17, 0.35)
    # every scan match also starts at these heading offsets (rad) from the odometry guess and keeps
    # the fit of lowest RMSE (among those of at least scan_min_fitness); () = one start. From one
    # start ICP keeps a fifth of the start's heading error (it stops in a local minimum near it), so
    # the odometry's heading drift leaked into every scan factor. On the Intel log (development log;
    # scripts/scan_odometry_drift.py, seeds 0-2), against one start and a 0.03 rad/m wheel-heading
    # sigma: start error kept 1.5 vs 20.1 %; loop-free 50 m relations at the base drift 0.47 m /
    # 2.8 deg vs 0.79 m / 4.8 deg, at twice it 0.52 m / 2.9 deg vs 1.12 m / 7.0 deg (without drift
    # 0.48 m / 2.6 deg vs 0.39 m / 2.5 deg). SLAM, seeds 0-8 (scripts/bench_slam.py --seed S --repeats 1
    # --drift D): mean ATE at the base drift 0.096 vs 0.093 m (not significant), four times it 0.110
    # vs 0.130 m (8 of 9 seeds better), eight times 0.182 vs 0.264 m (9 of 9)
    scan_start_yaw_offsets_rad: tuple_of(float) = (-0.035, -0.0175, 0.0175, 0.035)
    submap_keyframes: int = Field(5, ge=1)
    loop_radius_m: float = Field(3.0, gt=0)
    loop_min_gap: int = Field(40, ge=1)
    loop_icp: ICPConfig = Field(default_factory=lambda: ICPConfig(engine="p2l", max_correspondence_m=0.5,
                                                                  trim_ratio=0.9, min_pairs=30, max_iterations=40))
    # candidates: old keyframes within loop_radius_m + 3 sigma of the drift accumulated since them
    # (loop_drift_per_sqrt_m[0] * sqrt(path length)), at most loop_search_max_m; the nearest
    # loop_candidates of them, at least loop_candidate_gap keyframes apart, are verified
    loop_candidates: int = Field(3, ge=1)
    loop_max_per_keyframe: int = Field(1, ge=1)  # stop verifying a keyframe's candidates after its first closure(s)
    # skip a candidate whose scan at the predicted pose has fewer points this near the candidate's
    # submap (within loop_icp.max_correspondence_m) than this share: ICP would not reach a fit
    loop_min_overlap: float = Field(0.3, ge=0, le=1)
    loop_candidate_gap: int = Field(10, ge=1)
    loop_search_max_m: float = Field(15.0, gt=0)
    # verification seeds: where the predicted heading is uncertain (2 sigma above 0.15 rad), ICP also
    # starts from headings spread over +/- 2 sigma (at most loop_yaw_seeds starts) and keeps the best fit
    # (1 = off: on the Intel log no correct closure came from another start than the prediction)
    loop_yaw_seeds: int = Field(1, ge=1)
    # aliasing test (corridors, repeated doors): a closure is refused when ICP started this far (m)
    # to either side along the match's least-constrained direction converges to another pose at
    # least half as far away that fits about as well (fitness within loop_ambiguity_fitness, RMSE
    # within loop_max_rmse_m); 0 = off. On the Intel log every false closure that survived was
    # such a 2 m corridor alias to the start.
    loop_ambiguity_m: float = Field(1.0, ge=0)
    # where ICP from the prediction finds no closure, a correlative grid search over the
    # prediction's 3-sigma window (at most this half-width, m; 0 = off) gives ICP another start.
    # 6 m, on the Intel log (development log), mean SLAM ATE over seeds 0-2 against 3 m: base drift
    # 0.117 vs 0.112 m, four times the base drift 0.179 vs 0.264 m (scripts/bench_slam.py --drift)
    loop_correlative_m: float = Field(6.0, ge=0)
    loop_correlative_step_m: float = Field(0.3, gt=0)  # translation step and hit radius of that search
    # how that window is searched: 'bnb' (branch and bound over blocks of translations: the same best
    # score as 'exhaustive', every pose scored, at a fraction of the cost on wide windows)
    loop_correlative_search: Literal["bnb", "exhaustive"] = "bnb"
    loop_correlative_per_keyframe: int = Field(1, ge=0)  # at most this many such searches per keyframe
    loop_ambiguity_fitness: float = Field(0.05, ge=0, le=1)
    loop_min_fitness: float = Field(0.6, ge=0, le=1)
    loop_max_rmse_m: float = Field(0.05, gt=0)  # point-to-line RMSE; chosen on the Intel log (development log)
    loop_sigma: Pos3 = (0.05, 0.05, 0.02)
    loop_drift_per_sqrt_m: NonNeg3 = (0.1, 0.1, 0.05)
    loop_chi2_p: float = Field(0.999, gt=0, lt=1)
    # search closures at every n-th keyframe. 2 since the revisit factors: on the Intel log (development
    # log; scripts/bench_slam.py --seed S --repeats 1 --drift D, seeds 0-8) mean ATE with 2 against 1 at
    # the base / twice / four / eight times the drift 0.058 / 0.060 / 0.061 / 0.062 m against 0.061 /
    # 0.061 / 0.069 / 0.067 m (21 of 36 seed-drift pairs better, 14 worse: not significant), at about
    # 1.5 s less per Intel run (the loop search is the largest item). Without the revisit factors every
    # second keyframe lost 1-8 cm there
    loop_every: int = Field(2, ge=1)
    # 'compiled': point-to-line ICP and the correlative branch and bound in numba (localizers/icp/
    # p2l_kernel.py, correlative_kernel.py: the same steps, poses equal to rounding, 2.4x faster end to
    # end on Intel); 'numpy': the numpy loops (the simulator's reference maps keep them)
    icp_kernel: Literal["compiled", "numpy"] = "compiled"
    robust: Literal["huber", "cauchy", "none"] = "huber"
    mode: Literal["isam2", "batch"] = "isam2"
    # after iSAM2 / LM: graduated non-convexity with a truncated-least-squares loss over all factors
    # (odometry and scan matching known inliers), which switches off false loop closures
    final_gnc: bool = True
    # revisit factors (localizers/backends/slam_revisits.py): after the optimisation, every keyframe's
    # scan is matched against each earlier place within revisit_radius_m of it on the optimised map (at
    # most loop_candidates places, loop_candidate_gap keyframes apart; loop_icp, loop_min_fitness and
    # loop_max_rmse_m), kept where ICP moves the relative pose by at most revisit_max_shift_m and
    # revisit_max_turn_rad, as loop_sigma factors the final GNC may switch off; then GNC runs again with them. The loop
    # search closes one loop per keyframe while the map still drifts; this ties each keyframe to every
    # place it came back to. Needs final_gnc. On the Intel log (development log; scripts/bench_slam.py
    # --seed S --repeats 1 --drift D, seeds 0-8, loop_every 1) mean ATE with against without at the base
    # / twice / four / eight times the drift 0.061 / 0.061 / 0.069 / 0.067 m against 0.064 / 0.064 /
    # 0.075 / 0.070 m: 25 of 36 seed-drift pairs better, 9 worse (sign test p = 0.009)
    revisit_factors: bool = True
    revisit_radius_m: float = Field(3.0, gt=0)
    revisit_max_shift_m: float = Field(0.3, gt=0)
    revisit_max_turn_rad: float = Field(0.05, gt=0)
    # the map built from the clouds at the SLAM poses (compared with the reference map)
    map: MapperConfig = Field(default_factory=lambda: MapperConfig(resolution=0.1, max_range_m=10.0))


SLAM_REPORTS = ("keyframes", "scan_factors", "loop_closures", "loop_candidates_tested", "loops_rejected_by_gnc",
                "loops_rejected_ambiguous", "loop_correlative_searches", "revisit_factors", "revisits_rejected_by_gnc",
                "slam_wall_s", "scan_matching_s", "loop_search_s", "revisit_s", "optimisation_s")


def _ambiguous(matcher, scan, r, cfg: "SLAMConfig") -> bool:
    """True when ICP started ``loop_ambiguity_m`` to either side of the match ``r`` along its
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
    d = cfg.loop_ambiguity_m
    for sign in (1.0, -1.0):
        g = T.copy()
        g[:2] += sign * d * axis
        r2 = matcher.align(scan, g)
        if (r2.ok and r2.fitness >= r.fitness - cfg.loop_ambiguity_fitness and r2.rmse <= cfg.loop_max_rmse_m
                and float(np.hypot(*(np.asarray(r2.T_world_base)[:2] - T[:2]))) > 0.5 * d):
            return True
    return False


def _gnc(graph, initial, unknown: set[int]):
    """Graduated non-convexity (truncated least squares) on ``graph`` from ``initial``, every factor
    but those of index in ``unknown`` a known inlier: the estimate and every factor's weight (< 0.5: off)."""
    import gtsam

    gp = gtsam.GncLMParams()
    gp.setLossType(gtsam.GncLossType.TLS)
    gp.setKnownInliers([i for i in range(graph.size()) if i not in unknown])
    gnc = gtsam.GncLMOptimizer(graph, initial, gp)
    result = gnc.optimize()
    return result, np.asarray(gnc.getWeights())


def _pose2(T):
    import gtsam

    return gtsam.Pose2(float(T[0]), float(T[1]), float(T[2]))


def _noise(sigmas, robust: str, cov: NDArray | None = None):
    """Diagonal ``sigmas`` or, where given, the full covariance ``cov`` plus ``diag(sigmas^2)`` (a floor),
    wrapped in a Huber or Cauchy kernel."""
    import gtsam

    if cov is not None:
        base = gtsam.noiseModel.Gaussian.Covariance(np.asarray(cov, float) + np.diag(np.square(sigmas)))
    else:
        base = gtsam.noiseModel.Diagonal.Sigmas(np.asarray(sigmas, float))
    if robust == "huber":
        return gtsam.noiseModel.Robust.Create(gtsam.noiseModel.mEstimator.Huber.Create(1.345), base)
    if robust == "cauchy":
        return gtsam.noiseModel.Robust.Create(gtsam.noiseModel.mEstimator.Cauchy.Create(0.1), base)
    return base


@dataclass
class _FinalStage:
    """What :meth:`PoseGraphSLAM._final_stage` returns: the final estimate (``gtsam.Values``, poses
    only), the pose graph (the g2o export), each keyframe's odometry bias (N, 3; zeros without the
    bias state), and the counts and time (s) of the revisit pass."""

    result: object
    pose_graph: object
    kf_bias: NDArray[np.float64]
    loops_rejected: int
    revisits: int
    revisits_rejected: int
    revisit_s: float


class PoseGraphSLAM:
    """GTSAM pose-graph SLAM on one front end's clouds and the odometry (no prior map)."""

    name = "slam"

    def __init__(self, cfg: SLAMConfig = SLAMConfig()) -> None:
        self.cfg = cfg

    def _matcher(self, icp: ICPConfig, points_map: NDArray[np.floating], covariance: bool = True):
        """The ICP matcher of ``icp`` on ``points_map``, with this config's kernel choice (``covariance``
        False: its results need not carry one, where the engine can skip it)."""
        matcher = _make_matcher(icp, points_map)
        if hasattr(matcher, "compiled"):
            matcher.compiled = self.cfg.icp_kernel == "compiled"
        if hasattr(matcher, "with_covariance"):
            matcher.with_covariance = covariance
        return matcher

    def keyframes(self, odom_pose: NDArray[np.floating]) -> NDArray[np.int64]:
        """Indices of the keyframes: the first frame, then each frame ``keyframe_dist_m`` or
        ``keyframe_rot_rad`` of odometry motion (``odom_pose`` (N, 3)) past the last keyframe."""
        cfg = self.cfg
        kf = [0]
        for i in range(1, len(odom_pose)):
            d = relative(odom_pose[kf[-1]], odom_pose[i])
            if np.hypot(d[0], d[1]) >= cfg.keyframe_dist_m or abs(d[2]) >= cfg.keyframe_rot_rad:
                kf.append(i)
        return np.array(kf)

    def match_scan(self, points_submap: NDArray[np.floating], points_base: NDArray[np.floating],
                   guess: NDArray[np.floating], prev_motion: NDArray[np.floating] | None = None):
        """The scan factor's match: ``points_base`` (the new keyframe's scan, its base frame)
        against ``points_submap`` (the previous keyframes' scans in the last keyframe's frame)
        from ``guess`` (the odometry's relative pose) and from it turned by each of
        ``scan_start_yaw_offsets_rad``, keeping the fit of lowest RMSE; below ``scan_good_fitness``
        also from ``prev_motion`` and ``scan_yaw_seeds_rad``. The :class:`ICPResult`, or None where
        there are too few points or no fit reaches ``scan_min_fitness``."""
        cfg = self.cfg
        if len(points_submap) < cfg.scan_icp.min_pairs or len(points_base) < cfg.scan_icp.min_pairs:
            return None
        matcher = self._matcher(cfg.scan_icp, points_submap)
        r = matcher.align(points_base, guess)
        for o in cfg.scan_start_yaw_offsets_rad:
            r2 = matcher.align(points_base, guess + np.array([0.0, 0.0, o]))
            if r2.ok and r2.fitness >= cfg.scan_min_fitness and (
                    not (r.ok and r.fitness >= cfg.scan_min_fitness) or r2.rmse < r.rmse):
                r = r2
        if not (r.ok and r.fitness >= cfg.scan_good_fitness):
            # a poor fit from the odometry guess: also start from the last scan-matched motion and
            # from headings around the odometry's, keep the best fit
            seeds = ([] if prev_motion is None else [prev_motion]) + [
                guess + np.array([0.0, 0.0, o]) for o in cfg.scan_yaw_seeds_rad]
            for sd in seeds:
                r2 = matcher.align(points_base, sd)
                if r2.ok and (not r.ok or (r2.fitness, -r2.rmse) > (r.fitness, -r.rmse)):
                    r = r2
        return r if (r.ok and r.fitness >= cfg.scan_min_fitness) else None

    def _final_stage(self, result, gauss: list, loop_factor_ids: list[int], scans: list[NDArray[np.float64]],
                     n_kf: int, bkey) -> "_FinalStage":
        """From the iSAM2 / LM estimate ``result`` (poses 0..n_kf-1, and biases ``bkey(j)`` with
        ``odom_bias``): the pose graph of ``gauss`` with each odometry factor corrected by its
        keyframe's estimated bias, the final GNC over it (``loop_factor_ids`` its unknowns), and
        with ``revisit_factors`` the revisit pass and the second GNC (see the module docstring)."""
        import gtsam

        cfg = self.cfg
        n_rejected = 0
        kf_bias = (np.array([result.atVector(bkey(j)) for j in range(n_kf)]) if cfg.odom_bias
                   else np.zeros((n_kf, 3)))
        pose_graph = gtsam.NonlinearFactorGraph()  # gauss, the odometry bias fixed at its estimate
        for f in gauss:
            if isinstance(f, tuple):
                i, j, d, sig = f
                f = gtsam.BetweenFactorPose2(i, j, _pose2(corrected_increment(d, kf_bias[i])), _noise(sig, "none"))
            pose_graph.add(f)
        if cfg.odom_bias:  # the pose values only (GNC and g2o)
            poses_only = gtsam.Values()
            for j in range(n_kf):
                poses_only.insert(j, result.atPose2(j))
            result = poses_only
        loops_off: set[int] = set()  # indices in pose_graph of the closures GNC switched off
        if cfg.final_gnc and loop_factor_ids:
            result, w = _gnc(pose_graph, result, set(loop_factor_ids))
            loops_off = {i for i in loop_factor_ids if w[i] < 0.5}
            n_rejected = len(loops_off)
        n_revisit = n_revisit_rejected = 0
        t_revisit = 0.0
        if cfg.revisit_factors:  # on the optimised map: every keyframe against the places it came back to
            tick = time.perf_counter()
            P = np.array([[result.atPose2(j).x(), result.atPose2(j).y(), result.atPose2(j).theta()]
                          for j in range(n_kf)])
            matches = revisit_matches(
                P, scans, functools.partial(self._matcher, cfg.loop_icp, covariance=False),
                radius_m=cfg.revisit_radius_m, min_gap=cfg.loop_candidate_gap, n_candidates=cfg.loop_candidates,
                min_fitness=cfg.loop_min_fitness,
                max_rmse_m=cfg.loop_max_rmse_m, max_correction=(cfg.revisit_max_shift_m, cfg.revisit_max_turn_rad),
                min_points=cfg.loop_icp.min_pairs)
            t_revisit = time.perf_counter() - tick
            if matches:
                # GNC again, without the closures it switched off (decided; their large residuals would
                # only lengthen its schedule), the kept closures and the revisit factors its unknowns
                second = gtsam.NonlinearFactorGraph()
                unknown: list[int] = []
                loops = set(loop_factor_ids)
                for i in range(pose_graph.size()):
                    if i in loops_off:
                        continue
                    if i in loops:
                        unknown.append(second.size())
                    second.add(pose_graph.at(i))
                n_loops_kept = len(unknown)
                for m in matches:
                    f = gtsam.BetweenFactorPose2(m.c, m.k, _pose2(m.T_c_k), _noise(cfg.loop_sigma, "none"))
                    pose_graph.add(f)  # the g2o export holds them too
                    unknown.append(second.size())
                    second.add(f)
                result, w = _gnc(second, result, set(unknown))
                n_rejected += int(np.sum(w[unknown[:n_loops_kept]] < 0.5))
                n_revisit_rejected = int(np.sum(w[unknown[n_loops_kept:]] < 0.5))
            n_revisit = len(matches)
        return _FinalStage(result, pose_graph, kf_bias, n_rejected, n_revisit, n_revisit_rejected, t_revisit)

    def run(self, inputs: BackEndInputs) -> BackEndResult:
        if inputs.clouds is None:
            raise ValueError(f"{inputs.seq.meta.name}: SLAM needs a front end's clouds")
        seq = inputs.seq
        start = inputs.T_world_start if inputs.T_world_start is not None else (
            seq.pose_gt[0] if seq.pose_gt is not None else np.zeros(3))
        res = self.run_clouds(seq, inputs.clouds, start)
        res.map = build_map(res.poses, [inputs.clouds[i] for i in range(seq.n_frames)], self.cfg.map)
        return res

    def run_clouds(self, seq: Sequence, clouds: Ragged, T_world_start: NDArray[np.floating],
                   odom_pose: NDArray[np.floating] | None = None, g2o_path: str | Path | None = None) -> BackEndResult:
        """Optimise the graph of ``seq`` (odometry: ``odom_pose`` or the sequence's own)."""
        import gtsam

        cfg = self.cfg
        t_start = time.perf_counter()
        if odom_pose is None and seq.odom_pose is None:
            raise MissingInput(f"{seq.meta.name}: SLAM needs an odometry pose per frame (odom_pose)")
        odo = np.asarray(odom_pose if odom_pose is not None else seq.odom_pose, float)
        if len(odo) != seq.n_frames:
            raise ValueError(f"{seq.meta.name}: {len(odo)} odometry poses for {seq.n_frames} frames")
        kf = self.keyframes(odo)
        scans = [np.asarray(clouds[i], float) for i in kf]
        graph = gtsam.NonlinearFactorGraph()  # factors not yet given to iSAM2
        values = gtsam.Values()
        all_graph = gtsam.NonlinearFactorGraph()  # every factor (batch mode)
        # the pose-to-pose factors without robust kernels, in order (the final GNC's graph and the g2o
        # export, which rejects robust models): a factor, or (i, j, raw odometry increment, sigmas) for an
        # odometry factor with the bias, whose measurement is the increment corrected by the estimated bias
        gauss: list = []

        def bkey(k: int) -> int:
            return gtsam.symbol("b", k)

        def add_factor(f, f_gauss=None) -> None:
            graph.add(f)
            all_graph.add(f)
            if f_gauss is not None:
                gauss.append(f_gauss)

        def add(i: int, j: int, T: NDArray[np.float64], sig, robust: str, cov: NDArray | None = None) -> None:
            add_factor(gtsam.BetweenFactorPose2(i, j, _pose2(T), _noise(sig, robust, cov)),
                       gtsam.BetweenFactorPose2(i, j, _pose2(T), _noise(sig, "none", cov)))

        prior = gtsam.PriorFactorPose2(0, _pose2(T_world_start), gtsam.noiseModel.Diagonal.Sigmas(np.full(3, 1e-4)))
        add_factor(prior, prior)
        est = [np.asarray(T_world_start, float)]
        values.insert(0, _pose2(est[0]))
        bias = [np.zeros(3)]  # with odom_bias: the current estimate of each keyframe's odometry bias
        if cfg.odom_bias:
            f = gtsam.PriorFactorVector(bkey(0), np.zeros(3), gtsam.noiseModel.Diagonal.Sigmas(
                np.asarray(cfg.odom_bias_prior_sigma, float)))
            add_factor(f)
            values.insert(bkey(0), np.zeros(3))
        isam = gtsam.ISAM2() if cfg.mode == "isam2" else None
        if isam is not None:
            isam.update(graph, values)
            graph, values = gtsam.NonlinearFactorGraph(), gtsam.Values()

        path_len = np.zeros(len(kf))
        n_scan, n_loop, n_loop_tested, n_ambiguous, n_correlative = 0, 0, 0, 0, 0
        grids: dict[int, CorrelativeGrid] = {}  # correlative-search grids of candidate keyframes
        loop_factor_ids: list[int] = []  # indices in gauss of the loop-closure factors
        prev_motion = np.zeros(3)
        t_scan = t_loop = t_opt = 0.0  # the time split: scan matching, loop search and verification, optimisation
        closures: list[tuple] = []  # (frame of c, frame of k, measured T_c_k)
        gate = float(chi2.ppf(cfg.loop_chi2_p, 3))
        for k in range(1, len(kf)):
            i0, i1 = kf[k - 1], kf[k]
            d_odo = relative(odo[i0], odo[i1])
            dist = float(np.hypot(d_odo[0], d_odo[1]))
            path_len[k] = path_len[k - 1] + dist
            sig = np.asarray(cfg.odom_sigma_base) + np.asarray(cfg.odom_sigma_per_m) * (dist + abs(d_odo[2]))
            if cfg.odom_bias:
                add_factor(odometry_factor(k - 1, k, bkey(k - 1), d_odo, _noise(sig, "none")), (k - 1, k, d_odo, sig))
                walk = np.asarray(cfg.odom_bias_walk, float) * np.sqrt(max(dist, 1e-3))
                add_factor(gtsam.BetweenFactorVector(bkey(k - 1), bkey(k), np.zeros(3),
                                                     gtsam.noiseModel.Diagonal.Sigmas(walk)))
                values.insert(bkey(k), bias[-1])
                bias.append(bias[-1].copy())
                d_odo = corrected_increment(d_odo, bias[-1])  # the ICP start and the guess without a scan factor
            else:
                add(k - 1, k, d_odo, sig, "none")
            guess = compose(est[-1], d_odo)
            # scan matching against a local submap in keyframe k-1's frame
            tick = time.perf_counter()
            sub = []
            for j in range(max(0, k - cfg.submap_keyframes), k):
                rel = relative(est[k - 1], est[j])
                sub.append(transform_points(rel, scans[j]))
            sub_pts = np.concatenate(sub) if sub else np.zeros((0, 2))
            r = self.match_scan(sub_pts, scans[k], d_odo, prev_motion)
            if r is not None:
                prev_motion = r.T_world_base
                cov = r.covariance if (cfg.scan_covariance == "icp" and r.covariance is not None) else None
                add(k - 1, k, r.T_world_base, cfg.scan_sigma, cfg.robust, cov)
                guess = compose(est[-1], r.T_world_base)
                n_scan += 1
            est.append(guess)
            values.insert(k, _pose2(guess))
            tock = time.perf_counter()
            t_scan += tock - tick
            # loop closures: several candidates within a radius that grows with the drift since them
            if k % cfg.loop_every == 0 and k > cfg.loop_min_gap:
                P = np.array(est)
                old = np.arange(k - cfg.loop_min_gap)
                dist_est = np.hypot(P[old, 0] - P[k, 0], P[old, 1] - P[k, 1])
                travelled = np.maximum(path_len[k] - path_len[old], 0.0)
                radius = np.minimum(cfg.loop_radius_m + 3 * cfg.loop_drift_per_sqrt_m[0] * np.sqrt(travelled),
                                    cfg.loop_search_max_m)
                picks = nearest_spread(old[dist_est < radius], dist_est, cfg.loop_candidate_gap, cfg.loop_candidates)
                corr_k, closed_k = 0, 0
                for c in picks:
                    if closed_k >= cfg.loop_max_per_keyframe:
                        break
                    n_loop_tested += 1
                    sub = [transform_points(relative(P[c], P[j]), scans[j])
                           for j in range(max(0, c - 2), min(k - cfg.loop_min_gap, c + 3))]
                    sub_pts = np.concatenate(sub)
                    if len(sub_pts) < cfg.loop_icp.min_pairs:
                        continue
                    pred = relative(P[c], P[k])
                    s_grow = np.asarray(cfg.loop_sigma) + np.asarray(cfg.loop_drift_per_sqrt_m) * np.sqrt(
                        max(path_len[k] - path_len[c], 0.0))
                    matcher = self._matcher(cfg.loop_icp, sub_pts)
                    overlap = getattr(matcher, "overlap", None)
                    starts: list[np.ndarray] = []
                    if not (callable(overlap) and cfg.loop_yaw_seeds == 1
                            and overlap(scans[k], pred) < cfg.loop_min_overlap):
                        spread = min(2 * s_grow[2], np.pi)
                        offsets = [0.0]
                        if spread > 0.15 and cfg.loop_yaw_seeds > 1:
                            offsets += sorted((o for o in np.linspace(-spread, spread, cfg.loop_yaw_seeds)
                                               if abs(o) > 1e-9), key=abs)
                        starts = [pred + np.array([0.0, 0.0, o]) for o in offsets]
                    probe = None  # the cheaper matcher of the aliasing test, built once per candidate

                    def verify(starts: list[np.ndarray]) -> bool:
                        """Add the closure of the first start whose fit passes every check; True if one did."""
                        nonlocal probe, n_ambiguous, n_loop, closed_k
                        for start in starts:
                            r = matcher.align(scans[k], start)
                            if not (r.ok and r.fitness >= cfg.loop_min_fitness and r.rmse <= cfg.loop_max_rmse_m):
                                continue
                            y = r.T_world_base - pred
                            y[2] = wrap_angle(y[2])
                            if float(np.sum((y / s_grow) ** 2)) > gate:
                                continue
                            if cfg.loop_ambiguity_m > 0:
                                if probe is None:
                                    probe_cfg = cfg.loop_icp.model_copy(update={"max_iterations": 12})
                                    share = getattr(matcher, "with_config", None)  # same map: reuse its tree and normals
                                    probe = share(probe_cfg) if callable(share) else self._matcher(probe_cfg, sub_pts)
                                if _ambiguous(probe, scans[k], r, cfg):
                                    n_ambiguous += 1
                                    return False
                            add(c, k, r.T_world_base, cfg.loop_sigma, cfg.robust)
                            loop_factor_ids.append(len(gauss) - 1)
                            closures.append((int(kf[c]), int(kf[k]), *r.T_world_base, r.fitness, r.rmse,
                                             float(start[2] - pred[2])))
                            n_loop += 1
                            closed_k += 1
                            return True
                        return False

                    if verify(starts) or cfg.loop_correlative_m <= 0:
                        continue
                    # ICP could not get there from the prediction: search the window of the
                    # prediction's uncertainty (3 sigma, at most loop_correlative_m) on a grid
                    half_xy = min(3 * float(max(s_grow[0], s_grow[1])), cfg.loop_correlative_m)
                    if half_xy <= cfg.loop_icp.max_correspondence_m or corr_k >= cfg.loop_correlative_per_keyframe:
                        continue  # within ICP's own reach, or this keyframe's searches are spent
                    if c not in grids:  # the candidate's submap in its own frame barely changes: built once
                        grids[c] = CorrelativeGrid(sub_pts, resolution_m=0.1, hit_radius_m=cfg.loop_correlative_step_m)
                    # coarse: ICP refines from within its reach (max_correspondence_m, a few degrees)
                    search = (functools.partial(grids[c].search_bnb, compiled=cfg.icp_kernel == "compiled")
                              if cfg.loop_correlative_search == "bnb" else grids[c].search)
                    cr = search(scans[k], pred, half_xy, min(3 * float(s_grow[2]), 0.5),
                                step_m=cfg.loop_correlative_step_m, yaw_step_rad=0.05)
                    n_correlative += 1
                    corr_k += 1
                    if cr.score >= cfg.loop_min_overlap:
                        verify([cr.T_map_base])
            tick = time.perf_counter()
            t_loop += tick - tock
            if isam is not None:
                isam.update(graph, values)
                graph, values = gtsam.NonlinearFactorGraph(), gtsam.Values()
                current = isam.calculateEstimate()
                est = list(gtsam.utilities.extractPose2(current))  # keys 0..k in order (the biases are not poses)
                if cfg.odom_bias:
                    bias[-1] = np.asarray(current.atVector(bkey(k)), float)
            t_opt += time.perf_counter() - tick
        tick = time.perf_counter()
        if isam is not None:
            result = isam.calculateEstimate()
        else:
            init = gtsam.Values()
            for j, T in enumerate(est):
                init.insert(j, _pose2(T))
                if cfg.odom_bias:
                    init.insert(bkey(j), bias[j])
            params = gtsam.LevenbergMarquardtParams()
            params.setMaxIterations(100)
            result = gtsam.LevenbergMarquardtOptimizer(all_graph, init, params).optimize()
        stage = self._final_stage(result, gauss, loop_factor_ids, scans, len(kf), bkey)
        result, pose_graph, kf_bias = stage.result, stage.pose_graph, stage.kf_bias
        n_rejected, n_revisit, n_revisit_rejected, t_revisit = (stage.loops_rejected, stage.revisits,
                                                                stage.revisits_rejected, stage.revisit_s)
        t_opt += time.perf_counter() - tick - t_revisit
        kf_poses = np.array([[result.atPose2(j).x(), result.atPose2(j).y(), result.atPose2(j).theta()]
                             for j in range(len(kf))])
        if g2o_path is not None:
            export = gtsam.NonlinearFactorGraph()
            for i in range(1, pose_graph.size()):  # without the prior
                export.add(pose_graph.at(i))
            gtsam.writeG2o(export, result, str(g2o_path))
        # per-frame poses: last keyframe's optimised pose composed with the odometry increment
        owner = np.searchsorted(kf, np.arange(seq.n_frames), side="right") - 1
        inc = compose(invert(odo[kf[owner]]), odo)
        if cfg.odom_bias:
            inc = corrected_increment(inc, kf_bias[owner])  # the increments within each keyframe's span, corrected
        poses = compose(kf_poses[owner], inc)
        metrics = {"keyframes": float(len(kf)), "scan_factors": float(n_scan), "loop_closures": float(n_loop),
                   "loop_candidates_tested": float(n_loop_tested), "loops_rejected_by_gnc": float(n_rejected),
                   "loops_rejected_ambiguous": float(n_ambiguous), "loop_correlative_searches": float(n_correlative),
                   "revisit_factors": float(n_revisit), "revisits_rejected_by_gnc": float(n_revisit_rejected),
                   "slam_wall_s": time.perf_counter() - t_start, "scan_matching_s": t_scan, "loop_search_s": t_loop,
                   "revisit_s": t_revisit, "optimisation_s": t_opt}
        return BackEndResult(f"slam[{cfg.mode}]", np.asarray(seq.t, float), poses, np.zeros(seq.n_frames, bool),
                             metrics, {"mode": cfg.mode, "robust": cfg.robust, "closures": closures,
                                       "keyframe_frames": kf.tolist(),
                                       **({"odometry_bias": kf_bias.tolist()} if cfg.odom_bias else {})})
