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

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ragnnarok.geometry import transform_points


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
        # ring buffer of the window: points in the odom frame, frame stamp, validity
        self._pts = np.zeros((0, 2))
        self._stamp = np.zeros(0, np.int64)
        self._valid: NDArray[np.bool_] | None = np.zeros(0, bool)
        self._count = 0
        self._occ = np.zeros((self.n_frames, self.n_cells * self.n_cells), bool)

    def kept_mask(self, cells: NDArray[np.int64]) -> NDArray[np.bool_]:
        """A lookup table over all cells, true at ``cells``."""
        m = np.zeros(self.n_cells * self.n_cells, bool)
        m[cells] = True
        return m

    def kept_detections(self, points_base: NDArray[np.floating], selected: NDArray[np.bool_],
                        kept_cells: NDArray[np.int64]) -> NDArray[np.bool_]:
        """The ``selected`` detections ``(N, 2+)`` (base frame) whose cell is one of ``kept_cells``."""
        cid = self.cell_ids(points_base[:, :2])
        return selected & (cid >= 0) & self.kept_mask(kept_cells)[np.maximum(cid, 0)]

    def cell_ids(self, points_base: NDArray[np.floating]) -> NDArray[np.int64]:
        """Flat cell id of each point (``-1`` outside the grid)."""
        p = np.asarray(points_base, dtype=float)
        if len(p) == 0:
            return np.zeros(0, np.int64)
        return self._ids(p[:, 0], p[:, 1])

    def _ids(self, x: NDArray[np.float64], y: NDArray[np.float64]) -> NDArray[np.int64]:
        inside = (np.abs(x) <= self.half) & (np.abs(y) <= self.half)
        ix = np.rint((x + self.half) / self.res).astype(np.int64)
        iy = np.rint((y + self.half) / self.res).astype(np.int64)
        return np.where(inside, ix * self.n_cells + iy, -1)

    def update(self, T_odom_base: NDArray[np.float64], points_base: NDArray[np.floating],
               valid: NDArray[np.bool_] | None = None) -> GridNodes:
        """Add this frame's static detections ``(K, 2)`` (base frame) and return the grid nodes."""
        pts = np.asarray(points_base, dtype=float).reshape(-1, 2)
        k = self._count
        self._count += 1
        keep = self._stamp > k - self.n_frames  # drop the frame leaving the window
        self._pts = np.concatenate([self._pts[keep], transform_points(T_odom_base, pts)])
        self._stamp = np.concatenate([self._stamp[keep], np.full(len(pts), k, np.int64)])
        if valid is None or self._valid is None:
            self._valid = None
        else:
            self._valid = np.concatenate([self._valid[keep], np.asarray(valid, bool)])
        # re-express the whole window in the current base frame and snap, in one pass
        tx, ty, yaw = T_odom_base
        c, s_ = np.cos(yaw), np.sin(yaw)
        dx, dy = self._pts[:, 0] - tx, self._pts[:, 1] - ty
        cells = self._ids(c * dx + s_ * dy, -s_ * dx + c * dy)
        ok = cells >= 0
        # binary grid per frame (rows of a reused boolean buffer), then frames per cell
        occ = self._occ
        occ[:] = False
        occ[self._stamp[ok] % self.n_frames, cells[ok]] = True
        counts_all = occ.sum(0)
        ucell = np.flatnonzero(counts_all)
        counts = counts_all[ucell]
        ix, iy = ucell // self.n_cells, ucell % self.n_cells
        nodes = np.column_stack([self.centres[ix], self.centres[iy], np.zeros(len(ucell)),
                                 counts / self.n_frames]).astype(np.float32)
        labels = None
        if self._valid is not None:
            vmask = np.zeros(self.n_cells * self.n_cells, bool)
            vmask[cells[ok & self._valid]] = True
            labels = vmask[ucell].astype(np.int8)
        return GridNodes(nodes, ucell.astype(np.int64), labels)
