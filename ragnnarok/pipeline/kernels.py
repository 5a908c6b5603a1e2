"""Compiled (numba) kernels of the RaGNNarok pipeline: the same steps as the numpy stages, in one
compiled call per stage and frame.

The numpy stages (:mod:`preprocess`, :mod:`grid`, :mod:`graph`, :class:`ragnnarok.models.gnn.DenseGNN`,
:mod:`history`) are the reference; each kernel here computes the same values with the same
float64 operations in the same order, so positions, masks, cell ids and neighbour sets are
identical (tested: ``tests/test_pipeline_kernels.py``; the GNN's kernel is
:mod:`ragnnarok.pipeline.gnn_kernel`). Per frame the numpy path
spends its time in per-call overhead on arrays of a few hundred elements; these loops do not.

Frames: ``det`` rows are detections in their radar's frame ``[x, y, z, v_radial, snr]`` with that
radar's mounting ``(mx, my, myaw)`` per row (base frame, m, rad); grid and history points are in
the odom frame, ``T`` is ``T_odom_base`` ``(x, y, yaw)``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ragnnarok.numba_cache import configure
from ragnnarok.pipeline.gnn_kernel import gnn_kernel
from ragnnarok.selection import kth_smallest

configure()  # numba's cache folder named by the compiled sources: an edited callee is never served stale


@njit(cache=True)
def preprocess_kernel(det, mounts, counts, taus, v, omega, min_range_m, threshold, squared, compensate):
    """:func:`ragnnarok.pipeline.preprocess.preprocess` on the radars' stacked detections ``det``
    (radar by radar, ``counts[r]`` rows of radar ``r`` mounted at ``mounts[r]`` and measured
    ``taus[r]`` s before the frame): ``(P (N, 4) [x, y, v_radial, snr] base frame, keep_range,
    static)``."""
    n = det.shape[0]
    P = np.empty((n, 4))
    keep = np.empty(n, np.bool_)
    static = np.empty(n, np.bool_)
    any_tau = False
    for r in range(taus.shape[0]):
        if taus[r] > 0 and counts[r] > 0:
            any_tau = True
    r, left = 0, counts[0] if counts.shape[0] else 0
    for i in range(n):
        while left == 0:
            r += 1
            left = counts[r]
        left -= 1
        mx, my, myaw = mounts[r, 0], mounts[r, 1], mounts[r, 2]
        x, y, z, vr, snr = (np.float64(det[i, 0]), np.float64(det[i, 1]), np.float64(det[i, 2]),
                            np.float64(det[i, 3]), np.float64(det[i, 4]))
        bad = not (np.isfinite(x) and np.isfinite(y) and np.isfinite(z) and np.isfinite(vr))
        rng = math.hypot(x, y)
        c, s = math.cos(myaw), math.sin(myaw)
        vbx, vby = v - omega * my, omega * mx
        vsx, vsy = c * vbx + s * vby, -s * vbx + c * vby
        dv = vr + (x * vsx + y * vsy) / max(rng, 1e-9)
        st = (abs(dv) <= threshold) if not squared else (dv * dv < threshold)
        row = (c * x - s * y + mx, s * x + c * y + my, vr, snr)
        for k in range(4):
            P[i, k] = row[k] if np.isfinite(row[k]) else 0.0
        if compensate and any_tau:
            # ragnnarok.odometry.undo_motion for this row
            t = taus[r]
            th = omega * t
            if abs(th) < 1e-9:
                dx, dy = v * t, 0.5 * v * t * th
            else:
                dx, dy = v / omega * math.sin(th), v / omega * (1.0 - math.cos(th))
            qx, qy = P[i, 0] - dx, P[i, 1] - dy
            ct, st_ = math.cos(th), math.sin(th)
            P[i, 0], P[i, 1] = ct * qx + st_ * qy, -st_ * qx + ct * qy
        keep[i] = (rng >= min_range_m) and not bad
        static[i] = st and not bad
    return P, keep, static


@njit(cache=True)
def _cell(x, y, half, res, n_cells):
    if abs(x) <= half and abs(y) <= half:
        return np.int64(np.rint((x + half) / res)) * n_cells + np.int64(np.rint((y + half) / res))
    return np.int64(-1)


@njit(cache=True)
def grid_update_kernel(pts, stamps, new_base, T, k, n_frames, half, res, n_cells, centres, occ, seen):
    """One step of :meth:`ragnnarok.pipeline.grid.OccupancyHistory.update` (without labels).

    ``pts (W, 2)``/``stamps (W,)``: the window in the odom frame; ``new_base (K, 2)``: this frame's
    static detections (base frame); ``k``: this frame's number; ``occ (n_frames, cells)`` and
    ``seen (cells,)``: zeroed scratch, returned zeroed. Returns the new window, the nodes
    ``(M, 4) [cx, cy, 0, p]`` (float32) and their sorted cell ids."""
    c0, s0 = math.cos(T[2]), math.sin(T[2])
    keep = 0
    for i in range(stamps.shape[0]):
        if stamps[i] > k - n_frames:
            keep += 1
    m = keep + new_base.shape[0]
    P = np.empty((m, 2))
    S = np.empty(m, np.int64)
    j = 0
    for i in range(stamps.shape[0]):
        if stamps[i] > k - n_frames:
            P[j, 0], P[j, 1], S[j] = pts[i, 0], pts[i, 1], stamps[i]
            j += 1
    for i in range(new_base.shape[0]):  # ragnnarok.geometry.transform_points(T, new_base)
        x, y = new_base[i, 0], new_base[i, 1]
        P[j, 0] = c0 * x - s0 * y + T[0]
        P[j, 1] = s0 * x + c0 * y + T[1]
        S[j] = k
        j += 1
    # the window in the current base frame, snapped; frames per cell
    touched = np.empty(m, np.int64)
    nt = 0
    for i in range(m):
        dx, dy = P[i, 0] - T[0], P[i, 1] - T[1]
        cell = _cell(c0 * dx + s0 * dy, -s0 * dx + c0 * dy, half, res, n_cells)
        if cell < 0:
            continue
        f = S[i] % n_frames
        if not occ[f, cell]:
            occ[f, cell] = True
            if seen[cell] == 0:
                touched[nt] = cell
                nt += 1
            seen[cell] += 1
    ucell = np.sort(touched[:nt])
    nodes = np.empty((nt, 4), np.float32)
    for a in range(nt):
        cell = ucell[a]
        nodes[a, 0] = centres[cell // n_cells]
        nodes[a, 1] = centres[cell % n_cells]
        nodes[a, 2] = 0.0
        nodes[a, 3] = seen[cell] / n_frames
        seen[cell] = 0
        for f in range(n_frames):
            occ[f, cell] = False
    return P, S, nodes, ucell


@njit(cache=True)
def neighbours_kernel(pos, radius, knn, max_neighbors):
    """:func:`ragnnarok.pipeline.graph.neighbor_matrix` as neighbour lists: ``(start (N + 1,),
    nbr)``, centre ``i``'s neighbours ``nbr[start[i]:start[i + 1]]`` in increasing index."""
    n = pos.shape[0]
    r2 = radius * radius
    full = (not knn) or n - 1 <= max_neighbors
    start = np.zeros(n + 1, np.int64)
    nbr = np.empty(n * max(n - 1, 0), np.int64)  # keys that tie could select more than k
    x = np.empty(n)
    y = np.empty(n)
    for j in range(n):
        x[j], y[j] = np.float64(pos[j, 0]), np.float64(pos[j, 1])
    d2 = np.empty(n)
    key = np.empty(n)
    within = np.empty(n, np.bool_)
    e = 0
    for i in range(n):
        for j in range(n):
            dx, dy = x[i] - x[j], y[i] - y[j]
            d2[j] = dx * dx + dy * dy
        d2[i] = np.inf
        if full:
            for j in range(n):
                if d2[j] <= r2:
                    nbr[e] = j
                    e += 1
        else:
            # the reference's key: distance where within the radius, tie-broken by node index
            for j in range(n):
                within[j] = d2[j] <= r2
                key[j] = (d2[j] if within[j] else np.inf) + j * 1e-12
                d2[j] = key[j]
            kth = kth_smallest(d2, max_neighbors - 1)  # reorders d2, rebuilt for the next row
            for j in range(n):
                if key[j] <= kth and within[j]:
                    nbr[e] = j
                    e += 1
        start[i + 1] = e
    return start, nbr[:e]


