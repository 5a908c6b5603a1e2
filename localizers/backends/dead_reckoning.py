"""Dead reckoning from the first ground-truth pose: the floor every localizer must beat."""

from __future__ import annotations

from typing import Literal

import numpy as np

from localizers.backends.base import BackEndConfig, BackEndInputs, BackEndResult
from ragnnarok.data.errors import MissingInput
from ragnnarok.data.sequence import Sequence
from ragnnarok.odometry import anchor, integrate_sequence


class DeadReckoningConfig(BackEndConfig):
    """``source``: ``integrate`` (wheel speed + yaw rate frame by frame) or ``odom_pose`` (the
    sequence's own odometry poses, e.g. a log's, anchored at the start pose)."""

    yaw_rate_source: Literal["gyro", "wheel"] = "gyro"
    source: Literal["integrate", "odom_pose"] = "integrate"


class DeadReckoning:
    """Odometry alone, anchored at the start pose (no clouds, no map)."""

    name = "dead_reckoning"

    def __init__(self, cfg: DeadReckoningConfig = DeadReckoningConfig()) -> None:
        self.cfg = cfg

    def run(self, inputs: BackEndInputs) -> BackEndResult:
        seq = inputs.seq
        if self.cfg.source == "odom_pose":
            if seq.odom_pose is None:
                raise MissingInput(f"{seq.meta.name}: dead_reckoning source 'odom_pose' needs odometry poses")
            poses = anchor(seq.odom_pose, inputs.start_pose(origin_without_truth=True))
        else:
            if seq.odom is None:
                raise MissingInput(f"{seq.meta.name}: dead reckoning needs wheel odometry (v, omega); this source has none")
            poses = dead_reckoning(seq, inputs.start_pose(origin_without_truth=True), self.cfg.yaw_rate_source)
        return BackEndResult("dead_reckoning", np.asarray(seq.t, float), poses, np.zeros(seq.n_frames, bool))


def dead_reckoning(seq: Sequence, T_world_start: np.ndarray | None = None, yaw_rate_source: str = "gyro") -> np.ndarray:
    """``(F, 3)`` ``T_world_base`` from integrating wheel speed + yaw rate frame to frame, anchored at
    ``T_world_start`` (default: the first ground-truth pose, as localization in a known map starts)."""
    if T_world_start is None:
        if seq.pose_gt is None:
            raise ValueError(f"{seq.meta.name}: no ground truth to anchor dead reckoning; pass T_world_start")
        T_world_start = seq.pose_gt[0]
    return anchor(integrate_sequence(seq, yaw_rate_source), T_world_start)
