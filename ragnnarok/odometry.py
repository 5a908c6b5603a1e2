"""Odometry helpers shared by front ends and back ends (never ground truth).

Dead reckoning from wheel speed and gyro yaw rate, integration over a whole sequence,
anchoring odometry in the world, wheel speeds from odometry poses, and seeded drifted
odometry for logs whose odometry is already corrected. This module sits below both the
front-end pipeline and the back ends (it imports only :mod:`ragnnarok.data` and
:mod:`ragnnarok.geometry`).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ragnnarok import stable_math as sm
from ragnnarok.data.errors import MissingInput
from ragnnarok.data.sequence import Frame
from ragnnarok.geometry import compose, invert


def frame_yaw_rate(frame: Frame, source: str = "gyro") -> float:
    """Yaw rate (rad/s) over the frame interval: mean gyro z of its IMU samples, else wheel.

    ``source='wheel'`` always uses the wheel odometry's omega.
    """
    n = len(frame.imu)
    if source == "gyro" and n:
        return float(frame.imu[:, 3].sum() / n)  # np.mean's value (the same pairwise sum), without its overhead
    if frame.odom is None:
        raise MissingInput(f"frame {frame.index}: no wheel odometry and no IMU samples for the yaw rate")
    return float(frame.odom[1])


class DeadReckoning:
    """Integrates ``(v_wheel, omega)`` frame to frame into ``T_odom_base``.

    The first frame defines the odom frame (identity). Each step uses the exact arc for
    constant speed and yaw rate over the frame interval.
    """

    def __init__(self, yaw_rate_source: str = "gyro") -> None:
        if yaw_rate_source not in ("gyro", "wheel"):
            raise ValueError(f"yaw_rate_source must be 'gyro' or 'wheel', not {yaw_rate_source!r}")
        self.source = yaw_rate_source
        self.reset()

    def reset(self) -> None:
        self.T_odom_base = np.zeros(3)
        self.t: float | None = None
        self._x = self._y = self._yaw = 0.0

    def update(self, frame: Frame, yaw_rate: float | None = None) -> NDArray[np.float64]:
        """Advance to ``frame`` and return ``T_odom_base`` at its time. ``yaw_rate`` (rad/s): the
        frame's :func:`frame_yaw_rate` where the caller has it already (else computed here)."""
        if frame.odom is None:
            raise MissingInput(f"frame {frame.index}: the pipeline needs wheel odometry (v), this source has none")
        if self.t is not None:
            dt = frame.t - self.t
            if not dt > 0:
                raise ValueError(f"frame {frame.index}: time does not increase ({self.t} -> {frame.t})")
            v = float(frame.odom[0])
            w = frame_yaw_rate(frame, self.source) if yaw_rate is None else yaw_rate
            dth = w * dt
            if abs(dth) < 1e-9:
                dx, dy = v * dt, 0.5 * v * dt * dth
            else:
                dx, dy = v / w * math.sin(dth), v / w * (1.0 - math.cos(dth))
            x, y, yaw = self._x, self._y, self._yaw
            c, s = math.cos(yaw), math.sin(yaw)  # scalar compose: T_odom_base * step
            self._x, self._y = x + c * dx - s * dy, y + s * dx + c * dy
            self._yaw = math.atan2(math.sin(yaw + dth), math.cos(yaw + dth))
            self.T_odom_base = np.array([self._x, self._y, self._yaw])
        self.t = frame.t
        return self.T_odom_base.copy()


def integrate_sequence(seq, yaw_rate_source: str = "gyro") -> NDArray[np.float64]:
    """``(F, 3)`` ``T_odom_base`` of every frame of ``seq`` by :class:`DeadReckoning` (frame 0 = identity)."""
    dr = DeadReckoning(yaw_rate_source)
    return np.array([dr.update(fr) for fr in seq])


def anchor(T_odom_base: NDArray[np.floating], T_world_start: NDArray[np.floating]) -> NDArray[np.float64]:
    """Odometry poses re-expressed in the world so that the first one equals ``T_world_start``:
    ``T_world_base[i] = T_world_start * T_odom_base[0]^-1 * T_odom_base[i]``."""
    odo = np.asarray(T_odom_base, float)
    T_world_odom = compose(np.asarray(T_world_start, float), invert(odo[0]))
    return compose(np.broadcast_to(T_world_odom, odo.shape), odo)


