"""Compiled (numba) point-to-line ICP: the loop of ``p2l.PointToLineICP.align`` with its
nearest-neighbour search on a bucket grid instead of a k-d tree, in one compiled call per
alignment. Same correspondences (the nearest map point within ``max_correspondence_m``; ties to the
lower index), same trimming, the same Gauss-Newton step and convergence test; the
sums run in another order, so poses agree with the numpy loop to rounding (tested on real scans).
On 200 Intel scan pairs 0.92 vs 2.97 ms per alignment (median, the grid built in it), 3.2x
(``scripts/bench_p2l_kernel.py``); Intel SLAM end to end 9.0 vs 21.8 s (README).

``build_grid``: map points (M, 2, world frame, m) bucketed in square cells of ``cell`` m (at least
the correspondence radius, so the 3 x 3 cells around a query hold every candidate); ``align``: one
alignment, returning the pose, whether it is usable, pairs, iterations, convergence, the last
normal matrix and its centre of rotation, and the RMSE of the last step (inf when there was none).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ragnnarok.numba_cache import configure

configure()  # numba's cache folder named by the compiled sources: an edited callee is never served stale


@njit(cache=True)
def build_grid(m, cell):
    """Bucket the map points ``m`` (M, 2) in cells of ``cell`` m: origin (x, y), cells (nx, ny),
    the start of each cell's run in ``items`` (nx * ny + 1) and the point indices by cell."""
    n = m.shape[0]
    ox, oy = m[0, 0], m[0, 1]
    mx, my = ox, oy
    for i in range(n):
        ox = min(ox, m[i, 0])
        oy = min(oy, m[i, 1])
        mx = max(mx, m[i, 0])
        my = max(my, m[i, 1])
    nx = int((mx - ox) / cell) + 1
    ny = int((my - oy) / cell) + 1
    starts = np.zeros(nx * ny + 1, np.int64)
    cid = np.empty(n, np.int64)
    for i in range(n):
        c = int((m[i, 0] - ox) / cell) * ny + int((m[i, 1] - oy) / cell)
        cid[i] = c
        starts[c + 1] += 1
    for c in range(nx * ny):
        starts[c + 1] += starts[c]
    items = np.empty(n, np.int64)
    fill = starts[:-1].copy()
    for i in range(n):
        items[fill[cid[i]]] = i
        fill[cid[i]] += 1
    return ox, oy, nx, ny, starts, items


@njit(cache=True, inline="always")
def _in_bucket(c, qx, qy, m, starts, items, best, bj):
    """``(best, bj)`` updated by the map points of bucket ``c``: a point replaces the best where it
    is nearer, or as near with a lower index (``bj`` -1: none yet)."""
    for t in range(starts[c], starts[c + 1]):
        j = items[t]
        dx = m[j, 0] - qx
        dy = m[j, 1] - qy
        d2 = dx * dx + dy * dy
        if d2 < best or (d2 == best and bj >= 0 and j < bj):
            best, bj = d2, j
    return best, bj


@njit(cache=True)
def _nearest(qx, qy, m, ox, oy, nx, ny, cell, starts, items, d2max):
    """Index and squared distance of the map point nearest ``(qx, qy)`` within ``sqrt(d2max)``
    (-1 where none; a tie goes to the lower index), from the 3 x 3 buckets around the query's."""
    gx = int(math.floor((qx - ox) / cell))
    gy = int(math.floor((qy - oy) / cell))
    best, bj = d2max, -1
    for ix in range(max(gx - 1, 0), min(gx + 2, nx)):
        for iy in range(max(gy - 1, 0), min(gy + 2, ny)):
            # the bucket's nearest edge: skipped where even that is farther than the best so far
            # (a margin far above the rounding of the bucketing, so no point as near is skipped)
            x0, y0 = ox + ix * cell, oy + iy * cell
            ex = max(x0 - qx, 0.0, qx - (x0 + cell))
            ey = max(y0 - qy, 0.0, qy - (y0 + cell))
            if ex * ex + ey * ey <= best + 1e-9:
                best, bj = _in_bucket(ix * ny + iy, qx, qy, m, starts, items, best, bj)
    return bj, best


