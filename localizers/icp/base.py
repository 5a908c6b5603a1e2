"""ICP interface, config and factory.

A matcher is built once per map (``points_world (M, 2)``) and aligns a scan
``points_base (N, 2)`` from an initial ``T_world_base`` guess. Engines:

- ``"p2p"``: our vectorised point-to-point ICP (nearest neighbours from a precomputed
  field over the map raster, ``nn='grid'``, or an exact k-d tree, ``nn='kdtree'``;
  distance and trimming rejection, minimum pair count, convergence test, closed-form
  2D Kabsch);
- ``"p2l"``: point-to-line ICP (normals from local line fits of the map; for laser scans);
- ``"kiss"``: KISS-ICP's registration against a prior voxel map (``z = 0``);
- ``"open3d"``: open3d's ``registration_icp`` (point-to-point), where open3d imports.

Defaults follow the authors' radar settings (reference.md s.2): match threshold 0.5 m,
keep the best 85 % of pairs, at least 7 pairs, 5 iterations.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, Protocol

import numpy as np
from numpy.typing import NDArray
from pydantic import Field

from ragnnarok import stable_math as sm
from ragnnarok.config import StrictConfig


class ICPConfig(StrictConfig):
    """Scan-to-map registration settings (metres, radians)."""

    engine: Literal["p2p", "p2l", "kiss", "open3d"] = "p2p"
    max_correspondence_m: float = Field(0.5, gt=0)
    trim_ratio: float = Field(0.85, gt=0, le=1)  # keep the best share of pairs
    min_pairs: int = Field(7, ge=3)
    max_iterations: int = Field(5, ge=1)
    convergence_m: float = Field(1e-3, ge=0)
    convergence_rad: float = Field(1e-4, ge=0)
    kiss_voxel_m: float = Field(0.1, gt=0)
    # p2p nearest neighbours: exact k-d tree (default) or a precomputed field ("grid": about 2x faster;
    # less accurate on real maps: on the Intel log from perturbed starts median 0.087 vs 0.04 m, tested by hand)
    nn: Literal["grid", "kdtree"] = "kdtree"
    nn_grid_m: float = Field(0.025, gt=0)  # at 0.025 m as accurate as the k-d tree (tested), at 0.05 m not
    # the nearest-neighbour lookups (the grid's, and the k-d tree's exact search as a bucket search) and
    # the batched filters' trimming as compiled loops ('compiled', the same values) or numpy / scipy
    # ('numpy', the reference)
    nn_kernel: Literal["compiled", "numpy"] = "compiled"

    def selected_code(self) -> tuple[str, ...]:
        """The module of the engine this config builds (see :func:`make_matcher`)."""
        return (ENGINES[self.engine].partition(":")[0],)


@dataclass(frozen=True)
class ICPResult:
    """``T_world_base`` after alignment; ``ok`` false when too few pairs matched."""

    T_world_base: NDArray[np.float64]
    ok: bool
    n_pairs: int
    fitness: float  # share of scan points with a correspondence
    rmse: float
    iterations: int
    converged: bool
    # 3 x 3 covariance of the result in its own tangent space (x, y, theta in the frame of
    # T_world_base, as GTSAM's Pose2 local coordinates), from the final Gauss-Newton system where
    # the engine has one (point-to-line): large along directions the scan does not constrain
    covariance: NDArray[np.float64] | None = None
    # the final Gauss-Newton system (normal matrix A, centre of rotation) where the engine has one
    # and was asked for no covariance: the engine's ``covariance(result)`` gives it when needed
    normal_equations: tuple[NDArray[np.float64], NDArray[np.float64]] | None = field(default=None, repr=False,
                                                                                     compare=False)


class ScanMatcher(Protocol):
    name: str

    def align(self, points_base: NDArray[np.floating], T_init: NDArray[np.floating]) -> ICPResult: ...


# engine -> "module:class". Imported by name when built, so a cell's code digest covers the engine
# its config selects (ICPConfig.selected_code), not every engine this module could build.
ENGINES = {"p2p": "localizers.icp.p2p:PointToPointICP", "p2l": "localizers.icp.p2l:PointToLineICP",
           "kiss": "localizers.icp.kiss:KissICPMatcher", "open3d": "localizers.icp.open3d_icp:Open3DMatcher"}


def make_matcher(cfg: ICPConfig, map_points_world: NDArray[np.floating]) -> ScanMatcher:
    """Build the engine named in ``cfg`` for a map given as world points."""
    import importlib

    if cfg.engine not in ENGINES:
        raise ValueError(f"unknown ICP engine {cfg.engine!r}; allowed: {sorted(ENGINES)}")
    module, _, cls = ENGINES[cfg.engine].partition(":")
    return getattr(importlib.import_module(module), cls)(cfg, map_points_world)


def _se2_to_mat(T: NDArray[np.floating]) -> NDArray[np.float64]:
    c, s = sm.cos(T[2]), sm.sin(T[2])
    M = np.eye(4)
    M[:2, :2] = [[c, -s], [s, c]]
    M[:2, 3] = T[:2]
    return M


def _mat_to_se2(M: NDArray[np.floating]) -> NDArray[np.float64]:
    return np.array([M[0, 3], M[1, 3], sm.arctan2(M[1, 0], M[0, 0])])


def score(points_base: NDArray[np.float64], T_world_base: NDArray[np.float64], tree,
          max_corr: float) -> tuple[int, float, float]:
    """Pairs within ``max_corr`` of the scan placed at ``T_world_base``, their share, and RMSE
    (for engines that do not report them)."""
    c, s = sm.cos(T_world_base[2]), sm.sin(T_world_base[2])
    p = points_base
    points_world = np.column_stack([c * p[:, 0] - s * p[:, 1] + T_world_base[0],
                                    s * p[:, 0] + c * p[:, 1] + T_world_base[1]])
    if len(points_world) == 0:
        return 0, 0.0, float("inf")
    d, _ = tree.query(points_world, distance_upper_bound=max_corr)
    ok = np.isfinite(d)
    return int(ok.sum()), float(ok.mean()), float(np.sqrt(np.mean(d[ok] ** 2))) if ok.any() else float("inf")
