"""Metrics that need no ground truth: what a recording without lidar, truth or labels still tells.

Registered with :mod:`ragnnarok.metrics` (``needs_truth=False``), so they run on every sequence,
simulated or real:

- ``cloud`` (point clouds): points per frame, the share of empty frames, and the output points
  per radar detection;
- ``doppler`` (point clouds, filtering front ends): how well the kept detections agree with one
  rigid motion of the platform. Each frame's radar ego-motion is fitted by RANSAC over all its
  detections (:func:`ragnnarok.ego_velocity.frame_base_motion`, with the gyro where there is one);
  static reflectors fit it, moving people and clutter mostly do not. A remover of such detections
  keeps a higher share of Doppler-consistent detections than it was given, and removes more of
  the inconsistent ones than of the consistent ones: a signal that needs no labels. It is blind to
  specular multipath: the mirror image of a static reflector is static too, so its Doppler fits
  (docs/decisions/0014-label-free-metrics.md). Computed where the
  detections carry no truth labels;
- ``occupancy`` (maps): occupied and known cells, and the mean binary entropy of the known cells
  (bits; a sharp map is near 0, a smeared or contradictory one higher);
- ``motion`` (trajectories): path length, the largest step between frames and the steps longer
  than :data:`JUMP_M` (a localizer that jumps has lost and re-found itself).

Units: m, m/s, bits.
"""

from __future__ import annotations

import numpy as np

from ragnnarok.metrics import MapInputs, MetricKind, PointCloudInputs, TrajectoryInputs, register_metric

#: A step between consecutive frames longer than this (m) is a jump (a robot at 1 m/s moves 5 cm a frame).
JUMP_M = 0.5
#: A detection fits the frame's ego-motion when its Doppler residual is below this (m/s): the RANSAC threshold.
DOPPLER_THRESHOLD = 0.15


@register_metric("cloud", MetricKind.POINTCLOUD, needs_truth=False,
                 description="points per frame, empty-frame share, output points per radar detection")
def cloud(inputs: PointCloudInputs) -> dict[str, float]:
    """Points per evaluated frame (mean), the share of evaluated frames with none, and the output
    points per detection of every radar in those frames (1 for Naive; below 1 for a filter; above
    for a front end that accumulates frames or synthesises points)."""
    run, seq = inputs.run, inputs.seq
    n = run.clouds.counts().astype(float)
    ev = run.evaluated_mask()
    det = sum(r.detections.counts().astype(float) for r in seq.radars.values()) \
        if seq.radars else np.zeros(len(n))
    if not ev.any():
        return {}
    return {"points_mean": float(n[ev].mean()), "empty_share": float((n[ev] == 0).mean()),
            "points_per_detection": float(n[ev].sum() / det[ev].sum()) if det[ev].sum() > 0 else float("nan")}


def doppler_inliers(seq) -> tuple[np.ndarray, np.ndarray]:
    """Per merged detection of every frame (the order of ``Frame.radar_points_base``): whether it
    fits its frame's ego-motion, and whether the fit exists (enough detections agreed)."""
    from ragnnarok.ego_velocity import frame_base_motion

    inl, fitted = [], []
    for fr in seq:
        n = sum(len(r.points_radar) for r in fr.radars.values())
        fit = frame_base_motion(fr, use_gyro=True, threshold=DOPPLER_THRESHOLD) if n else None
        ok = fit is not None and fit.ok and len(fit.inliers) == n
        inl.append(fit.inliers if ok else np.zeros(n, bool))
        fitted.append(np.full(n, ok))
    cat = (lambda xs: np.concatenate(xs) if xs else np.zeros(0, bool))
    return cat(inl), cat(fitted)


def _labelled(seq) -> bool:
    """Whether the detections carry truth labels (simulated data): there the labelled metrics (ghosts
    removed, detection precision) measure removal directly, and this proxy (about 3 ms a frame) is
    not computed."""
    return any(r.labels is not None and bool((np.asarray(r.labels) >= 0).any()) for r in seq.radars.values())


@register_metric("doppler", MetricKind.POINTCLOUD, needs_truth=False,
                 description="kept detections' agreement with one rigid ego-motion (blind to specular ghosts)")
def doppler(inputs: PointCloudInputs) -> dict[str, float]:
    """For front ends that keep or drop detections: the Doppler-consistent share of all detections
    and of the kept ones, and the share of inconsistent and of consistent detections removed.
    Nothing for front ends that synthesise points (no per-detection decisions)."""
    run, seq = inputs.run, inputs.seq
    if run.keep is None or not seq.radars or _labelled(seq):
        return {}
    inl, fitted = doppler_inliers(seq)
    keep = np.asarray(run.keep, bool)
    if len(keep) != len(inl):
        return {}
    per_frame = sum(r.detections.counts() for r in seq.radars.values())
    frames = np.repeat(np.arange(seq.n_frames), per_frame)
    m = fitted & run.evaluated_mask()[frames]
    if not m.any():
        return {}
    i, k = inl[m], keep[m]
    share = (lambda x: float(x.mean()) if len(x) else float("nan"))
    return {"fitted_share": float(fitted.mean()) if len(fitted) else float("nan"),
            "consistent_share_in": share(i), "consistent_share_kept": share(i[k]),
            "inconsistent_removed": share(~k[~i]), "consistent_removed": share(~k[i])}


@register_metric("occupancy", MetricKind.MAP, needs_truth=False,
                 description="occupied and known cells, mean entropy of the known cells (bits)")
def occupancy(inputs: MapInputs) -> dict[str, float]:
    """Occupied cells (p > 0.65), known cells (observed at least once) and their mean binary
    entropy in bits."""
    m = inputs.map
    known = m.known()
    p = np.clip(m.probability()[known].astype(float), 1e-9, 1 - 1e-9)
    h = -(p * np.log2(p) + (1 - p) * np.log2(1 - p))
    return {"occupied_cells": float(m.occupied().sum()), "known_cells": float(known.sum()),
            "entropy_mean_bits": float(h.mean()) if len(h) else float("nan")}


@register_metric("motion", MetricKind.TRAJECTORY, needs_truth=False,
                 description="path length, largest step between frames, jumps longer than 0.5 m")
def motion(inputs: TrajectoryInputs) -> dict[str, float]:
    """Path length (m), the largest step between consecutive frames (m) and the number of steps
    longer than :data:`JUMP_M`."""
    p = np.asarray(inputs.poses, float)
    if len(p) < 2:
        return {}
    step = np.hypot(*np.diff(p[:, :2], axis=0).T)
    return {"path_length_m": float(step.sum()), "max_step_m": float(step.max()), "jumps": float((step > JUMP_M).sum())}
