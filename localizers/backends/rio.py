"""The ``rio`` back end: radar-inertial odometry (:mod:`localizers.core.radar_inertial`) for
recordings without wheels; it starts at the origin on a recording without ground truth."""

from __future__ import annotations

import numpy as np

from localizers.backends.base import BackEndConfig, BackEndInputs, BackEndResult
from localizers.core.radar_inertial import RIOSettings, radar_inertial_odometry


class RIOConfig(RIOSettings, BackEndConfig):
    """The settings of :class:`localizers.core.radar_inertial.RIOSettings`, as a back end's config."""


class RadarInertialOdometry:
    """Dead reckoning from the radar's Doppler speed and the gyro (or the Doppler yaw rate)."""

    name = "rio"

    def __init__(self, cfg: RIOConfig = RIOConfig()) -> None:
        self.cfg = cfg

    def run(self, inputs: BackEndInputs) -> BackEndResult:
        seq = inputs.seq
        poses, metrics = radar_inertial_odometry(seq, inputs.start_pose(origin_without_truth=True), self.cfg)
        return BackEndResult("rio", np.asarray(seq.t, float), poses, np.zeros(seq.n_frames, bool), metrics=metrics)
