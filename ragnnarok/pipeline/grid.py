"""The 20-frame probabilistic occupancy grid of static detections (the GNN's input nodes).

As in the authors' code: cell centres ``-half + res * k`` (51 centres per axis for
0.2 m over +/-5 m); points outside +/-``half`` are dropped, the rest snap to the
nearest centre per axis. A cell's probability is the number of the last ``n_frames``
frames whose binary grid contains it, divided by ``n_frames`` (always, also while the
window is filling). Past frames are re-expressed in the current base frame through the
dead-reckoned odometry pose. A cell is labelled valid (training) when it holds a valid
detection from the window.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ragnnarok.geometry import invert, transform_points


@dataclass(frozen=True)
class GridNodes:
    """Occupied cells of the current frame (base frame), sorted by cell id.

    ``nodes``: ``(M, 4)`` ``[cx, cy, 0, p]``; ``cells``: ``(M,)`` flat cell ids;
    ``labels``: ``(M,)`` 1 where the cell holds a valid detection (if validity was given).
    """

    nodes: NDArray[np.float32]
    cells: NDArray[np.int64]
    labels: NDArray[np.int8] | None


class OccupancyHistory:
    def __init__(self, resolution_m: float = 0.2, half_extent_m: float = 5.0, n_frames: int = 20) -> None:
        if resolution_m <= 0 or half_extent_m <= 0 or n_frames < 1:
            raise ValueError("resolution_m and half_extent_m must be > 0 and n_frames >= 1")
        self.res = float(resolution_m)
        self.half = float(half_extent_m)
        self.n_frames = int(n_frames)
        self.n_cells = int(round(2 * self.half / self.res)) + 1
        self.centres = -self.half + self.res * np.arange(self.n_cells)
        self.reset()

    def reset(self) -> None:
        self._frames: deque[tuple[NDArray[np.float64], NDArray[np.bool_] | None]] = deque(maxlen=self.n_frames)

    def cell_ids(self, points_base: NDArray[np.floating]) -> NDArray[np.int64]:
        """Flat cell id of each point (``-1`` outside the grid)."""
        p = np.asarray(points_base, dtype=float)
        if len(p) == 0:
            return np.zeros(0, np.int64)
        inside = (np.abs(p[:, 0]) <= self.half) & (np.abs(p[:, 1]) <= self.half)
        ix = np.clip(np.rint((p[:, 0] + self.half) / self.res).astype(np.int64), 0, self.n_cells - 1)
        iy = np.clip(np.rint((p[:, 1] + self.half) / self.res).astype(np.int64), 0, self.n_cells - 1)
        return np.where(inside, ix * self.n_cells + iy, -1)

    def update(self, T_odom_base: NDArray[np.float64], points_base: NDArray[np.floating],
               valid: NDArray[np.bool_] | None = None) -> GridNodes:
        """Add this frame's static detections ``(K, 2)`` (base frame) and return the grid nodes."""
        pts = np.asarray(points_base, dtype=float).reshape(-1, 2)
        self._frames.append((transform_points(T_odom_base, pts), None if valid is None else np.asarray(valid, bool)))
        T_base_odom = invert(T_odom_base)
        all_pts = np.concatenate([f[0] for f in self._frames])
        fid = np.concatenate([np.full(len(f[0]), k) for k, f in enumerate(self._frames)])
        cells = self.cell_ids(transform_points(T_base_odom, all_pts))
        ok = cells >= 0
        cells, fid = cells[ok], fid[ok]
        # binary grid per frame, then count frames per cell
        pair = np.unique(fid * (self.n_cells**2) + cells)
        ucell, counts = np.unique(pair % (self.n_cells**2), return_counts=True)
        ix, iy = ucell // self.n_cells, ucell % self.n_cells
        nodes = np.column_stack([self.centres[ix], self.centres[iy], np.zeros(len(ucell)),
                                 counts / self.n_frames]).astype(np.float32)
        labels = None
        if all(f[1] is not None for f in self._frames):
            vflag = np.concatenate([f[1] for f in self._frames])[ok]  # type: ignore[misc]
            valid_cells = np.unique(cells[vflag])
            labels = np.isin(ucell, valid_cells).astype(np.int8)
        return GridNodes(nodes, ucell.astype(np.int64), labels)
