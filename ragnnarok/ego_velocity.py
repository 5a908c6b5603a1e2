"""The platform's motion from one radar scan's Doppler velocities (Kellner et al. 2013; REVE).

A static point at unit direction ``u`` (sensor frame) shows the radial velocity ``v_r = -u . v_s``,
where ``v_s`` is the sensor's velocity. Moving objects and multipath ghosts do not fit that line,
so the fit runs inside RANSAC over the scan's detections.

- :func:`sensor_velocity`: ``v_s`` (2D or 3D) of one radar from its detections, with its covariance
  and inliers.
- :func:`base_motion`: the robot's forward speed and yaw rate ``(v, omega)`` from every radar of a
  frame at once, for a non-holonomic base (no sideways motion). Each radar's mounting
  ``T_base_radar`` makes its Doppler depend on both: ``v_s = R^T (v e_x + omega x r)``. With
  ``omega`` given (a gyro), only ``v`` is fitted. The planar model, for wheeled robots.
- :func:`ego_velocity_3d` / :func:`frame_ego_velocity`: REVE's estimator (Doer & Trommer) for
  platforms that move in any direction (handheld rigs, drones, legged robots): the base's full
  3D velocity ``v_b`` from every radar of a frame, by least squares inside RANSAC over 3-point
  minimal sets, an inlier threshold on the Doppler residual (m/s), a refit on the inliers and
  its covariance; zero velocity declared when the scan's Doppler velocities are all near 0.
  With a gyro, each radar's lever arm ``omega x r`` is removed. Falls back to the planar
  ``(v_x, v_y)`` fit (``v_z = 0``) where the detections span no elevation.

Sign convention as the simulator and TI: ``v_r > 0`` when the range grows. Units: m, m/s, rad/s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray


@dataclass(frozen=True)
class MotionFit:
    """A Doppler fit: ``params`` (the fitted velocity or ``(v, omega)``), its ``cov``, the
    ``inliers`` mask over the detections used, and the inliers' ``residual_rms`` (m/s)."""

    params: NDArray[np.float64]
    cov: NDArray[np.float64]
    inliers: NDArray[np.bool_]
    residual_rms: float

    @property
    def ok(self) -> bool:
        return bool(np.all(np.isfinite(self.params)))


