"""Planar (SE(2)) geometry on numpy arrays.

A pose ``T_a_b`` is an array ``(x, y, yaw)`` (metres, radians) that maps points
expressed in frame ``b`` into frame ``a``. Batched poses are ``(N, 3)`` arrays.
All functions are pure and vectorised.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ragnnarok import stable_math as sm

FloatArray = NDArray[np.float64]


def wrap_angle(angle: ArrayLike) -> NDArray[np.float64]:
    """Wrap angles (radians) to the half-open interval (-pi, pi]."""
    a = np.asarray(angle, dtype=float)
    wrapped = np.mod(a + np.pi, 2.0 * np.pi) - np.pi
    return np.where(wrapped == -np.pi, np.pi, wrapped)


def transform_points(T_a_b: ArrayLike, points_b: ArrayLike) -> FloatArray:
    """Map ``(N, 2+)`` points from frame b into frame a; extra columns pass through."""
    T = np.asarray(T_a_b, dtype=float)
    pts = np.asarray(points_b, dtype=float)
    out = pts.copy()
    if pts.size == 0:
        return out.reshape(pts.shape)
    c, s = sm.cos(T[2]), sm.sin(T[2])
    out[:, 0] = c * pts[:, 0] - s * pts[:, 1] + T[0]
    out[:, 1] = s * pts[:, 0] + c * pts[:, 1] + T[1]
    return out


def compose(T_a_b: ArrayLike, T_b_c: ArrayLike) -> FloatArray:
    """``T_a_c = T_a_b * T_b_c``; broadcasts over leading dimensions."""
    A = np.asarray(T_a_b, dtype=float)
    B = np.asarray(T_b_c, dtype=float)
    c, s = sm.cos(A[..., 2]), sm.sin(A[..., 2])
    x = A[..., 0] + c * B[..., 0] - s * B[..., 1]
    y = A[..., 1] + s * B[..., 0] + c * B[..., 1]
    return np.stack([x, y, wrap_angle(A[..., 2] + B[..., 2])], -1)


def invert(T_a_b: ArrayLike) -> FloatArray:
    """``T_b_a`` from ``T_a_b``; broadcasts over leading dimensions."""
    T = np.asarray(T_a_b, dtype=float)
    c, s = sm.cos(T[..., 2]), sm.sin(T[..., 2])
    x = -(c * T[..., 0] + s * T[..., 1])
    y = -(-s * T[..., 0] + c * T[..., 1])
    return np.stack([x, y, wrap_angle(-T[..., 2])], -1)


def relative(T_w_a: ArrayLike, T_w_b: ArrayLike) -> FloatArray:
    """``T_a_b = T_w_a^-1 * T_w_b``."""
    return compose(invert(T_w_a), T_w_b)


def integrate_unicycle(T_w_b0: ArrayLike, v: ArrayLike, omega: ArrayLike, dt: ArrayLike) -> FloatArray:
    """Dead-reckon a unicycle from ``T_w_b0`` with per-step speed (m/s), yaw rate (rad/s), dt (s).

    Uses the exact arc (constant v, omega over each step). Returns ``(K+1, 3)`` poses,
    the first being ``T_w_b0``.
    """
    v = np.asarray(v, dtype=float)
    w = np.asarray(omega, dtype=float)
    dt = np.broadcast_to(np.asarray(dt, dtype=float), v.shape)
    dth = w * dt
    small = np.abs(dth) < 1e-9
    safe = np.where(small, 1.0, dth)
    # body-frame displacement of an arc
    fx = np.where(small, 1.0 - dth**2 / 6.0, sm.sin(safe) / safe)
    fy = np.where(small, dth / 2.0, (1.0 - sm.cos(safe)) / safe)
    dx_b = v * dt * fx
    dy_b = v * dt * fy
    T0 = np.asarray(T_w_b0, dtype=float)
    yaw = T0[2] + np.concatenate([[0.0], np.cumsum(dth)])
    c, s = sm.cos(yaw[:-1]), sm.sin(yaw[:-1])
    x = T0[0] + np.concatenate([[0.0], np.cumsum(c * dx_b - s * dy_b)])
    y = T0[1] + np.concatenate([[0.0], np.cumsum(s * dx_b + c * dy_b)])
    return np.stack([x, y, wrap_angle(yaw)], -1)


def yaw_to_quaternion(yaw: ArrayLike) -> FloatArray:
    """Quaternion ``(qw, qx, qy, qz)`` of a rotation by ``yaw`` about z."""
    h = 0.5 * np.asarray(yaw, dtype=float)
    z = np.zeros_like(h)
    return np.stack([sm.cos(h), z, z, sm.sin(h)], -1)


def quaternion_to_yaw(qw: ArrayLike, qx: ArrayLike, qy: ArrayLike, qz: ArrayLike) -> FloatArray:
    """Yaw (rotation about z, radians) of quaternions in (w, x, y, z) order."""
    qw, qx, qy, qz = (np.asarray(a, dtype=float) for a in (qw, qx, qy, qz))
    return sm.arctan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
