"""Many EKF + ICP filters on one sequence at once: the restart windows of a localization protocol.

Every window of a protocol shares the sequence's odometry, the front end's clouds and the
map; only the start frame and start pose differ. So the filters are advanced together, frame
by frame: the prediction is one vectorised step over all active filters, the point-to-point
ICP aligns the same scan from every filter's pose in one nearest-neighbour query per
iteration, and the update (filterpy's equations, Joseph form) is batched with ``einsum``.
For one filter the result equals :class:`~localizers.backends.ekf.EKFLocalizer` (filterpy)
to rounding (tested). Supported: ``motion_model='velocity'`` with the ``p2p`` ICP engine;
other settings run window by window through :class:`EKFLocalizer`.
"""

from __future__ import annotations

import time
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from localizers.backends.base import BackEndInputs, BackEndResult
from localizers.backends.motion_inputs import yaw_rates
from localizers.icp.p2p import PointToPointICP
from ragnnarok import stable_math as sm
from ragnnarok.data.errors import MissingInput
from ragnnarok.geometry import wrap_angle

if TYPE_CHECKING:  # pragma: no cover
    from localizers.backends.ekf import EKFConfig
    from localizers.protocols import Window


class BatchPointToPoint(PointToPointICP):
    """:class:`~localizers.icp.p2p.PointToPointICP`'s algorithm (same map, same neighbour lookup)
    for K poses of one scan at once."""

    def align_batch(self, points_base: NDArray[np.floating], T_init: NDArray[np.floating]
              ) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
        """``(T (K, 3), ok (K,))``: each pose of ``T_init`` refined against the map."""
        cfg = self.cfg
        p = np.asarray(points_base, float).reshape(-1, 2)
        p = p[np.isfinite(p).all(1)]
        T = np.array(T_init, float, copy=True).reshape(-1, 3)
        if self.field is not None and cfg.nn_kernel == "compiled":
            from localizers.icp.nn_kernel import align_batch_grid

            f = self.field
            return align_batch_grid(np.ascontiguousarray(p), T, float(f.lo[0]), float(f.lo[1]), float(f.res),
                                    f.nearest32, self.map, float(cfg.max_correspondence_m), float(cfg.trim_ratio),
                                    int(cfg.min_pairs), int(cfg.max_iterations), float(cfg.convergence_m),
                                    float(cfg.convergence_rad))
        K, N = len(T), len(p)
        ok = np.zeros(K, bool)
        if N < cfg.min_pairs or K == 0:
            return T, ok
        running = np.ones(K, bool)  # still iterating
        failed = np.zeros(K, bool)
        for _ in range(cfg.max_iterations):
            r = np.flatnonzero(running)
            if len(r) == 0:
                break
            c, s = sm.cos(T[r, 2]), sm.sin(T[r, 2])
            px = c[:, None] * p[None, :, 0] - s[:, None] * p[None, :, 1] + T[r, 0, None]
            py = s[:, None] * p[None, :, 0] + c[:, None] * p[None, :, 1] + T[r, 1, None]
            d, idx = self._nn_xy(px.ravel(), py.ravel())
            d, idx = d.reshape(len(r), N), idx.reshape(len(r), N)
            valid = np.isfinite(d)
            n_ok = valid.sum(1)
            sel = valid
            if cfg.trim_ratio < 1.0:
                keep = np.maximum(cfg.min_pairs, np.ceil(cfg.trim_ratio * n_ok).astype(np.int64))
                sel = trimmed(d, valid, keep, n_ok > cfg.min_pairs, cfg.nn_kernel)
            n = sel.sum(1)
            bad = n < cfg.min_pairs
            failed[r[bad]] = True
            running[r[bad]] = False
            g = ~bad
            if not g.any():
                continue
            rr, W = r[g], sel[g].astype(float)
            nn_ = n[g].astype(float)
            sx, sy = px[g], py[g]
            q = self.map[idx[g]]
            dx, dy = q[..., 0], q[..., 1]
            csx, csy = (W * sx).sum(1) / nn_, (W * sy).sum(1) / nn_
            cdx, cdy = (W * dx).sum(1) / nn_, (W * dy).sum(1) / nn_
            ax, ay = sx - csx[:, None], sy - csy[:, None]
            bx, by = dx - cdx[:, None], dy - cdy[:, None]
            th = sm.arctan2((W * (ax * by - ay * bx)).sum(1), (W * (ax * bx + ay * by)).sum(1))
            cth, sth = sm.cos(th), sm.sin(th)
            tx = cdx - (cth * csx - sth * csy)
            ty = cdy - (sth * csx + cth * csy)
            x, y = T[rr, 0], T[rr, 1]
            T[rr, 0], T[rr, 1] = cth * x - sth * y + tx, sth * x + cth * y + ty
            T[rr, 2] = sm.arctan2(sm.sin(T[rr, 2] + th), sm.cos(T[rr, 2] + th))
            conv = (np.hypot(tx, ty) < cfg.convergence_m) & (np.abs(th) < cfg.convergence_rad)
            running[rr[conv]] = False
        ok = ~failed
        return T, ok