@njit(cache=True)
def _count_below(dd, t):
    """How many of ``dd`` are below ``t`` (one vectorised pass)."""
    c = 0
    for j in range(dd.shape[0]):
        c += dd[j] < t
    return c


@njit(cache=True)
def lattice_neighbours_kernel(pos, ix, iy, radius, knn, max_neighbors):
    """:func:`neighbours_kernel` for nodes at grid-cell centres ``pos`` with integer cell indices
    ``(ix, iy)`` (the occupancy grid's nodes), faster and with the same neighbour sets.

    The k-th key of a row is found through the integer squared cell distance ``D``: keys of a
    smaller ``D`` are smaller (their float distances differ by at least one squared cell size, far
    above the float32 error of the centres). Per row, one pass bins every node by ``D`` (coarsened
    to at most 256 bins; nodes outside the radius, and the centre, in a bin beyond them all), the
    bin holding the k-th is found by counting passes from the last row's bin (rows of neighbouring
    cells have neighbouring bins), and only that bin's nodes are selected among, by the reference's
    float keys. Every pass but the merge of the two index-ordered lists is branch-free."""
    n = pos.shape[0]
    if (not knn) or n - 1 <= max_neighbors:
        return neighbours_kernel(pos, radius, knn, max_neighbors)
    r2 = radius * radius
    k = max_neighbors
    start = np.zeros(n + 1, np.int64)
    nbr = np.empty(n * (n - 1) + 1, np.int64)  # keys that tie could select more than k; one spare write
    x = np.empty(n)
    y = np.empty(n)
    for j in range(n):
        x[j], y[j] = np.float64(pos[j, 0]), np.float64(pos[j, 1])
    span = max(ix.max() - ix.min(), iy.max() - iy.min())
    shift = 0
    while (2 * span * span) >> shift >= 256:
        shift += 1
    outside = ((2 * span * span) >> shift) + 1  # the bin beyond every bin: outside the radius, or the centre
    d2 = np.empty(n)
    dd = np.empty(n, np.int64)
    low = np.empty(n + 1, np.int64)  # the row's nodes in bins below the k-th's, in index order
    shell = np.empty(n + 1, np.int64)  # the k-th's bin, in index order
    key = np.empty(n + 1)
    sel = np.empty(n + 1)
    b, e = 0, 0
    for i in range(n):
        xi, yi, ixi, iyi = x[i], y[i], ix[i], iy[i]
        for j in range(n):
            dx, dy = xi - x[j], yi - y[j]
            d = dx * dx + dy * dy
            d2[j] = d
            u, w = ixi - ix[j], iyi - iy[j]
            q = (u * u + w * w) >> shift
            dd[j] = q if d <= r2 else outside
        dd[i] = outside
        if _count_below(dd, outside) <= k:  # k or fewer within the radius: all of them
            for j in range(n):
                nbr[e] = j
                e += dd[j] < outside
            start[i + 1] = e
            continue
        # b: the lowest bin with at least k nodes at or below it (it exists: more than k are inside)
        b = min(b, outside - 1)
        while _count_below(dd, b + 1) < k:
            b += 1
        while b > 0 and _count_below(dd, b) >= k:
            b -= 1
        nl, m = 0, 0
        for j in range(n):  # branch-free appends: the conditions are unpredictable
            low[nl] = j
            nl += dd[j] < b
            shell[m] = j
            m += dd[j] == b
        for s in range(m):
            key[s] = d2[shell[s]] + shell[s] * 1e-12  # the reference's key, tie-broken by node index
            sel[s] = key[s]
        kth = kth_smallest(sel[:m], k - 1 - nl)
        p, s = 0, 0
        while p < nl or s < m:  # the two index-ordered lists merged, the shell's keys above the k-th left out
            if s == m or (p < nl and low[p] < shell[s]):
                nbr[e] = low[p]
                e += 1
                p += 1
            else:
                nbr[e] = shell[s]
                e += key[s] <= kth
                s += 1
        start[i + 1] = e
    return start, nbr[:e]


