"""Point-to-line ICP against a fixed 2D map (the 2D form of point-to-plane; Censi's PL-ICP family).

Each map point carries a unit normal from the principal axes of its ``normal_k`` nearest map
points (a line fit); a scan point ``p`` matched to map point ``q`` contributes the residual
``n . (R p + t - q)``, the distance to the map's local line rather than to one of its points,
so sparse, regularly sampled laser scans align without the "sliding along the wall" bias of
point-to-point ICP. Correspondences beyond ``max_correspondence_m`` are dropped, the worst
``1 - trim_ratio`` are trimmed, and each Gauss-Newton step solves the 3 x 3 normal equations
(small-angle linearisation, exact rotation update). Map points whose neighbourhood is not
line-like (both principal spreads similar) use point-to-point residuals instead.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from localizers.icp.base import ICPConfig, ICPResult

try:  # the compiled loop (localizers/icp/p2l_kernel.py); without numba, the numpy loop below
    from localizers.icp import p2l_kernel as _kernel
except ImportError:  # pragma: no cover - numba is a dependency; kept for a stripped install
    _kernel = None


def line_normals(points: NDArray[np.float64], k: int = 8, tree: cKDTree | None = None
                 ) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Unit normals ``(M, 2)`` of the local line through each point's ``k`` nearest neighbours,
    and whether the neighbourhood is line-like (smaller spread below 30 % of the larger).
    ``tree``: a k-d tree of ``points`` already built (else one is)."""
    m = len(points)
    if m < 3:
        return np.zeros((m, 2)), np.zeros(m, bool)
    k = min(k, m)
    _, idx = (tree if tree is not None else cKDTree(points)).query(points, k=k)
    nb = points[idx]  # (M, k, 2)
    c = nb - nb.mean(1, keepdims=True)
    sxx, syy, sxy = (c[..., 0] ** 2).mean(1), (c[..., 1] ** 2).mean(1), (c[..., 0] * c[..., 1]).mean(1)
    tr, det = sxx + syy, sxx * syy - sxy ** 2
    disc = np.sqrt(np.maximum(tr * tr / 4 - det, 0.0))
    l_big, l_small = tr / 2 + disc, tr / 2 - disc
    # eigenvector of the smaller eigenvalue: the normal
    nx, ny = sxy, l_small - sxx
    bad = np.hypot(nx, ny) < 1e-12
    nx, ny = np.where(bad, l_small - syy, nx), np.where(bad, sxy, ny)
    norm = np.maximum(np.hypot(nx, ny), 1e-12)
    normals = np.column_stack([nx / norm, ny / norm])
    linear = l_small < 0.09 * np.maximum(l_big, 1e-12)  # spread ratio below 0.3
    return normals, linear


def _body_covariance(A: NDArray[np.float64], centre: NDArray[np.float64], T: NDArray[np.float64],
                     sigma: float) -> NDArray[np.float64]:
    """``sigma^2 A^-1`` (the Gauss-Newton covariance of a world-frame step rotating about ``centre``)
    in the tangent space of ``T`` (body x, y, theta): ``xi_b = M delta`` with
    ``M = [[R^T, R^T perp(p_T - centre)], [0, 0, 1]]``."""
    cov_w = sigma ** 2 * np.linalg.pinv(A + 1e-12 * np.eye(3))
    c, s = math.cos(T[2]), math.sin(T[2])
    Rt = np.array([[c, s], [-s, c]])
    v = T[:2] - centre
    M = np.zeros((3, 3))
    M[:2, :2] = Rt
    M[:2, 2] = Rt @ np.array([-v[1], v[0]])
    M[2, 2] = 1.0
    return M @ cov_w @ M.T


_NORMALS_CELL_M = 0.25  # buckets of the compiled neighbour search (fastest of 0.05-0.25 m on Intel maps)
_DAMP = 1e-9 * np.eye(3)  # keeps the 3 x 3 normal equations solvable on degenerate geometry


