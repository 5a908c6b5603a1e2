"""Compiled (numba) nearest-neighbour lookups of the point-to-point ICP, each with the same values
as its numpy / scipy reference (tested equal), without their temporaries and per-call overhead:

- :func:`field_nearest`: :class:`localizers.icp.p2p.NearestField`'s raster lookup, element by
  element with the numpy lookup's operations;
- :func:`bucket_nearest`: the exact nearest map point within the correspondence distance, the
  k-d tree's answer (``cKDTree.query`` with ``distance_upper_bound``), from a bucket raster
  (:class:`localizers.icp.buckets.BucketIndex`): the same distance to the last bit, and the same index
  except where two map points are exactly equally near (then either is the nearest).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ragnnarok.numba_cache import configure
from ragnnarok.selection import kth_smallest

configure()  # numba's cache folder named by the compiled sources: an edited callee is never served stale


@njit(cache=True)
def field_nearest(x, y, lo_x, lo_y, res, nearest, map_pts, max_correspondence_m):
    """``(d, idx)`` per query ``(x[i], y[i])`` (world frame, m): the distance to the map point the
    raster ``nearest`` names for the query's cell (inf outside the raster or beyond
    ``max_correspondence_m``) and that point's index (0 where there is none)."""
    n = x.shape[0]
    rows, cols = nearest.shape
    d = np.empty(n)
    idx = np.empty(n, np.int64)
    for i in range(n):
        c = np.int64(math.floor((x[i] - lo_x) / res))
        r = np.int64(math.floor((y[i] - lo_y) / res))
        j = nearest[r, c] if (r >= 0 and r < rows and c >= 0 and c < cols) else -1
        k = max(j, 0)
        dist = math.hypot(x[i] - map_pts[k, 0], y[i] - map_pts[k, 1])
        d[i] = np.inf if (j < 0 or dist > max_correspondence_m) else dist
        idx[i] = k
    return d, idx


@njit(cache=True)
def bucket_nearest(x, y, lo_x, lo_y, cell, nx, ny, start, px, py, index, max_correspondence_m):
    """``(d, idx)`` per query ``(x[i], y[i])`` (world frame, m): the distance to the nearest map point
    if it is nearer than ``max_correspondence_m`` (else inf) and that point's index (0 where there is
    none). The map is bucketed in square cells of side ``cell >= max_correspondence_m`` from
    ``(lo_x, lo_y)``, ``nx`` by ``ny``: bucket ``b = row * nx + col`` holds the points
    ``px/py[start[b]:start[b + 1]]``, map indices ``index[...]``; a point within the distance lies
    in the query's bucket or one of its eight neighbours. Distances as the k-d tree computes them
    (``sqrt(dx * dx + dy * dy)``, strictly nearer than the bound); ties go to the lower index."""
    n = x.shape[0]
    d = np.empty(n)
    idx = np.zeros(n, np.int64)
    bound2 = max_correspondence_m * max_correspondence_m
    for i in range(n):
        qx, qy = x[i], y[i]
        cx = np.int64(math.floor((qx - lo_x) / cell))
        cy = np.int64(math.floor((qy - lo_y) / cell))
        best, bj = np.inf, np.int64(-1)
        for row in range(max(cy - 1, 0), min(cy + 2, ny)):
            for col in range(max(cx - 1, 0), min(cx + 2, nx)):
                b = row * nx + col
                for k in range(start[b], start[b + 1]):
                    dx, dy = qx - px[k], qy - py[k]
                    d2 = dx * dx + dy * dy
                    if d2 < best or (d2 == best and index[k] < bj):
                        best, bj = d2, index[k]
        if bj >= 0 and best < bound2:
            d[i] = math.sqrt(best)
            idx[i] = bj
        else:
            d[i] = np.inf
    return d, idx


@njit(cache=True)
def place_and_match(px, py, x, y, c, s, lo_x, lo_y, cell, nx, ny, start, bpx, bpy, index, max_correspondence_m, pw):
    """One iteration's first half of :meth:`localizers.icp.p2p.PointToPointICP.align` with the bucket
    search: the scan ``(px, py)`` (base frame) placed at ``(x, y)`` with ``c, s`` = cos, sin of the
    yaw into ``pw (N, 2)`` (world frame, numpy's operations in its order), each point's nearest map
    point (:func:`bucket_nearest`) and the points that have one. Returns ``(d, idx, ok)``: as the
    numpy steps' ``d, idx`` and ``np.flatnonzero(d < inf)``."""
    n = px.shape[0]
    wx = np.empty(n)
    wy = np.empty(n)
    for i in range(n):
        wx[i] = c * px[i] - s * py[i] + x
        wy[i] = s * px[i] + c * py[i] + y
        pw[i, 0], pw[i, 1] = wx[i], wy[i]
    d, idx = bucket_nearest(wx, wy, lo_x, lo_y, cell, nx, ny, start, bpx, bpy, index, max_correspondence_m)
    m = 0
    for i in range(n):
        m += d[i] < np.inf
    ok = np.empty(m, np.int64)
    m = 0
    for i in range(n):
        if d[i] < np.inf:
            ok[m] = i
            m += 1
    return d, idx, ok


