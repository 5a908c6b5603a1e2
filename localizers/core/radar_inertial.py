"""Radar-inertial odometry: an EKF over the radars' Doppler ego-velocity and the gyro, no wheels.

State ``[x, y, yaw, v]`` (``T_world_base`` and the forward speed, m and rad). Each frame, the
gyro's yaw rate over the frame integrates the heading (``source: radar_imu``), or the yaw rate
fitted to the Doppler velocities does (``source: radar``, with the state ``[x, y, yaw, v, omega]``
and omega measured). The Doppler speed of :func:`ragnnarok.ego_velocity.frame_base_motion` then
updates ``v`` with its own variance (floored at ``doppler_sigma_mps``), after a chi-square gate.
The filter is filterpy's EKF. The ``rio`` back end runs it; the pose-graph SLAM takes it as its
odometry (``odometry.source: rio``).

``motion_model``: ``'planar'`` (above: a wheeled, non-holonomic base that moves along its x axis)
or ``'body_3d'``, for platforms that move in any direction (handheld rigs, drones, legged robots):
the state ``[x, y, yaw, v_x, v_y, b]`` with ``(v_x, v_y)`` the horizontal velocity in the level
frame that turns with the heading and ``b`` the gyro's bias about the vertical (rad/s). Each
frame, REVE's 3D Doppler ego-velocity (:func:`ragnnarok.ego_velocity.frame_ego_velocity`) is
levelled by a gravity-aided tilt (:func:`ragnnarok.inertial.tilt_tracker`) and updates
``(v_x, v_y)``; the vertical gyro rate, less ``b``, turns the heading. A frame the radar calls
zero-velocity updates ``(v_x, v_y) = 0``; a frame the IMU also calls stationary
(:func:`ragnnarok.inertial.stationary_frames`: a rig turned in place shows no Doppler but turns)
updates ``b`` = the measured vertical rate (a zero-rate update): the bias is estimated at every
rest and carried through the motion.
Requires ``source: radar_imu``.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from filterpy.kalman import ExtendedKalmanFilter
from numpy.typing import NDArray
from pydantic import Field

from ragnnarok.config import StrictConfig
from ragnnarok.data.errors import MissingInput
from ragnnarok.data.sequence import Sequence


class RIOSettings(StrictConfig):
    """``source``: the yaw rate from the gyro (``radar_imu``) or from the Doppler (``radar``)."""

    source: Literal["radar_imu", "radar"] = "radar_imu"
    accel_sigma_mps2: float = Field(1.0, gt=0)  # random walk of the speed (m/s^2)
    omega_sigma_radps2: float = Field(1.0, gt=0)  # random walk of the yaw rate (source radar)
    gyro_sigma_radps: float = Field(0.01, gt=0)
    doppler_sigma_mps: float = Field(0.03, gt=0)  # floor of the Doppler speed's sigma
    doppler_omega_sigma_radps: float = Field(0.05, gt=0)
    gate_probability: float = Field(0.997, gt=0, lt=1)
    # after this many consecutive gated Doppler measurements the speed (and yaw rate) state restarts
    # from the measurement, its correlation with the pose dropped; 0 = never
    restart_after_rejected: int = Field(3, ge=0)
    motion_model: Literal["planar", "body_3d"] = "planar"
    doppler_threshold_mps: float = Field(0.1, gt=0)  # body_3d: REVE's RANSAC inlier threshold
    zero_velocity_mps: float = Field(0.05, gt=0)  # body_3d: median |v_r| below this is a rest
    zero_velocity_sigma_mps: float = Field(0.01, gt=0)  # body_3d: the zero-velocity update's sigma
    bias_sigma_radps: float = Field(0.02, gt=0)  # body_3d: the gyro bias' initial sigma
    bias_walk_radps2: float = Field(1e-4, gt=0)  # body_3d: the bias' random walk
    # body_3d: which frames update the bias: those the IMU also calls stationary ('imu_rest'), or every
    # zero-Doppler frame ('zero_doppler': wrong where a hand turns the rig in place; decision 0021)
    zero_rate_updates: Literal["imu_rest", "zero_doppler"] = "imu_rest"


def radar_inertial_odometry(seq: Sequence, start: NDArray[np.floating], cfg: RIOSettings = RIOSettings()
                            ) -> tuple[NDArray[np.float64], dict[str, float]]:
    """``T_world_base`` per frame (N, 3) of ``seq`` from ``start``, from its radars' Doppler and
    (``source: radar_imu``) its gyro alone, and the run's metrics: the gated share, the motion
    restarts and, where ``seq`` has ground truth, the Doppler ego-speed's error against it."""
    from scipy.stats import chi2

    from ragnnarok.ego_velocity import frame_base_motion

    if not seq.radars:
        raise MissingInput(f"{seq.meta.name}: radar-inertial odometry needs radar scans")
    gyro = cfg.source == "radar_imu"
    if gyro and not len(seq.imu.values):
        raise MissingInput(f"{seq.meta.name}: source 'radar_imu' needs IMU samples (or use source 'radar')")
    if cfg.motion_model == "body_3d":
        if not gyro:
            raise ValueError("motion_model 'body_3d' needs source 'radar_imu' (the gyro turns the heading)")
        return _body_3d(seq, np.asarray(start, float), cfg)
    n = 4 if gyro else 5
    kf = ExtendedKalmanFilter(dim_x=n, dim_z=1 if gyro else 2)
    kf.x = np.r_[start, np.zeros(n - 3)]
    kf.P = np.diag([1e-6, 1e-6, 1e-6, 1.0] + ([1.0] if not gyro else []))
    gate = chi2.ppf(cfg.gate_probability, 1 if gyro else 2)
    poses = np.zeros((seq.n_frames, 3))
    rejected = run = restarts = 0
    doppler_speed = np.full(seq.n_frames, np.nan)  # the Doppler fit's forward speed per frame (m/s)
    for k in range(seq.n_frames):
        f = seq.frame(k)
        if k:
            dt = float(seq.t[k] - seq.t[k - 1])
            w = float(np.mean(f.imu[:, 3])) if gyro and len(f.imu) else (0.0 if gyro else kf.x[4])
            x, y, th, v = kf.x[:4]
            kf.x[0], kf.x[1], kf.x[2] = x + v * np.cos(th) * dt, y + v * np.sin(th) * dt, th + w * dt
            F = np.eye(n)
            F[0, 2], F[0, 3] = -v * np.sin(th) * dt, np.cos(th) * dt
            F[1, 2], F[1, 3] = v * np.cos(th) * dt, np.sin(th) * dt
            Q = np.zeros((n, n))
            Q[3, 3] = (cfg.accel_sigma_mps2 * dt) ** 2
            if gyro:
                Q[2, 2] = (cfg.gyro_sigma_radps * dt) ** 2
            else:
                F[2, 4] = dt
                Q[4, 4] = (cfg.omega_sigma_radps2 * dt) ** 2
            kf.P = F @ kf.P @ F.T + Q
        fit = frame_base_motion(f, use_gyro=False) if not gyro else frame_base_motion(f, use_gyro=True)
        if fit.ok:
            doppler_speed[k] = float(fit.params[0])
            sv = max(float(np.sqrt(fit.cov[0, 0])) if np.isfinite(fit.cov[0, 0]) else 0.0, cfg.doppler_sigma_mps)
            if gyro:
                z, R = np.array([fit.params[0]]), np.array([[sv * sv]])
                H = np.zeros((1, n))
                H[0, 3] = 1.0
            else:
                sw = max(float(np.sqrt(fit.cov[1, 1])) if np.isfinite(fit.cov[1, 1]) else 0.0,
                         cfg.doppler_omega_sigma_radps)
                z, R = np.asarray(fit.params[:2], float), np.diag([sv * sv, sw * sw])
                H = np.zeros((2, n))
                H[0, 3] = H[1, 4] = 1.0
            run, rej, res = _gated_update(kf, z, H, R, gate, run, cfg.restart_after_rejected)
            rejected, restarts = rejected + rej, restarts + res
        kf.x[2] = (kf.x[2] + np.pi) % (2 * np.pi) - np.pi
        poses[k] = kf.x[:3]
    metrics = {"doppler_rejected_share": rejected / max(seq.n_frames, 1), "motion_restarts": float(restarts)}
    if seq.pose_gt is not None:
        metrics.update(doppler_speed_error(doppler_speed, np.asarray(seq.t, float), np.asarray(seq.pose_gt, float)))
    return poses, metrics


