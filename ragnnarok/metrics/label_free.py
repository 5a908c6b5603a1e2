"""Metrics that need no ground truth: what a recording without lidar, truth or labels still tells.

Registered with :mod:`ragnnarok.metrics` (``needs_truth=False``), so they run on every sequence,
simulated or real:

- ``cloud`` (point clouds): points per frame, the share of empty frames, and the output points
  per radar detection;
- ``doppler`` (point clouds, filtering front ends): how well the kept detections agree with the
  platform's motion as the **IMU** measures it, a criterion no front end uses: the IMU-integrated
  velocity between the recording's two rests (:func:`ragnnarok.inertial.imu_velocity_reference`)
  predicts every static reflector's radial velocity; a detection within :data:`IMU_CONSISTENT_MPS`
  of it is consistent. Reported for the rest frames and the moving frames apart (at rest every
  static return reads 0 and any front end scores near 1), and beside the score of a trivial
  Doppler gate (keep what is within :data:`DOPPLER_THRESHOLD` of the frame's own RANSAC fit) on
  the same frames, so that a front end that only gates on Doppler is seen as such. Also: the share
  of detections kept at rest and while moving, and the moving frames with no output. It is blind
  to specular multipath (the mirror image of a static reflector is static too) and not computed
  where the recording has no IMU reference (no IMU, or no rest at both ends) or where detections
  carry truth labels (docs/decisions/0014-label-free-metrics.md);
- ``occupancy`` (maps): occupied and known cells, and the mean binary entropy of the known cells
  (bits; a sharp map is near 0, a smeared or contradictory one higher);
- ``motion`` (trajectories): path length, the largest step between frames and the steps longer
  than :data:`JUMP_M` (a localizer that jumps has lost and re-found itself), and the end pose's
  distance and heading from the start pose (for a recording that starts and ends at the same
  place: the loop-closure error, also as % of the path length, as radar-inertial odometry papers
  report it).

Units: m, m/s, bits.
"""

from __future__ import annotations

import numpy as np

from ragnnarok.metrics import MapInputs, MetricKind, PointCloudInputs, TrajectoryInputs, register_metric

#: A step between consecutive frames longer than this (m) is a jump (a robot at 1 m/s moves 5 cm a frame).
JUMP_M = 0.5
def _defined(values: dict[str, float]) -> dict[str, float]:
    """``values`` without the ones that could not be computed (NaN): a metric's values are finite."""
    return {k: v for k, v in values.items() if np.isfinite(v)}


#: The trivial Doppler gate's threshold (m/s) around the frame's own RANSAC ego-velocity.
DOPPLER_THRESHOLD = 0.15
#: A detection is consistent with the IMU's velocity when its Doppler is within this (m/s) of the
#: prediction: about twice the IMU reference's own median velocity error on the TI bag (decision 0021).
IMU_CONSISTENT_MPS = 0.25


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
    return _defined({"points_mean": float(n[ev].mean()), "empty_share": float((n[ev] == 0).mean()),
                     "points_per_detection": float(n[ev].sum() / det[ev].sum()) if det[ev].sum() > 0 else float("nan")})