@njit(cache=True)
def kept_detections_kernel(xy, sel, kept_cells, half, res, n_cells):
    """Detections ``xy (N, 2+)`` (base frame) selected by ``sel`` whose cell is in ``kept_cells``."""
    lut = np.zeros(n_cells * n_cells, np.bool_)
    for c in kept_cells:
        lut[c] = True
    out = np.zeros(xy.shape[0], np.bool_)
    for i in range(xy.shape[0]):
        if sel[i]:
            cell = _cell(xy[i, 0], xy[i, 1], half, res, n_cells)
            out[i] = cell >= 0 and lut[cell]
    return out


@njit(cache=True)
def history_kernel(hist, lengths, n_frames, current_base, T):
    """:meth:`ragnnarok.pipeline.history.DetectionHistory.update`: ``hist (H, 2)`` the kept frames'
    points in the odom frame, oldest first, ``lengths`` their counts; returns the new ``hist``,
    ``lengths`` and the last ``n_frames`` frames' points in the current base frame (float32)."""
    drop = lengths.shape[0] - n_frames + 1  # frames leaving the window
    drop = max(drop, 0)
    skip = 0
    for f in range(drop):
        skip += lengths[f]
    m = hist.shape[0] - skip + current_base.shape[0]
    new = np.empty((m, 2))
    new[: hist.shape[0] - skip] = hist[skip:]
    new[hist.shape[0] - skip:] = to_odom_kernel(current_base, T)
    new_lengths = np.empty(lengths.shape[0] - drop + 1, np.int64)
    new_lengths[:-1] = lengths[drop:]
    new_lengths[-1] = current_base.shape[0]
    return new, new_lengths, to_base_kernel(new, T)


