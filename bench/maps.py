"""Reference maps per environment: a dedicated mapping trial, lidar + ground-truth poses.

Our stand-in for the paper's hector mapping: one map per environment, built from its
own trial (own seed, so movable furniture stands where it stood that day, not where it
stands in the test trials), written as a ROS map_server map ``maps/<env>.yaml``.
"""

from __future__ import annotations

from pathlib import Path

from localizers.mapping.occupancy import MapperConfig, OccupancyMap, build_map
from localizers.tools.map_server import load_map, save_map
from ragnnarok.sim.builtin import BUILTIN, load_environment
from ragnnarok.sim.simulator import TrialSpec, simulate_trial, trial_seed

MAPPING_TRIAL = 99


def mapping_trial(env: str, seed: int = 0, n_frames: int = 2400):
    spec = TrialSpec(env, MAPPING_TRIAL, n_frames, trial_seed(seed, env, MAPPING_TRIAL), 0, "map")
    return simulate_trial(load_environment(env), spec)


def build_reference_maps(out: str | Path = "maps", seed: int = 0, resolution: float = 0.05,
                         envs: tuple[str, ...] = BUILTIN, force: bool = False) -> dict[str, Path]:
    out = Path(out)
    paths = {}
    for env in envs:
        p = out / f"{env}.yaml"
        if not p.exists() or force:
            seq = mapping_trial(env, seed)
            m = build_map(seq.pose_gt, [seq.lidar[i] for i in range(seq.n_frames)], MapperConfig(resolution=resolution))
            save_map(m, p)
        paths[env] = p
    return paths


def reference_map(env: str, maps_dir: str | Path = "maps") -> OccupancyMap:
    p = Path(maps_dir) / f"{env}.yaml"
    if not p.exists():
        build_reference_maps(maps_dir, envs=(env,))
    return load_map(p)
