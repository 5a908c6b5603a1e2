"""Occupancy mapping of a front end's clouds at poses every front end shares (no localization).

Isolates map quality from pose quality: the map is compared with the reference map by the
runner (the spec says ``builds_map``, no trajectory). ``poses``: ``ground_truth`` (default), or
``rio`` for a recording without truth: the radar-inertial odometry of the sequence (``rio``
settings), which depends on the sequence alone, so every front end's map is built at the same
poses over the same frames and the label-free map metrics compare front ends, not trajectories."""

from __future__ import annotations

import numpy as np
from typing import Literal

from pydantic import Field

from ragnnarok.data.errors import MissingInput
from localizers.backends.base import BackEndConfig, BackEndInputs, BackEndResult
from localizers.core.radar_inertial import RIOSettings, radar_inertial_odometry
from localizers.mapping.occupancy import MapperConfig, build_map


class MappingConfig(BackEndConfig):
    """The map built from the clouds at the ground-truth poses (or the radar-inertial odometry's)."""

    map: MapperConfig = Field(default_factory=lambda: MapperConfig(resolution=0.1, max_range_m=10.0))
    poses: Literal["ground_truth", "rio"] = "ground_truth"
    rio: RIOSettings = Field(default_factory=lambda: RIOSettings(motion_model="body_3d"))


class GroundTruthMapping:
    name = "mapping"

    def __init__(self, cfg: MappingConfig = MappingConfig()) -> None:
        self.cfg = cfg

    def run(self, inputs: BackEndInputs) -> BackEndResult:
        seq = inputs.seq
        if inputs.clouds is None:
            raise ValueError(f"{seq.meta.name}: mapping needs a front end's clouds")
        if self.cfg.poses == "rio":
            poses, _ = radar_inertial_odometry(seq, inputs.start_pose(origin_without_truth=True), self.cfg.rio)
        elif seq.pose_gt is None:
            raise MissingInput(f"{seq.meta.name}: mapping at ground-truth poses needs ground truth (or poses: rio)")
        else:
            poses = seq.pose_gt
        m = build_map(poses, [inputs.clouds[i] for i in range(seq.n_frames)], self.cfg.map)
        return BackEndResult("mapping", np.asarray(seq.t, float), None, None, map=m)
