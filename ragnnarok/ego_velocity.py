"""The platform's motion from one radar scan's Doppler velocities (Kellner et al. 2013; REVE).

A static point at unit direction ``u`` (sensor frame) shows the radial velocity ``v_r = -u . v_s``,
where ``v_s`` is the sensor's velocity. Moving objects and multipath ghosts do not fit that line,
so the fit runs inside RANSAC over the scan's detections.

- :func:`sensor_velocity`: ``v_s`` (2D or 3D) of one radar from its detections, with its covariance
  and inliers.
- :func:`base_motion`: the robot's forward speed and yaw rate ``(v, omega)`` from every radar of a
  frame at once, for a non-holonomic base (no sideways motion). Each radar's mounting
  ``T_base_radar`` makes its Doppler depend on both: ``v_s = R^T (v e_x + omega x r)``. With
  ``omega`` given (a gyro), only ``v`` is fitted.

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