def imu_predicted_radial(seq, ref) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per merged detection of every frame (the order of ``Frame.radar_points_base``): its measured
    radial velocity, the one a static reflector would show under the IMU reference's motion (m/s;
    :func:`ragnnarok.ego_velocity.static_radial`, the IMU's body frame being the base frame, each
    radar's lever arm turning with the frame's mean gyro), and the frame index."""
    from ragnnarok.ego_velocity import static_radial

    v_body = ref.v_body()
    measured, pred, frames = [], [], []
    for k, fr in enumerate(seq):
        omega = np.mean(fr.imu[:, 1:4], axis=0) if len(fr.imu) else np.zeros(3)
        for r in fr.radars.values():
            if not len(r.points_radar):
                continue
            measured.append(np.asarray(r.points_radar, float)[:, 3])
            pred.append(static_radial(r, v_body[k], omega))
            frames.append(np.full(len(r.points_radar), k))
    cat = (lambda xs, d: np.concatenate(xs) if xs else np.zeros(0, d))
    return cat(measured, float), cat(pred, float), cat(frames, int)


def trivial_gate(seq, threshold: float = DOPPLER_THRESHOLD) -> np.ndarray:
    """Per merged detection: kept by a trivial Doppler gate, within ``threshold`` of the frame's own
    3D RANSAC ego-velocity (:func:`ragnnarok.ego_velocity.frame_ego_velocity`)."""
    from ragnnarok.ego_velocity import frame_ego_velocity

    out = []
    for fr in seq:
        n = sum(len(r.points_radar) for r in fr.radars.values())
        fit = frame_ego_velocity(fr, threshold) if n else None
        out.append(fit.inliers if fit is not None and len(fit.inliers) == n else np.zeros(n, bool))
    return np.concatenate(out) if out else np.zeros(0, bool)


def _labelled(seq) -> bool:
    """Whether the detections carry truth labels (simulated data): there the labelled metrics (ghosts
    removed, detection precision) measure removal directly, and this proxy is not computed."""
    return any(r.labels is not None and bool((np.asarray(r.labels) >= 0).any()) for r in seq.radars.values())


def _imu_reference(seq):
    from ragnnarok.inertial import imu_velocity_reference

    if not len(seq.imu.values):
        return None
    try:
        return imu_velocity_reference(seq, rest="zero_doppler")
    except ValueError:
        return None


@register_metric("doppler", MetricKind.POINTCLOUD, needs_truth=False,
                 description="kept detections' agreement with the IMU's motion, rest and moving apart, beside a trivial gate")
def doppler(inputs: PointCloudInputs) -> dict[str, float]:
    """For front ends that keep or drop detections, on a recording with an IMU reference (module
    docstring): per phase (``rest``, ``moving``) the IMU-consistent share of all detections and of
    the kept ones, the share of detections kept, and the trivial gate's consistent share of its kept
    ones; the moving frames with no output. Nothing for front ends that synthesise points."""
    run, seq = inputs.run, inputs.seq
    if run.keep is None or not seq.radars or _labelled(seq):
        return {}
    ref = _imu_reference(seq)
    if ref is None:
        return {}
    keep = np.asarray(run.keep, bool)
    vr, pred, frames = imu_predicted_radial(seq, ref)
    if len(keep) != len(pred):
        return {}
    consistent = np.abs(vr - pred) <= IMU_CONSISTENT_MPS
    gate = trivial_gate(seq)
    ev = run.evaluated_mask()[frames]
    share = (lambda x: float(x.mean()) if len(x) else float("nan"))
    out: dict[str, float] = {}
    for phase, m in (("rest", ~ref.moving[frames] & ev), ("moving", ref.moving[frames] & ev)):
        c, k, g = consistent[m], keep[m], gate[m]
        out[f"consistent_share_in_{phase}"] = share(c)
        out[f"consistent_share_kept_{phase}"] = share(c[k])
        out[f"kept_share_{phase}"] = share(k)
        out[f"trivial_gate_consistent_share_kept_{phase}"] = share(c[g])
    n_out = run.clouds.counts()
    mov = ref.moving & run.evaluated_mask()
    out["empty_moving_frames_share"] = float((n_out[mov] == 0).mean()) if mov.any() else float("nan")
    return _defined(out)


@register_metric("occupancy", MetricKind.MAP, needs_truth=False,
                 description="occupied and known cells, mean entropy of the known cells (bits), occupied share of known")
def occupancy(inputs: MapInputs) -> dict[str, float]:
    """Occupied cells (p > 0.65), known cells (observed at least once), their mean binary entropy
    in bits, and the occupied share of the known cells (coverage-normalised: thin walls over much
    observed free space score low). Both follow coverage; compare front ends on maps built at
    equal poses over equal frames (the ``mapping`` back end with ``poses: rio``)."""
    m = inputs.map
    known = m.known()
    p = np.clip(m.probability()[known].astype(float), 1e-9, 1 - 1e-9)
    h = -(p * np.log2(p) + (1 - p) * np.log2(1 - p))
    occ = float(m.occupied().sum())
    return _defined({"occupied_cells": occ, "known_cells": float(known.sum()),
                     "entropy_mean_bits": float(h.mean()) if len(h) else float("nan"),
                     "occupied_share_of_known": occ / float(known.sum()) if known.any() else float("nan")})


@register_metric("motion", MetricKind.TRAJECTORY, needs_truth=False,
                 description="path length, largest step, jumps longer than 0.5 m, end pose's offset from the start")
def motion(inputs: TrajectoryInputs) -> dict[str, float]:
    """Path length (m), the largest step between consecutive frames (m), the number of steps
    longer than :data:`JUMP_M`, and the end pose's offset from the start (m, deg, % of the path):
    the loop-closure error where the recording starts and ends at the same place."""
    p = np.asarray(inputs.poses, float)
    if len(p) < 2:
        return {}
    step = np.hypot(*np.diff(p[:, :2], axis=0).T)
    length = float(step.sum())
    end_m = float(np.hypot(*(p[-1, :2] - p[0, :2])))
    end_deg = float(np.degrees(abs((p[-1, 2] - p[0, 2] + np.pi) % (2 * np.pi) - np.pi)))
    return _defined({"path_length_m": length, "max_step_m": float(step.max()), "jumps": float((step > JUMP_M).sum()),
                     "end_to_start_m": end_m, "end_to_start_deg": end_deg,
                     "end_to_start_pct": 100.0 * end_m / length if length > 0 else float("nan")})
