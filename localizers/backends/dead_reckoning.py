"""Dead reckoning (wheel speed + gyro yaw rate) from the first ground-truth pose: the floor."""

from __future__ import annotations

import numpy as np

from localizers.backends.base import BackEndResult
from ragnnarok.data.sequence import Sequence
from ragnnarok.geometry import compose
from ragnnarok.pipeline.odometry import DeadReckoning


def dead_reckoning(seq: Sequence, T_world_start: np.ndarray | None = None, yaw_rate_source: str = "gyro") -> BackEndResult:
    """Integrate odometry frame to frame; the odom frame is anchored at ``T_world_start``
    (default: the first ground-truth pose, as localization in a known map starts)."""
    if T_world_start is None:
        if seq.pose_gt is None:
            raise ValueError(f"{seq.meta.name}: no ground truth to anchor dead reckoning; pass T_world_start")
        T_world_start = seq.pose_gt[0]
    dr = DeadReckoning(yaw_rate_source)
    T_odom = np.array([dr.update(fr) for fr in seq])
    poses = compose(np.broadcast_to(np.asarray(T_world_start, float), T_odom.shape), T_odom)
    return BackEndResult("dead_reckoning", np.asarray(seq.t, float), poses, np.zeros(seq.n_frames, bool))