def _lsq(A: NDArray[np.float64], b: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
    x, *_ = np.linalg.lstsq(A, b, rcond=None)
    r = b - A @ x
    dof = max(len(b) - A.shape[1], 1)
    s2 = float(r @ r) / dof
    try:
        cov = np.linalg.inv(A.T @ A) * s2
    except np.linalg.LinAlgError:
        cov = np.full((A.shape[1], A.shape[1]), np.inf)
    return x, cov, float(np.sqrt(np.mean(r * r))) if len(r) else float("nan")


def ransac_lsq(A: NDArray[np.float64], b: NDArray[np.float64], threshold: float = 0.15, iterations: int = 60,
               rng: np.random.Generator | None = None, min_inliers: int | None = None) -> MotionFit:
    """Least squares of ``A x = b`` inside RANSAC: minimal samples, the largest consensus within
    ``threshold``, refitted on it. Seeded (``rng`` default: seed 0) so a frame gives one answer."""
    n, k = A.shape
    need = max(min_inliers or 0, k + 1)
    bad = MotionFit(np.full(k, np.nan), np.full((k, k), np.nan), np.zeros(n, bool), float("nan"))
    if n < need:
        return bad
    rng = rng or np.random.default_rng(0)
    best = np.zeros(n, bool)
    for _ in range(iterations):
        idx = rng.choice(n, k, replace=False)
        try:
            x = np.linalg.solve(A[idx], b[idx]) if k > 1 else b[idx] / A[idx, 0]
        except np.linalg.LinAlgError:
            continue
        inl = np.abs(A @ np.atleast_1d(x) - b) <= threshold
        if inl.sum() > best.sum():
            best = inl
    if best.sum() < need:
        return bad
    x, cov, rms = _lsq(A[best], b[best])
    inl = np.abs(A @ x - b) <= threshold  # one refinement of the consensus with the refitted model
    if inl.sum() >= need:
        x, cov, rms = _lsq(A[inl], b[inl])
        best = inl
    return MotionFit(x, cov, best, rms)


def sensor_velocity(points_radar: NDArray[np.floating], v_radial: NDArray[np.floating], dims: int = 2,
                    threshold: float = 0.15, rng: np.random.Generator | None = None) -> MotionFit:
    """The sensor's velocity in its own frame (``dims`` 2: ``(vx, vy)``; 3: ``(vx, vy, vz)``) from
    detections at ``points_radar[:, :dims]`` with radial velocities ``v_radial``."""
    p = np.asarray(points_radar, float)[:, :dims]
    r = np.linalg.norm(p, axis=1)
    ok = r > 0.1
    u = p[ok] / r[ok, None]
    fit = ransac_lsq(-u, np.asarray(v_radial, float)[ok], threshold, rng=rng)
    inl = np.zeros(len(p), bool)
    inl[np.flatnonzero(ok)] = fit.inliers
    return MotionFit(fit.params, fit.cov, inl, fit.residual_rms)


def base_motion_rows(points_radar: NDArray[np.floating], T_base_radar: NDArray[np.floating]
                     ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Per detection, the coefficients ``(a, b)`` of ``v_r = a v + b omega`` for a radar at
    ``T_base_radar`` on a non-holonomic base. The direction uses x, y and, where given, z."""
    p = np.asarray(points_radar, float)
    xyz = p[:, :3] if p.shape[1] >= 5 else np.column_stack([p[:, :2], np.zeros(len(p))])
    r = np.maximum(np.linalg.norm(xyz, axis=1), 1e-9)
    ux, uy = xyz[:, 0] / r, xyz[:, 1] / r
    mx, my, yaw = (float(x) for x in T_base_radar)
    c, s = np.cos(yaw), np.sin(yaw)
    # v_s (radar frame) = R^T (v_base + omega x r): for v: R^T e_x = (c, -s); for omega: R^T (-my, mx)
    a = -(ux * c - uy * s)
    b = -(ux * (c * -my + s * mx) + uy * (-s * -my + c * mx))
    return a, b


def base_motion(radars: list[tuple[NDArray[np.floating], NDArray[np.floating]]], omega: float | None = None,
                threshold: float = 0.15, rng: np.random.Generator | None = None) -> MotionFit:
    """``(v, omega)`` of the base (``params``; ``(v,)`` when ``omega`` is given) from every radar's
    ``(points_radar (N, 4+), T_base_radar)``; column 3 of the points is the radial velocity."""
    rows_a, rows_b, vr, sizes = [], [], [], []
    for pts, T in radars:
        pts = np.asarray(pts, float)
        ok = np.isfinite(pts[:, :4]).all(1) & (np.hypot(pts[:, 0], pts[:, 1]) > 0.1)
        a, b = base_motion_rows(pts[ok], T)
        rows_a.append(a)
        rows_b.append(b)
        vr.append(pts[ok, 3])
        sizes.append((len(pts), np.flatnonzero(ok)))
    a, b, y = (np.concatenate(x) if x else np.zeros(0) for x in (rows_a, rows_b, vr))
    if omega is None:
        fit = ransac_lsq(np.column_stack([a, b]), y, threshold, rng=rng, min_inliers=4)
    else:
        fit = ransac_lsq(a[:, None], y - b * omega, threshold, rng=rng, min_inliers=3)
    inl, k = [], 0
    for n, idx in sizes:
        m = np.zeros(n, bool)
        m[idx] = fit.inliers[k:k + len(idx)]
        k += len(idx)
        inl.append(m)
    return MotionFit(fit.params, fit.cov, np.concatenate(inl) if inl else np.zeros(0, bool), fit.residual_rms)


def frame_base_motion(frame, use_gyro: bool = True, threshold: float = 0.15) -> MotionFit:
    """:func:`base_motion` of a :class:`ragnnarok.data.Frame`'s radars (the gyro's mean yaw rate over
    the frame as ``omega`` where ``use_gyro`` and the frame has IMU samples). ``params`` is always
    ``(v, omega)``."""
    radars = [(r.points_radar, r.T_base_radar) for r in frame.radars.values() if len(r.points_radar)]
    omega = float(np.mean(frame.imu[:, 3])) if use_gyro and len(frame.imu) else None
    seed = np.random.default_rng(int(frame.index))
    fit = base_motion(radars, omega, threshold, seed)
    if omega is None:
        return fit
    cov = np.array([[fit.cov[0, 0], 0.0], [0.0, np.nan]])
    return MotionFit(np.array([fit.params[0], omega]), cov, fit.inliers, fit.residual_rms)


@dataclass(frozen=True)
class EgoVelocity:
    """A frame's base velocity from its Doppler (:func:`frame_ego_velocity`): ``v_base (3,)`` m/s in
    the base frame, its ``cov (3, 3)``, the ``inliers`` over the frame's merged detections (the
    order of ``Frame.radar_points_base``), ``zero_velocity`` (the scan says the platform is at
    rest), ``dims`` (3, or 2 for the planar fallback) and the inliers' ``residual_rms`` (m/s)."""

    v_base: NDArray[np.float64]
    cov: NDArray[np.float64]
    inliers: NDArray[np.bool_]
    zero_velocity: bool
    dims: int
    residual_rms: float

    @property
    def ok(self) -> bool:
        return bool(np.all(np.isfinite(self.v_base)))


