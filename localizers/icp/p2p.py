"""Our vectorised point-to-point ICP against a fixed map (2D, closed-form Kabsch)."""

from __future__ import annotations

import functools
import math

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from localizers.icp.base import ICPConfig, ICPResult
from localizers.icp.buckets import BucketIndex


class NearestField:
    """Nearest map point for every cell of a raster (one distance transform, then O(1) lookups).

    The neighbour of a query is the map point nearest to the centre of the query's cell,
    so the chosen point can differ from the exact one by at most a cell diagonal.
    """

    def __init__(self, points: NDArray[np.float64], res: float, margin: float) -> None:
        from scipy import ndimage

        self.res = res
        # half-cell offset: points on a lattice (occupied-cell centres) fall inside field cells, not on their edges
        self.lo = points.min(0) - margin - 0.5 * res
        shape = (np.ceil((points.max(0) + margin - self.lo) / res).astype(int) + 1)[::-1]  # (rows=y, cols=x)
        ij = np.floor((points - self.lo) / res).astype(np.int64)
        owner = np.full(tuple(shape), -1, np.int64)
        owner[ij[:, 1], ij[:, 0]] = np.arange(len(points))
        _, (ri, ci) = ndimage.distance_transform_edt(owner < 0, return_indices=True)
        self.nearest = owner[ri, ci]
        self.shape = shape

    @functools.cached_property
    def nearest32(self) -> NDArray[np.int32]:
        """:attr:`nearest` as int32, for the compiled lookups: half the bytes (fewer cache misses), the
        same values; made on first use."""
        return self.nearest.astype(np.int32)

    def query(self, q: NDArray[np.float64]) -> NDArray[np.int64]:
        """Index of the nearest map point per query, ``-1`` outside the raster."""
        c = np.floor((q[:, 0] - self.lo[0]) / self.res).astype(np.int64)
        r = np.floor((q[:, 1] - self.lo[1]) / self.res).astype(np.int64)
        inside = (r >= 0) & (r < self.shape[0]) & (c >= 0) & (c < self.shape[1])
        out = np.full(len(q), -1, np.int64)
        out[inside] = self.nearest[r[inside], c[inside]]
        return out


def _kabsch_step(x: float, y: float, yaw: float, th: float, csx: float, csy: float, cdx: float, cdy: float
                 ) -> tuple[float, float, float, float, float]:
    """``T <- dT * T`` for one Kabsch step (``dT`` acts in the world frame): the rotation ``th`` (rad)
    and the translation that carries the scan pairs' centroid ``(csx, csy)`` onto the map pairs'
    ``(cdx, cdy)``. Returns the new ``(x, y, yaw)`` and that translation ``(tx, ty)`` (m)."""
    cth, sth = math.cos(th), math.sin(th)
    tx = cdx - (cth * csx - sth * csy)
    ty = cdy - (sth * csx + cth * csy)
    return cth * x - sth * y + tx, sth * x + cth * y + ty, math.atan2(math.sin(yaw + th), math.cos(yaw + th)), tx, ty