@njit(cache=True)
def kabsch_sums(pw, map_pts, idx, ok, d):
    """The second half of an iteration of :meth:`~localizers.icp.p2p.PointToPointICP.align` on the
    pairs ``ok`` (in that order): ``(cs_x, cs_y, cd_x, cd_y, cross, dot, sq)``, the centroids of the
    scan points and of their map points, ``sum(a x b)``, ``sum(a . b)`` of the centred pairs and the
    squared distances' sum, each as numpy computes it (the column sums in sequence, the others
    pairwise over numpy's temporaries), so to the last bit."""
    n = ok.shape[0]
    sx = np.empty(n)
    sy = np.empty(n)
    dx = np.empty(n)
    dy = np.empty(n)
    for t in range(n):
        i = ok[t]
        sx[t], sy[t] = pw[i, 0], pw[i, 1]
        j = idx[i]
        dx[t], dy[t] = map_pts[j, 0], map_pts[j, 1]
    csx, csy, cdx, cdy = sx[0], sy[0], dx[0], dy[0]  # ndarray.sum(0): row by row
    for t in range(1, n):
        csx += sx[t]
        csy += sy[t]
        cdx += dx[t]
        cdy += dy[t]
    csx, csy, cdx, cdy = csx / n, csy / n, cdx / n, cdy / n
    cross = np.empty(n)
    dot = np.empty(2 * n)  # (a * b) of shape (n, 2), summed as one flat array
    sq = np.empty(n)
    for t in range(n):
        ax, ay = sx[t] - csx, sy[t] - csy
        bx, by = dx[t] - cdx, dy[t] - cdy
        cross[t] = ax * by - ay * bx
        dot[2 * t], dot[2 * t + 1] = ax * bx, ay * by
        dk = d[ok[t]]
        sq[t] = dk * dk
    return csx, csy, cdx, cdy, _pairwise(cross, 0, n), _pairwise(dot, 0, 2 * n), _pairwise(sq, 0, n)


@njit(cache=True)
def trim_rows(d, valid, keep, trim):
    """Per row of ``d (K, N)``: the ``keep[k]`` smallest valid distances where ``trim[k]`` (ties to
    the lower index, as ranks from a stable sort), else every valid one."""
    K, N = d.shape
    sel = np.zeros((K, N), np.bool_)
    buf = np.empty(N)
    for k in range(K):
        if not trim[k]:
            sel[k] = valid[k]
            continue
        m = 0
        for j in range(N):
            if valid[k, j]:
                buf[m] = d[k, j]
                m += 1
        t = kth_smallest(buf[:m], keep[k] - 1)
        less = 0
        for j in range(N):
            if valid[k, j] and d[k, j] < t:
                less += 1
        room = keep[k] - less  # the ties at t that fit, lowest index first
        for j in range(N):
            if valid[k, j]:
                if d[k, j] < t:
                    sel[k, j] = True
                elif d[k, j] == t and room > 0:
                    sel[k, j] = True
                    room -= 1
    return sel


@njit(cache=True)
def _block(a, lo, n):
    """numpy's pairwise sum of a block of at most 128 values: 8 running sums, then the rest."""
    if n < 8:
        res = 0.0
        for i in range(n):
            res += a[lo + i]
        return res
    r0, r1, r2, r3 = a[lo], a[lo + 1], a[lo + 2], a[lo + 3]
    r4, r5, r6, r7 = a[lo + 4], a[lo + 5], a[lo + 6], a[lo + 7]
    i = 8
    while i < n - (n % 8):
        r0 += a[lo + i]
        r1 += a[lo + i + 1]
        r2 += a[lo + i + 2]
        r3 += a[lo + i + 3]
        r4 += a[lo + i + 4]
        r5 += a[lo + i + 5]
        r6 += a[lo + i + 6]
        r7 += a[lo + i + 7]
        i += 8
    res = ((r0 + r1) + (r2 + r3)) + ((r4 + r5) + (r6 + r7))
    while i < n:
        res += a[lo + i]
        i += 1
    return res


@njit(cache=True)
def _pairwise(a, lo, n):
    """numpy's pairwise sum of ``a[lo:lo + n]`` (float64, contiguous), operation for operation: the
    same value as ``a[lo:lo + n].sum()`` to the last bit (tested). numpy halves a range of more than
    128 values (the first half a multiple of 8) and adds the halves' sums; here its recursion runs on
    an explicit stack (a recursive function cannot be loaded from numba's cache)."""
    if n <= 128:
        return _block(a, lo, n)
    s_lo = np.empty(64, np.int64)
    s_n = np.empty(64, np.int64)
    s_state = np.empty(64, np.int64)
    vals = np.empty(64)
    top, nv = 0, 0
    s_lo[0], s_n[0], s_state[0] = lo, n, 0
    while top >= 0:
        m = s_n[top]
        if m <= 128:
            vals[nv] = _block(a, s_lo[top], m)
            nv += 1
            top -= 1
            continue
        half = m // 2
        half -= half % 8
        if s_state[top] == 0:  # the first half
            s_state[top] = 1
            top += 1
            s_lo[top], s_n[top], s_state[top] = s_lo[top - 1], half, 0
        elif s_state[top] == 1:  # the second half
            s_state[top] = 2
            top += 1
            s_lo[top], s_n[top], s_state[top] = s_lo[top - 1] + half, m - half, 0
        else:  # both halves summed: first + second
            vals[nv - 2] = vals[nv - 2] + vals[nv - 1]
            nv -= 1
            top -= 1
    return vals[0]


