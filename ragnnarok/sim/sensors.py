"""Lidar, wheel odometry and IMU models (noise and bias; no ground truth leaks out)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from ragnnarok import stable_math as sm
from ragnnarok.geometry import integrate_unicycle
from ragnnarok.sim.environment import MATERIALS, Layout, Material
from ragnnarok.sim.raycast import cast_rays


@dataclass(frozen=True)
class LidarConfig:
    """A 2D slice of a 360 deg lidar (Livox MID-360 class) at the base origin."""

    n_beams: int = 360
    max_range_m: float = 12.0
    min_range_m: float = 0.1
    range_noise_m: float = 0.02
    dropout: float = 0.01


@dataclass(frozen=True)
class OdometryConfig:
    """Wheel encoders (Create3-like) and a MEMS/Xsens-class IMU, with per-trial systematic errors.

    Per trial: each wheel's scale ``N(1, wheel_scale_std)``; a common encoder over-read
    ``1 + U(wheel_overread)`` (encoders count more than the robot moves where wheels slip: the
    Create 3's documentation says so, and a Create 2 measured on carpet over-read by 8-12 %;
    2-5 % for hard floors); a turn slip ``U(turn_slip)`` by which the wheels' differential
    over-reads the yaw rate; a gyro scale factor error of magnitude ``U(gyro_scale)`` with a
    random sign (the MPU-6050 class specifies +/-3 %); a gyro bias of magnitude
    ``U(gyro_bias_dps)`` deg/s with a random sign, a random walk and white noise of
    ``gyro_noise_dps_rthz`` deg/s/sqrt(Hz). Speeds carry white noise. ``ideal()`` turns the
    systematic errors added for the localization protocol (over-read, slip, gyro scale) off.
    """

    wheel_scale_std: float = 0.01
    wheel_speed_noise_mps: float = 0.005
    wheel_separation_m: float = 0.233
    wheel_overread: tuple[float, float] = (0.02, 0.05)
    turn_slip: tuple[float, float] = (0.01, 0.04)
    gyro_scale: tuple[float, float] = (0.01, 0.03)
    gyro_bias_dps: tuple[float, float] = (0.1, 0.2)
    gyro_bias_walk_dps_rts: float = 0.005
    gyro_noise_dps_rthz: float = 0.03
    accel_noise_mps2_rthz: float = 0.002
    imu_rate_hz: float = 200.0

    @classmethod
    def ideal(cls) -> "OdometryConfig":
        return cls(wheel_overread=(0.0, 0.0), turn_slip=(0.0, 0.0), gyro_scale=(0.0, 0.0))


class Lidar:
    def __init__(self, cfg: LidarConfig, layout: Layout) -> None:
        self.cfg = cfg
        visible = np.array([MATERIALS[Material(int(m))].lidar_visible for m in layout.seg_mat], bool)
        self.seg = layout.seg[visible]
        self.angles_base = np.arange(cfg.n_beams) * 2 * np.pi / cfg.n_beams - np.pi

    def scan(self, T_world_base: NDArray[np.float64], people_pos: NDArray[np.float64],
             rng: np.random.Generator) -> NDArray[np.float32]:
        """Returns ``(M, 2)`` points in the base frame (no-returns dropped)."""
        x, y, yaw = T_world_base
        circles = np.column_stack([people_pos, np.full(len(people_pos), 0.18)]) if len(people_pos) else None
        r, _ = cast_rays(np.array([x, y]), self.angles_base + yaw, self.seg, self.cfg.max_range_m, circles)
        r = r + rng.normal(0, self.cfg.range_noise_m, len(r))
        ok = np.isfinite(r) & (r > self.cfg.min_range_m) & (rng.random(len(r)) > self.cfg.dropout)
        a = self.angles_base[ok]
        return np.column_stack([r[ok] * sm.cos(a), r[ok] * sm.sin(a)]).astype(np.float32)


@dataclass
class OdometryOutput:
    v: NDArray[np.float64]  # per internal step, measured wheel speed (m/s)
    omega: NDArray[np.float64]  # per internal step, measured wheel yaw rate (rad/s)
    odom_pose: NDArray[np.float64]  # (K, 3) T_odom_base from the wheels
    imu: NDArray[np.float64]  # (K, 7) [t, wx, wy, wz, ax, ay, az]
    errors: dict[str, float] = field(default_factory=dict)  # the trial's drawn systematic errors


def measure_odometry(cfg: OdometryConfig, t: NDArray[np.float64], v: NDArray[np.float64],
                     omega: NDArray[np.float64], accel: NDArray[np.float64], T0: NDArray[np.float64],
                     rng: np.random.Generator) -> OdometryOutput:
    """Noisy wheel odometry and IMU from the true motion on the internal clock ``t``."""
    dt = float(t[1] - t[0]) if len(t) > 1 else 0.005
    b = cfg.wheel_separation_m
    vl_true, vr_true = v - omega * b / 2, v + omega * b / 2
    kl, kr = rng.normal(1.0, cfg.wheel_scale_std, 2)
    over = 1.0 + rng.uniform(*cfg.wheel_overread)
    slip = rng.uniform(*cfg.turn_slip)
    g_scale = 1.0 + rng.uniform(*cfg.gyro_scale) * rng.choice([-1.0, 1.0])
    # the wheels' differential over-reads the rotation by `slip` (scrubbing in turns)
    vl_slip, vr_slip = v - (1 + slip) * omega * b / 2, v + (1 + slip) * omega * b / 2
    vl = over * kl * vl_slip + rng.normal(0, cfg.wheel_speed_noise_mps, len(t))
    vr = over * kr * vr_slip + rng.normal(0, cfg.wheel_speed_noise_mps, len(t))
    stopped = (np.abs(vl_true) < 1e-6) & (np.abs(vr_true) < 1e-6)
    vl, vr = np.where(stopped, 0.0, vl), np.where(stopped, 0.0, vr)  # encoders read zero at rest
    v_m, w_m = 0.5 * (vl + vr), (vr - vl) / b
    odom_pose = integrate_unicycle(T0, v_m, w_m, dt)[:-1]
    # bias magnitude of this IMU class (reference.md s.3: 0.1 to 0.2 deg/s), random sign
    bias0 = np.deg2rad(rng.uniform(*cfg.gyro_bias_dps) * rng.choice([-1.0, 1.0]))
    bias = bias0 + np.cumsum(rng.normal(0, np.deg2rad(cfg.gyro_bias_walk_dps_rts) * np.sqrt(dt), len(t)))
    sig_g = np.deg2rad(cfg.gyro_noise_dps_rthz) * np.sqrt(1.0 / dt)
    sig_a = cfg.accel_noise_mps2_rthz * np.sqrt(1.0 / dt)
    n = len(t)
    imu = np.column_stack([
        t,
        rng.normal(0, sig_g, n), rng.normal(0, sig_g, n), g_scale * omega + bias + rng.normal(0, sig_g, n),
        accel + rng.normal(0, sig_a, n), v * omega + rng.normal(0, sig_a, n), 9.81 + rng.normal(0, sig_a, n),
    ])
    return OdometryOutput(v_m, w_m, odom_pose, imu, {"wheel_overread": over - 1.0, "turn_slip": slip,
                                                     "gyro_scale": g_scale - 1.0, "gyro_bias_dps": float(np.rad2deg(bias0)),
                                                     "wheel_scale_left": kl, "wheel_scale_right": kr})
