"""Detection history: valid points are kept for ``n_frames`` frames, re-aligned each frame."""

from __future__ import annotations

from collections import deque

import numpy as np
from numpy.typing import NDArray

from ragnnarok.geometry import invert, transform_points


class DetectionHistory:
    def __init__(self, n_frames: int = 10) -> None:
        if n_frames < 1:
            raise ValueError("n_frames must be >= 1")
        self.n_frames = n_frames
        self.reset()

    def reset(self) -> None:
        self._frames: deque[NDArray[np.float64]] = deque(maxlen=self.n_frames)

    def update(self, T_odom_base: NDArray[np.float64], points_base: NDArray[np.floating]) -> NDArray[np.float32]:
        """Add this frame's points ``(K, 2)`` (base) and return the last ``n_frames`` frames' points
        in the current base frame."""
        self._frames.append(transform_points(T_odom_base, np.asarray(points_base, dtype=float).reshape(-1, 2)))
        pts = np.concatenate(list(self._frames))
        return transform_points(invert(T_odom_base), pts).astype(np.float32)