def trimmed(d: NDArray[np.float64], valid: NDArray[np.bool_], keep: NDArray[np.int64], trim: NDArray[np.bool_],
            kernel: str = "compiled") -> NDArray[np.bool_]:
    """Per row of ``d (K, N)``: the ``keep`` smallest valid distances where ``trim`` (ties to the lower
    index), else every valid one. ``'compiled'``: a selection per row
    (:func:`localizers.icp.nn_kernel.trim_rows`); ``'numpy'``: ranks from a stable sort (the reference)."""
    if kernel == "compiled":
        from localizers.icp.nn_kernel import trim_rows

        return trim_rows(d, valid, keep, trim)
    order = np.argsort(d, axis=1, kind="stable")
    rank = np.empty_like(order)
    np.put_along_axis(rank, order, np.arange(d.shape[1])[None, :].repeat(len(d), 0), axis=1)
    return np.where(trim[:, None], valid & (rank < keep[:, None]), valid)


def supports(cfg: "EKFConfig") -> bool:
    """Whether :func:`run_batch` implements ``cfg`` (else the windows run one by one)."""
    return cfg.motion_model == "velocity" and cfg.icp.engine == "p2p"


def run_batch(cfg: "EKFConfig", inputs: BackEndInputs, windows: list["Window"],
              init_sigma: list[NDArray[np.float64]] | None = None) -> list[BackEndResult]:
    """Filter every window (frames ``[start, stop)`` from its start pose) together.

    ``init_sigma``: per window the initial pose sigmas (m, m, rad); default ``cfg.init_sigma``
    plus ``|cfg.init_perturbation|``, as :class:`EKFLocalizer` does."""
    from scipy.stats import chi2

    seq, clouds = inputs.seq, inputs.clouds
    if clouds is None or inputs.map_points_world is None:
        raise ValueError(f"{seq.meta.name}: the EKF needs a front end's clouds and a prior map")
    if seq.odom is None:
        raise MissingInput(f"{seq.meta.name}: EKF prediction needs wheel odometry")
    if not supports(cfg):
        raise ValueError("run_batch supports motion_model 'velocity' with the p2p ICP engine only")
    icp = BatchPointToPoint(cfg.icp, inputs.map_points_world)
    gate = float(chi2.ppf(cfg.gate_probability, 3))
    R = np.diag(np.square(cfg.r_sigma))
    K = len(windows)
    start = np.array([w.start for w in windows])
    stop = np.array([w.stop for w in windows])
    X = np.zeros((K, 5))
    P = np.zeros((K, 5, 5))
    last_ok = np.zeros(K)
    out_poses = [np.zeros((w.stop - w.start, 3)) for w in windows]
    out_lost = [np.zeros(w.stop - w.start, bool) for w in windows]
    counts = _Counts(K)
    fail_n = np.zeros(K)
    t = np.asarray(seq.t, float)
    odom = np.asarray(seq.odom, float)
    yaw_rate = yaw_rates(seq, cfg.yaw_rate_source)
    t_icp = t_ekf = 0.0
    for i in range(int(start.min()), int(stop.max())):
        t0 = time.perf_counter()
        new = np.flatnonzero(start == i)
        for k in new:
            X[k] = [*(np.asarray(windows[k].T_world_start, float) + cfg.init_perturbation), 0.0, 1.0]
            sig = init_sigma[k] if init_sigma is not None else np.asarray(cfg.init_sigma) + np.abs(cfg.init_perturbation)
            P[k] = np.diag([*np.square(sig), 1e-4, 1e-4])
            last_ok[k] = t[i]
        act = np.flatnonzero((start <= i) & (i < stop))
        if len(act) == 0:
            continue
        pred = act[start[act] < i]
        if len(pred):  # prediction, exactly _EKF.predict_x and filterpy's P = F P F^T + Q
            _predict(X, P, pred, float(odom[i, 0]), float(yaw_rate[i]),
                     float(t[i] - t[i - 1]), cfg)
        t1 = time.perf_counter()
        T_icp, ok = icp.align_batch(clouds[i], X[act, :3])
        t2 = time.perf_counter()
        fail_n[act[~ok]] += 1
        a = _update(X, P, act[ok], T_icp[ok], R, gate, counts)
        last_ok[a] = t[i]
        P[act] = 0.5 * (P[act] + np.transpose(P[act], (0, 2, 1)))
        for k in act:
            j = i - start[k]
            out_poses[k][j] = X[k, :3]
            out_lost[k][j] = t[i] - last_ok[k] > cfg.lost_after_s
        t_ekf += (t1 - t0) + (time.perf_counter() - t2)
        t_icp += t2 - t1
    frames = float(sum(stop - start))
    timing = {"icp_ms_per_frame": 1e3 * t_icp / frames, "ekf_ms_per_frame": 1e3 * t_ekf / frames}
    return [BackEndResult("ekf[p2p]", t[w.start:w.stop], out_poses[k], out_lost[k],
                          {**counts.metrics(k, fail_n[k] / (w.stop - w.start)), **timing},
                          {"bias_gyro": float(X[k, 3]), "wheel_scale": float(X[k, 4])})
            for k, w in enumerate(windows)]


