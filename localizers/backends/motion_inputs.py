"""The filters' per-frame motion inputs read from a sequence's arrays, without building a
:class:`~ragnnarok.data.sequence.Frame` per frame (which costs more than the EKF step itself).

:func:`yaw_rates` gives, for every frame, the value :func:`ragnnarok.odometry.frame_yaw_rate`
gives for ``seq.frame(i)``, computed with the same operations (the IMU samples as float64,
their gyro z summed as numpy sums it, divided by their count); tested equal frame by frame.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ragnnarok.data.errors import MissingInput
from ragnnarok.data.sequence import Sequence


def yaw_rates(seq: Sequence, source: str = "gyro") -> NDArray[np.float64]:
    """``(F,)`` yaw rate (rad/s) per frame: the mean gyro z of the frame's IMU samples, else (or
    with ``source='wheel'``) the wheel odometry's omega. Raises :class:`MissingInput` naming the
    first frame with neither."""
    n = seq.n_frames
    out = np.empty(n)
    counts = seq.imu.counts() if source == "gyro" else np.zeros(n, np.int64)
    odom = None if seq.odom is None else np.asarray(seq.odom, dtype=float)
    for i in range(n):
        if counts[i]:
            out[i] = float(np.asarray(seq.imu[i], dtype=float)[:, 3].sum() / counts[i])
        elif odom is None:
            raise MissingInput(f"frame {i}: no wheel odometry and no IMU samples for the yaw rate")
        else:
            out[i] = float(odom[i, 1])
    return out
