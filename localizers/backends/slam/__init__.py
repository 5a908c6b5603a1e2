"""Pose-graph SLAM on GTSAM from odometry and scans.

Keyframes are taken every ``keyframes.dist_m`` or ``keyframes.rot_rad`` of odometry motion.
Factors (``BetweenFactorPose2`` but for the bias-corrected odometry, measured in the frame of
the first pose, sigmas ordered x, y, theta):

- odometry between consecutive keyframes (from ``odom_pose``), sigmas growing with motion; with
  ``odometry.bias`` each keyframe also has a bias state (scale error, heading drift per metre, turn
  scale error; a random walk, ``odometry_bias.py``) that corrects the increment, so the sigmas are
  the odometry's random noise and the graph estimates its systematic drift;
- scan matching (:mod:`.factors`): ICP of each keyframe's scan against a local submap of the
  previous keyframes (in the previous keyframe's frame), started from the odometry's guess and from
  it turned by a few degrees, the lowest-RMSE fit kept; kept when the fit is good;
- loop closures (:mod:`.loops`): keyframes within a radius of the current estimate that grows with
  the drift since them, at least ``loops.min_gap`` keyframes apart, verified by ICP fitness/RMSE,
  a chi-square test of the ICP result against the current relative estimate and an aliasing test,
  with a correlative grid search where ICP cannot reach from the prediction; robust Huber or Cauchy
  kernels (or none).

``optimiser.mode='isam2'`` updates an ``ISAM2`` estimate at every keyframe (closure candidates use
it); ``'batch'`` searches candidates on the chained odometry + scan-matching estimate and solves
once with Levenberg-Marquardt (:mod:`.graph`). A prior fixes the first keyframe at the start pose.
Per-frame poses between keyframes are the optimised keyframe pose composed with the odometry
increment (corrected by that keyframe's bias). The final GNC, and the g2o export, hold the pose
graph alone, each odometry factor's increment corrected by the bias estimated before it (gtsam's GNC
clones its factors, which a Python ``CustomFactor`` cannot be). With ``revisits.enabled``, every
keyframe is then matched against the earlier places it came back to on the optimised map
(:mod:`.revisits`), and GNC runs again with those factors. Settings: :mod:`.config`.
"""

from localizers.backends.slam.backend import SLAM_REPORTS, PoseGraphSLAM, frame_poses
from localizers.backends.slam.config import (CorrelativeConfig, KeyframeConfig, LoopConfig, OdometryConfig,
                                             OptimiserConfig, RevisitConfig, ScanFactorConfig, SLAMConfig)

__all__ = ["SLAM_REPORTS", "PoseGraphSLAM", "frame_poses", "SLAMConfig", "KeyframeConfig", "OdometryConfig",
           "ScanFactorConfig", "LoopConfig", "CorrelativeConfig", "RevisitConfig", "OptimiserConfig"]
