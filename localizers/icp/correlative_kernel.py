"""Compiled (numba) branch and bound of ``correlative.CorrelativeGrid.search_bnb``: the same bounds,
the same order of blocks (by bound, a tie to the earlier one), the same first best pose within a
block, so the same result as the numpy loop (tested), without its Python overhead per block.

Inputs are the grid's bordered flattened hit and max-pooled arrays (``width`` columns, ``n_i`` x
``n_j`` cells inside the border), the scan points' cells at each heading (n_yaw, N, 2), the first
translation of each block (steps) and the lattice's half-width ``n_xy`` (steps of ``k`` cells).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ragnnarok.numba_cache import configure

configure()  # numba's cache folder named by the compiled sources: an edited callee is never served stale


@njit(cache=True)
def _score(grid, base, a, ox, oy, k, width, n_i, n_j):
    """Hits of heading ``a``'s points shifted by ``(ox, oy)`` steps (an index outside lands on the border)."""
    total = 0
    for t in range(base.shape[1]):
        i = min(max(base[a, t, 0] + ox * k + 1, 0), n_i + 1)
        j = min(max(base[a, t, 1] + oy * k + 1, 0), n_j + 1)
        total += grid[i * width + j]
    return total


@njit(cache=True)
def branch_and_bound(flat, pooled, width, n_i, n_j, base, bx, by, k, block, n_xy):
    """Best score and its heading index and translation (steps); then, per searched block, its best
    score, heading index and translation (for the runner-up)."""
    n_yaw, n_b = base.shape[0], bx.shape[0]
    bounds = np.empty(n_yaw * n_b)
    for a in range(n_yaw):
        for b in range(n_b):
            bounds[a * n_b + b] = _score(pooled, base, a, bx[b], by[b], k, width, n_i, n_j)
    order = np.argsort(-bounds, kind="mergesort")
    best, best_a, best_x, best_y = -1, 0, 0, 0
    found = np.empty((n_yaw * n_b, 4), np.int64)
    n_found = 0
    for f in order:
        if bounds[f] <= best:
            break  # no translation of this block (nor of any later one) can beat the best
        a, b = f // n_b, f % n_b
        blk, blk_x, blk_y = -1, 0, 0
        for u in range(block):
            gx = bx[b] + u
            if gx > n_xy:
                break
            for v in range(block):
                gy = by[b] + v
                if gy > n_xy:
                    break
                sc = _score(flat, base, a, gx, gy, k, width, n_i, n_j)
                if sc > blk:
                    blk, blk_x, blk_y = sc, gx, gy
        found[n_found, 0], found[n_found, 1], found[n_found, 2], found[n_found, 3] = blk, a, blk_x, blk_y
        n_found += 1
        if blk > best:
            best, best_a, best_x, best_y = blk, a, blk_x, blk_y
    return best, best_a, best_x, best_y, found[:n_found]