class PointToPointICP:
    """Point-to-point ICP (trimmed, closed-form 2D Kabsch) of a scan against a fixed map.

    Nearest neighbours (``cfg.nn``): ``'kdtree'``, the exact nearest map point, through
    :class:`BucketIndex`'s compiled search (``nn_kernel='compiled'``, with the iterations compiled
    too: :meth:`_align_compiled`) or scipy's k-d tree and the numpy steps (``'numpy'``, the
    reference; the same results to the last bit); ``'grid'``, a precomputed :class:`NearestField`."""

    name = "p2p"

    def __init__(self, cfg: ICPConfig, map_points_world: NDArray[np.floating]) -> None:
        self.cfg = cfg
        self.map = np.asarray(map_points_world, float)
        if len(self.map) == 0:
            raise ValueError("ICP needs a non-empty map")
        self.field: NearestField | None = None
        self.tree: cKDTree | None = None
        self.buckets: BucketIndex | None = None
        if cfg.nn == "grid":
            self.field = NearestField(self.map, cfg.nn_grid_m, cfg.max_correspondence_m + 1.0)
        elif cfg.nn_kernel == "compiled":
            self.buckets = BucketIndex(self.map, cfg.max_correspondence_m)
        else:
            self.tree = cKDTree(self.map)

    def _nn(self, pw: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
        """``(d, idx)``: distance to the nearest map point of each query ``pw (M, 2)`` (inf beyond
        ``max_correspondence_m``) and its index (0 where there is none)."""
        if self.tree is not None:
            d, idx = self.tree.query(pw, distance_upper_bound=self.cfg.max_correspondence_m)
            return d, np.where(np.isfinite(d), idx, 0)
        return self._nn_xy(np.ascontiguousarray(pw[:, 0]), np.ascontiguousarray(pw[:, 1]))

    def _nn_xy(self, x: NDArray[np.float64], y: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
        """:meth:`_nn` of the queries ``(x, y)`` (flat arrays)."""
        if self.tree is not None:
            return self._nn(np.column_stack([x, y]))
        if self.buckets is not None:
            return self.buckets.nearest(x, y, self.cfg.max_correspondence_m)
        if self.cfg.nn_kernel == "compiled":
            from localizers.icp.nn_kernel import field_nearest

            f = self.field
            return field_nearest(x, y, float(f.lo[0]), float(f.lo[1]), float(f.res), f.nearest32, self.map,
                                 float(self.cfg.max_correspondence_m))
        idx = self.field.query(np.column_stack([x, y]))  # type: ignore[union-attr]
        q = self.map[np.maximum(idx, 0)]
        d = np.hypot(x - q[:, 0], y - q[:, 1])
        d[(idx < 0) | (d > self.cfg.max_correspondence_m)] = np.inf
        return d, np.maximum(idx, 0)

    def _trimmed(self, d: NDArray[np.float64], ok: NDArray[np.int64]) -> NDArray[np.int64]:
        """The pairs ``ok`` (indices into ``d``) cut to the nearest ``trim_ratio`` share, at least
        ``min_pairs`` (in ``argpartition``'s order), or all of them."""
        cfg = self.cfg
        if cfg.trim_ratio < 1.0 and len(ok) > cfg.min_pairs:
            keep = max(cfg.min_pairs, int(math.ceil(cfg.trim_ratio * len(ok))))
            return ok[np.argpartition(d[ok], keep - 1)[:keep]]
        return ok

    def align(self, points_base: NDArray[np.floating], T_init: NDArray[np.floating]) -> ICPResult:
        cfg = self.cfg
        p = np.asarray(points_base, float)
        p = p[np.isfinite(p).all(1)] if len(p) else p.reshape(0, 2)
        T = np.asarray(T_init, float).copy()
        n_pairs, rmse, converged, it = 0, float("inf"), False, 0
        if len(p) < cfg.min_pairs:
            return ICPResult(T, False, len(p), 0.0, rmse, 0, False)
        px, py = p[:, 0].copy(), p[:, 1].copy()
        pw = np.empty_like(p)
        x, y, yaw = float(T[0]), float(T[1]), float(T[2])
        if self.buckets is not None:
            return self._align_compiled(px, py, pw, x, y, yaw)
        for it in range(1, cfg.max_iterations + 1):
            c, s = math.cos(yaw), math.sin(yaw)
            pw[:, 0] = c * px - s * py + x
            pw[:, 1] = s * px + c * py + y
            d, idx = self._nn(pw)
            ok = self._trimmed(d, np.flatnonzero(d < np.inf))
            n_pairs = len(ok)
            if n_pairs < cfg.min_pairs:
                return ICPResult(np.array([x, y, yaw]), False, n_pairs, n_pairs / len(p), rmse, it, False)
            src, dst = pw[ok], self.map[idx[ok]]
            cs, cd = src.sum(0) / n_pairs, dst.sum(0) / n_pairs
            a, b = src - cs, dst - cd
            th = math.atan2(float((a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]).sum()), float((a * b).sum()))
            x, y, yaw, tx, ty = _kabsch_step(x, y, yaw, th, cs[0], cs[1], cd[0], cd[1])
            dk = d[ok]
            rmse = math.sqrt(float((dk * dk).sum()) / n_pairs)
            if math.hypot(tx, ty) < cfg.convergence_m and abs(th) < cfg.convergence_rad:
                converged = True
                break
        T = np.array([x, y, yaw])
        return ICPResult(T, True, n_pairs, n_pairs / len(p), rmse, it, converged)

    def _align_compiled(self, px: NDArray[np.float64], py: NDArray[np.float64], pw: NDArray[np.float64],
                        x: float, y: float, yaw: float) -> ICPResult:
        """:meth:`align`'s iterations with the bucket search, each in two compiled calls around the
        trimming (:func:`~localizers.icp.nn_kernel.place_and_match`,
        :func:`~localizers.icp.nn_kernel.kabsch_sums`): numpy's operations in numpy's order, so
        the same result as the numpy steps to the last bit (tested). The trimming stays numpy's
        ``argpartition``, whose order the sums follow."""
        from localizers.icp.nn_kernel import kabsch_sums, place_and_match

        cfg, b = self.cfg, self.buckets
        assert b is not None
        lo_x, lo_y, corr = float(b.lo[0]), float(b.lo[1]), float(cfg.max_correspondence_m)
        n_pairs, rmse, converged, it = 0, float("inf"), False, 0
        for it in range(1, cfg.max_iterations + 1):
            c, s = math.cos(yaw), math.sin(yaw)
            d, idx, ok = place_and_match(px, py, x, y, c, s, lo_x, lo_y, b.cell, b.nx, b.ny, b.start, b.px, b.py,
                                         b.index, corr, pw)
            ok = self._trimmed(d, ok)
            n_pairs = len(ok)
            if n_pairs < cfg.min_pairs:
                return ICPResult(np.array([x, y, yaw]), False, n_pairs, n_pairs / len(px), rmse, it, False)
            csx, csy, cdx, cdy, cross, dot, sq = kabsch_sums(pw, self.map, idx, ok, d)
            th = math.atan2(cross, dot)
            x, y, yaw, tx, ty = _kabsch_step(x, y, yaw, th, csx, csy, cdx, cdy)
            rmse = math.sqrt(sq / n_pairs)
            if math.hypot(tx, ty) < cfg.convergence_m and abs(th) < cfg.convergence_rad:
                converged = True
                break
        return ICPResult(np.array([x, y, yaw]), True, n_pairs, n_pairs / len(px), rmse, it, converged)
