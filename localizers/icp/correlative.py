"""Brute-force correlative pose search on a likelihood grid (one resolution, as in Olson's
real-time correlative scan matching, 2009): where a local matcher (ICP) cannot reach the right
pose from a prediction that is metres off, score every pose of a window and start ICP there.

A point map becomes a boolean "hit" grid: a cell is a hit when a map point lies within
``hit_radius_m`` of it. A pose's score is the share of scan points that land on hits. The
search evaluates every translation of a square window (``step_m`` apart) for every heading of
a window (``yaw_step_rad`` apart) in one vectorised lookup per heading. Frames: the map points
and the returned pose are in the map's frame (for loop closure: the candidate keyframe's
frame); the scan is in its own base frame.

For windows of many metres, ``search_bnb`` finds the same best score with a two-level branch and
bound over the translations (as Cartographer's multi-resolution correlative matcher, with one
coarse level): blocks of ``block x block`` lattice translations are scored on a max-pooled grid,
an upper bound of every translation inside, and only blocks whose bound beats the best pose found
so far are searched at full resolution.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ragnnarok import stable_math as sm

try:  # the compiled branch and bound (localizers/icp/correlative_kernel.py); else the numpy loop
    from localizers.icp import correlative_kernel as _kernel
except ImportError:  # pragma: no cover - numba is a dependency; kept for a stripped install
    _kernel = None


@dataclass(frozen=True)
class CorrelativeResult:
    """The best pose of the window, its score (share of scan points on hits) and the best score
    at least ``min_separation_m`` away from it (how ambiguous the window is)."""

    T_map_base: NDArray[np.float64]
    score: float
    runner_up: float


class CorrelativeGrid:
    """The hit grid of ``points_map`` (m, map frame)."""

    def __init__(self, points_map: NDArray[np.floating], resolution_m: float = 0.1, hit_radius_m: float = 0.25,
                 pad_m: float = 4.0) -> None:
        from scipy.ndimage import distance_transform_edt

        p = np.asarray(points_map, float).reshape(-1, 2)
        p = p[np.isfinite(p).all(1)]
        if len(p) == 0:
            raise ValueError("correlative grid: the map has no points")
        self.res = float(resolution_m)
        self.pad_m, self.hit_radius_m = float(pad_m), float(hit_radius_m)
        self.origin = p.min(0) - pad_m
        shape = np.ceil((p.max(0) + pad_m - self.origin) / self.res).astype(int) + 1
        occ = np.zeros(shape, bool)
        ij = np.floor((p - self.origin) / self.res).astype(int)
        occ[ij[:, 0], ij[:, 1]] = True
        self.hits = distance_transform_edt(~occ) * self.res <= hit_radius_m
        self.shape = np.array(shape)
        # the same grid with a one-cell border of misses, flattened: a lookup clips its indices
        # onto the border instead of masking the ones outside (same scores, fewer array passes)
        padded = np.zeros((shape[0] + 2, shape[1] + 2), bool)
        padded[1:-1, 1:-1] = self.hits
        self._flat = padded.ravel()
        self._width = shape[1] + 2
        self._pooled: dict[tuple[int, int], np.ndarray] = {}  # (step cells, block) -> bordered max-pooled grid

    def _pool(self, k: int, block: int) -> np.ndarray:
        """The bordered, flattened grid ``M[c] = max over u, v < block of hits[c + (k u, k v)]``: where
        a point lands on a miss of ``M`` at a block's first translation, it misses at every
        translation of the block (``k`` cells apart), so a block's score on ``M`` bounds theirs."""
        key = (k, block)
        if key not in self._pooled:
            n_i, n_j = (int(v) for v in self.shape)
            m = np.zeros((n_i, n_j), bool)
            for u in range(block):
                for v in range(block):
                    du, dv = k * u, k * v
                    if du < n_i and dv < n_j:
                        m[: n_i - du, : n_j - dv] |= self.hits[du:, dv:]
            padded = np.zeros((n_i + 2, n_j + 2), bool)
            padded[1:-1, 1:-1] = m
            self._pooled[key] = padded.ravel()
        return self._pooled[key]

    @staticmethod
    def _scan(points_base: NDArray[np.floating], max_points: int) -> NDArray[np.float64]:
        """The scan's finite points, an evenly spread subset of at most ``max_points`` (the score is
        a share, so it keeps its meaning)."""
        p = np.asarray(points_base, float).reshape(-1, 2)
        p = p[np.isfinite(p).all(1)]
        return p[np.linspace(0, len(p) - 1, max_points).astype(int)] if len(p) > max_points else p

    def _cells(self, p: NDArray[np.float64], cx: float, cy: float, yaws: NDArray[np.float64]) -> NDArray[np.int64]:
        """The grid cell (i, j) of each scan point at each heading, translated to (cx, cy): (n_yaw, N, 2)."""
        c, s = sm.cos(yaws)[:, None], sm.sin(yaws)[:, None]
        w = np.stack([c * p[None, :, 0] - s * p[None, :, 1] + cx, s * p[None, :, 0] + c * p[None, :, 1] + cy], -1)
        return np.floor((w - self.origin) / self.res).astype(np.int64)

    def search(self, points_base: NDArray[np.floating], center: NDArray[np.floating], half_xy_m: float,
               half_yaw_rad: float, step_m: float = 0.2, yaw_step_rad: float = 0.035, max_points: int = 120,
               min_separation_m: float = 0.5) -> CorrelativeResult:
        """Score every pose within ``half_xy_m`` (square) and ``half_yaw_rad`` of ``center``."""
        p = self._scan(points_base, max_points)
        if len(p) == 0:  # an empty scan fits nowhere (a score of 0, never NaN)
            return CorrelativeResult(np.asarray(center, float).copy(), 0.0, 0.0)
        cx, cy, cyaw = (float(v) for v in center)
        k = max(1, int(round(step_m / self.res)))
        n_xy = int(np.floor(half_xy_m / (k * self.res)))
        offs = np.arange(-n_xy, n_xy + 1) * k  # cells
        ox, oy = np.meshgrid(offs, offs, indexing="ij")
        ox, oy = ox.ravel(), oy.ravel()
        n_yaw = int(np.floor(half_yaw_rad / yaw_step_rad)) if yaw_step_rad > 0 else 0
        yaws = cyaw + np.arange(-n_yaw, n_yaw + 1) * yaw_step_rad
        scores = np.empty((len(yaws), len(ox)))
        n_i, n_j = int(self.shape[0]), int(self.shape[1])
        for a, base in enumerate(self._cells(p, cx, cy, yaws)):
            # +1: the border; an index outside the grid lands on the border's misses
            i = np.clip(base[:, :1] + ox[None, :] + 1, 0, n_i + 1)
            j = np.clip(base[:, 1:] + oy[None, :] + 1, 0, n_j + 1)
            scores[a] = self._flat[i * self._width + j].sum(0) / len(p)
        a, b = np.unravel_index(int(np.argmax(scores)), scores.shape)
        best = np.array([cx + ox[b] * self.res, cy + oy[b] * self.res, yaws[a]])
        # the best score of poses at least min_separation_m from the winner (any heading)
        dx = (ox - ox[b]) * self.res
        dy = (oy - oy[b]) * self.res
        far = np.hypot(dx, dy) >= min_separation_m
        runner = float(scores[:, far].max()) if far.any() else 0.0
        return CorrelativeResult(best, float(scores[a, b]), runner)

    def search_bnb(self, points_base: NDArray[np.floating], center: NDArray[np.floating], half_xy_m: float,
                   half_yaw_rad: float, step_m: float = 0.2, yaw_step_rad: float = 0.035, max_points: int = 120,
                   min_separation_m: float = 0.5, block: int = 4, compiled: bool = True) -> CorrelativeResult:
        """``search`` over the same poses by branch and bound: the same best score (a tie between
        poses may resolve to another of them). ``runner_up`` is a lower bound here: the best score
        at least ``min_separation_m`` from the winner among the blocks that were searched."""
        p = self._scan(points_base, max_points)
        if len(p) == 0:
            return CorrelativeResult(np.asarray(center, float).copy(), 0.0, 0.0)
        cx, cy, cyaw = (float(v) for v in center)
        k = max(1, int(round(step_m / self.res)))
        if (block - 1) * k * self.res + self.hit_radius_m + self.res >= self.pad_m:
            # a point left of the grid at a block's first translation could reach a hit within the
            # block, where the pooled grid (a miss out there) would not bound it: score every pose
            return self.search(points_base, center, half_xy_m, half_yaw_rad, step_m, yaw_step_rad, max_points,
                               min_separation_m)
        n_xy = int(np.floor(half_xy_m / (k * self.res)))
        lattice = np.arange(-n_xy, n_xy + 1)  # translations in steps, as in ``search``
        first = lattice[::block]  # each block's first translation (steps); a block spans first .. first + block - 1
        bx, by = np.meshgrid(first, first, indexing="ij")
        bx, by = bx.ravel(), by.ravel()
        n_yaw = int(np.floor(half_yaw_rad / yaw_step_rad)) if yaw_step_rad > 0 else 0
        yaws = cyaw + np.arange(-n_yaw, n_yaw + 1) * yaw_step_rad
        n_i, n_j = int(self.shape[0]), int(self.shape[1])
        pooled = self._pool(k, block)
        bases = self._cells(p, cx, cy, yaws)
        if compiled and _kernel is not None:  # the same search, compiled (``compiled=False``: the loop below)
            sc, a, gx, gy, found = _kernel.branch_and_bound(self._flat, pooled, self._width, n_i, n_j, bases,
                                                             bx.astype(np.int64), by.astype(np.int64), k, block, n_xy)
            best = np.array([cx + gx * k * self.res, cy + gy * k * self.res, yaws[a]])
            far = np.hypot((found[:, 2] - gx) * k * self.res, (found[:, 3] - gy) * k * self.res) >= min_separation_m
            runner = int(found[far, 0].max()) if far.any() else 0
            return CorrelativeResult(best, int(sc) / len(p), runner / len(p))
        bounds = np.empty((len(yaws), len(bx)))
        for a, base in enumerate(bases):
            i = np.clip(base[:, :1] + bx[None, :] * k + 1, 0, n_i + 1)
            j = np.clip(base[:, 1:] + by[None, :] * k + 1, 0, n_j + 1)
            bounds[a] = pooled[i * self._width + j].sum(0)
        order = np.argsort(-bounds, axis=None, kind="stable")
        best_score, best, found = -1, np.array([cx, cy, cyaw]), []
        inner = np.arange(block)
        for flat in order:
            a, b = divmod(int(flat), len(bx))
            if bounds[a, b] <= best_score:
                break  # no translation of this block (nor of any later one) can beat the best
            ox = bx[b] + inner
            oy = by[b] + inner
            ox, oy = ox[ox <= n_xy], oy[oy <= n_xy]
            gx, gy = np.meshgrid(ox, oy, indexing="ij")
            gx, gy = gx.ravel(), gy.ravel()
            base = bases[a]
            i = np.clip(base[:, :1] + gx[None, :] * k + 1, 0, n_i + 1)
            j = np.clip(base[:, 1:] + gy[None, :] * k + 1, 0, n_j + 1)
            sc = self._flat[i * self._width + j].sum(0)
            m = int(np.argmax(sc))
            pose = np.array([cx + gx[m] * k * self.res, cy + gy[m] * k * self.res, yaws[a]])
            found.append((int(sc[m]), pose))
            if sc[m] > best_score:
                best_score, best = int(sc[m]), pose
        runner = max((sc for sc, pose in found if np.hypot(*(pose[:2] - best[:2])) >= min_separation_m), default=0)
        return CorrelativeResult(best, best_score / len(p), runner / len(p))
