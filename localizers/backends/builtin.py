"""The built-in back ends, registered with their specs (see :mod:`localizers.backends.registry`)."""

from __future__ import annotations

from localizers.backends.dead_reckoning import DeadReckoning, DeadReckoningConfig
from localizers.backends.ekf import EKF_REPORTS, EKFConfig, EKFLocalizer
from localizers.backends.mapping import GroundTruthMapping, MappingConfig
from localizers.backends.external import ExternalConfig, ExternalTrajectory, input_files
from localizers.backends.registry import register_backend
from localizers.backends.rio import RIOConfig, RadarInertialOdometry
from localizers.backends.slam import SLAM_REPORTS, PoseGraphSLAM, SLAMConfig

def _ekf_label(cfg: EKFConfig) -> str:
    """``ekf[p2p]``, ``ekf[kiss]``...; ``ekf[p2p/grid]`` where p2p looks neighbours up in a grid field."""
    nn = "/grid" if cfg.icp.engine == "p2p" and cfg.icp.nn == "grid" else ""
    return f"ekf[{cfg.icp.engine}{nn}]"


register_backend("ekf", EKFConfig, needs_map=True, localizer=True, reports=EKF_REPORTS, label=_ekf_label)(EKFLocalizer)
register_backend("dead_reckoning", DeadReckoningConfig, needs_clouds=False)(DeadReckoning)
register_backend("slam", SLAMConfig, builds_map=True, reports=SLAM_REPORTS,
                 label=lambda cfg: f"slam[{cfg.optimiser.mode}]")(PoseGraphSLAM)
register_backend("external", ExternalConfig, needs_clouds=False, reports=("matched_share",),
                 label=lambda cfg: f"external[{cfg.name}]", input_files=input_files,
                 row_source=lambda cfg: cfg.name)(ExternalTrajectory)
register_backend("rio", RIOConfig, needs_clouds=False, reports=("doppler_rejected_share",),
                 label=lambda cfg: f"rio[{cfg.source}]")(RadarInertialOdometry)
register_backend("mapping", MappingConfig, trajectory=False, builds_map=True)(GroundTruthMapping)