@njit(cache=True)
def to_base_kernel(pts_odom, T):
    """``transform_points(invert(T), pts_odom)`` as float32: odom-frame points in the base frame."""
    c, s = math.cos(T[2]), math.sin(T[2])
    ix = -(c * T[0] + s * T[1])
    iy = -(-s * T[0] + c * T[1])
    a = -T[2] + np.pi
    yaw = a % (2.0 * np.pi) - np.pi  # ragnnarok.geometry.wrap_angle
    if yaw == -np.pi:
        yaw = np.pi
    ci, si = math.cos(yaw), math.sin(yaw)
    out = np.empty((pts_odom.shape[0], 2), np.float32)
    for i in range(pts_odom.shape[0]):
        x, y = pts_odom[i, 0], pts_odom[i, 1]
        out[i, 0] = ci * x - si * y + ix
        out[i, 1] = si * x + ci * y + iy
    return out


@njit(cache=True)
def to_odom_kernel(pts_base, T):
    """``transform_points(T, pts_base)[:, :2]``: base-frame points in the odom frame (float64)."""
    c, s = math.cos(T[2]), math.sin(T[2])
    out = np.empty((pts_base.shape[0], 2))
    for i in range(pts_base.shape[0]):
        x, y = np.float64(pts_base[i, 0]), np.float64(pts_base[i, 1])
        out[i, 0] = c * x - s * y + T[0]
        out[i, 1] = s * x + c * y + T[1]
    return out


@njit(cache=True)
def _rows(a, mask, ncols):
    """``a[mask][:, :ncols]`` (a copy)."""
    out = np.empty((mask.sum(), ncols), a.dtype)
    j = 0
    for i in range(a.shape[0]):
        if mask[i]:
            for c in range(ncols):
                out[j, c] = a[i, c]
            j += 1
    return out


@njit(cache=True)
def frame_step(det, mounts, counts, taus, v, omega, T, k, prm, stage, win_pts, win_stamps, occ, seen, centres,
               hist, hist_lengths, Wl1, bl1, Wr1, Wl2, bl2, Wr2, Wl3, bl3, Wr3):
    """One frame of :class:`ragnnarok.frontends.builtin.RaGNNarok` (``engine='numpy'``): preprocess,
    grid, graph, GNN, kept detections, history, each step the kernel above.

    ``prm``: ``[min_range_m, velocity_threshold_mps, squared test, compensate latency, grid half
    extent, resolution, cells per axis, grid frames, graph radius, knn graph, max neighbours,
    threshold, grid threshold, history frames, output cells]``; ``stage``: 0 gnn, 1 grid, 2 velocity.
    Returns ``(points (K, 2) float32 base frame, detection_keep, dynamic (D, 3) float32, nodes,
    valid nodes, window points, window stamps, history, history lengths)``."""
    P, keep, static = preprocess_kernel(det, mounts, counts, taus, v, omega, prm[0], prm[1], prm[2] > 0,
                                        prm[3] > 0)
    sel = keep & static
    dyn = keep & ~static
    dynamic = _rows(P, dyn, 3).astype(np.float32)
    static_pts = _rows(P, sel, 2)
    if stage == 2:
        return (static_pts.astype(np.float32), sel, dynamic, np.int64(0), np.int64(0), win_pts, win_stamps, hist,
                hist_lengths)
    half, res, n_cells, n_frames = prm[4], prm[5], np.int64(prm[6]), np.int64(prm[7])
    win_pts, win_stamps, nodes, ucell = grid_update_kernel(win_pts, win_stamps, static_pts, T, k, n_frames, half,
                                                           res, n_cells, centres, occ, seen)
    m = nodes.shape[0]
    # thresholds compare in float32, as numpy compares a float32 array with a Python float
    if stage == 1:
        valid = nodes[:, 3] >= np.float32(prm[12])
    elif m == 0:
        valid = np.zeros(0, np.bool_)
    else:
        start, nbr = lattice_neighbours_kernel(nodes[:, :2], ucell // n_cells, ucell % n_cells, prm[8], prm[9] > 0,
                                               np.int64(prm[10]))
        valid = gnn_kernel(nodes, start, nbr, Wl1, bl1, Wr1, Wl2, bl2, Wr2, Wl3, bl3, Wr3) > np.float32(prm[11])
    det_keep = kept_detections_kernel(P, sel, ucell[valid], half, res, n_cells)
    current = _rows(nodes, valid, 2).astype(np.float64) if prm[14] > 0 else _rows(P, det_keep, 2)
    hist, hist_lengths, out = history_kernel(hist, hist_lengths, np.int64(prm[13]), current, T)
    return out, det_keep, dynamic, np.int64(m), np.int64(valid.sum()), win_pts, win_stamps, hist, hist_lengths
