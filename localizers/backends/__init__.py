"""Back ends: a sequence plus one front end's per-frame clouds in, a trajectory (and map) out."""

from localizers.backends.base import BackEndResult
from localizers.backends.dead_reckoning import dead_reckoning
from localizers.backends.ekf import EKFConfig, EKFLocalizer

__all__ = ["BackEndResult", "EKFConfig", "EKFLocalizer", "dead_reckoning"]
