"""The back-end interface: what every back end takes, returns and declares.

A back end is a class built from its typed config (``cls(cfg)``) with one method,
``run(inputs) -> BackEndResult``. Its :class:`~localizers.backends.registry.BackEndSpec`
declares what it needs (the front end's clouds, a prior map) and what it yields (a
trajectory to score, a map to compare with the reference, the scalar metrics it reports),
so that the runner, the report and the tables dispatch on the spec and never on a name.

Frames: clouds are ``points_base (N, 2)`` per frame; the prior map is
``map_points_world (M, 2)`` (occupied cell centres); poses are ``T_world_base``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from localizers.mapping.occupancy import OccupancyMap
from ragnnarok.config import StrictConfig
from ragnnarok.data.sequence import Ragged, Sequence


class BackEndConfig(StrictConfig):
    """Base of every back end's config: frozen, strict, unknown keys are errors."""


@dataclass(frozen=True)
class BackEndInputs:
    """What a back end gets for one sequence.

    ``clouds``: one front end's per-frame clouds (None for back ends that need none);
    ``map_points_world``: the prior map's occupied points (None unless the spec needs a map);
    ``T_world_start``: the start pose (None: the first ground-truth pose, where there is one);
    ``dataset``: the name of the matrix dataset the sequence comes from ("" outside a matrix).
    """

    seq: Sequence
    clouds: Ragged | None = None
    map_points_world: NDArray[np.float64] | None = None
    T_world_start: NDArray[np.float64] | None = None
    dataset: str = ""

    def start_pose(self, origin_without_truth: bool = False) -> NDArray[np.float64]:
        """``T_world_start`` if given, else the first ground-truth pose; without either, the origin
        where ``origin_without_truth`` (odometry of a recording without truth: its own start frame),
        else a ``ValueError`` (a localizer must be told where it starts)."""
        if self.T_world_start is not None:
            return np.asarray(self.T_world_start, float)
        if self.seq.pose_gt is None:
            if origin_without_truth:
                return np.zeros(3)
            raise ValueError(f"{self.seq.meta.name}: no ground truth for the start pose; pass T_world_start")
        return np.asarray(self.seq.pose_gt[0], float)


@dataclass
class BackEndResult:
    """``poses``: ``(N, 3)`` estimated ``T_world_base`` at the sequence's timestamps ``t`` (None for a
    back end that yields no trajectory). ``lost``: per frame, whether the back end considered
    itself lost. ``metrics``: the scalar per-run numbers its spec ``reports`` (they reach
    ``metrics.csv`` under these names). ``diagnostics``: anything else worth keeping (stored in
    the cell record). ``map``: the map it built, for back ends whose spec ``builds_map``.
    """

    name: str
    t: NDArray[np.float64]
    poses: NDArray[np.float64] | None
    lost: NDArray[np.bool_] | None = None
    metrics: dict[str, float] = field(default_factory=dict)
    diagnostics: dict[str, Any] = field(default_factory=dict)
    map: OccupancyMap | None = None


@runtime_checkable
class BackEnd(Protocol):
    """What every back end implements."""

    name: str

    def run(self, inputs: BackEndInputs) -> BackEndResult: ...