class PointToLineICP:
    name = "p2l"

    def __init__(self, cfg: ICPConfig, map_points_world: NDArray[np.floating]) -> None:
        self.cfg = cfg
        self.map = np.asarray(map_points_world, float)
        if len(self.map) == 0:
            raise ValueError("ICP needs a non-empty map")
        self._tree: cKDTree | None = None  # built on first use (the numpy loop, ``overlap``)
        self._lines: tuple[NDArray[np.float64], NDArray[np.bool_]] | None = None  # computed on first use
        self._grids: dict[float, tuple] = {}  # the compiled loop's bucket grids, by cell size (m)
        self.compiled = True  # False: always the numpy loop (what the simulator's reference maps were built with)
        # False: results carry no covariance (not computed; a caller that does not use it, or that asks
        # ``covariance(result)`` for the one it keeps)
        self.with_covariance = True

    def with_config(self, cfg: ICPConfig) -> "PointToLineICP":
        """The same map (its k-d tree and line normals, computed once) under other ICP settings."""
        other = object.__new__(PointToLineICP)
        other.cfg, other.map, other._tree = cfg, self.map, self._tree
        other._lines = self._fit_lines()
        other._grids, other.compiled, other.with_covariance = self._grids, self.compiled, self.with_covariance
        return other

    @property
    def tree(self) -> cKDTree:
        """A k-d tree of the map, built once when first asked for (the compiled loop has its own buckets)."""
        if self._tree is None:
            self._tree = cKDTree(self.map)
        return self._tree

    def _fit_lines(self) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
        """The map's line normals and line test, computed once: compiled where the kernel is in use
        (equal to ``line_normals`` but for the order of exactly equidistant neighbours, 2.2x
        faster), else ``line_normals`` in numpy."""
        if self._lines is None:
            if _kernel is not None and self.compiled and len(self.map) >= 3:
                self._lines = _kernel.line_normals(self.map, min(8, len(self.map)), _NORMALS_CELL_M)
            else:
                self._lines = line_normals(self.map, tree=self.tree)
        return self._lines

    @property
    def normals(self) -> NDArray[np.float64]:
        return self._fit_lines()[0]

    @property
    def linear(self) -> NDArray[np.bool_]:
        return self._fit_lines()[1]

    def overlap(self, points_base: NDArray[np.floating], T: NDArray[np.floating]) -> float:
        """Share of scan points within ``max_correspondence_m`` of the map at pose ``T`` (cheap: one query)."""
        p = np.asarray(points_base, float).reshape(-1, 2)
        if len(p) == 0:
            return 0.0
        c, s = math.cos(T[2]), math.sin(T[2])
        pw = np.column_stack([c * p[:, 0] - s * p[:, 1] + T[0], s * p[:, 0] + c * p[:, 1] + T[1]])
        d, _ = self.tree.query(pw, distance_upper_bound=self.cfg.max_correspondence_m)
        return float(np.isfinite(d).mean())

    def align(self, points_base: NDArray[np.floating], T_init: NDArray[np.floating]) -> ICPResult:
        """Align the scan (N, 2, base frame, m) from ``T_init`` (x, y, yaw in the map's frame): the
        compiled loop where numba is there, else the numpy loop (the same steps, tested equal)."""
        p, x, y, yaw, early = self._start(points_base, T_init)
        if early is not None:
            return early
        if _kernel is None or not self.compiled:
            return self._align_numpy(p, x, y, yaw)
        cfg = self.cfg
        cell = float(cfg.max_correspondence_m)
        fine = cell / 2  # the searches from a point's last nearest (fastest of 1/5-1/2 on Intel's maps)
        for c in (cell, fine):
            if c not in self._grids:
                self._grids[c] = _kernel.build_grid(self.map, c)
        ox, oy, nx, ny, starts, items = self._grids[cell]
        try:
            x, y, yaw, ok, n_pairs, it, converged, A, cx, cy, rmse = _kernel.align(
                np.ascontiguousarray(p[:, 0]), np.ascontiguousarray(p[:, 1]), x, y, yaw, self.map, self.normals,
                self.linear, ox, oy, nx, ny, cell, starts, items, cell, float(cfg.trim_ratio), int(cfg.min_pairs),
                int(cfg.max_iterations), float(cfg.convergence_m), float(cfg.convergence_rad),
                *self._grids[fine][:4], fine, *self._grids[fine][4:])
        except np.linalg.LinAlgError:  # a singular step: the numpy loop reports it as not usable
            return self._align_numpy(p, x, y, yaw)
        T = np.array([x, y, yaw])
        if not ok:
            return ICPResult(T, False, int(n_pairs), n_pairs / len(p), float(rmse), int(it), False)
        return self._result(T, int(n_pairs), n_pairs / len(p), float(rmse), int(it), bool(converged), A,
                            np.array([cx, cy]))

    def _result(self, T, n_pairs, fitness, rmse, it, converged, A, centre) -> ICPResult:
        """A usable result, with its covariance (``with_covariance``) or the system it comes from."""
        r = ICPResult(T, True, n_pairs, fitness, rmse, it, converged, None, (A, centre))
        return ICPResult(T, True, n_pairs, fitness, rmse, it, converged, self.covariance(r)) if self.with_covariance else r

    def covariance(self, r: ICPResult) -> NDArray[np.float64] | None:
        """``r``'s covariance (the rmse, at least 1 cm, as sigma), from its normal equations: for a
        result of this matcher made without one (None where it has neither)."""
        if r.covariance is not None or r.normal_equations is None:
            return r.covariance
        A, centre = r.normal_equations
        return _body_covariance(A, centre, r.T_world_base, max(float(r.rmse), 0.01))

    def _start(self, points_base: NDArray[np.floating], T_init: NDArray[np.floating]
               ) -> tuple[NDArray[np.float64], float, float, float, ICPResult | None]:
        """The scan's finite points, the start pose (x, y, yaw), and the not-usable result to
        return at once when there are fewer points than ``min_pairs`` (else None)."""
        p = np.asarray(points_base, float).reshape(-1, 2)
        p = p[np.isfinite(p).all(1)]
        x, y, yaw = (float(v) for v in np.asarray(T_init, float))
        if len(p) < self.cfg.min_pairs:
            return p, x, y, yaw, ICPResult(np.array([x, y, yaw]), False, len(p), 0.0, float("inf"), 0, False)
        return p, x, y, yaw, None

    def align_numpy(self, points_base: NDArray[np.floating], T_init: NDArray[np.floating]) -> ICPResult:
        """``align`` in numpy: a k-d tree query and vectorised sums per iteration."""
        p, x, y, yaw, early = self._start(points_base, T_init)
        return early if early is not None else self._align_numpy(p, x, y, yaw)

    def _align_numpy(self, p: NDArray[np.float64], x: float, y: float, yaw: float) -> ICPResult:
        """The numpy loop on the scan's finite points ``p`` (at least ``min_pairs``) from (x, y, yaw)."""
        cfg = self.cfg
        px, py = p[:, 0].copy(), p[:, 1].copy()
        normals, linear, tree, map_pts = self.normals, self.linear, self.tree, self.map
        pw = np.empty_like(p)
        n_pairs, converged, it = 0, False, 0
        last: tuple | None = None  # (lin, r_l, src - q) of the last step: its RMSE is computed once, when asked

        def rmse_of(step: tuple | None) -> float:
            if step is None:
                return float("inf")
            lin, r_l, e = step
            res = np.where(lin, np.abs(r_l), np.hypot(e[:, 0], e[:, 1]))
            return math.sqrt(float(np.mean(res * res)))

        for it in range(1, cfg.max_iterations + 1):
            c, s = math.cos(yaw), math.sin(yaw)
            pw[:, 0] = c * px - s * py + x
            pw[:, 1] = s * px + c * py + y
            d, idx = tree.query(pw, distance_upper_bound=cfg.max_correspondence_m)
            ok = np.flatnonzero(np.isfinite(d))
            if cfg.trim_ratio < 1.0 and len(ok) > cfg.min_pairs:
                keep = max(cfg.min_pairs, int(math.ceil(cfg.trim_ratio * len(ok))))
                ok = ok[np.argpartition(d[ok], keep - 1)[:keep]]
            n_pairs = len(ok)
            if n_pairs < cfg.min_pairs:
                return ICPResult(np.array([x, y, yaw]), False, n_pairs, n_pairs / len(p), rmse_of(last), it, False)
            j = idx[ok]
            q, src = map_pts[j], pw[ok]
            nrm, lin = normals[j], linear[j]
            # Jacobian of R(dth) src + dt w.r.t. (dtx, dty, dth) at 0: [I, perp(src - centre)]
            ctr = src.mean(0)
            rel = src - ctr
            perp = np.column_stack([-rel[:, 1], rel[:, 0]])
            e = src - q
            r_l = np.einsum("ij,ij->i", nrm, e)  # point-to-line residuals
            J_l = np.column_stack([nrm, np.einsum("ij,ij->i", nrm, perp)])
            J_lin = J_l[lin]
            A = J_lin.T @ J_lin
            b = J_lin.T @ r_l[lin]
            pp = ~lin  # point-to-point rows (x and y) where the map is not locally a line
            n_pp = int(np.count_nonzero(pp))
            if n_pp:
                e_pp = e[pp]
                perp_pp = perp[pp]
                Jx = np.column_stack([np.ones(n_pp), np.zeros(n_pp), perp_pp[:, 0]])
                Jy = np.column_stack([np.zeros(n_pp), np.ones(n_pp), perp_pp[:, 1]])
                A = A + Jx.T @ Jx + Jy.T @ Jy
                b = b + Jx.T @ e_pp[:, 0] + Jy.T @ e_pp[:, 1]
            try:
                dx, dy, dth = -np.linalg.solve(A + _DAMP, b)
            except np.linalg.LinAlgError:
                return ICPResult(np.array([x, y, yaw]), False, n_pairs, n_pairs / len(p), rmse_of(last), it, False)
            # apply: rotate about the centre of the matched points, then translate (world frame)
            cth, sth = math.cos(dth), math.sin(dth)
            tx = ctr[0] + dx - (cth * ctr[0] - sth * ctr[1])
            ty = ctr[1] + dy - (sth * ctr[0] + cth * ctr[1])
            x, y = cth * x - sth * y + tx, sth * x + cth * y + ty
            yaw = math.atan2(math.sin(yaw + dth), math.cos(yaw + dth))
            last = (lin, r_l, e)
            if math.hypot(dx, dy) < cfg.convergence_m and abs(dth) < cfg.convergence_rad:
                converged = True
                break
        return self._result(np.array([x, y, yaw]), n_pairs, n_pairs / len(p), rmse_of(last), it, converged, A, ctr)
