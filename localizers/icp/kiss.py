"""KISS-ICP's registration against a prior voxel map (2D points with z = 0)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from localizers.icp.base import ICPConfig, ICPResult, _mat_to_se2, _se2_to_mat, score
from localizers.icp.buckets import exact_index


class KissICPMatcher:
    name = "kiss"

    def __init__(self, cfg: ICPConfig, map_points_world: NDArray[np.floating]) -> None:
        from kiss_icp.mapping import VoxelHashMap
        from kiss_icp.registration import Registration

        self.cfg = cfg
        m = np.asarray(map_points_world, float)
        if len(m) == 0:
            raise ValueError("ICP needs a non-empty map")
        self.voxel_map = VoxelHashMap(voxel_size=cfg.kiss_voxel_m, max_distance=1e6, max_points_per_voxel=20)
        self.voxel_map.add_points(np.column_stack([m, np.zeros(len(m))]))
        self.reg = Registration(max_num_iterations=max(cfg.max_iterations, 1), convergence_criterion=1e-4,
                                max_num_threads=1)
        self.tree = exact_index(m, cfg.nn_kernel, cfg.max_correspondence_m)  # scores the result

    def align(self, points_base: NDArray[np.floating], T_init: NDArray[np.floating]) -> ICPResult:
        cfg = self.cfg
        p = np.asarray(points_base, float).reshape(-1, 2)
        p = p[np.isfinite(p).all(1)]
        T0 = np.asarray(T_init, float)
        if len(p) < cfg.min_pairs:
            return ICPResult(T0.copy(), False, len(p), 0.0, float("inf"), 0, False)
        M = self.reg.align_points_to_map(np.column_stack([p, np.zeros(len(p))]), self.voxel_map, _se2_to_mat(T0),
                                         max_correspondance_distance=cfg.max_correspondence_m,
                                         kernel=cfg.max_correspondence_m / 3)
        T = _mat_to_se2(M)
        n, fit, rmse = score(p, T, self.tree, cfg.max_correspondence_m)
        return ICPResult(T, n >= cfg.min_pairs, n, fit, rmse, cfg.max_iterations, True)