def _body_3d(seq: Sequence, start: NDArray[np.float64], cfg: RIOSettings) -> tuple[NDArray[np.float64], dict[str, float]]:
    """The ``body_3d`` motion model (module docstring)."""
    from scipy.stats import chi2

    from ragnnarok.ego_velocity import frame_ego_velocity
    from ragnnarok.inertial import level, stationary_frames, tilt_tracker

    fits = [frame_ego_velocity(seq.frame(k), cfg.doppler_threshold_mps, cfg.zero_velocity_mps)
            for k in range(seq.n_frames)]
    zero = np.array([f.zero_velocity for f in fits])
    still = zero & stationary_frames(seq) if cfg.zero_rate_updates == "imu_rest" else zero
    imu = seq.imu.values[np.argsort(seq.imu.values[:, 0], kind="stable")]
    ti = imu[:, 0]
    t = np.asarray(seq.t, float)
    frame_of = np.clip(np.searchsorted(t, ti, side="left"), 0, seq.n_frames - 1)  # samples in (t_prev, t]
    R_wb = tilt_tracker(ti, imu[:, 1:4], imu[:, 4:7], still[frame_of])
    tilt = level(R_wb)
    w_lvl = np.einsum("nij,nj->ni", tilt, imu[:, 1:4])[:, 2]  # the vertical rate in the level frame
    kf = ExtendedKalmanFilter(dim_x=6, dim_z=2)
    kf.x = np.r_[start, 0.0, 0.0, 0.0]
    kf.P = np.diag([1e-6, 1e-6, 1e-6, 1.0, 1.0, cfg.bias_sigma_radps ** 2])
    gate = chi2.ppf(cfg.gate_probability, 2)
    poses = np.zeros((seq.n_frames, 3))
    rejected = run = restarts = moving = 0
    for k in range(seq.n_frames):
        in_frame = frame_of == k
        wk = float(np.mean(w_lvl[in_frame])) if in_frame.any() else 0.0
        j = int(np.flatnonzero(in_frame)[-1]) if in_frame.any() else int(np.clip(np.searchsorted(ti, t[k]) - 1, 0, len(ti) - 1))
        Tk = tilt[j] if len(ti) else np.eye(3)
        if k:
            dt = float(t[k] - t[k - 1])
            x, y, th, vx, vy, b = kf.x
            c, s_ = np.cos(th), np.sin(th)
            kf.x[:3] = [x + (c * vx - s_ * vy) * dt, y + (s_ * vx + c * vy) * dt, th + (wk - b) * dt]
            F = np.eye(6)
            F[0, 2], F[0, 3], F[0, 4] = (-s_ * vx - c * vy) * dt, c * dt, -s_ * dt
            F[1, 2], F[1, 3], F[1, 4] = (c * vx - s_ * vy) * dt, s_ * dt, c * dt
            F[2, 5] = -dt
            Q = np.diag([0.0, 0.0, (cfg.gyro_sigma_radps * dt) ** 2, (cfg.accel_sigma_mps2 * dt) ** 2,
                         (cfg.accel_sigma_mps2 * dt) ** 2, (cfg.bias_walk_radps2 * dt) ** 2])
            kf.P = F @ kf.P @ F.T + Q
        f = fits[k]
        if f.zero_velocity:
            rows = [3, 4, 5] if still[k] else [3, 4]
            H = np.zeros((len(rows), 6))
            H[np.arange(len(rows)), rows] = 1.0
            n_s = max(int(in_frame.sum()), 1)
            Rm = np.diag(([cfg.zero_velocity_sigma_mps ** 2] * 2 + [cfg.gyro_sigma_radps ** 2 / n_s])[:len(rows)])
            z = np.array([0.0, 0.0, wk])[:len(rows)]
            kf.update(z, HJacobian=lambda _x, H=H: H, Hx=lambda x, H=H: H @ x, R=Rm)
            run = 0
        elif f.ok:
            moving += 1
            v_lvl = Tk @ f.v_base
            C = (Tk @ f.cov @ Tk.T)[:2, :2] if np.isfinite(f.cov).all() else np.zeros((2, 2))
            Rm = C + np.eye(2) * cfg.doppler_sigma_mps ** 2
            z = v_lvl[:2]
            H = np.zeros((2, 6))
            H[0, 3] = H[1, 4] = 1.0
            run, rej, res = _gated_update(kf, z, H, Rm, gate, run, cfg.restart_after_rejected)
            rejected, restarts = rejected + rej, restarts + res
        kf.x[2] = (kf.x[2] + np.pi) % (2 * np.pi) - np.pi
        poses[k] = kf.x[:3]
    metrics = {"doppler_rejected_share": rejected / max(moving, 1), "motion_restarts": float(restarts),
               "zero_velocity_share": float(zero.mean()), "zero_rate_share": float(still.mean()),
               "gyro_bias_radps": float(kf.x[5])}
    return poses, metrics