class _Counts:
    """Per window: ICP results tried against the gate, their NIS sum, and how many were gated."""

    def __init__(self, K: int) -> None:
        self.nis_sum, self.tried, self.gated = np.zeros(K), np.zeros(K), np.zeros(K)

    def metrics(self, k: int, icp_fail_share: float) -> dict[str, float]:
        return {"gated_share": float(self.gated[k] / self.tried[k]) if self.tried[k] else float("nan"),
                "icp_fail_share": float(icp_fail_share),
                "nis_mean": float(self.nis_sum[k] / self.tried[k]) if self.tried[k] else float("nan")}


def _predict(X: NDArray[np.float64], P: NDArray[np.float64], pred: NDArray[np.intp], v: float, w: float, dt: float,
             cfg: "EKFConfig") -> None:
    """The wheel model's prediction of the filters ``pred`` in place: speed ``v`` (m/s), yaw rate
    ``w`` (rad/s) over ``dt`` s (``_EKF.predict_x`` and filterpy's ``P = F P F^T + Q``)."""
    yaw, bg, k_ = X[pred, 2], X[pred, 3], X[pred, 4]
    wc = w - bg
    mid = yaw + 0.5 * wc * dt
    cm, sn = sm.cos(mid), sm.sin(mid)
    F = np.broadcast_to(np.eye(5), (len(pred), 5, 5)).copy()
    F[:, 0, 2] = -k_ * v * dt * sn
    F[:, 1, 2] = k_ * v * dt * cm
    F[:, 0, 3] = 0.5 * k_ * v * dt * dt * sn
    F[:, 1, 3] = -0.5 * k_ * v * dt * dt * cm
    F[:, 0, 4] = v * dt * cm
    F[:, 1, 4] = v * dt * sn
    F[:, 2, 3] = -dt
    Qd = np.asarray(cfg.q_diag_per_s) * dt
    if cfg.q_motion != (0.0, 0.0):
        Qd = Qd.copy()
        Qd[:2] += (cfg.q_motion[0] * abs(v) * dt) ** 2
        Qd[2] += (cfg.q_motion[1] * abs(w) * dt) ** 2
    X[pred, 0] += k_ * v * dt * cm
    X[pred, 1] += k_ * v * dt * sn
    X[pred, 2] = wrap_angle(yaw + wc * dt)
    P[pred] = np.einsum("kij,kjl,kml->kim", F, P[pred], F) + np.diag(Qd)


def _update(X: NDArray[np.float64], P: NDArray[np.float64], u: NDArray[np.intp], T_icp: NDArray[np.float64],
            R: NDArray[np.float64], gate: float, counts: _Counts) -> NDArray[np.intp]:
    """The ICP update of the filters ``u`` (their matches ``T_icp``, world frame) in place, each
    behind the chi-square ``gate`` (Joseph form, as filterpy's ``update``). Returns the filters updated."""
    if not len(u):
        return u
    y = T_icp - X[u, :3]
    y[:, 2] = wrap_angle(y[:, 2])
    SI = np.linalg.inv(P[u, :3, :3] + R)
    d2 = np.einsum("ki,kij,kj->k", y, SI, y)
    counts.tried[u] += 1
    counts.nis_sum[u] += d2
    acc = d2 <= gate
    counts.gated[u[~acc]] += 1
    a = u[acc]
    if len(a):
        Pa = P[a]
        Kg = np.einsum("kij,kjl->kil", Pa[:, :, :3], SI[acc])  # P H^T S^-1, (k, 5, 3)
        X[a] += np.einsum("kij,kj->ki", Kg, y[acc])
        X[a, 2] = wrap_angle(X[a, 2])
        IKH = np.broadcast_to(np.eye(5), (len(a), 5, 5)).copy()
        IKH[:, :, :3] -= Kg
        P[a] = np.einsum("kij,kjl,kml->kim", IKH, Pa, IKH) + np.einsum("kij,jl,kml->kim", Kg, R, Kg)
    return a


def filter_frames_per_s(windows: list["Window"], wall_s: float) -> float:
    """Filter-frames per second of wall time (the throughput figure of ``scripts/bench_backends.py``)."""
    return float(sum(w.stop - w.start for w in windows)) / max(wall_s, 1e-12)


__all__ = ["BatchPointToPoint", "filter_frames_per_s", "run_batch", "supports", "trimmed"]
