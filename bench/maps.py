"""Reference maps per environment, from a dedicated mapping trial, as the paper built its maps.

The paper drove each environment once with the lidar and built the localization map with a
lidar SLAM (hector mapping). Our default does the same: one mapping trial per environment
(its own seed, so movable furniture stands where it stood that day, not where it stands in
the test trials), the lidar through the GTSAM pose-graph SLAM back end on the trial's own
wheel odometry, and the lidar scans mapped at the SLAM poses. ``source='ground_truth'``
maps the scans at the true poses instead (an ablation: a perfect mapping run).

Maps are ROS map_server files ``maps/<env>.yaml`` + ``.pgm``, with ``maps/<env>.json``
beside each: how it was built (source, seed, the SLAM trajectory's ATE against the truth)
and the key of the computation (simulator and mapping code, seed, settings). A map whose
key differs from the current one is rebuilt, so a map from older code is never used.
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Literal

from bench.cache import key_of
from bench.presets import preset_params
from localizers.mapping.occupancy import MapperConfig, OccupancyMap, build_map
from localizers.tools.map_server import load_map, save_map
from ragnnarok.codehash import code_digest
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.sim.builtin import BUILTIN, load_environment
from ragnnarok.sim.simulator import TrialSpec, generator_version, simulate_trial, trial_seed

MAPPING_TRIAL = 99
MapSource = Literal["slam", "ground_truth"]

#: SLAM on the simulator (bench/presets/slam/simulator.yaml) and the reference-map runs
#: (bench/presets/slam/reference_map.yaml): named settings defined once, as YAML.
SIMULATOR_SLAM = preset_params("slam", "simulator")
SIMULATOR_ODOMETRY = {k: SIMULATOR_SLAM[k] for k in ("odom_bias", "odom_sigma_base", "odom_sigma_per_m")}
REFERENCE_MAP_SLAM = preset_params("slam", "reference_map")


#: A reference map below these is flagged in ``maps/<env>.json``, the report and ``--check``: its
#: occupied cells against the map of the same scans at the true poses (F1 within 0.1 m, and how many
#: more cells it has: a smeared map has far more), and the mapping run's mean heading error
#: (docs/decisions/0010-reference-map-quality.md).
MIN_MAP_F1 = 0.7
MAX_MAP_HEADING_DEG = 1.5
MAX_CELL_RATIO = 1.5


def mapping_trial(env: str, seed: int = 0, n_frames: int = 2400, env_file: str | None = None):
    spec = TrialSpec(env, MAPPING_TRIAL, n_frames, trial_seed(seed, env, MAPPING_TRIAL), 0, "map")
    return simulate_trial(load_environment(env_file or env), spec)


def _env_file(env: str, env_file: str | None) -> str:
    from ragnnarok.sim.builtin import builtin_path

    if env_file:
        return env_file
    if env in BUILTIN:
        return str(builtin_path(env))
    raise FileNotFoundError(f"{env}: no floor-plan file for this environment, so no reference map can be built "
                            "(simulate it from a plan file, or give maps_dir a map named after it)")


def map_key(env: str, seed: int, resolution: float, source: MapSource, env_file: str | None = None) -> str:
    """The identity of a reference map: environment (name and floor-plan bytes), seed, settings,
    simulator and mapping code."""
    import hashlib

    from localizers.backends.slam import SLAMConfig
    from ragnnarok.config import selected_code

    plan = hashlib.sha256(Path(_env_file(env, env_file)).read_bytes()).hexdigest()
    return key_of("reference-map", env, plan, seed, resolution, source, generator_version(), REFERENCE_MAP_SLAM,
                  code_digest(build_reference_map, "localizers.backends.slam", "localizers.mapping.occupancy",
                              *selected_code(SLAMConfig(**REFERENCE_MAP_SLAM))))


def map_quality(info: dict) -> list[str]:
    """Why a reference map is below the stated quality (empty: it is not), from its ``.json`` facts."""
    q = info.get("quality") or {}
    out = []
    ratio = q.get("occupied_cells", 0) / max(q.get("occupied_cells_true_poses", 0), 1) if q else None
    if ratio is not None and ratio > MAX_CELL_RATIO:
        out.append(f"{ratio:.2f}x the occupied cells of the true-pose map > {MAX_CELL_RATIO} (smeared)")
    if q.get("f1_vs_true_poses") is not None and not q["f1_vs_true_poses"] >= MIN_MAP_F1:
        out.append(f"occupancy F1 against the true-pose map {q['f1_vs_true_poses']:.2f} < {MIN_MAP_F1}")
    h = info.get("slam_heading_mean_deg")
    if h is not None and not h <= MAX_MAP_HEADING_DEG:
        out.append(f"mapping-run heading error {h:.2f} deg > {MAX_MAP_HEADING_DEG}")
    return out


def build_reference_map(env: str, seed: int = 0, resolution: float = 0.05,
                        source: MapSource = "slam", env_file: str | None = None) -> tuple[OccupancyMap, dict]:
    """The map of ``env`` from its mapping trial, and facts about how it was built: the mapping run's
    errors and the map's quality against the map of the same scans at the true poses."""
    import numpy as np

    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
    from localizers.core.metrics import per_frame_errors, summarise
    from localizers.mapping.occupancy import compare_maps

    seq = mapping_trial(env, seed, env_file=_env_file(env, env_file))
    scans = [seq.lidar[i] for i in range(seq.n_frames)]
    info: dict = {"environment": env, "seed": seed, "resolution": resolution, "source": source,
                  "mapping_trial": f"{env}_t{MAPPING_TRIAL}", "frames": seq.n_frames}
    if source == "slam":
        res = PoseGraphSLAM(SLAMConfig(**REFERENCE_MAP_SLAM)).run_clouds(seq, seq.lidar, seq.pose_gt[0])
        poses = res.poses
        s = summarise(per_frame_errors(poses, seq.pose_gt))
        info.update({"slam_ate_mean_m": s.ate_tr_mean, "slam_ate_max_m": float(np.max(per_frame_errors(poses, seq.pose_gt).ate_tr)),
                     "slam_heading_mean_deg": s.ate_hd_mean_deg, "slam": {k: float(v) for k, v in res.metrics.items()}})
    else:
        poses = seq.pose_gt
    m = build_map(poses, scans, MapperConfig(resolution=resolution))
    truth = build_map(seq.pose_gt, scans, MapperConfig(resolution=resolution))
    c = compare_maps(m, truth, tolerance_m=0.1)
    info["quality"] = {"f1_vs_true_poses": c["f1"], "chamfer_vs_true_poses_m": c["chamfer_m"],
                       "occupied_cells": c["est_cells"], "occupied_cells_true_poses": c["ref_cells"]}
    info["below_quality"] = map_quality(info)
    return m, info


