"""Dead reckoning from wheel speed and gyro yaw rate (never ground truth)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from ragnnarok.data.sequence import Frame


def frame_yaw_rate(frame: Frame, source: str = "gyro") -> float:
    """Yaw rate (rad/s) over the frame interval: mean gyro z of its IMU samples, else wheel.

    ``source='wheel'`` always uses the wheel odometry's omega.
    """
    if source == "gyro" and len(frame.imu):
        return float(np.mean(frame.imu[:, 3]))
    if frame.odom is None:
        raise ValueError(f"frame {frame.index}: no wheel odometry and no IMU samples for the yaw rate")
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

    def update(self, frame: Frame) -> NDArray[np.float64]:
        """Advance to ``frame`` and return ``T_odom_base`` at its time."""
        if frame.odom is None:
            raise ValueError(f"frame {frame.index}: the pipeline needs wheel odometry (v), this source has none")
        if self.t is not None:
            dt = frame.t - self.t
            if not dt > 0:
                raise ValueError(f"frame {frame.index}: time does not increase ({self.t} -> {frame.t})")
            v, w = float(frame.odom[0]), frame_yaw_rate(frame, self.source)
            dth = w * dt
            if abs(dth) < 1e-9:
                dx, dy = v * dt, 0.5 * v * dt * dth
            else:
                dx, dy = v / w * math.sin(dth), v / w * (1.0 - math.cos(dth))
            x, y, yaw = (float(a) for a in self.T_odom_base)
            c, s = math.cos(yaw), math.sin(yaw)  # scalar compose: T_odom_base * step
            yaw_new = math.atan2(math.sin(yaw + dth), math.cos(yaw + dth))
            self.T_odom_base = np.array([x + c * dx - s * dy, y + s * dx + c * dy, yaw_new])
        self.t = frame.t
        return self.T_odom_base.copy()