@njit(cache=True)
def _nearest_from(qx, qy, m, ox, oy, nx, ny, cell, starts, items, d2max, j0):
    """:func:`_nearest` from the map point ``j0`` (the query's nearest at the last iteration):
    only the buckets (of ``cell`` m, finer than the correspondence distance) within ``j0``'s
    distance of the query are searched, which hold every point as near. The same answer as the
    full search; ``(-1, d2max)`` where ``j0`` is -1 or not within ``sqrt(d2max)`` (search in full then)."""
    if j0 < 0:
        return -1, d2max
    dx = m[j0, 0] - qx
    dy = m[j0, 1] - qy
    best, bj = dx * dx + dy * dy, j0
    if not best < d2max:
        return -1, d2max
    r = math.sqrt(best) + 1e-9  # a margin far above the rounding of the bucketing
    x0 = max(int(math.floor((qx - r - ox) / cell)), 0)
    x1 = min(int(math.floor((qx + r - ox) / cell)), nx - 1)
    y0 = max(int(math.floor((qy - r - oy) / cell)), 0)
    y1 = min(int(math.floor((qy + r - oy) / cell)), ny - 1)
    for ix in range(x0, x1 + 1):
        for iy in range(y0, y1 + 1):
            best, bj = _in_bucket(ix * ny + iy, qx, qy, m, starts, items, best, bj)
    return bj, best


@njit(cache=True)
def _normal_equations(sel_i, mj, wx, wy, m, nrm, lin_map, ctrx, ctry):
    """The Gauss-Newton system (upper triangle of ``A``, ``b``) and the squared residuals of the
    pairs ``(sel_i, mj)`` (scan points in the world ``wx, wy``; map points ``m`` with normals
    ``nrm`` where ``lin_map``: point to line, else point to point), the rotation about ``(ctrx, ctry)``."""
    n_pairs = sel_i.shape[0]
    A = np.zeros((3, 3))
    b = np.zeros(3)
    sq = 0.0
    for t in range(n_pairs):
        i, j = sel_i[t], mj[t]
        prx, pry = -(wy[i] - ctry), wx[i] - ctrx  # perp(src - centre)
        ex, ey = wx[i] - m[j, 0], wy[i] - m[j, 1]
        if lin_map[j]:  # point to line: one row (n, n . perp), residual n . e
            j0, j1 = nrm[j, 0], nrm[j, 1]
            j2 = j0 * prx + j1 * pry
            r = j0 * ex + j1 * ey
            A[0, 0] += j0 * j0
            A[0, 1] += j0 * j1
            A[0, 2] += j0 * j2
            A[1, 1] += j1 * j1
            A[1, 2] += j1 * j2
            A[2, 2] += j2 * j2
            b[0] += j0 * r
            b[1] += j1 * r
            b[2] += j2 * r
            sq += r * r
        else:  # point to point: rows (1, 0, perp_x) and (0, 1, perp_y)
            A[0, 0] += 1.0
            A[0, 2] += prx
            A[1, 1] += 1.0
            A[1, 2] += pry
            A[2, 2] += prx * prx + pry * pry
            b[0] += ex
            b[1] += ey
            b[2] += prx * ex + pry * ey
            sq += ex * ex + ey * ey
    return A, b, sq