def _gated_update(kf, z: np.ndarray, H: np.ndarray, R: np.ndarray, gate: float, run: int,
                  restart_after: int) -> tuple[int, int, int]:
    """One Doppler measurement ``z = H x`` through the chi-square ``gate``: applied when its
    normalised innovation is within the gate; otherwise counted as rejected, and after
    ``restart_after`` rejections in a row (0: never) the motion states restart from it
    (:func:`_restart_motion`). Returns the new run of rejections, and whether this one was
    rejected and whether it restarted (0 or 1 each)."""
    innov = z - H @ kf.x
    S = H @ kf.P @ H.T + R
    if float(innov @ np.linalg.solve(S, innov)) <= gate:
        kf.update(z, HJacobian=lambda _x, H=H: H, Hx=lambda x, H=H: H @ x, R=R)
        return 0, 0, 0
    run += 1
    if restart_after and run >= restart_after:
        _restart_motion(kf, z, R)
        return 0, 1, 1
    return run, 1, 0


def _restart_motion(kf, z: np.ndarray, R: np.ndarray) -> None:
    """The motion states (speed; and yaw rate with ``source: radar``) set to the measurement ``z``
    with its covariance ``R``, uncorrelated with the pose. After a run of gated measurements (the
    platform sped up faster than the speed's random walk allows), an accepted one would otherwise
    move the pose through the grown pose-speed covariance: on the TI bag, jumps of 1.14 and 0.99 m
    within one 0.1 s frame."""
    idx = np.arange(3, 3 + len(z))
    kf.x[idx] = z
    kf.P[idx, :] = 0.0
    kf.P[:, idx] = 0.0
    kf.P[np.ix_(idx, idx)] = R


def doppler_speed_error(speed: np.ndarray, t: np.ndarray, pose_gt: np.ndarray) -> dict[str, float]:
    """The radar's Doppler ego-speed against the truth: the true forward speed (m/s) per frame from
    ``pose_gt`` (central differences, projected on the heading); the mean and 90th percentile of
    ``|speed - truth|`` over the frames with a fit (``speed`` finite)."""
    if len(t) < 3:
        return {}
    vx, vy = np.gradient(pose_gt[:, 0], t), np.gradient(pose_gt[:, 1], t)
    true = vx * np.cos(pose_gt[:, 2]) + vy * np.sin(pose_gt[:, 2])
    ok = np.isfinite(speed)
    if not ok.any():
        return {}
    err = np.abs(speed[ok] - true[ok])
    return {"doppler_speed_error_mps_mean": float(err.mean()),
            "doppler_speed_error_mps_p90": float(np.percentile(err, 90)),
            "doppler_fitted_share": float(ok.mean())}