def directions_base(radar) -> NDArray[np.float64]:
    """A :class:`ragnnarok.data.sequence.RadarFrame`'s detections ``(N, 3)`` rotated from its
    levelled frame into the base frame's axes (its mounting yaw; not translated: directions from
    the radar)."""
    p = np.asarray(radar.points_radar, float)
    xyz = p[:, :3] if p.shape[1] >= 5 else np.column_stack([p[:, :2], np.zeros(len(p))])
    c, s = np.cos(float(radar.T_base_radar[2])), np.sin(float(radar.T_base_radar[2]))
    return xyz @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]).T


def lever_velocity(radar, omega: NDArray[np.floating]) -> NDArray[np.float64]:
    """``omega x r``: the velocity (m/s, base frame) a radar mounted at ``r = (x, y, 0)`` of the base
    has from the base's angular velocity ``omega`` (rad/s, 3D)."""
    return np.cross(np.asarray(omega, float), [float(radar.T_base_radar[0]), float(radar.T_base_radar[1]), 0.0])


def static_radial(radar, v_base: NDArray[np.floating], omega: NDArray[np.floating]) -> NDArray[np.float64]:
    """Per detection of a radar frame, the radial velocity (m/s) a static reflector in its direction
    shows when the base moves at ``v_base`` (3D, base frame) turning at ``omega``:
    ``-u . (v_base + omega x r)``."""
    xyz = directions_base(radar)
    u = xyz / np.maximum(np.linalg.norm(xyz, axis=1, keepdims=True), 1e-9)
    return -u @ (np.asarray(v_base, float) + lever_velocity(radar, omega))