@njit(cache=True)
def _weighted_sum(terms, w, v):
    """numpy's ``(w * v).sum()`` over one row (``terms`` is scratch of the row's length)."""
    for j in range(v.shape[0]):
        terms[j] = w[j] * v[j]
    return _pairwise(terms, 0, v.shape[0])


@njit(cache=True)
def align_batch_grid(p, T0, lo_x, lo_y, res, nearest, map_pts, max_corr, trim_ratio, min_pairs, max_iterations,
                     convergence_m, convergence_rad):
    """:meth:`localizers.backends.ekf_batch.BatchPointToPoint.align_batch` with the nearest field, pose
    by pose: the numpy version's operations in its order (its row sums as :func:`_pairwise`), so the
    same poses to the last bit (tested). ``p (N, 2)`` the scan (base frame, finite), ``T0 (K, 3)``."""
    K, N = T0.shape[0], p.shape[0]
    T = T0.copy()
    ok = np.zeros(K, np.bool_)
    if N < min_pairs or K == 0:
        return T, ok
    px, py, d = np.empty(N), np.empty(N), np.empty(N)
    dx, dy = np.empty(N), np.empty(N)
    idx = np.empty(N, np.int64)
    valid, sel = np.empty((1, N), np.bool_), np.empty(N, np.bool_)
    keep, trim = np.empty(1, np.int64), np.empty(1, np.bool_)
    w = np.empty(N)
    terms = np.empty(N)
    for k in range(K):
        failed = False
        for _ in range(max_iterations):
            c, s = math.cos(T[k, 2]), math.sin(T[k, 2])
            n_ok = 0
            for j in range(N):
                px[j] = c * p[j, 0] - s * p[j, 1] + T[k, 0]
                py[j] = s * p[j, 0] + c * p[j, 1] + T[k, 1]
                cc = np.int64(math.floor((px[j] - lo_x) / res))
                rr = np.int64(math.floor((py[j] - lo_y) / res))
                i = nearest[rr, cc] if (rr >= 0 and rr < nearest.shape[0] and cc >= 0 and cc < nearest.shape[1]) else -1
                m = max(i, 0)
                dist = math.hypot(px[j] - map_pts[m, 0], py[j] - map_pts[m, 1])
                d[j] = np.inf if (i < 0 or dist > max_corr) else dist
                idx[j] = m
                valid[0, j] = d[j] < np.inf
                n_ok += valid[0, j]
            if trim_ratio < 1.0:
                keep[0] = max(min_pairs, np.int64(math.ceil(trim_ratio * n_ok)))
                trim[0] = n_ok > min_pairs
                sel[:] = trim_rows(d.reshape(1, N), valid, keep, trim)[0]
            else:
                sel[:] = valid[0]
            n = 0
            for j in range(N):
                n += sel[j]
            if n < min_pairs:
                failed = True
                break
            nn_ = np.float64(n)
            for j in range(N):
                w[j] = 1.0 if sel[j] else 0.0
                dx[j], dy[j] = map_pts[idx[j], 0], map_pts[idx[j], 1]
            csx, csy = _weighted_sum(terms, w, px) / nn_, _weighted_sum(terms, w, py) / nn_
            cdx, cdy = _weighted_sum(terms, w, dx) / nn_, _weighted_sum(terms, w, dy) / nn_
            for j in range(N):
                ax, ay, bx, by = px[j] - csx, py[j] - csy, dx[j] - cdx, dy[j] - cdy
                terms[j] = w[j] * (ax * by - ay * bx)
            num = _pairwise(terms, 0, N)
            for j in range(N):
                ax, ay, bx, by = px[j] - csx, py[j] - csy, dx[j] - cdx, dy[j] - cdy
                terms[j] = w[j] * (ax * bx + ay * by)
            th = math.atan2(num, _pairwise(terms, 0, N))
            cth, sth = math.cos(th), math.sin(th)
            tx = cdx - (cth * csx - sth * csy)
            ty = cdy - (sth * csx + cth * csy)
            x, y = T[k, 0], T[k, 1]
            T[k, 0], T[k, 1] = cth * x - sth * y + tx, sth * x + cth * y + ty
            T[k, 2] = math.atan2(math.sin(T[k, 2] + th), math.cos(T[k, 2] + th))
            if math.hypot(tx, ty) < convergence_m and abs(th) < convergence_rad:
                break
        ok[k] = not failed
    return T, ok
