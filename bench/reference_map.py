"""The reference map of one environment: the computation and its identity.

The paper drove each environment once with the lidar and built the localization map with a
lidar SLAM (hector mapping). Our default does the same: one mapping trial per environment
(its own seed, so movable furniture stands where it stood that day, not where it stands in
the test trials), the lidar through the GTSAM pose-graph SLAM back end on the trial's own
wheel odometry, and the lidar scans mapped at the SLAM poses. ``source='ground_truth'``
maps the scans at the true poses instead (an ablation: a perfect mapping run).

:func:`map_key` is the identity of :func:`build_reference_map`: the floor plan's bytes, seed,
settings and the code this module runs (not the code that stores, copies or schedules maps,
:mod:`bench.maps`, whose edits rebuild nothing).
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from bench.cache import key_of
from bench.presets import preset_params
from localizers.mapping.occupancy import MapperConfig, OccupancyMap, build_map
from ragnnarok.codehash import code_digest
from ragnnarok.sim.builtin import BUILTIN, load_environment
from ragnnarok.sim.simulator import TrialSpec, generator_version, simulate_trial, trial_seed

MAPPING_TRIAL = 99
MapSource = Literal["slam", "ground_truth"]
#: The mapping run's route: ``random`` (legs to random goals, 2,400 frames: a two-minute drive) or
#: ``coverage`` (a tour through every part of the plan and back, as many frames as it takes;
#: docs/decisions/0026-coverage-routes-for-mapping-runs.md).
MapRoute = Literal["random", "coverage"]
MAPPING_FRAMES = 2400
#: A coverage run's frames: its planned tour at this mean speed (the simulated robot averages
#: 0.37-0.40 m/s with its turns and stops), at most MAX_MAPPING_FRAMES (10 minutes).
MAPPING_SPEED_MPS = 0.33
MAX_MAPPING_FRAMES = 12_000
#: Coverage is the share of the roadmap within this geodesic distance of the mapping run's path (the
#: lidar sees it up close); the coverage route plans tighter (``SimConfig.coverage_m``, 3 m), so
#: that it drives into every aisle and room, not only past its end.
COVERAGE_M = 5.0

#: SLAM on the simulator (bench/presets/slam/simulator.yaml) and the reference-map runs
#: (bench/presets/slam/reference_map.yaml): named settings defined once, as YAML.
SIMULATOR_SLAM = preset_params("slam", "simulator")
SIMULATOR_ODOMETRY = {"odometry": SIMULATOR_SLAM["odometry"]}
REFERENCE_MAP_SLAM = preset_params("slam", "reference_map")


#: A reference map below these is flagged in ``maps/<env>.json``, the report and ``--check``: its
#: occupied cells against the map of the same scans at the true poses (F1 within 0.1 m, and how many
#: more cells it has: a smeared map has far more), and the mapping run's mean heading error
#: (docs/decisions/0010-reference-map-quality.md).
MIN_MAP_F1 = 0.7
MAX_MAP_HEADING_DEG = 1.5
MAX_CELL_RATIO = 1.5
#: ... and below this coverage (a map of part of the plan: the true-pose map of the same scans
#: misses the same part, so F1 cannot see it).
MIN_COVERAGE = 0.8


def mapping_trial(env: str, seed: int = 0, n_frames: int = MAPPING_FRAMES, env_file: str | None = None,
                  route: MapRoute = "random"):
    """The mapping run of ``env``: ``n_frames`` frames on a random route, or, on a coverage route, at
    least as many as its tour takes (:data:`MAPPING_SPEED_MPS`, at most :data:`MAX_MAPPING_FRAMES`)."""
    import math

    from ragnnarok.sim.simulator import SimConfig, planned_route_m

    plan = load_environment(env_file or env)
    spec = TrialSpec(env, MAPPING_TRIAL, n_frames, trial_seed(seed, env, MAPPING_TRIAL), 0, "map")
    if route == "random":
        return simulate_trial(plan, spec)
    cfg = SimConfig(route="coverage")
    need = math.ceil(planned_route_m(plan, spec, cfg) / MAPPING_SPEED_MPS * cfg.frame_rate_hz)
    spec = TrialSpec(env, MAPPING_TRIAL, min(max(n_frames, need), MAX_MAPPING_FRAMES), spec.seed, 0, "map")
    return simulate_trial(plan, spec, cfg)


def mapping_coverage(env: str, seed: int, seq, env_file: str | None = None) -> float:
    """:func:`ragnnarok.sim.motion.coverage_share` of a mapping run's true path (within :data:`COVERAGE_M`)."""
    from ragnnarok.sim.motion import coverage_share
    from ragnnarok.sim.simulator import SimConfig, trial_roadmap

    spec = TrialSpec(env, MAPPING_TRIAL, seq.n_frames, trial_seed(seed, env, MAPPING_TRIAL), 0, "map")
    rm = trial_roadmap(load_environment(env_file or env), spec, SimConfig())
    return coverage_share(rm, seq.pose_gt[:, :2], COVERAGE_M)


def _env_file(env: str, env_file: str | None) -> str:
    from ragnnarok.sim.builtin import builtin_path

    if env_file:
        return env_file
    if env in BUILTIN:
        return str(builtin_path(env))
    raise FileNotFoundError(f"{env}: no floor-plan file for this environment, so no reference map can be built "
                            "(simulate it from a plan file, or give maps_dir a map named after it)")


def map_key(env: str, seed: int, resolution: float, source: MapSource, env_file: str | None = None,
            route: MapRoute = "random") -> str:
    """The identity of a reference map: environment (name and floor-plan bytes), seed, settings
    (resolution, source, the mapping run's route), simulator and mapping code."""
    import hashlib

    from localizers.backends.slam import SLAMConfig
    from ragnnarok.config import selected_code

    plan = hashlib.sha256(Path(_env_file(env, env_file)).read_bytes()).hexdigest()
    return key_of("reference-map", env, plan, seed, resolution, source, route, generator_version(), REFERENCE_MAP_SLAM,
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
    cov = info.get("coverage_share")
    if cov is not None and not cov >= MIN_COVERAGE:
        out.append(f"mapping run covered {cov:.0%} of the plan < {MIN_COVERAGE:.0%} (within {COVERAGE_M:g} m)")
    return out


def build_reference_map(env: str, seed: int = 0, resolution: float = 0.05,
                        source: MapSource = "slam", env_file: str | None = None,
                        route: MapRoute = "random") -> tuple[OccupancyMap, dict]:
    """The map of ``env`` from its mapping trial, and facts about how it was built: the mapping run's
    route, length and coverage of the plan, its errors, and the map's quality against the map of
    the same scans at the true poses."""
    import numpy as np

    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
    from localizers.core.metrics import per_frame_errors, summarise
    from localizers.mapping.occupancy import compare_maps

    seq = mapping_trial(env, seed, env_file=_env_file(env, env_file), route=route)
    scans = [seq.lidar[i] for i in range(seq.n_frames)]
    info: dict = {"environment": env, "seed": seed, "resolution": resolution, "source": source,
                  "mapping_trial": f"{env}_t{MAPPING_TRIAL}", "frames": seq.n_frames, "route": route,
                  "path_length_m": seq.path_length_m(),
                  "coverage_share": mapping_coverage(env, seed, seq, _env_file(env, env_file))}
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
