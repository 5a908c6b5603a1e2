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
from pathlib import Path
from typing import Literal

from bench.cache import key_of
from localizers.mapping.occupancy import MapperConfig, OccupancyMap, build_map
from localizers.tools.map_server import load_map, save_map
from ragnnarok.codehash import code_digest
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.sim.builtin import BUILTIN, load_environment
from ragnnarok.sim.simulator import TrialSpec, generator_version, simulate_trial, trial_seed

MAPPING_TRIAL = 99
MapSource = Literal["slam", "ground_truth"]

#: The odometry model of SLAM on the simulator's wheel odometry (bench/maps_eval.py; the paper and quick
#: matrices set the same in their YAML): no bias state, the sigmas the real-log defaults had before theirs
#: were set to the real matrix's odometry with the bias state.
SIMULATOR_ODOMETRY = {"odom_bias": False, "odom_sigma_base": (0.02, 0.02, 0.01), "odom_sigma_per_m": (0.05, 0.05, 0.12)}

#: SLAM on the simulator (bench/maps_eval.py, the reference maps; the matrices set the same in their YAML):
#: its odometry model, no revisit factors and the loop search at every keyframe (SLAMConfig's
#: revisit_factors and loop_every 2 came later, chosen on the real Intel log), so the simulator's maps
#: and matrices stay as they were built.
SIMULATOR_SLAM = {**SIMULATOR_ODOMETRY, "revisit_factors": False, "loop_every": 1}

#: The SLAM settings of the reference-map runs, pinned: one closure per keyframe, the aliasing test
#: and the correlative loop search (SLAMConfig's defaults since they were tuned on the real laser
#: logs, issue 13) are off here, as when the paper matrix's maps were first built. Measured on the
#: mapping trials (mean SLAM ATE, pinned vs the new defaults): env1_office 0.020 vs 0.020 m,
#: env2_basement 0.046 vs 0.103 m, env3_hall 0.019 vs 0.026 m. The real-log defaults make these
#: short, well-observed simulated loops no better (env2 worse: fewer closures), so the maps, and
#: every Table III number built on them, stay as they were. They also keep the numpy ICP loops: the
#: compiled ones (SLAMConfig.icp_kernel) agree to rounding, which can still flip a closure and so a map.
#: And the single-start scan factors and the odometry model they were built with: the simulator's,
#: but with the wheel-heading sigma of then, 0.03 rad/m (the real logs' multi-start scan matching, the
#: 0.12 rad/m heading sigma and then the odometry bias state came later).
REFERENCE_MAP_SLAM = {"loop_max_per_keyframe": 3, "loop_ambiguity_m": 0.0, "loop_correlative_m": 0.0,
                      "icp_kernel": "numpy", "scan_start_yaw_offsets_rad": (),
                      **SIMULATOR_SLAM, "odom_sigma_per_m": (0.05, 0.05, 0.03)}


def mapping_trial(env: str, seed: int = 0, n_frames: int = 2400):
    spec = TrialSpec(env, MAPPING_TRIAL, n_frames, trial_seed(seed, env, MAPPING_TRIAL), 0, "map")
    return simulate_trial(load_environment(env), spec)


def map_key(env: str, seed: int, resolution: float, source: MapSource) -> str:
    """The identity of a reference map: environment, seed, settings, simulator and mapping code."""
    from localizers.backends.slam import SLAMConfig
    from ragnnarok.config import selected_code

    return key_of("reference-map", env, seed, resolution, source, generator_version(),
                  code_digest(build_reference_map, "localizers.backends.slam", "localizers.mapping.occupancy",
                              *selected_code(SLAMConfig(**REFERENCE_MAP_SLAM))))


def build_reference_map(env: str, seed: int = 0, resolution: float = 0.05,
                        source: MapSource = "slam") -> tuple[OccupancyMap, dict]:
    """The map of ``env`` from its mapping trial, and facts about how it was built."""
    import numpy as np

    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
    from localizers.core.metrics import per_frame_errors, summarise

    seq = mapping_trial(env, seed)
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
    return build_map(poses, scans, MapperConfig(resolution=resolution)), info


def build_reference_maps(out: str | Path = "maps", seed: int = 0, resolution: float = 0.05,
                         envs: tuple[str, ...] = BUILTIN, force: bool = False,
                         source: MapSource = "slam", progress: bool = False) -> dict[str, Path]:
    """Build (or reuse, where its key is current) the reference map of every environment in ``envs``.

    With ``progress``, one bar (a plain line outside a terminal) counts the maps that have to be
    built: each is a 2,400-frame simulation and a lidar SLAM run, about 3 minutes on one core.
    """
    from bench.progress import progress as bar

    out = Path(out)
    paths = {env: out / f"{env}.yaml" for env in envs}
    stale = []
    for env in envs:
        side = out / f"{env}.json"
        key = map_key(env, seed, resolution, source)
        current = side.exists() and json.loads(side.read_text()).get("key") == key
        if force or not (paths[env].exists() and current):
            stale.append((env, key))
    if not stale:
        return paths
    pb = bar(len(stale), f"reference maps ({', '.join(e for e, _ in stale)})", enabled=progress)
    for env, key in stale:
        m, info = build_reference_map(env, seed, resolution, source)
        save_map(m, paths[env])
        atomic_write_text(out / f"{env}.json", json.dumps({**info, "key": key}, indent=1))
        pb.update()
    pb.close()
    return paths


def reference_map(env: str, maps_dir: str | Path = "maps") -> OccupancyMap:
    p = Path(maps_dir) / f"{env}.yaml"
    if not p.exists():
        build_reference_maps(maps_dir, envs=(env,))
    return load_map(p)
