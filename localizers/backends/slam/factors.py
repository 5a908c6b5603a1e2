"""The graph's measurements: noise models, keyframes, the scan factor's match (m, rad; x, y, theta)."""

from __future__ import annotations

import dataclasses

import numpy as np
from numpy.typing import NDArray

from localizers.backends.slam.config import KeyframeConfig, ScanFactorConfig
from localizers.icp.base import ICPConfig
from localizers.icp.base import make_matcher as _make_matcher
from ragnnarok.geometry import relative, transform_points


def pose2(T):
    """``T`` (x, y, yaw) as a ``gtsam.Pose2``."""
    import gtsam

    return gtsam.Pose2(float(T[0]), float(T[1]), float(T[2]))


def noise(sigmas, robust: str, cov: NDArray | None = None):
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


def make_matcher(icp: ICPConfig, points_map: NDArray[np.floating], icp_kernel: str, covariance: bool = True):
    """The ICP matcher of ``icp`` on ``points_map`` with the kernel choice ``icp_kernel``
    (``compiled`` / ``numpy``); ``covariance`` False: its results need not carry one, where the
    engine can skip it."""
    matcher = _make_matcher(icp, points_map)
    if hasattr(matcher, "compiled"):
        matcher.compiled = icp_kernel == "compiled"
    if hasattr(matcher, "with_covariance"):
        matcher.with_covariance = covariance
    return matcher


def keyframes(odom_pose: NDArray[np.floating], cfg: KeyframeConfig) -> NDArray[np.int64]:
    """Indices of the keyframes: the first frame, then each frame ``cfg.dist_m`` or ``cfg.rot_rad``
    of odometry motion (``odom_pose`` (N, 3)) past the last keyframe."""
    kf = [0]
    for i in range(1, len(odom_pose)):
        d = relative(odom_pose[kf[-1]], odom_pose[i])
        if np.hypot(d[0], d[1]) >= cfg.dist_m or abs(d[2]) >= cfg.rot_rad:
            kf.append(i)
    return np.array(kf)


def submap(T_world_kf, scans: list[NDArray[np.float64]], frame: int, keyframes: range) -> NDArray[np.float64]:
    """The scans of ``keyframes`` (base frame each) in keyframe ``frame``'s frame, from the poses
    ``T_world_kf`` (indexable by keyframe; world frame); (0, 2) for none."""
    if not len(keyframes):
        return np.zeros((0, 2))
    T = relative(T_world_kf[frame], np.array([T_world_kf[j] for j in keyframes]))  # (len, 3): one call
    return np.concatenate([transform_points(T[i], scans[j]) for i, j in enumerate(keyframes)])


def match_scan(cfg: ScanFactorConfig, icp_kernel: str, points_submap: NDArray[np.floating],
               points_base: NDArray[np.floating], guess: NDArray[np.floating],
               prev_motion: NDArray[np.floating] | None = None):
    """The scan factor's match: ``points_base`` (the new keyframe's scan, its base frame) against
    ``points_submap`` (the previous keyframes' scans in the last keyframe's frame) from ``guess``
    (the odometry's relative pose) and from it turned by each of ``cfg.start_yaw_offsets_rad``,
    keeping the fit of lowest RMSE; below ``cfg.good_fitness`` also from ``prev_motion`` and
    ``cfg.yaw_seeds_rad``. The :class:`ICPResult` (with ``cfg.covariance: icp`` its covariance,
    computed for the kept fit only), or None where there are too few points or no fit reaches
    ``cfg.min_fitness``."""
    if len(points_submap) < cfg.icp.min_pairs or len(points_base) < cfg.icp.min_pairs:
        return None
    matcher = make_matcher(cfg.icp, points_submap, icp_kernel, covariance=False)  # only the kept fit's, below
    r = matcher.align(points_base, guess)
    for o in cfg.start_yaw_offsets_rad:
        r2 = matcher.align(points_base, guess + np.array([0.0, 0.0, o]))
        if r2.ok and r2.fitness >= cfg.min_fitness and (not (r.ok and r.fitness >= cfg.min_fitness) or r2.rmse < r.rmse):
            r = r2
    if not (r.ok and r.fitness >= cfg.good_fitness):
        # a poor fit from the odometry guess: also start from the last scan-matched motion and from
        # headings around the odometry's, keep the best fit
        seeds = ([] if prev_motion is None else [prev_motion]) + [
            guess + np.array([0.0, 0.0, o]) for o in cfg.yaw_seeds_rad]
        for sd in seeds:
            r2 = matcher.align(points_base, sd)
            if r2.ok and (not r.ok or (r2.fitness, -r2.rmse) > (r.fitness, -r.rmse)):
                r = r2
    if not (r.ok and r.fitness >= cfg.min_fitness):
        return None
    return with_covariance(matcher, r) if cfg.covariance == "icp" else r


def with_covariance(matcher, r):
    """``r`` with its covariance, where ``matcher`` made it without one (engines that give none: as is)."""
    cov = getattr(matcher, "covariance", None)
    return dataclasses.replace(r, covariance=cov(r)) if callable(cov) and r.covariance is None else r
