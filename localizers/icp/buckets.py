"""The map's points in square buckets for the exact nearest-neighbour search of the ICP engines
(:func:`localizers.icp.nn_kernel.bucket_nearest`): the k-d tree's answers without its per-query
cost. ``nn_kernel: numpy`` keeps scipy's ``cKDTree`` instead (the reference)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from localizers.icp.nn_kernel import bucket_nearest


class BucketIndex:
    """The map's points bucketed in square cells of ``cell`` m (at least the correspondence
    distance), sorted by bucket, for :func:`localizers.icp.nn_kernel.bucket_nearest`: the exact
    nearest neighbour within the distance searches the query's bucket and its eight neighbours."""

    def __init__(self, points: NDArray[np.float64], cell: float) -> None:
        self.cell = float(cell)
        self.lo = points.min(0) - cell
        self.nx, self.ny = (int(v) for v in np.floor((points.max(0) + cell - self.lo) / cell) + 1)
        ij = np.floor((points - self.lo) / cell).astype(np.int64)
        bucket = ij[:, 1] * self.nx + ij[:, 0]
        order = np.argsort(bucket, kind="stable")
        self.index = order.astype(np.int64)
        self.start = np.zeros(self.nx * self.ny + 1, np.int64)
        np.cumsum(np.bincount(bucket, minlength=self.nx * self.ny), out=self.start[1:])
        self.px = np.ascontiguousarray(points[order, 0])
        self.py = np.ascontiguousarray(points[order, 1])

    def nearest(self, x: NDArray[np.float64], y: NDArray[np.float64], max_correspondence_m: float
                ) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
        """``(d, idx)`` of the queries ``(x, y)`` (flat, contiguous): as ``cKDTree.query`` with
        ``distance_upper_bound`` (inf and index 0 where no point is that near)."""
        return bucket_nearest(x, y, float(self.lo[0]), float(self.lo[1]), self.cell, self.nx, self.ny, self.start,
                              self.px, self.py, self.index, float(max_correspondence_m))

    def query(self, points: NDArray[np.floating], distance_upper_bound: float) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
        """``cKDTree.query(points, distance_upper_bound=...)`` for one neighbour: ``(d, idx)``, inf and
        the number of map points where none is nearer than the bound."""
        q = np.asarray(points, float).reshape(-1, 2)
        d, idx = self.nearest(np.ascontiguousarray(q[:, 0]), np.ascontiguousarray(q[:, 1]), distance_upper_bound)
        return d, np.where(np.isfinite(d), idx, len(self.index))


def exact_index(points: NDArray[np.floating], nn_kernel: str, cell: float):
    """The exact nearest-neighbour index of the map ``points`` that an engine scores with:
    :class:`BucketIndex` (buckets of ``cell`` m, at least the correspondence distance) where
    ``nn_kernel == 'compiled'``, else scipy's ``cKDTree`` (the reference). Both answer
    ``query(points, distance_upper_bound=...)`` with the same distances."""
    if len(points) == 0:
        raise ValueError("ICP needs a non-empty map")
    if nn_kernel == "compiled":
        return BucketIndex(np.asarray(points, float).reshape(-1, 2), cell)
    from scipy.spatial import cKDTree

    return cKDTree(points)