@njit(cache=True)
def align(px, py, x, y, yaw, m, nrm, lin_map, ox, oy, nx, ny, cell, starts, items,
          max_corr, trim_ratio, min_pairs, max_iter, conv_m, conv_rad, fox, foy, fnx, fny, fcell, fstarts, fitems):
    """One point-to-line alignment of the scan ``(px, py)`` (base frame) from ``(x, y, yaw)``: the
    map's buckets of ``cell`` (the correspondence distance) for a point's first search, its finer
    buckets (``f*``) for the searches from its last nearest (:func:`_nearest_from`)."""
    n = px.shape[0]
    d2max = max_corr * max_corr
    idx = np.empty(n, np.int64)
    nnj = np.empty(n, np.int64)
    last_j = np.full(n, -1, np.int64)  # each scan point's nearest map point at the last iteration
    dist = np.empty(n)
    wx = np.empty(n)
    wy = np.empty(n)
    A = np.zeros((3, 3))
    ctrx, ctry = 0.0, 0.0
    n_pairs, it, converged = 0, 0, False
    last_sq, last_cnt = 0.0, 0  # the last step's squared residuals and pairs (its RMSE)
    for it in range(1, max_iter + 1):
        c, s = math.cos(yaw), math.sin(yaw)
        cnt = 0
        for i in range(n):
            qx = c * px[i] - s * py[i] + x
            qy = s * px[i] + c * py[i] + y
            wx[i], wy[i] = qx, qy
            bj, best = _nearest_from(qx, qy, m, fox, foy, fnx, fny, fcell, fstarts, fitems, d2max, last_j[i])
            if bj < 0:
                bj, best = _nearest(qx, qy, m, ox, oy, nx, ny, cell, starts, items, d2max)
            last_j[i] = bj
            if bj >= 0 and best < d2max:
                idx[cnt], nnj[cnt], dist[cnt] = i, bj, math.sqrt(best)
                cnt += 1
        sel_i, mj = idx[:cnt].copy(), nnj[:cnt].copy()
        if trim_ratio < 1.0 and cnt > min_pairs:  # keep the nearest share of the pairs
            keep = max(min_pairs, int(math.ceil(trim_ratio * cnt)))
            order = np.argsort(dist[:cnt], kind="mergesort")[:keep]
            sel_i, mj = sel_i[order], mj[order]
        n_pairs = sel_i.shape[0]
        if n_pairs < min_pairs:
            rm = math.sqrt(last_sq / last_cnt) if last_cnt > 0 else np.inf
            return x, y, yaw, False, n_pairs, it, False, A, ctrx, ctry, rm
        ctrx, ctry = 0.0, 0.0
        for t in range(n_pairs):
            ctrx += wx[sel_i[t]]
            ctry += wy[sel_i[t]]
        ctrx /= n_pairs
        ctry /= n_pairs
        A, b, sq = _normal_equations(sel_i, mj, wx, wy, m, nrm, lin_map, ctrx, ctry)
        A[1, 0], A[2, 0], A[2, 1] = A[0, 1], A[0, 2], A[1, 2]
        delta = np.linalg.solve(A + 1e-9 * np.eye(3), -b)
        dx, dy, dth = delta[0], delta[1], delta[2]
        cth, sth = math.cos(dth), math.sin(dth)  # rotate about the centre, then translate
        tx = ctrx + dx - (cth * ctrx - sth * ctry)
        ty = ctry + dy - (sth * ctrx + cth * ctry)
        x, y = cth * x - sth * y + tx, sth * x + cth * y + ty
        yaw = math.atan2(math.sin(yaw + dth), math.cos(yaw + dth))
        last_sq, last_cnt = sq, n_pairs
        if math.hypot(dx, dy) < conv_m and abs(dth) < conv_rad:
            converged = True
            break
    rm = math.sqrt(last_sq / last_cnt) if last_cnt > 0 else np.inf
    return x, y, yaw, True, n_pairs, it, converged, A, ctrx, ctry, rm


@njit(cache=True)
def _reduce(v, k):
    """``v[:k].sum()`` in numpy's order for a contiguous run: in sequence below eight values,
    its unrolled pairwise block at exactly eight."""
    if k == 8:
        return ((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7]))
    s = v[0]
    for t in range(1, k):
        s += v[t]
    return s


@njit(cache=True, inline="always")
def _nearest_in_cell(c, qx, qy, m, starts, items, k, bd, bj, have):
    """Offer cell ``c``'s points to the ``k`` best so far (``bd``/``bj``, ``have`` of them, ordered by
    squared distance, then index); returns the new count."""
    for t in range(starts[c], starts[c + 1]):
        j = items[t]
        dx = m[j, 0] - qx
        dy = m[j, 1] - qy
        d2 = dx * dx + dy * dy
        if have == k and (d2 > bd[k - 1] or (d2 == bd[k - 1] and j > bj[k - 1])):
            continue
        p = have if have < k else k - 1  # insertion by (distance, index)
        while p > 0 and (bd[p - 1] > d2 or (bd[p - 1] == d2 and bj[p - 1] > j)):
            bd[p] = bd[p - 1]
            bj[p] = bj[p - 1]
            p -= 1
        bd[p] = d2
        bj[p] = j
        if have < k:
            have += 1
    return have


