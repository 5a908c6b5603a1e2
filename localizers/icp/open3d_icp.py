"""open3d's point-to-point ``registration_icp`` (open3d imported through :mod:`.open3d_import`)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from localizers.icp.base import ICPConfig, ICPResult, _mat_to_se2, _se2_to_mat, score
from localizers.icp.buckets import exact_index


class Open3DMatcher:
    name = "open3d"

    def __init__(self, cfg: ICPConfig, map_points_world: NDArray[np.floating]) -> None:
        from localizers.icp.open3d_import import import_open3d

        o3d = import_open3d()
        self.o3d = o3d
        self.cfg = cfg
        m = np.asarray(map_points_world, float)
        self.target = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.column_stack([m, np.zeros(len(m))])))
        self.tree = exact_index(m, cfg.nn_kernel, cfg.max_correspondence_m)  # scores the result

    def align(self, points_base: NDArray[np.floating], T_init: NDArray[np.floating]) -> ICPResult:
        o3d, cfg = self.o3d, self.cfg
        p = np.asarray(points_base, float).reshape(-1, 2)
        T0 = np.asarray(T_init, float)
        if len(p) < cfg.min_pairs:
            return ICPResult(T0.copy(), False, len(p), 0.0, float("inf"), 0, False)
        src = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.column_stack([p, np.zeros(len(p))])))
        r = o3d.pipelines.registration.registration_icp(
            src, self.target, cfg.max_correspondence_m, _se2_to_mat(T0),
            o3d.pipelines.registration.TransformationEstimationPointToPoint(),
            o3d.pipelines.registration.ICPConvergenceCriteria(max_iteration=cfg.max_iterations))
        T = _mat_to_se2(np.asarray(r.transformation))
        n, fit, rmse = score(p, T, self.tree, cfg.max_correspondence_m)
        return ICPResult(T, n >= cfg.min_pairs, n, fit, rmse, cfg.max_iterations, True)