def wheel_speeds_from_poses(t: NDArray[np.floating], T_odom_base: NDArray[np.floating]) -> NDArray[np.float64]:
    """``(F, 2)`` wheel ``(v, omega)`` per frame from consecutive odometry poses (frame 0: zeros).

    ``v`` is the increment's length over ``dt`` with the sign of its forward part (m/s);
    ``omega`` its yaw change over ``dt`` (rad/s). For sources that give poses but no speeds
    (CARMEN ODOM lines, drifted odometry)."""
    odo = np.asarray(T_odom_base, float)
    inc = compose(invert(odo[:-1]), odo[1:])
    dt = np.maximum(np.diff(np.asarray(t, float)), 1e-6)
    v = np.r_[0.0, np.hypot(inc[:, 0], inc[:, 1]) * np.sign(inc[:, 0] + 1e-12) / dt]
    w = np.r_[0.0, inc[:, 2] / dt]
    return np.column_stack([v, w])


def drifted_odometry(odom_pose: NDArray[np.floating], rng: np.random.Generator, scale_error: float = 0.02,
                     yaw_drift_rad_per_m: float = 0.01, noise: tuple[float, float, float] = (0.005, 0.005, 0.002)
                     ) -> NDArray[np.float64]:
    """Re-integrate odometry increments with a scale error, a heading drift per metre and noise.

    For logs whose ODOM lines were already corrected (the Radish ``*-corrected`` logs
    in fixtures: their ODOM poses stay within 0.6 m of the corrected poses), this makes
    the raw-odometry drift that pose-graph SLAM must remove; seeded and reported as such.
    Noise sigmas are per increment (m, m, rad), applied only where the robot moved.
    """
    odo = np.asarray(odom_pose, float)
    inc = compose(invert(odo[:-1]), odo[1:])
    d = np.hypot(inc[:, 0], inc[:, 1])
    moved = d > 1e-4
    inc = inc.copy()
    inc[:, :2] *= 1.0 + scale_error
    inc[:, 2] += yaw_drift_rad_per_m * d + rng.normal(0, noise[2], len(d)) * moved
    inc[:, 0] += rng.normal(0, noise[0], len(d)) * moved
    inc[:, 1] += rng.normal(0, noise[1], len(d)) * moved
    out = np.empty((len(odo), 3))
    out[0] = odo[0]
    for k, s in enumerate(inc):
        out[k + 1] = compose(out[k], s)
    return out


def undo_motion(points_base: NDArray[np.floating], v: float, omega: float,
                tau_s: NDArray[np.floating] | float) -> NDArray[np.float64]:
    """Points measured ``tau_s`` seconds ago (in the base frame of that moment) in the base frame now.

    The robot moved by the arc ``Delta(tau) = (v/w sin(w tau), v/w (1 - cos(w tau)), w tau)``
    at constant wheel speed ``v`` (m/s) and yaw rate ``omega`` (rad/s) since; a static point
    ``p`` then is ``Delta^-1 p`` now. ``tau_s`` may differ per point (per radar)."""
    p = np.asarray(points_base, float)
    tau = np.broadcast_to(np.asarray(tau_s, float), (len(p),))
    th = omega * tau
    small = np.abs(th) < 1e-9
    w = np.where(small, 1.0, omega)
    dx = np.where(small, v * tau, v / w * sm.sin(th))
    dy = np.where(small, 0.5 * v * tau * th, v / w * (1.0 - sm.cos(th)))
    qx, qy = p[:, 0] - dx, p[:, 1] - dy
    c, s = sm.cos(th), sm.sin(th)
    return np.column_stack([c * qx + s * qy, -s * qx + c * qy])


def radar_delays(frame: Frame) -> NDArray[np.float64]:
    """Per merged detection (order of :meth:`Frame.radar_points_base`), how long before the frame
    its radar measured it (s; 0 where the source has no radar timestamps)."""
    parts = [np.full(len(r.points_radar), 0.0 if r.t_capture is None else max(frame.t - r.t_capture, 0.0))
             for r in frame.radars.values()]
    return np.concatenate(parts) if parts else np.zeros(0)


def radar_points_now(frame: Frame, yaw_rate_source: str = "gyro") -> NDArray[np.float64]:
    """:meth:`Frame.radar_points_base` with x, y moved to where each detection is at the frame's time
    (motion since its radar's capture undone with the frame's wheel speed and yaw rate)."""
    p = frame.radar_points_base()
    tau = radar_delays(frame)
    if len(p) == 0 or not np.any(tau > 0) or frame.odom is None:
        return p
    out = p.copy()
    out[:, :2] = undo_motion(p[:, :2], float(frame.odom[0]), frame_yaw_rate(frame, yaw_rate_source), tau)
    return out