def build_reference_maps(out: str | Path = "maps", seed: int = 0, resolution: float = 0.05,
                         envs: tuple[str, ...] = BUILTIN, force: bool = False,
                         source: MapSource = "slam", progress: bool = False,
                         env_files: dict[str, str] | None = None, workers: int | None = 1) -> dict[str, Path]:
    """Build (or reuse, where its key is current) the reference map of every environment in ``envs``
    (built-in names, or names with their floor-plan file in ``env_files``).

    With ``progress``, one bar (a plain line outside a terminal) counts the maps that have to be
    built: each is a 2,400-frame simulation and a lidar SLAM run, about 3 minutes on one core.
    """
    from bench.progress import progress as bar

    out = Path(out)
    paths = {env: out / f"{env}.yaml" for env in envs}
    stale = []
    for env in envs:
        side = out / f"{env}.json"
        key = map_key(env, seed, resolution, source, (env_files or {}).get(env))
        current = side.exists() and json.loads(side.read_text()).get("key") == key
        if force or not (paths[env].exists() and current):
            stale.append((env, key))
    if not stale:
        return paths
    pb = bar(len(stale), f"reference maps ({', '.join(e for e, _ in stale)})", enabled=progress)
    jobs = [(env, seed, resolution, source, (env_files or {}).get(env)) for env, _ in stale]
    workers = min(len(jobs), workers or os.cpu_count() or 1)
    if workers > 1:  # one map per process, one native thread each (as the benchmark workers)
        from concurrent.futures import ProcessPoolExecutor, as_completed

        ex = ProcessPoolExecutor(workers, initializer=_one_thread, initargs=(os.getpid(),))
        try:
            futs = {ex.submit(_build_one, *j): k for k, j in enumerate(jobs)}
            for f in as_completed(futs):
                env, key = stale[futs[f]]
                m, info = f.result()
                save_map(m, paths[env])
                atomic_write_text(out / f"{env}.json", json.dumps({**info, "key": key}, indent=1))
                pb.update()
        finally:  # Ctrl-C / SIGTERM / an error: stop the workers now, not after their maps
            for proc in list(getattr(ex, "_processes", {}).values()):
                if proc.is_alive():
                    proc.terminate()
            ex.shutdown(wait=True, cancel_futures=True)
    else:
        for (env, key), j in zip(stale, jobs):
            m, info = _build_one(*j)
            save_map(m, paths[env])
            atomic_write_text(out / f"{env}.json", json.dumps({**info, "key": key}, indent=1))
            pb.update()
    pb.close()
    return paths


def _one_thread(parent: int) -> None:
    """Map worker: one native thread; dies with its parent (Linux PR_SET_PDEATHSIG); SIGTERM kills it."""
    import ctypes
    import signal
    import sys

    from threadpoolctl import threadpool_limits

    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, int(signal.SIGKILL))
        except OSError:  # pragma: no cover
            pass
    if os.getppid() != parent:
        os._exit(1)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    threadpool_limits(1)


def _build_one(env: str, seed: int, resolution: float, source: MapSource, env_file: str | None):
    return build_reference_map(env, seed, resolution, source, env_file)


def reference_map(env: str, maps_dir: str | Path = "maps", env_file: str | None = None) -> OccupancyMap:
    p = Path(maps_dir) / f"{env}.yaml"
    if not p.exists():
        build_reference_maps(maps_dir, envs=(env,), env_files={env: env_file} if env_file else None)
    return load_map(p)
