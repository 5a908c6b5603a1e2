"""EKF localization in a prior map with ICP pose updates and chi-square gating (filterpy).

State ``[x, y, yaw, b_g, k_v]`` (world frame; gyro bias rad/s; wheel-speed scale).
Prediction per frame from the wheel speed ``v`` and the mean gyro yaw rate ``w`` over
the frame interval: ``yaw' = yaw + (w - b_g) dt``, ``x' = x + k_v v dt cos(yaw + (w - b_g) dt / 2)``
(and ``y`` with sin), first-order Jacobian. Measurement: the ICP pose ``[x, y, yaw]``
of the scan against the map, seeded by the predicted pose, covariance ``R``. The
chi-square gate is computed before the update (filterpy's ``update`` never gates):
``d2 = y^T S^-1 y`` with the yaw residual wrapped; the update is skipped when
``d2 > chi2.ppf(p, 3)`` (7.815 at 0.95). The covariance is kept symmetric.

Lost: after ``lost_after_s`` seconds without an accepted update while moving, the
frames are flagged (reported, not averaged away silently); a later accepted update
clears the flag.
"""

from __future__ import annotations

import time
from typing import Literal

import numpy as np
from filterpy.kalman import ExtendedKalmanFilter
from numpy.typing import NDArray
from pydantic import Field
from scipy.stats import chi2

from localizers.backends.base import BackEndConfig, BackEndInputs, BackEndResult
from localizers.backends.motion_inputs import yaw_rates
from localizers.icp.base import ICPConfig, ScanMatcher, make_matcher
from ragnnarok.config import Float3, NonNeg2, NonNeg3, NonNeg5, Pos3
from ragnnarok.data.errors import MissingInput
from ragnnarok.data.sequence import Ragged, Sequence
from ragnnarok.geometry import compose, invert, wrap_angle


class EKFConfig(BackEndConfig):
    """EKF + ICP localization in a prior map (SI units; sigmas in m, m, rad)."""

    icp: ICPConfig = Field(default_factory=ICPConfig)
    q_diag_per_s: NonNeg5 = (1e-3, 1e-3, 5e-3, 1e-5, 1e-5)  # authors: Q = diag(dt * [...])
    # motion-proportional process noise (sigma per metre for x, y; per radian for yaw); 0 keeps the
    # authors' time-only Q, right for 20 Hz data; sparse logs (CARMEN, 0.3 Hz) need it
    q_motion: NonNeg2 = (0.0, 0.0)
    r_sigma: Pos3 = (0.5, 0.5, 0.25)  # authors: R = diag([0.5, 0.5, 0.25])^2
    gate_probability: float = Field(0.95, gt=0, lt=1)  # chi-square gate, 3 dof (7.815 at 0.95)
    init_sigma: NonNeg3 = (0.05, 0.05, 0.02)
    init_perturbation: Float3 = (0.0, 0.0, 0.0)  # added to the start pose (m, m, rad)
    lost_after_s: float = Field(5.0, gt=0)
    yaw_rate_source: Literal["gyro", "wheel"] = "gyro"
    # 'velocity': wheel speed + gyro (the authors', for 20 Hz data); 'odometry_increment':
    # x' = x (+) Delta_odom from consecutive odom poses (for sparse logs whose increments have
    # lateral parts a unicycle cannot represent, e.g. CARMEN at ~0.3 Hz)
    motion_model: Literal["velocity", "odometry_increment"] = "velocity"