def _unit_rows(points_base_rel: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    r = np.linalg.norm(points_base_rel, axis=1)
    ok = np.isfinite(points_base_rel).all(1) & (r > 0.1)
    u = np.zeros_like(points_base_rel)
    u[ok] = points_base_rel[ok] / r[ok, None]
    return u, ok


def ego_velocity_3d(u: NDArray[np.floating], v_radial: NDArray[np.floating], threshold: float = 0.1,
                    iterations: int = 100, zero_velocity_mps: float = 0.05, min_inliers: int = 5,
                    min_elevation_spread: float = 0.05, rng: np.random.Generator | None = None) -> EgoVelocity:
    """REVE's 3D ego-velocity of a sensor from unit directions ``u (N, 3)`` (any frame; the result
    is in that frame) and radial velocities ``v_radial`` (``v_r = -u . v``).

    Zero velocity when the median ``|v_r|`` is below ``zero_velocity_mps`` (then ``v = 0`` with the
    inliers those within the threshold of 0). Otherwise RANSAC with minimal sets of 3 (2 in the
    planar fallback, taken when the ``z`` components' standard deviation is below
    ``min_elevation_spread``), the largest consensus within ``threshold`` m/s, a least-squares
    refit on it and its covariance (residual variance times ``(A^T A)^-1``; ``v_z`` fixed at 0
    with zero variance in the fallback)."""
    u = np.asarray(u, float).reshape(-1, 3)
    vr = np.asarray(v_radial, float).reshape(-1)
    n = len(u)
    nan = EgoVelocity(np.full(3, np.nan), np.full((3, 3), np.nan), np.zeros(n, bool), False, 3, float("nan"))
    ok = np.isfinite(vr) & np.isfinite(u).all(1)
    if ok.sum() < min_inliers:
        return nan
    if float(np.median(np.abs(vr[ok]))) < zero_velocity_mps:
        inl = ok & (np.abs(vr) <= threshold)
        var = float(np.mean(vr[inl] ** 2)) if inl.any() else threshold ** 2
        A = -u[inl]
        try:
            cov = np.linalg.pinv(A.T @ A) * max(var, 1e-6)
        except np.linalg.LinAlgError:
            cov = np.eye(3) * threshold ** 2
        return EgoVelocity(np.zeros(3), cov, inl, True, 3, float(np.sqrt(var)))
    dims = 3 if float(np.std(u[ok, 2])) >= min_elevation_spread else 2
    fit = ransac_lsq(-u[ok][:, :dims], vr[ok], threshold, iterations, rng, min_inliers)
    inl = np.zeros(n, bool)
    inl[np.flatnonzero(ok)] = fit.inliers
    if not fit.ok:
        return EgoVelocity(np.full(3, np.nan), np.full((3, 3), np.nan), inl, False, dims, float("nan"))
    v = np.zeros(3)
    v[:dims] = fit.params
    cov = np.zeros((3, 3))
    cov[:dims, :dims] = fit.cov
    return EgoVelocity(v, cov, inl, False, dims, fit.residual_rms)


def frame_ego_velocity(frame, threshold: float = 0.1, zero_velocity_mps: float = 0.05,
                       use_gyro: bool = True) -> EgoVelocity:
    """:func:`ego_velocity_3d` over every radar of a :class:`ragnnarok.data.Frame` at once, in the
    base frame: each detection's direction rotated by its radar's mounting yaw (the detections are
    in each radar's levelled frame, see :mod:`ragnnarok.data.rosbag`), and, with ``use_gyro`` and IMU
    samples, each radar's lever-arm velocity ``omega x r`` (the frame's mean 3D gyro) removed so
    that ``v_base`` is the velocity of the base origin. Seeded by the frame index."""
    us, vrs = [], []
    omega = np.mean(frame.imu[:, 1:4], axis=0) if use_gyro and len(frame.imu) else np.zeros(3)
    for r in frame.radars.values():
        p = np.asarray(r.points_radar, float)
        if not len(p):
            us.append(np.zeros((0, 3)))
            vrs.append(np.zeros(0))
            continue
        u, good = _unit_rows(directions_base(r))
        # v_r = -u . (v_base + omega x r)  ->  -u . v_base = v_r + u . lever
        vr = p[:, 3] + u @ lever_velocity(r, omega)
        vr[~good] = np.nan
        us.append(u)
        vrs.append(vr)
    u = np.concatenate(us) if us else np.zeros((0, 3))
    vr = np.concatenate(vrs) if vrs else np.zeros(0)
    return ego_velocity_3d(u, vr, threshold, zero_velocity_mps=zero_velocity_mps,
                           rng=np.random.default_rng(int(frame.index)))
