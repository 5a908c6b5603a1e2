"""What an IMU alone tells about a recording: rest, gyro bias, attitude, and a velocity reference.

Radar + IMU recordings (handheld rigs, drones) carry no ground truth. For one that starts and
ends at rest, the IMU integrated over the motion between the two rests is a reference for the
radar's ego-velocity that shares nothing with the radar (ekf_rio's evaluation idea, REVE):

- :func:`stationary_frames`: per frame, whether the IMU says the platform stands still (every
  gyro sample's norm below ``gyro_max_radps`` and each accelerometer axis' standard deviation
  below ``accel_std_max_mps2``);
- :func:`gyro_bias`: the mean gyro over the stationary frames given (rad/s, body frame);
- :func:`integrate_attitude`: ``R_world_body`` per IMU sample, the bias-corrected gyro
  integrated (trapezoid, rotation vectors) from the attitude gravity gives at the first rest
  (yaw 0; ``z`` up in the world);
- :func:`imu_velocity_reference`: strapdown integration of the accelerometer with that attitude
  over the one motion segment (from the end of the first rest of at least ``min_rest_s`` to the
  start of the last one), velocity 0 at both ends: the integration's drift removed as a linear
  trend in time (the residual velocity at the second rest spread over the segment).

Frames: body = the IMU's frame (the rio calibration's ``b``), world = gravity-aligned, ``z`` up,
yaw 0 at the start. Units: s, m/s, rad/s, m/s^2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ragnnarok import stable_math as sm

#: Standard gravity (m/s^2); the measured magnitude at rest is used where there is a rest.
GRAVITY = 9.80665


def _rotvec_to_matrix(w: NDArray[np.float64]) -> NDArray[np.float64]:
    th = float(np.linalg.norm(w))
    K = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
    if th < 1e-12:
        return np.eye(3) + K
    return np.eye(3) + sm.sin(th) / th * K + (1 - sm.cos(th)) / th ** 2 * (K @ K)


def stationary_frames(seq, gyro_max_radps: float = 0.05, accel_std_max_mps2: float = 0.1) -> NDArray[np.bool_]:
    """Per frame: the IMU says the platform is at rest (a frame without IMU samples takes its
    predecessor's answer; the first frame's, if it has none, is the next one's)."""
    out = np.zeros(seq.n_frames, bool)
    has = np.zeros(seq.n_frames, bool)
    offs = seq.imu.offsets
    vals = seq.imu.values
    for k in range(seq.n_frames):
        im = vals[offs[k]:offs[k + 1]]
        if len(im) >= 2:
            has[k] = True
            out[k] = bool(np.linalg.norm(im[:, 1:4], axis=1).max() < gyro_max_radps
                          and im[:, 4:7].std(0).max() < accel_std_max_mps2)
    if not has.any():
        return out
    first = int(np.argmax(has))
    out[:first] = out[first]
    for k in range(first + 1, seq.n_frames):
        if not has[k]:
            out[k] = out[k - 1]
    return out


def rest_runs(rest: NDArray[np.bool_], t: NDArray[np.float64], min_rest_s: float) -> list[tuple[int, int]]:
    """The runs ``(first, last)`` (frame indices, inclusive) of ``rest`` lasting at least ``min_rest_s``."""
    runs, k = [], 0
    n = len(rest)
    while k < n:
        if rest[k]:
            j = k
            while j + 1 < n and rest[j + 1]:
                j += 1
            if t[j] - t[k] >= min_rest_s:
                runs.append((k, j))
            k = j + 1
        else:
            k += 1
    return runs


def gyro_bias(seq, frames: NDArray[np.bool_]) -> NDArray[np.float64]:
    """The mean gyro (rad/s, body frame) over the IMU samples of the frames marked in ``frames``."""
    offs, vals = seq.imu.offsets, seq.imu.values
    rows = [vals[offs[k]:offs[k + 1], 1:4] for k in np.flatnonzero(frames)]
    rows = [r for r in rows if len(r)]
    if not rows:
        return np.zeros(3)
    return np.concatenate(rows).mean(0)


def gravity_attitude(accel_mean: NDArray[np.float64]) -> NDArray[np.float64]:
    """``R_world_body`` (yaw 0) that turns the mean specific force at rest into ``+z`` (world up)."""
    z = np.asarray(accel_mean, float) / np.linalg.norm(accel_mean)
    ax = np.cross(z, [0.0, 0.0, 1.0])
    s, c = float(np.linalg.norm(ax)), float(z[2])
    if s < 1e-12:
        return np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    return _rotvec_to_matrix(ax / s * sm.arctan2(s, c))


def integrate_attitude(t_imu: NDArray[np.float64], gyro: NDArray[np.float64], bias: NDArray[np.float64],
                       R0: NDArray[np.float64]) -> NDArray[np.float64]:
    """``R_world_body (K, 3, 3)`` per IMU sample from ``R0`` at the first: the bias-corrected gyro
    integrated with the trapezoid rule, one rotation vector per sample interval."""
    R = np.empty((len(t_imu), 3, 3))
    R[0] = R0
    w = np.asarray(gyro, float) - np.asarray(bias, float)
    dt = np.diff(t_imu)
    for k in range(1, len(t_imu)):
        R[k] = R[k - 1] @ _rotvec_to_matrix(0.5 * (w[k] + w[k - 1]) * dt[k - 1])
    return R


def heading(R_world_body: NDArray[np.float64]) -> NDArray[np.float64]:
    """The yaw (rad) of the body's x axis projected onto the world's x-y plane."""
    R = np.asarray(R_world_body, float)
    return sm.arctan2(R[..., 1, 0], R[..., 0, 0])


@dataclass(frozen=True)
class ImuReference:
    """The IMU's reference for one recording (:func:`imu_velocity_reference`).

    ``v_world (F, 3)``: the platform's velocity per radar frame (m/s, world frame; 0 outside the
    motion segment); ``R_world_body (F, 3, 3)``: the attitude at each frame; ``moving (F,)``: the
    frames inside the motion segment; ``segment``: its first and last frame; ``bias (3,)``: the
    gyro bias (rad/s) from the first rest; ``drift_mps (3,)``: the velocity the integration
    reached at the second rest (removed as a linear trend); ``gravity``: the magnitude measured at
    the first rest (m/s^2)."""

    t: NDArray[np.float64]
    v_world: NDArray[np.float64]
    R_world_body: NDArray[np.float64]
    moving: NDArray[np.bool_]
    segment: tuple[int, int]
    bias: NDArray[np.float64]
    drift_mps: NDArray[np.float64]
    gravity: float

    def v_body(self) -> NDArray[np.float64]:
        """The velocity per frame in the body frame (m/s)."""
        return np.einsum("nji,nj->ni", self.R_world_body, self.v_world)


def zero_doppler_frames(seq, mps: float = 0.05) -> NDArray[np.bool_]:
    """Per frame: the median ``|v_r|`` of all its radar detections is below ``mps`` (a radar that
    sees the world standing still: a translational rest, whatever the rig's rotation). Frames
    without detections take their predecessor's answer."""
    out = np.zeros(seq.n_frames, bool)
    for k in range(seq.n_frames):
        vr = np.concatenate([np.asarray(r.detections[k], float)[:, 3] for r in seq.radars.values()]) \
            if seq.radars else np.zeros(0)
        out[k] = bool(np.median(np.abs(vr)) < mps) if len(vr) else (out[k - 1] if k else False)
    return out


def imu_velocity_reference(seq, rest: str = "imu", min_rest_s: float = 0.5, gyro_max_radps: float = 0.05,
                           accel_std_max_mps2: float = 0.1, segment: tuple[int, int] | None = None) -> ImuReference:
    """The IMU-integrated velocity of a recording that starts and ends at rest (module docstring).

    ``rest``: which frames bound the motion segment: ``'imu'`` (:func:`stationary_frames`, the
    IMU alone) or ``'zero_doppler'`` (:func:`zero_doppler_frames`: translational rest as the radar
    sees it, which a gyro-based detector misses while a hand turns the rig in place). The gyro
    bias and gravity always come from the IMU's own first rest. ``segment``: the motion segment's
    first and last frame, given explicitly. Raises ``ValueError`` naming what is missing: IMU
    samples, or two rests of ``min_rest_s``."""
    if rest not in ("imu", "zero_doppler"):
        raise ValueError(f"rest must be 'imu' or 'zero_doppler', not {rest!r}")
    vals = seq.imu.values
    name = getattr(seq.meta, "name", "sequence")
    if len(vals) < 10:
        raise ValueError(f"{name}: an IMU velocity reference needs IMU samples")
    t = np.asarray(seq.t, float)
    still = stationary_frames(seq, gyro_max_radps, accel_std_max_mps2)
    runs = rest_runs(still, t, min_rest_s)
    if len(runs) < 2:
        raise ValueError(f"{name}: an IMU velocity reference needs a rest of at least {min_rest_s} s at the start "
                         f"and at the end (found {len(runs)})")
    first = runs[0]  # the IMU's first rest: the gyro bias and gravity
    if rest == "zero_doppler":
        runs = rest_runs(zero_doppler_frames(seq), t, min_rest_s)
        if len(runs) < 2:
            raise ValueError(f"{name}: no zero-Doppler rest of at least {min_rest_s} s at the start and the end")
    k0, k1 = runs[0][1], runs[-1][0]  # the motion segment: from the end of the first rest to the start of the last
    if segment is not None:
        k0, k1 = int(segment[0]), int(segment[1])
        if not 0 <= k0 < k1 < len(t):
            raise ValueError(f"{name}: segment {segment} is not inside the {len(t)} frames")
    order = np.argsort(vals[:, 0], kind="stable")
    imu = vals[order]
    ti, w, f = imu[:, 0], imu[:, 1:4], imu[:, 4:7]
    at_rest0 = (ti > t[first[0]] - (t[1] - t[0])) & (ti <= t[first[1]])
    bias = w[at_rest0].mean(0)
    f0 = f[at_rest0].mean(0)
    g = float(np.linalg.norm(f0))
    R = integrate_attitude(ti, w, bias, gravity_attitude(f0))
    a_world = np.einsum("nij,nj->ni", R, f) - np.array([0.0, 0.0, g])
    seg = (ti > t[k0]) & (ti <= t[k1])
    dt = np.diff(ti, prepend=ti[0])
    inc = 0.5 * (a_world + np.roll(a_world, 1, axis=0)) * dt[:, None]
    inc[~seg] = 0.0
    v = np.cumsum(inc, axis=0)
    v[~seg] = 0.0
    idx = np.flatnonzero(seg)
    drift = v[idx[-1]].copy() if len(idx) else np.zeros(3)
    if len(idx):
        v[seg] -= np.outer((ti[seg] - t[k0]) / (t[k1] - t[k0]), drift)
    vf = np.column_stack([np.interp(t, ti, v[:, j]) for j in range(3)])
    moving = np.zeros(len(t), bool)
    moving[k0 + 1:k1 + 1] = True
    vf[~moving] = 0.0
    # the attitude at each frame: the last IMU sample at or before it
    j = np.clip(np.searchsorted(ti, t, side="right") - 1, 0, len(ti) - 1)
    return ImuReference(t, vf, R[j], moving, (int(k0), int(k1)), bias, drift, g)


def velocity_errors(v_body_est: NDArray[np.floating], ref: ImuReference, frames: NDArray[np.bool_] | None = None,
                    min_speed_mps: float = 0.2) -> dict[str, float]:
    """An ego-velocity estimate (m/s, body frame, NaN where none) against the IMU reference over
    its moving frames (or ``frames``), in the world's horizontal plane: the median and 90th
    percentile of the horizontal vector error and of the speed error (m/s), the share of frames
    with an estimate; over the frames where the reference moves at ``min_speed_mps`` or more (a
    direction is defined there): the median direction error (deg) and the frames whose estimate
    points backwards (more than 90 deg off: a negative forward speed)."""
    v = np.asarray(v_body_est, float)
    m = ref.moving if frames is None else np.asarray(frames, bool)
    est_w = np.einsum("nij,nj->ni", ref.R_world_body, np.nan_to_num(v))
    ok = m & np.isfinite(v).all(1)
    if not ok.any():
        return {"fitted_share": 0.0}
    e, r = est_w[ok, :2], ref.v_world[ok, :2]
    vec = np.linalg.norm(e - r, axis=1)
    sp = np.abs(np.linalg.norm(e, axis=1) - np.linalg.norm(r, axis=1))
    fast = np.linalg.norm(r, axis=1) >= min_speed_mps
    ang = np.abs(sm.angle(np.exp(1j * (sm.arctan2(e[fast, 1], e[fast, 0]) - sm.arctan2(r[fast, 1], r[fast, 0])))))
    return {"velocity_error_mps_median": float(np.median(vec)), "velocity_error_mps_p90": float(np.percentile(vec, 90)),
            "speed_error_mps_median": float(np.median(sp)), "speed_error_mps_p90": float(np.percentile(sp, 90)),
            "direction_error_deg_median": float(np.degrees(np.median(ang))) if len(ang) else float("nan"),
            "backwards_frames": float((ang > np.pi / 2).sum()), "direction_frames": float(fast.sum()),
            "fitted_share": float(ok.sum() / max(m.sum(), 1)), "frames": float(m.sum())}


def tilt_tracker(t_imu: NDArray[np.float64], gyro: NDArray[np.float64], accel: NDArray[np.float64],
                 bias_at: NDArray[np.bool_], gain: float = 0.01, accel_window_mps2: float = 0.5,
                 ) -> NDArray[np.float64]:
    """A causal attitude ``R_world_body (K, 3, 3)`` per IMU sample for a radar-inertial filter: the
    gyro integrated minus a running bias (the mean gyro of the samples marked ``bias_at`` so far:
    the platform at rest), pulled towards gravity by ``gain`` per sample wherever the specific
    force's magnitude is within ``accel_window_mps2`` of the first sample's (a complementary
    filter: roll and pitch drift-free, the heading the gyro's). Only its tilt is meant to be used
    (:func:`level`); the heading is the filter's own."""
    n = len(t_imu)
    R = np.empty((n, 3, 3))
    if not n:
        return R
    g0 = float(np.linalg.norm(accel[0]))
    R[0] = gravity_attitude(accel[0])
    bsum, bn = np.zeros(3), 0
    ez = np.array([0.0, 0.0, 1.0])
    for k in range(1, n):
        if bias_at[k - 1]:
            bsum += gyro[k - 1]
            bn += 1
        b = bsum / bn if bn else np.zeros(3)
        Rk = R[k - 1] @ _rotvec_to_matrix((0.5 * (gyro[k] + gyro[k - 1]) - b) * (t_imu[k] - t_imu[k - 1]))
        fn = float(np.linalg.norm(accel[k]))
        if abs(fn - g0) < accel_window_mps2:
            u = Rk @ (accel[k] / fn)
            axis = np.cross(u, ez)
            s = float(np.linalg.norm(axis))
            if s > 1e-12:
                Rk = _rotvec_to_matrix(axis / s * gain * sm.arcsin(min(s, 1.0))) @ Rk
        R[k] = Rk
    return R


def level(R_world_body: NDArray[np.float64]) -> NDArray[np.float64]:
    """The tilt of an attitude: ``Rz(-heading) @ R_world_body``, from the body frame into the level
    frame that turns with the body's heading (``x`` its heading, ``z`` up)."""
    R = np.asarray(R_world_body, float)
    h = heading(R)
    c, s = sm.cos(h), sm.sin(h)
    Rz_inv = np.zeros(R.shape)
    Rz_inv[..., 0, 0], Rz_inv[..., 0, 1], Rz_inv[..., 1, 0], Rz_inv[..., 1, 1] = c, s, -s, c
    Rz_inv[..., 2, 2] = 1.0
    return Rz_inv @ R
