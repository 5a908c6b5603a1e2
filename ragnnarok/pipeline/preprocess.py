"""Merge radars into the base frame, remove near-range detections, split static/dynamic.

Sign convention (TI, and the simulator): ``v_radial > 0`` when the range grows. For a
static point at unit direction ``u`` from the sensor (radar frame) and sensor velocity
``v_s`` (radar frame), the range rate is ``-u . v_s``: the paper's
``v_hat = <-q/|q|, v_ego>``. For an off-centre sensor, ``v_s = v_base + omega x r_s``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ragnnarok.data.sequence import Frame
from ragnnarok.geometry import transform_points


def sensor_velocity_radar(T_base_radar: NDArray[np.float64], v: float, omega: float) -> NDArray[np.float64]:
    """Velocity (m/s) of a sensor mounted at ``T_base_radar``, expressed in the radar frame."""
    x, y, yaw = T_base_radar
    vb = np.array([v - omega * y, omega * x])  # v_base + omega x r_s, base frame
    c, s = np.cos(yaw), np.sin(yaw)
    return np.array([c * vb[0] + s * vb[1], -s * vb[0] + c * vb[1]])


def predicted_static_velocity(points_radar: NDArray[np.floating], v_sensor_radar: NDArray[np.float64]) -> NDArray[np.float64]:
    """Radial velocity a static point at ``points_radar[:, :2]`` would show (positive receding)."""
    p = np.asarray(points_radar[:, :2], dtype=float)
    r = np.maximum(np.hypot(p[:, 0], p[:, 1]), 1e-9)
    return -(p[:, 0] * v_sensor_radar[0] + p[:, 1] * v_sensor_radar[1]) / r


@dataclass(frozen=True)
class Preprocessed:
    """One frame's merged detections in the base frame.

    ``points_base``: ``(N, 4)`` ``[x, y, v_radial, snr]`` of all detections (both radars);
    ``keep_range``: beyond the minimum range; ``static``: passes the static-velocity test
    (only meaningful where ``keep_range``); ``labels``: truth labels (UNKNOWN = -1 where none).
    """

    points_base: NDArray[np.float64]
    keep_range: NDArray[np.bool_]
    static: NDArray[np.bool_]
    labels: NDArray[np.int8]


def preprocess(frame: Frame, v: float, omega: float, min_range_m: float, velocity_threshold_mps: float,
               velocity_test: str = "abs") -> Preprocessed:
    """Merge both radars into the base frame, then range-gate and velocity-split.

    ``velocity_test='abs'`` (paper): static when ``|v - v_hat| <= threshold``;
    ``'squared'`` (authors' code): static when ``(v - v_hat)^2 < threshold``.
    The range gate uses each detection's range from its own radar.
    """
    pts, keep, static, labels = [], [], [], []
    for r in frame.radars.values():
        det = np.asarray(r.points_radar, dtype=float)
        if len(det) == 0:
            continue
        bad = ~np.isfinite(det[:, :4]).all(1)
        rng = np.hypot(det[:, 0], det[:, 1])
        vs = sensor_velocity_radar(r.T_base_radar, v, omega)
        dv = det[:, 3] - predicted_static_velocity(det, vs)
        if velocity_test == "abs":
            st = np.abs(dv) <= velocity_threshold_mps
        elif velocity_test == "squared":
            st = dv**2 < velocity_threshold_mps
        else:
            raise ValueError(f"velocity_test must be 'abs' or 'squared', not {velocity_test!r}")
        b = transform_points(r.T_base_radar, det[:, :2])
        pts.append(np.column_stack([b, det[:, 3], det[:, 4]]))
        keep.append((rng >= min_range_m) & ~bad)
        static.append(st & ~bad)
        labels.append(r.labels if r.labels is not None else np.full(len(det), -1, np.int8))
    if not pts:
        return Preprocessed(np.zeros((0, 4)), np.zeros(0, bool), np.zeros(0, bool), np.zeros(0, np.int8))
    P = np.concatenate(pts)
    P[~np.isfinite(P)] = 0.0
    return Preprocessed(P, np.concatenate(keep), np.concatenate(static), np.concatenate(labels).astype(np.int8))
