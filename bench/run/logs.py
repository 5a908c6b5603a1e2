"""Library functions behind the ``slam`` and ``localize-log`` commands: one real laser log in,
a typed result out (and its files written to an explicit folder).

Each is a small matrix run through the :class:`~bench.run.runner.Runner` (:mod:`bench.run.single`): the
log as a CARMEN dataset, optionally with its (already corrected) odometry re-integrated with a
seeded drift, the lidar as the front end, the back end and the drifted odometry itself as cells,
scored against the log's corrected poses. So the commands share the matrices' cache and cell keys:
the same log, drift and settings give the values of ``bench/real.yaml``'s cells.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from bench.run.config import DatasetConfig, FrontEndVariant, OdometryDrift
from bench.presets import preset_params
from bench.run.single import SmallRun, backend, run_small
from localizers.backends.ekf import EKFConfig
from localizers.backends.slam import SLAMConfig
from localizers.core.metrics import TrajectorySummary, per_frame_errors, summarise
from localizers.mapping.occupancy import MapperConfig, build_map, compare_maps
from localizers.tools.map_server import save_map
from localizers.tools.tum import write_tum
from ragnnarok.data import carmen
from ragnnarok.data.atomic import atomic_write_text

ODOMETRY = ("odometry", "drifted_odometry")  # the (front end, back end) labels of the odometry's cell


@dataclass
class LogRunResult:
    """One back end on one log: trajectory summaries of the odometry it was given and of its own
    estimate, the back end's metrics, and the files written."""

    log: str
    frames: int
    backend: str
    odometry: TrajectorySummary
    estimate: TrajectorySummary
    metrics: dict[str, float]
    map_vs_reference: dict[str, float] = field(default_factory=dict)
    files: list[str] = field(default_factory=list)

    @property
    def reduction(self) -> float:
        """How many times lower the estimate's mean ATE is than the odometry's."""
        return self.odometry.ate_tr_mean / max(self.estimate.ate_tr_mean, 1e-12)

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["ate_reduction_factor"] = self.reduction
        return d


def _run_on_log(log: str | Path, out: Path, label: str, kind: str, params: dict[str, Any], drift: bool, seed: int,
                cache_dir: str | Path | None) -> tuple[Any, SmallRun, np.ndarray, np.ndarray]:
    """The back end and the odometry as cells on ``log``: ``(sequence, run, estimate, odometry)``,
    trajectories ``(F, 3)`` ``T_world_base``."""
    seq = carmen.read(log)
    if seq.pose_gt is None:
        raise ValueError(f"{log}: the log has no corrected poses to score against")
    if seq.odom_pose is None:
        raise ValueError(f"{seq.meta.name}: the log has no odometry poses")
    name = seq.meta.name
    ds = DatasetConfig(name=name.replace(".", "_"), kind="carmen", path=str(Path(log).resolve()), map="ground_truth",
                       odometry_drift=OdometryDrift(seed=seed) if drift else None)
    run = run_small(f"{name}_{label}".replace("[", "_").replace("]", ""), ds, [FrontEndVariant(name="lidar")],
                    [backend(kind, label, params), backend("dead_reckoning", ODOMETRY[1], {"source": "odom_pose"})],
                    out, cache_dir, workers=1)
    return seq, run, run.poses(run.cell("lidar", label)), run.poses(run.cell(*ODOMETRY))


def _summary(result: LogRunResult, path: Path, **extra: Any) -> None:
    atomic_write_text(path, json.dumps({**result.to_dict(), **extra}, indent=1, default=str))
    result.files.append(str(path))


def slam_on_log(log: str | Path, out: str | Path, cfg: SLAMConfig = SLAMConfig(), drift: bool = True,
                seed: int = 0, cache_dir: str | Path | None = None) -> LogRunResult:
    """GTSAM pose-graph SLAM on a CARMEN log (lidar front end), through the runner; writes TUM files,
    the map (map_server), a JSON summary and the run's folder into ``out``."""
    out = Path(out)
    mode = cfg.optimiser.mode
    label = f"slam[{mode}]"
    seq, run, poses, odo_w = _run_on_log(log, out, label, "slam", cfg.model_dump(mode="json"), drift, seed,
                                         cache_dir)
    name = seq.meta.name
    files = [out / f"{name}_gt.tum", out / f"{name}_odometry.tum", out / f"{name}_slam_{mode}.tum"]
    for f, p in zip(files, (seq.pose_gt, odo_w, poses)):
        write_tum(f, seq.t, p)
    scans = [seq.lidar[i] for i in range(seq.n_frames)]
    ref = build_map(seq.pose_gt, scans, MapperConfig(resolution=0.05))
    est = build_map(poses, scans, MapperConfig(resolution=0.05), template=ref)
    save_map(est, out / f"{name}_slam_{mode}.yaml")
    rec = run.cell("lidar", label)
    result = LogRunResult(str(log), seq.n_frames, label, summarise(per_frame_errors(odo_w, seq.pose_gt)),
                          summarise(per_frame_errors(poses, seq.pose_gt)), dict(rec.metrics), compare_maps(est, ref),
                          [str(f) for f in files + [out / f"{name}_slam_{mode}.yaml", run.run_dir]])
    _summary(result, out / f"{name}_slam_{mode}.json", drift=drift, seed=seed, cell_key=rec.key,
             config=cfg.model_dump(mode="json"))
    return result


#: EKF settings for logs with one scan every ~3 s (bench/presets/ekf/sparse_log.yaml).
SPARSE_LOG_EKF = EKFConfig(**preset_params("ekf", "sparse_log"))


def localize_on_log(log: str | Path, out: str | Path, cfg: EKFConfig = SPARSE_LOG_EKF, drift: bool = True,
                    seed: int = 0, cache_dir: str | Path | None = None) -> LogRunResult:
    """EKF + ICP localization on a CARMEN log in the map built from its corrected poses, through the
    runner (tracking from the first corrected pose); writes a TUM file, a JSON summary and the run's
    folder into ``out``."""
    out = Path(out)
    engine = cfg.icp.engine
    label = f"ekf[{engine}]"
    seq, run, poses, odo_w = _run_on_log(log, out, label, "ekf", cfg.model_dump(mode="json"), drift, seed, cache_dir)
    tum = out / f"{seq.meta.name}_ekf_{engine}.tum"
    write_tum(tum, seq.t, poses)
    rec = run.cell("lidar", label)
    result = LogRunResult(str(log), seq.n_frames, label, summarise(per_frame_errors(odo_w, seq.pose_gt)),
                          summarise(per_frame_errors(poses, seq.pose_gt)), dict(rec.metrics),
                          files=[str(tum), str(run.run_dir)])
    _summary(result, out / f"{seq.meta.name}_ekf_{engine}.json", drift=drift, seed=seed, cell_key=rec.key,
             diagnostics=rec.diagnostics, config=cfg.model_dump(mode="json"))
    return result
