"""A trajectory scored as evo scores it: evo's association, alignment, APE and RPE, called through
evo's own functions (``evo.core.sync``, ``evo.main_ape.ape``, ``evo.main_rpe.rpe``).

The conventions are evo's defaults (``evo_ape`` / ``evo_rpe`` with ``--t_max_diff 0.01``):

- **association**: each pose of the trajectory with fewer poses takes the other's pose of the
  nearest stamp within ``max_diff_s``; poses with no partner are left out (nothing is
  interpolated or held);
- **alignment** (:class:`Alignment`): ``none``; ``start`` (``--align_origin``: the estimate's first
  pose onto the reference's); ``se3`` (``--align``: Umeyama, rotation and translation); ``sim3``
  (``--align --correct_scale``); ``se2``: both trajectories projected to the xy plane first, then
  Umeyama on the projected poses (a rotation about z and a translation in the plane);
- **plane**: ``3d`` scores the full positions; ``xy`` projects both to the xy plane after the
  alignment (``--project_to_plane xy``), as a planar robot is scored;
- **APE**: translation part (m): RMSE, mean, median, max; **RPE**: translation part between poses
  ``rpe_delta`` frames apart (evo_rpe's default: 1 frame), RMSE and mean.

Duplicate stamps are kept as evo keeps them (its nearest-stamp search takes the last row of equal
stamps).
"""

from __future__ import annotations

import copy
from enum import Enum

from ragnnarok.data.trajectory_files import Trajectory3D


class Alignment(str, Enum):
    NONE = "none"
    START = "start"
    SE2 = "se2"
    SE3 = "se3"
    SIM3 = "sim3"


def to_evo(traj: Trajectory3D, name: str = ""):
    """An evo ``PoseTrajectory3D`` of ``traj`` (from its own matrices where the file held them)."""
    from evo.core.trajectory import PoseTrajectory3D

    if traj.se3 is not None:
        out = PoseTrajectory3D(poses_se3=list(traj.se3.copy()), timestamps=traj.t.copy())
    else:
        out = PoseTrajectory3D(positions_xyz=traj.xyz.copy(), orientations_quat_wxyz=traj.quat_wxyz.copy(),
                               timestamps=traj.t.copy())
    out.name = name
    return out


def evo_scores(ref: Trajectory3D, est: Trajectory3D, align: Alignment | str = Alignment.SE3,
               plane: str = "3d", max_diff_s: float = 0.01, rpe_delta: int = 1
               ) -> tuple[dict[str, float], tuple | None]:
    """``evo_ape_{rmse,mean,median,max}_m``, ``evo_rpe_{rmse,mean}_m``, the matched pairs and the
    Sim(3) scale (1 unless ``sim3``) of ``est`` against ``ref`` (see the module docstring), and for
    ``se2``/``se3``/``sim3`` the Umeyama fit ``(R, t, s)`` of the associated poses (None otherwise),
    for :func:`apply_alignment`."""
    from evo.core import metrics, sync
    from evo.core.trajectory import Plane
    from evo.main_ape import ape
    from evo.main_rpe import rpe

    align = Alignment(align)
    if plane not in ("3d", "xy"):
        raise ValueError(f"plane must be '3d' or 'xy', got {plane!r}")
    r, e = sync.associate_trajectories(to_evo(ref, "reference"), to_evo(est, "estimate"), max_diff=max_diff_s)
    if align == Alignment.SE2:
        r.project(Plane.XY)
        e.project(Plane.XY)
    flags = {"align": align in (Alignment.SE2, Alignment.SE3, Alignment.SIM3),
             "correct_scale": align == Alignment.SIM3, "align_origin": align == Alignment.START,
             "project_to_plane": Plane.XY if plane == "xy" and align != Alignment.SE2 else None}
    a = ape(copy.deepcopy(r), copy.deepcopy(e), metrics.PoseRelation.translation_part, **flags)
    out = {f"evo_ape_{k}_m": float(a.stats[k]) for k in ("rmse", "mean", "median", "max")}
    if r.num_poses > rpe_delta:
        p = rpe(copy.deepcopy(r), copy.deepcopy(e), metrics.PoseRelation.translation_part, delta=rpe_delta,
                delta_unit=metrics.Unit.frames, **flags)
        out.update({f"evo_rpe_{k}_m": float(p.stats[k]) for k in ("rmse", "mean")})
    out["evo_pairs"] = float(r.num_poses)
    fit = tuple(copy.deepcopy(e).align(r, correct_scale=align == Alignment.SIM3)) if flags["align"] else None
    out["evo_scale"] = float(fit[2]) if align == Alignment.SIM3 else 1.0
    return out, fit


def apply_alignment(est: Trajectory3D, align: Alignment | str, fit: tuple) -> Trajectory3D:
    """``est`` moved by the Umeyama ``fit`` of :func:`evo_scores` as evo moves a trajectory it
    aligns (``se2``: projected to the xy plane first, as the fit was made; ``sim3``: scaled first)."""
    from evo.core import lie_algebra
    from evo.core.trajectory import Plane

    align = Alignment(align)
    R, t, s = fit
    full = to_evo(est)
    if align == Alignment.SE2:
        full.project(Plane.XY)
    if align == Alignment.SIM3:
        full.scale(s)
    full.transform(lie_algebra.se3(R, t))
    return Trajectory3D(full.timestamps, full.positions_xyz, full.orientations_quat_wxyz)
