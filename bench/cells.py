"""Worker side of the runner: one task = one sequence x one front-end variant x its back ends.

A task runs the front end once (or loads its clouds from the cache), evaluates the clouds
against the lidar (the point-cloud cell), then runs every back end whose cell is not cached
yet. Each finished cell is stored atomically in the cache the moment it is done, so a run
killed halfway loses at most the cells in flight. A failing back end is recorded as a failed
cell with its error; the task's other cells still run. Dead-reckoning tasks have no front end.
"""

from __future__ import annotations

import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from bench.cache import Cache
from bench.config import BackendKind, MappingParams, ResolvedBackend, ResolvedFrontEnd
from bench.datasets import SequenceRef
from ragnnarok.data.sequence import Ragged, Sequence
from ragnnarok.frontends.run import FrontEndRun

POINTCLOUD = "pointcloud"  # the back-end label of point-cloud cells
ODOMETRY = "odometry"  # the front-end label of dead-reckoning cells


@dataclass(frozen=True)
class CellSpec:
    cell_id: str
    key: str
    backend: ResolvedBackend | None  # None: the point-cloud cell


@dataclass(frozen=True)
class Task:
    seq: SequenceRef
    frontend: ResolvedFrontEnd | None  # None: dead reckoning
    frontend_key: str | None
    cells: tuple[CellSpec, ...]
    cache_dir: str
    maps_dir: str
    map_digest: str | None = None
    extra: dict[str, Any] = field(default_factory=dict)


def _record(task: Task, cell: CellSpec, status: str, **kw: Any) -> dict[str, Any]:
    be = cell.backend
    return {"cell_id": cell.cell_id, "key": cell.key, "dataset": task.seq.dataset, "sequence": task.seq.name,
            "environment": task.seq.environment, "group": task.seq.group,
            "frontend": task.frontend.label if task.frontend else ODOMETRY,
            "frontend_name": task.frontend.name if task.frontend else None, "frontend_key": task.frontend_key,
            "backend": be.label if be else POINTCLOUD, "backend_kind": be.kind.value if be else POINTCLOUD,
            "status": status, **kw}


def _frontend_run(task: Task, seq: Sequence, cache: Cache) -> FrontEndRun:
    from ragnnarok.frontends.registry import create_frontend
    from ragnnarok.frontends.run import run_frontend

    got = cache.get_arrays("frontend", task.frontend_key)
    if got is not None:
        keep = got["keep"] if got["has_keep"].item() else None
        return FrontEndRun(task.frontend.name, seq.meta.name, Ragged(got["values"], got["offsets"]), keep,
                           got["latency_s"])
    run = run_frontend(create_frontend(task.frontend.name, task.frontend.params), seq)
    cache.put_arrays("frontend", task.frontend_key, values=run.clouds.values, offsets=run.clouds.offsets,
                     keep=run.keep if run.keep is not None else np.zeros(0, bool),
                     has_keep=np.array(run.keep is not None), latency_s=run.latency_s)
    return run


def _pointcloud_cell(run: FrontEndRun, seq: Sequence) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    from ragnnarok.eval.pointcloud import detection_counts, frame_metrics, summarise

    fm = frame_metrics(run, seq)
    dc = detection_counts(run, seq)
    metrics = summarise([fm])
    metrics["latency_median_ms"] = 1e3 * float(np.median(run.latency_s)) if len(run.latency_s) else float("nan")
    metrics["latency_p90_ms"] = 1e3 * float(np.percentile(run.latency_s, 90)) if len(run.latency_s) else float("nan")
    counts = dc.__dict__ if dc is not None else {}
    if dc is not None:
        metrics.update(dc.summary())
    arrays = {"n_points": fm.n_points, "chamfer": fm.chamfer, "hausdorff": fm.hausdorff}
    return {"metrics": metrics, "detection_counts": counts}, arrays


def _map_for(task: Task, seq: Sequence):
    from localizers.mapping.occupancy import MapperConfig, build_map
    from localizers.tools.map_server import load_map

    if task.seq.map_mode == "ground_truth":
        if seq.pose_gt is None:
            raise ValueError(f"{seq.meta.name}: map 'ground_truth' needs ground-truth poses")
        return build_map(seq.pose_gt, [seq.lidar[i] for i in range(seq.n_frames)],
                         MapperConfig(resolution=task.seq.map_resolution_m))
    p = Path(task.maps_dir) / f"{seq.meta.environment}.yaml"
    if not p.exists():
        raise FileNotFoundError(f"{seq.meta.name}: reference map {p} not found (environment "
                                f"{seq.meta.environment!r}); give the dataset map: ground_truth or add the map")
    return load_map(p)


def _map_metrics(poses: np.ndarray, clouds: Ragged, ref, p: MappingParams) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    from localizers.mapping.occupancy import MapperConfig, build_map, compare_maps

    m = build_map(poses, [clouds[i] for i in range(clouds.n_frames)],
                  MapperConfig(resolution=p.resolution, max_range_m=p.max_range_m))
    c = compare_maps(m, ref, p.tolerance_m)
    return ({f"map_{k}": v for k, v in c.items()},
            {"map_log_odds": m.log_odds, "map_origin": np.asarray(m.origin, float), "map_resolution": np.array(m.resolution)})