@njit(cache=True)
def _k_nearest(qx, qy, m, ox, oy, nx, ny, cell, starts, items, k, bd, bj):
    """The ``k`` map points nearest ``(qx, qy)`` into ``bj`` (indices) and ``bd`` (squared
    distances), nearest first, ties to the lower index: square rings of buckets around the query's
    (each ring's own cells only) until the k-th is nearer than any point outside the searched
    square can be, the query's distance to its nearest open side (exact)."""
    gx = int(math.floor((qx - ox) / cell))
    gy = int(math.floor((qy - oy) / cell))
    have = 0
    r = 0
    while True:
        x0, x1, y0, y1 = gx - r, gx + r, gy - r, gy + r
        if r == 0:
            if 0 <= gx < nx and 0 <= gy < ny:
                have = _nearest_in_cell(gx * ny + gy, qx, qy, m, starts, items, k, bd, bj, have)
        else:  # the ring: rows y0 and y1 in full, columns x0 and x1 between them
            for ix in range(max(x0, 0), min(x1 + 1, nx)):
                if y0 >= 0:
                    have = _nearest_in_cell(ix * ny + y0, qx, qy, m, starts, items, k, bd, bj, have)
                if y1 < ny:
                    have = _nearest_in_cell(ix * ny + y1, qx, qy, m, starts, items, k, bd, bj, have)
            for iy in range(max(y0 + 1, 0), min(y1, ny)):
                if x0 >= 0:
                    have = _nearest_in_cell(x0 * ny + iy, qx, qy, m, starts, items, k, bd, bj, have)
                if x1 < nx:
                    have = _nearest_in_cell(x1 * ny + iy, qx, qy, m, starts, items, k, bd, bj, have)
        if x0 <= 0 and y0 <= 0 and x1 >= nx - 1 and y1 >= ny - 1:
            return  # every bucket searched
        if have == k:
            # an unseen point lies beyond a side of the square with buckets behind it; the bound is
            # shrunk by a relative 1e-9 so that rounding in the bucket index can only search more
            b = math.inf
            if x0 > 0:
                b = min(b, qx - (ox + x0 * cell))
            if x1 < nx - 1:
                b = min(b, ox + (x1 + 1) * cell - qx)
            if y0 > 0:
                b = min(b, qy - (oy + y0 * cell))
            if y1 < ny - 1:
                b = min(b, oy + (y1 + 1) * cell - qy)
            b = b * (1.0 - 1e-9) - 1e-12
            if b > 0.0 and bd[k - 1] < b * b:
                return
        r += 1


@njit(cache=True)
def line_normals(m, k, cell):
    """``p2l.line_normals`` compiled (``k`` at most 8): the ``k`` nearest map points of every map
    point (itself included; ``_k_nearest`` on buckets of ``cell`` m), then the same line fit with
    numpy's summation order. The result equals the numpy one bit for bit except where two
    neighbours are exactly equally far, which the k-d tree may order the other way (a last-bit
    difference; tested on real maps)."""
    n = m.shape[0]
    ox, oy, nx, ny, starts, items = build_grid(m, cell)
    normals = np.zeros((n, 2))
    linear = np.zeros(n, np.bool_)
    bd = np.empty(k)
    bj = np.empty(k, np.int64)
    cx = np.empty(k)
    cy = np.empty(k)
    v = np.empty(k)
    for i in range(n):
        _k_nearest(m[i, 0], m[i, 1], m, ox, oy, nx, ny, cell, starts, items, k, bd, bj)
        for t in range(k):
            cx[t] = m[bj[t], 0]
            cy[t] = m[bj[t], 1]
        sx = cx[0]
        sy = cy[0]
        for t in range(1, k):  # numpy's mean over the neighbour axis (strided) runs in sequence
            sx += cx[t]
            sy += cy[t]
        mxx = sx / k
        myy = sy / k
        for t in range(k):
            v[t] = (cx[t] - mxx) ** 2
        sxx = _reduce(v, k) / k
        for t in range(k):
            v[t] = (cy[t] - myy) ** 2
        syy = _reduce(v, k) / k
        for t in range(k):
            v[t] = (cx[t] - mxx) * (cy[t] - myy)
        sxy = _reduce(v, k) / k
        tr = sxx + syy
        det = sxx * syy - sxy ** 2
        disc = math.sqrt(max(tr * tr / 4 - det, 0.0))
        l_big = tr / 2 + disc
        l_small = tr / 2 - disc
        ux, uy = sxy, l_small - sxx  # eigenvector of the smaller eigenvalue: the normal
        if math.hypot(ux, uy) < 1e-12:
            ux, uy = l_small - syy, sxy
        norm = max(math.hypot(ux, uy), 1e-12)
        normals[i, 0] = ux / norm
        normals[i, 1] = uy / norm
        linear[i] = l_small < 0.09 * max(l_big, 1e-12)
    return normals, linear
