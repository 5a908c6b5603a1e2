"""Library functions behind the ``slam`` and ``localize-log`` commands: one real laser log in,
a typed result out (and its files written to an explicit folder).

Both read a CARMEN log, optionally re-integrate its (already corrected) odometry with a
seeded drift, run a back end with the lidar as the front end, and score the trajectory
against the log's corrected poses.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from localizers.backends.ekf import EKFConfig, EKFLocalizer
from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
from localizers.core.metrics import TrajectorySummary, per_frame_errors, summarise
from bench.presets import preset_params
from localizers.icp.base import ICPConfig
from localizers.mapping.occupancy import MapperConfig, build_map, compare_maps
from localizers.tools.map_server import save_map
from localizers.tools.tum import write_tum
from ragnnarok.data import carmen
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.data.sequence import Sequence
from ragnnarok.odometry import anchor, drifted_odometry, wheel_speeds_from_poses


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


def _odometry(seq: Sequence, drift: bool, seed: int) -> np.ndarray:
    if seq.odom_pose is None:
        raise ValueError(f"{seq.meta.name}: the log has no odometry poses")
    return drifted_odometry(seq.odom_pose, np.random.default_rng(seed)) if drift else np.asarray(seq.odom_pose, float)


def slam_on_log(log: str | Path, out: str | Path, cfg: SLAMConfig = SLAMConfig(), drift: bool = True,
                seed: int = 0) -> LogRunResult:
    """GTSAM pose-graph SLAM on a CARMEN log (lidar front end); writes TUM files, a g2o graph,
    the map (map_server) and a JSON summary into ``out``."""
    seq = carmen.read(log)
    if seq.pose_gt is None:
        raise ValueError(f"{log}: the log has no corrected poses to score against")
    odo = _odometry(seq, drift, seed)
    name = seq.meta.name
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    mode = cfg.optimiser.mode
    res = PoseGraphSLAM(cfg).run_clouds(seq, seq.lidar, seq.pose_gt[0], odom_pose=odo,
                                        g2o_path=out / f"{name}_{mode}.g2o")
    odo_w = anchor(odo, seq.pose_gt[0])
    files = [out / f"{name}_gt.tum", out / f"{name}_odometry.tum", out / f"{name}_slam_{mode}.tum"]
    for f, poses in zip(files, (seq.pose_gt, odo_w, res.poses)):
        write_tum(f, seq.t, poses)
    scans = [seq.lidar[i] for i in range(seq.n_frames)]
    ref = build_map(seq.pose_gt, scans, MapperConfig(resolution=0.05))
    est = build_map(res.poses, scans, MapperConfig(resolution=0.05), template=ref)
    save_map(est, out / f"{name}_slam_{mode}.yaml")
    result = LogRunResult(str(log), seq.n_frames, f"slam[{mode}]", summarise(per_frame_errors(odo_w, seq.pose_gt)),
                          summarise(per_frame_errors(res.poses, seq.pose_gt)), res.metrics, compare_maps(est, ref),
                          [str(f) for f in files + [out / f"{name}_{mode}.g2o", out / f"{name}_slam_{mode}.yaml"]])
    summary = out / f"{name}_slam_{mode}.json"
    atomic_write_text(summary, json.dumps({**result.to_dict(), "drift": drift, "seed": seed,
                                           "config": cfg.model_dump(mode="json")}, indent=1, default=str))
    result.files.append(str(summary))
    return result


#: EKF settings for logs with one scan every ~3 s (bench/presets/ekf/sparse_log.yaml).
SPARSE_LOG_EKF = EKFConfig(**preset_params("ekf", "sparse_log"))


def localize_on_log(log: str | Path, out: str | Path, cfg: EKFConfig = SPARSE_LOG_EKF, drift: bool = True,
                    seed: int = 0) -> LogRunResult:
    """EKF + ICP localization on a CARMEN log in the map built from its corrected poses."""
    import dataclasses

    seq = carmen.read(log)
    if seq.pose_gt is None:
        raise ValueError(f"{log}: the log has no corrected poses to build a map from and score against")
    odo = _odometry(seq, drift, seed)
    s2 = dataclasses.replace(seq, odom=wheel_speeds_from_poses(seq.t, odo), odom_pose=odo)
    m = build_map(seq.pose_gt, [seq.lidar[i] for i in range(seq.n_frames)], MapperConfig(resolution=0.05))
    res = EKFLocalizer(cfg).run_clouds(s2, seq.lidar, m.occupied_points(), seq.pose_gt[0])
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    engine = cfg.icp.engine
    tum = out / f"{seq.meta.name}_ekf_{engine}.tum"
    write_tum(tum, seq.t, res.poses)
    result = LogRunResult(str(log), seq.n_frames, f"ekf[{engine}]",
                          summarise(per_frame_errors(anchor(odo, seq.pose_gt[0]), seq.pose_gt)),
                          summarise(per_frame_errors(res.poses, seq.pose_gt)), res.metrics, files=[str(tum)])
    summary = out / f"{seq.meta.name}_ekf_{engine}.json"
    atomic_write_text(summary, json.dumps({**result.to_dict(), "drift": drift, "seed": seed,
                                           "diagnostics": res.diagnostics, "config": cfg.model_dump(mode="json")},
                                          indent=1, default=str))
    result.files.append(str(summary))
    return result