def _backend_cell(be: ResolvedBackend, seq: Sequence, run: FrontEndRun | None, ref_map) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    from localizers.backends import EKFLocalizer, dead_reckoning
    from localizers.backends.slam import PoseGraphSLAM
    from localizers.core.metrics import per_frame_errors, summarise
    from ragnnarok.geometry import compose, invert

    if seq.pose_gt is None:
        raise ValueError(f"{seq.meta.name}: back-end cells need ground-truth poses to score against")
    arrays: dict[str, np.ndarray] = {}
    metrics: dict[str, Any] = {}
    if be.kind == BackendKind.MAPPING:
        m, arrays = _map_metrics(seq.pose_gt, run.clouds, ref_map, be.config)
        return {"metrics": m, "diagnostics": {}}, arrays
    if be.kind == BackendKind.DEAD_RECKONING:
        if be.config.source == "odom_pose":
            if seq.odom_pose is None:
                raise ValueError(f"{seq.meta.name}: dead_reckoning source 'odom_pose' needs odometry poses")
            odo = np.asarray(seq.odom_pose, float)
            poses = compose(np.broadcast_to(compose(seq.pose_gt[0], invert(odo[0])), odo.shape), odo)
            res_lost, diag = np.zeros(seq.n_frames, bool), {}
        else:
            res = dead_reckoning(seq, yaw_rate_source=be.config.yaw_rate_source)
            poses, res_lost, diag = res.poses, res.lost, res.diagnostics
    elif be.kind == BackendKind.EKF:
        res = EKFLocalizer(be.config, ref_map.occupied_points()).run(seq, run.clouds)
        poses, res_lost, diag = res.poses, res.lost, res.diagnostics
    elif be.kind == BackendKind.SLAM:
        res = PoseGraphSLAM(be.config).run(seq, run.clouds)
        poses, res_lost, diag = res.poses, res.lost, res.diagnostics
        m, arrays = _map_metrics(poses, run.clouds, ref_map, MappingParams())
        metrics.update(m)
    else:  # pragma: no cover  (the config enum is exhaustive)
        raise ValueError(f"unknown back end kind {be.kind}")
    err = per_frame_errors(poses, seq.pose_gt)
    metrics.update(summarise(err).to_dict())
    metrics["lost_share"] = float(np.mean(res_lost)) if len(res_lost) else float("nan")
    for k in ("gated_share", "icp_ms_per_frame", "mean_nis"):
        if k in diag:
            metrics[k] = diag[k]
    arrays.update({"t": np.asarray(seq.t, float), "poses": np.asarray(poses, float), "lost": np.asarray(res_lost),
                   "ate_tr": err.ate_tr, "ate_hd": err.ate_hd, "rte_tr": err.rte_tr, "rte_hd": err.rte_hd})
    return {"metrics": metrics, "diagnostics": diag}, arrays


def run_task(task: Task) -> list[dict[str, Any]]:
    """Compute every cell of ``task`` (each stored in the cache when done); returns the records.

    Never raises for a cell's own failure: that cell's record has status 'failed' and the
    error with its traceback."""
    import torch

    from ragnnarok.data import store

    torch.set_num_threads(1)  # one task per core; the executor provides the parallelism
    cache = Cache(task.cache_dir)
    out: list[dict[str, Any]] = []
    try:
        seq = store.load(task.seq.path)
        run = None
        if task.frontend is not None:
            t0 = time.perf_counter()
            run = _frontend_run(task, seq, cache)
            fe_s = time.perf_counter() - t0
        needs_map = any(c.backend is not None and c.backend.kind != BackendKind.DEAD_RECKONING for c in task.cells)
        ref_map = _map_for(task, seq) if needs_map else None
    except Exception as e:  # the whole task fails: every cell records why
        tb = traceback.format_exc()
        return [_record(task, c, "failed", error=f"{type(e).__name__}: {e}", traceback=tb) for c in task.cells]
    for cell in task.cells:
        t0 = time.perf_counter()
        try:
            if cell.backend is None:
                doc, arrays = _pointcloud_cell(run, seq)
                doc["frontend_wall_s"] = fe_s
            else:
                doc, arrays = _backend_cell(cell.backend, seq, run, ref_map)
            rec = _record(task, cell, "ok", wall_s=time.perf_counter() - t0, **doc)
            cache.put_arrays("cells", cell.key, **arrays)
            cache.put_json("cells", cell.key, rec)  # last: its presence means the cell is complete
        except Exception as e:
            rec = _record(task, cell, "failed", error=f"{type(e).__name__}: {e}", traceback=traceback.format_exc(),
                          wall_s=time.perf_counter() - t0)
        out.append(rec)
    return out
