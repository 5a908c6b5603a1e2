"""Occupancy mapping of a front end's clouds at the ground-truth poses (no localization).

Isolates map quality from pose quality: the map is compared with the reference map by the
runner (the spec says ``builds_map``, no trajectory)."""

from __future__ import annotations

import numpy as np
from pydantic import Field

from ragnnarok.data.errors import MissingInput
from localizers.backends.base import BackEndConfig, BackEndInputs, BackEndResult
from localizers.mapping.occupancy import MapperConfig, build_map


class MappingConfig(BackEndConfig):
    """The map built from the clouds at the ground-truth poses."""

    map: MapperConfig = Field(default_factory=lambda: MapperConfig(resolution=0.1, max_range_m=10.0))


class GroundTruthMapping:
    name = "mapping"

    def __init__(self, cfg: MappingConfig = MappingConfig()) -> None:
        self.cfg = cfg

    def run(self, inputs: BackEndInputs) -> BackEndResult:
        seq = inputs.seq
        if seq.pose_gt is None:
            raise MissingInput(f"{seq.meta.name}: mapping at ground-truth poses needs ground truth")
        if inputs.clouds is None:
            raise ValueError(f"{seq.meta.name}: mapping needs a front end's clouds")
        m = build_map(seq.pose_gt, [inputs.clouds[i] for i in range(seq.n_frames)], self.cfg.map)
        return BackEndResult("mapping", np.asarray(seq.t, float), None, None, map=m)
