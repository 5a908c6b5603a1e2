"""Vectorised 2D ray casting and line-of-sight tests against wall segments."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from ragnnarok import stable_math as sm

_EPS = 1e-9


def cast_rays(origin: NDArray[np.float64], angles: NDArray[np.float64], seg: NDArray[np.float64],
              max_range: float, circles: NDArray[np.float64] | None = None) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """First hit distance of rays from ``origin`` (world) at ``angles`` (world, rad).

    ``seg``: ``(S, 2, 2)``; ``circles``: optional ``(C, 3)`` ``[cx, cy, radius]`` occluders.
    Returns ``(ranges, hit)``: ``ranges`` (inf where nothing within ``max_range``) and the
    index of the hit segment (``-1`` none, ``-2 - c`` circle ``c``).
    """
    d = np.stack([sm.cos(angles), sm.sin(angles)], -1)  # (R, 2)
    a = seg[:, 0] - origin  # (S, 2)
    e = seg[:, 1] - seg[:, 0]  # (S, 2)
    denom = d[:, None, 0] * e[None, :, 1] - d[:, None, 1] * e[None, :, 0]  # (R, S)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (a[None, :, 0] * e[None, :, 1] - a[None, :, 1] * e[None, :, 0]) / denom
        u = (a[None, :, 0] * d[:, None, 1] - a[None, :, 1] * d[:, None, 0]) / denom
    valid = (np.abs(denom) > _EPS) & (t > _EPS) & (u >= 0.0) & (u <= 1.0)
    t = np.where(valid, t, np.inf)
    hit = np.argmin(t, axis=1)
    rng = t[np.arange(len(angles)), hit]
    hit = np.where(np.isfinite(rng), hit, -1)
    if circles is not None and len(circles):
        oc = origin - circles[:, :2]  # (C, 2)
        b = d @ oc.T  # (R, C)
        c = (oc**2).sum(1) - circles[:, 2] ** 2  # (C,)
        disc = b**2 - c[None, :]
        tc = np.where(disc >= 0, -b - np.sqrt(np.maximum(disc, 0)), np.inf)
        tc = np.where(tc > _EPS, tc, np.inf)
        ci = np.argmin(tc, axis=1)
        tcm = tc[np.arange(len(angles)), ci]
        closer = tcm < rng
        rng = np.where(closer, tcm, rng)
        hit = np.where(closer, -2 - ci, hit)
    far = rng > max_range
    rng = np.where(far, np.inf, rng)
    hit = np.where(far, -1, hit)
    return rng, hit


def segments_blocked(p: NDArray[np.float64], q: NDArray[np.float64], seg: NDArray[np.float64],
                     exclude: NDArray[np.int64] | None = None, exclude2: NDArray[np.int64] | None = None,
                     margin: float = 1e-3) -> NDArray[np.bool_]:
    """Whether each straight path ``p[i] -> q[i]`` crosses any segment.

    ``exclude``/``exclude2``: ``(N,)`` segment index per path to ignore (the reflecting
    wall, the wall a scatterer sits on), ``-1`` for none. Intersections within
    ``margin`` (fraction of the path) of either end do not count, so a path that ends
    on a wall is not blocked by that wall. Computed in float32 without divisions
    (parameters compared against the signed determinant), which is exact enough for
    indoor scenes (coordinates of tens of metres).
    """
    n = len(p)
    if n == 0 or len(seg) == 0:
        return np.zeros(n, bool)
    p32 = np.asarray(p, np.float32)
    q32 = np.asarray(q, np.float32)
    s0 = np.asarray(seg[:, 0], np.float32)
    s1 = np.asarray(seg[:, 1], np.float32)
    # bounding-box prefilter: only pairs whose boxes overlap can intersect
    pmin, pmax = np.minimum(p32, q32), np.maximum(p32, q32)
    smin, smax = np.minimum(s0, s1), np.maximum(s0, s1)
    cand = ((pmin[:, None, 0] <= smax[None, :, 0]) & (pmax[:, None, 0] >= smin[None, :, 0])
            & (pmin[:, None, 1] <= smax[None, :, 1]) & (pmax[:, None, 1] >= smin[None, :, 1]))
    if exclude is not None:
        ok = exclude >= 0
        cand[np.flatnonzero(ok), exclude[ok]] = False
    if exclude2 is not None:
        ok = exclude2 >= 0
        cand[np.flatnonzero(ok), exclude2[ok]] = False
    i, j = np.nonzero(cand)
    if len(i) == 0:
        return np.zeros(n, bool)
    pi = p32[i]
    r = q32[i] - pi
    e = s1[j] - s0[j]
    ax, ay = s0[j, 0] - pi[:, 0], s0[j, 1] - pi[:, 1]
    rx, ry, ex, ey = r[:, 0], r[:, 1], e[:, 0], e[:, 1]
    denom = rx * ey - ry * ex
    sgn = np.where(denom < 0, np.float32(-1), np.float32(1))
    ad = denom * sgn
    tn = (ax * ey - ay * ex) * sgn
    un = (ax * ry - ay * rx) * sgn
    hit = (ad > _EPS) & (tn > margin * ad) & (tn < (1.0 - margin) * ad) & (un >= 0) & (un <= ad)
    out = np.zeros(n, bool)
    out[i[hit]] = True
    return out


def segment_distances(seg: NDArray[np.float64], center: NDArray[np.float64]) -> NDArray[np.float64]:
    """Shortest distance (m) from ``center`` to each segment ``(S, 2, 2)``."""
    e = seg[:, 1] - seg[:, 0]
    rel = center - seg[:, 0]
    s = np.clip((rel[:, 0] * e[:, 0] + rel[:, 1] * e[:, 1]) / np.maximum(e[:, 0] ** 2 + e[:, 1] ** 2, 1e-12), 0, 1)
    return np.hypot(seg[:, 0, 0] + s * e[:, 0] - center[0], seg[:, 0, 1] + s * e[:, 1] - center[1])


def circles_blocked(p: NDArray[np.float64], q: NDArray[np.float64], circles: NDArray[np.float64],
                    exclude: NDArray[np.int64] | None = None) -> NDArray[np.bool_]:
    """Whether each path ``p[i] -> q[i]`` passes through any circle ``[cx, cy, r]``."""
    n = len(p)
    if n == 0 or circles is None or len(circles) == 0:
        return np.zeros(n, bool)
    live = circles[:, 2] > 0
    if not live.any():
        return np.zeros(n, bool)
    if not live.all():  # drop zero-radius circles, keeping exclude indices consistent
        remap = np.full(len(circles), -1, np.int64)
        remap[live] = np.arange(int(live.sum()))
        circles = circles[live]
        if exclude is not None:
            exclude = np.where(exclude >= 0, remap[np.maximum(exclude, 0)], -1)
    rx, ry = (q - p)[:, 0:1], (q - p)[:, 1:2]  # (N, 1)
    L2 = np.maximum(rx * rx + ry * ry, _EPS)
    wx = circles[None, :, 0] - p[:, 0:1]  # (N, C)
    wy = circles[None, :, 1] - p[:, 1:2]
    s = np.clip((wx * rx + wy * ry) / L2, 0.0, 1.0)
    dx, dy = s * rx - wx, s * ry - wy
    inside = (dx * dx + dy * dy < circles[None, :, 2] ** 2) & (s > 0.02) & (s < 0.98)
    if exclude is not None:
        ok = exclude >= 0
        inside[np.arange(n)[ok], exclude[ok]] = False
    return inside.any(axis=1)
