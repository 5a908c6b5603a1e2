"""What a cell computes: point-cloud quality of a front end's run, and one back end's run scored.

Dispatch is on the back end's spec (:class:`~localizers.backends.registry.BackEndSpec`):
localizers run under their protocol, trajectories are scored against ground truth, built
maps are compared with the reference map, and every metric the spec ``reports`` must be in
the result (a renamed or missing metric fails the cell, it is never silently dropped).
Returns a :class:`~bench.records.CellResult` and the arrays to store beside it.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from bench.records import CellResult
from localizers.backends.base import BackEndInputs
from localizers.mapping.occupancy import OccupancyMap, compare_maps
from ragnnarok.data.sequence import Ragged, Sequence
from ragnnarok.frontends.run import FrontEndRun


class NotApplicable(Exception):
    """A cell that cannot be computed on this data (e.g. no ground truth); recorded as such, not failed."""


def pointcloud_cell(run: FrontEndRun, seq: Sequence) -> tuple[CellResult, dict[str, np.ndarray]]:
    """Table II against the lidar where there is one, and every registered point-cloud metric (only
    the label-free ones on a recording without lidar)."""
    from ragnnarok.eval.pointcloud import detection_counts, frame_metrics, summarise
    from ragnnarok.metrics import MetricKind, PointCloudInputs, compute_metrics

    has_truth = seq.lidar.values.shape[0] > 0
    extra = compute_metrics(MetricKind.POINTCLOUD, PointCloudInputs(run, seq), has_truth)
    lat = np.asarray(run.latency_s)
    timing = {"latency_median_ms": 1e3 * float(np.median(lat)) if len(lat) else float("nan"),
              "latency_p90_ms": 1e3 * float(np.percentile(lat, 90)) if len(lat) else float("nan")}
    if not has_truth:
        if not extra:
            raise NotApplicable("no lidar scans to score the clouds against, and no label-free metric applies")
        return CellResult(metrics={**extra, **timing}), {"n_points": run.clouds.counts(), "evaluated": run.evaluated_mask()}
    fm = frame_metrics(run, seq)
    dc = detection_counts(run, seq)
    metrics = {**summarise([fm]), **timing}
    counts = dict(dc.__dict__) if dc is not None else None
    if dc is not None:
        metrics.update(dc.summary())
    metrics.update(extra)
    arrays = {"n_points": fm.n_points, "chamfer": fm.chamfer, "hausdorff": fm.hausdorff, "evaluated": fm.mask()}
    return CellResult(metrics={k: float(v) for k, v in metrics.items()}, detection_counts=counts), arrays


def _map_arrays(m: OccupancyMap) -> dict[str, np.ndarray]:
    return {"map_log_odds": m.log_odds, "map_origin": np.asarray(m.origin, float), "map_resolution": np.array(m.resolution)}


def _trajectory(poses: np.ndarray, seq: Sequence) -> tuple[dict[str, float], dict[str, np.ndarray]]:
    """The paper's per-frame errors and their summary, plus the SLAM field's: ATE after a rigid
    alignment and the relative-relations error (1 m relations from the reference poses)."""
    from localizers.core.metrics import aligned_ate, per_frame_errors, relative_relations_error, summarise

    err = per_frame_errors(poses, seq.pose_gt)
    arrays = {f: getattr(err, f) for f in err.FIELDS}
    m = summarise(err).to_dict()
    m["ate_aligned_mean"] = float(aligned_ate(poses, seq.pose_gt).mean())
    m.update(relative_relations_error(poses, seq.pose_gt, 1.0))
    return m, arrays


def _registered_trajectory(poses: np.ndarray, seq: Sequence) -> dict[str, float]:
    from ragnnarok.metrics import MetricKind, TrajectoryInputs, compute_metrics

    return compute_metrics(MetricKind.TRAJECTORY, TrajectoryInputs(poses, seq.pose_gt, np.asarray(seq.t, float), seq),
                           seq.pose_gt is not None)


def backend_cell(be: Any, seq: Sequence, clouds: Ragged | None, map_points_world: np.ndarray | None,
                 ref_map: OccupancyMap | None, map_tolerance_m: float, dataset: str = ""
                 ) -> tuple[CellResult, dict[str, np.ndarray]]:
    """Run the resolved back end ``be`` (:class:`bench.config.ResolvedBackend`) on ``seq`` of the
    matrix dataset ``dataset`` and score it."""
    spec = be.spec
    if spec.needs_map and map_points_world is None:
        raise NotApplicable("no prior map for this sequence")
    backend = spec.build(be.config)
    inputs = BackEndInputs(seq, clouds if spec.needs_clouds else None, map_points_world if spec.needs_map else None,
                           dataset=dataset)
    metrics: dict[str, float] = {}
    arrays: dict[str, np.ndarray] = {"t": np.asarray(seq.t, float)}
    if spec.localizer and be.protocol.kind != "tracking":
        from localizers.protocols import run_protocol

        pr = run_protocol(backend, inputs, be.protocol)
        metrics.update(pr.metrics)
        arrays.update({f"win_{k}": v for k, v in pr.arrays.items()})
        return CellResult(metrics=metrics, diagnostics={"protocol": be.protocol.model_dump(mode="json")}), arrays
    res = backend.run(inputs)
    missing = [k for k in spec.reports if k not in res.metrics]
    if missing:
        raise ValueError(f"back end {be.name!r} did not report {missing} (its spec promises {list(spec.reports)}; "
                         f"it reported {sorted(res.metrics)})")
    metrics.update({k: float(v) for k, v in res.metrics.items()})
    if spec.trajectory:
        if res.poses is None or np.asarray(res.poses).shape != (seq.n_frames, 3):
            raise ValueError(f"back end {be.name!r} returned poses of shape "
                             f"{None if res.poses is None else np.asarray(res.poses).shape}, "
                             f"expected ({seq.n_frames}, 3)")
        metrics.update(_registered_trajectory(np.asarray(res.poses, float), seq))
        if seq.pose_gt is not None:
            m, a = _trajectory(np.asarray(res.poses, float), seq)
            metrics.update(m)
            arrays.update(a)
        arrays["poses"] = np.asarray(res.poses, float)
        lost = np.zeros(seq.n_frames, bool) if res.lost is None else np.asarray(res.lost, bool)
        arrays["lost"] = lost
        metrics["lost_share"] = float(lost.mean()) if len(lost) else float("nan")
    if spec.builds_map:
        if res.map is None:
            raise ValueError(f"back end {be.name!r} promises a map (builds_map) and returned none")
        from ragnnarok.metrics import MapInputs, MetricKind, compute_metrics

        extra = compute_metrics(MetricKind.MAP, MapInputs(res.map, ref_map, seq), ref_map is not None)
        if ref_map is None and not extra:
            raise NotApplicable("no reference map to compare the built map with")
        if ref_map is not None:
            c = compare_maps(res.map, ref_map, map_tolerance_m)
            metrics.update({f"map_{k}": float(v) for k, v in c.items()})
        metrics.update(extra)
        arrays.update(_map_arrays(res.map))
    return CellResult(metrics=metrics, diagnostics=res.diagnostics), arrays