def _residual(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    y = a - b
    y[2] = wrap_angle(y[2])
    return y


class _EKF(ExtendedKalmanFilter):
    """filterpy's EKF with the nonlinear unicycle (or odometry-increment) prediction."""

    def predict_x(self, u: NDArray[np.float64] = 0) -> None:  # type: ignore[override]
        if len(u) == 4:  # odometry increment (dx, dy, dyaw) in the body frame
            dx, dy, dyaw, _ = u
            x, y, yaw, bg, k = self.x
            c, s = np.cos(yaw), np.sin(yaw)
            self.x = np.array([x + c * dx - s * dy, y + s * dx + c * dy, float(wrap_angle(yaw + dyaw)), bg, k])
            return
        v, w, dt = u
        x, y, yaw, bg, k = self.x
        wc = w - bg
        mid = yaw + 0.5 * wc * dt
        self.x = np.array([x + k * v * dt * np.cos(mid), y + k * v * dt * np.sin(mid),
                           float(wrap_angle(yaw + wc * dt)), bg, k])


EKF_REPORTS = ("gated_share", "icp_fail_share", "nis_mean", "icp_ms_per_frame", "ekf_ms_per_frame")


class EKFLocalizer:
    """EKF + ICP localization (see the module docstring). ``run(inputs)`` needs clouds and a map."""

    name = "ekf"

    def __init__(self, cfg: EKFConfig = EKFConfig()) -> None:
        self.cfg = cfg
        self.gate = float(chi2.ppf(cfg.gate_probability, 3))
        self.R = np.diag(np.square(cfg.r_sigma))
        self._matcher: tuple[int, ScanMatcher] | None = None

    def matcher(self, map_points_world: NDArray[np.floating]) -> ScanMatcher:
        """The ICP engine for a map (built once per map array)."""
        if self._matcher is None or self._matcher[0] != id(map_points_world):
            self._matcher = (id(map_points_world), make_matcher(self.cfg.icp, map_points_world))
        return self._matcher[1]

    def run(self, inputs: BackEndInputs) -> BackEndResult:
        if inputs.clouds is None or inputs.map_points_world is None:
            raise ValueError(f"{inputs.seq.meta.name}: the EKF needs a front end's clouds and a prior map")
        return self.run_clouds(inputs.seq, inputs.clouds, inputs.map_points_world, inputs.start_pose())

    def run_windows(self, inputs: BackEndInputs, windows: list, init_sigma: list | None = None) -> list[BackEndResult]:
        """Many runs of one sequence (a protocol's restart windows): batched where
        :func:`~localizers.backends.ekf_batch.supports` the config, else one by one. ``init_sigma``:
        per window the initial pose sigmas (m, m, rad) the filter is told."""
        from localizers.backends import ekf_batch

        if ekf_batch.supports(self.cfg):
            return ekf_batch.run_batch(self.cfg, inputs, windows, init_sigma)
        out = []
        for k, w in enumerate(windows):
            cfg = self.cfg if init_sigma is None else self.cfg.model_copy(update={"init_sigma": tuple(init_sigma[k])})
            sub = EKFLocalizer(cfg)
            sub._matcher = self._matcher
            out.append(sub.run_clouds(inputs.seq.frames(w.start, w.stop), inputs.clouds.slice(w.start, w.stop),
                                      inputs.map_points_world, w.T_world_start))
            self._matcher = sub._matcher
        return out

    def run_clouds(self, seq: Sequence, clouds: Ragged, map_points_world: NDArray[np.floating],
                   T_world_start: NDArray[np.floating]) -> BackEndResult:
        """Filter every frame of ``seq`` from ``T_world_start`` (+ ``init_perturbation``)."""
        cfg = self.cfg
        matcher = self.matcher(map_points_world)
        if clouds.n_frames != seq.n_frames:
            raise ValueError(f"{seq.meta.name}: {clouds.n_frames} clouds for {seq.n_frames} frames")
        odo = None
        if cfg.motion_model == "odometry_increment":
            if seq.odom_pose is None:
                raise MissingInput(f"{seq.meta.name}: the odometry-increment model needs odom_pose")
            odo = np.asarray(seq.odom_pose, float)
        elif seq.odom is None:
            raise MissingInput(f"{seq.meta.name}: EKF prediction needs wheel odometry")
        else:
            wheel_v = np.asarray(seq.odom, dtype=float)[:, 0]
            yaw_rate = yaw_rates(seq, cfg.yaw_rate_source)
        ekf = _EKF(dim_x=5, dim_z=3)
        ekf.x = np.array([*(np.asarray(T_world_start, float) + cfg.init_perturbation), 0.0, 1.0])
        ekf.P = np.diag([*np.square(np.asarray(cfg.init_sigma) + np.abs(cfg.init_perturbation)), 1e-4, 1e-4])
        H = np.hstack([np.eye(3), np.zeros((3, 2))])
        n = seq.n_frames
        poses = np.zeros((n, 3))
        lost = np.zeros(n, bool)
        nis = np.full(n, np.nan)
        gated = np.zeros(n, bool)
        icp_fail = np.zeros(n, bool)
        t_icp = t_ekf = 0.0
        last_ok_t = float(seq.t[0])
        for i in range(n):
            t0 = time.perf_counter()
            if i > 0 and cfg.motion_model == "odometry_increment":
                _predict_increment(ekf, compose(invert(odo[i - 1]), odo[i]), float(seq.t[i] - seq.t[i - 1]), cfg)
            elif i > 0:
                _predict_wheels(ekf, float(wheel_v[i]), float(yaw_rate[i]), float(seq.t[i] - seq.t[i - 1]), cfg)
            t1 = time.perf_counter()
            res = matcher.align(clouds[i], ekf.x[:3])
            t2 = time.perf_counter()
            if res.ok:
                y = _residual(res.T_world_base, ekf.x[:3])
                S = H @ ekf.P @ H.T + self.R
                d2 = float(y @ np.linalg.solve(S, y))
                nis[i] = d2
                if d2 <= self.gate:
                    ekf.update(res.T_world_base, HJacobian=lambda x: H, Hx=lambda x: x[:3], R=self.R,
                               residual=_residual)
                    ekf.x[2] = wrap_angle(ekf.x[2])
                    last_ok_t = float(seq.t[i])
                else:
                    gated[i] = True
            else:
                icp_fail[i] = True
            ekf.P = 0.5 * (ekf.P + ekf.P.T)
            t_ekf += (t1 - t0) + (time.perf_counter() - t2)
            t_icp += t2 - t1
            poses[i] = ekf.x[:3]
            lost[i] = float(seq.t[i]) - last_ok_t > cfg.lost_after_s
        tried = ~icp_fail
        metrics = {"gated_share": float(gated[tried].mean()) if tried.any() else float("nan"),
                   "icp_fail_share": float(icp_fail.mean()),
                   "nis_mean": float(np.nanmean(nis)) if tried.any() else float("nan"),
                   "icp_ms_per_frame": 1e3 * t_icp / n, "ekf_ms_per_frame": 1e3 * t_ekf / n}
        diag = {"gate": self.gate, "icp_engine": matcher.name,
                "final_P_min_eig": float(np.linalg.eigvalsh(ekf.P).min()),
                "bias_gyro": float(ekf.x[3]), "wheel_scale": float(ekf.x[4])}
        return BackEndResult(f"ekf[{matcher.name}]", np.asarray(seq.t, float), poses, lost, metrics, diag)


def _predict_increment(ekf, d: NDArray[np.float64], dt: float, cfg: EKFConfig) -> None:
    """The prediction of the odometry-increment model: ``d`` (x, y, yaw; base frame of the last
    odometry pose) over ``dt`` s, its noise growing with the step (``q_motion``)."""
    yaw = ekf.x[2]
    c, s = np.cos(yaw), np.sin(yaw)
    F = np.eye(5)
    F[0, 2] = -s * d[0] - c * d[1]
    F[1, 2] = c * d[0] - s * d[1]
    ekf.F = F
    step = float(np.hypot(d[0], d[1]))
    Q = np.asarray(cfg.q_diag_per_s) * dt
    Q = Q.copy()
    Q[:2] += (cfg.q_motion[0] * step) ** 2
    Q[2] += (cfg.q_motion[1] * abs(d[2])) ** 2
    ekf.Q = np.diag(Q)
    ekf.predict(u=np.array([d[0], d[1], d[2], 0.0]))


def _predict_wheels(ekf, v: float, w: float, dt: float, cfg: EKFConfig) -> None:
    """The prediction of the wheel model: speed ``v`` (m/s) and yaw rate ``w`` (rad/s) over ``dt``
    s, with the state's gyro bias and wheel scale (midpoint heading)."""
    _, _, yaw, bg, k = ekf.x
    wc = w - bg
    mid = yaw + 0.5 * wc * dt
    F = np.eye(5)
    F[0, 2] = -k * v * dt * np.sin(mid)
    F[1, 2] = k * v * dt * np.cos(mid)
    F[0, 3] = 0.5 * k * v * dt * dt * np.sin(mid)
    F[1, 3] = -0.5 * k * v * dt * dt * np.cos(mid)
    F[0, 4] = v * dt * np.cos(mid)
    F[1, 4] = v * dt * np.sin(mid)
    F[2, 3] = -dt
    ekf.F = F
    Q = np.asarray(cfg.q_diag_per_s) * dt
    if cfg.q_motion != (0.0, 0.0):
        Q = Q.copy()
        Q[:2] += (cfg.q_motion[0] * abs(v) * dt) ** 2
        Q[2] += (cfg.q_motion[1] * abs(w) * dt) ** 2
    ekf.Q = np.diag(Q)
    ekf.predict(u=np.array([v, w, dt]))
