"""Diagnostics of the pose-graph SLAM's parts on a log with reference poses (not used by a run)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from localizers.backends.slam.backend import PoseGraphSLAM
from localizers.backends.slam.factors import submap
from ragnnarok.data.sequence import Ragged
from ragnnarok.geometry import relative


def scan_factor_at_truth(slam: PoseGraphSLAM, scans_kf: list[NDArray[np.float64]], T_world_kf: NDArray[np.floating],
                         k: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """What keyframe ``k``'s scan factor matches against, with every pose at its reference: the scans
    (``scans_kf``, per keyframe, base frame) of the ``scan.submap_keyframes`` keyframes before it in keyframe
    k-1's frame (``T_world_kf`` (N, 3): the keyframes' reference poses), and the true relative pose of
    keyframe k in that frame (x, y, yaw; m, rad)."""
    G = np.asarray(T_world_kf, float)
    points_submap = submap(G, scans_kf, k - 1, range(max(0, k - slam.cfg.scan.submap_keyframes), k))
    return points_submap, relative(G[k - 1], G[k])


def start_error_kept(slam: PoseGraphSLAM, scans: Ragged, T_world_base: NDArray[np.floating],
                     error_rad: float = 0.015, every: int = 1, n_keyframes: int | None = None
                     ) -> tuple[float, int]:
    """How much of a start's heading error the scan factor's match keeps.

    Keyframes are taken on the reference poses ``T_world_base`` (N, 3) (``slam.keyframes``; the
    first ``n_keyframes`` of them); every ``every``-th keyframe's scan is matched
    (``slam.match_scan``) against the scans of the ``scan.submap_keyframes`` before it, all at their
    reference poses (:func:`scan_factor_at_truth`), once from the true relative pose and once from it
    turned by ``error_rad``.
    Returns the mean heading difference of the two results as a share of ``error_rad`` (shifts
    of 3 deg or more, jumps to another minimum altogether, left out), and how many keyframes
    got no match from one of the two starts (left out too).
    """
    G = np.asarray(T_world_base, float)
    kf = slam.keyframes(G)[:n_keyframes]
    scans_kf = [np.asarray(scans[i], float) for i in kf]
    shift, missing = [], 0
    for k in range(1, len(kf), every):
        sub, true = scan_factor_at_truth(slam, scans_kf, G[kf], k)
        scan = scans_kf[k]
        r0 = slam.match_scan(sub, scan, true)
        r1 = slam.match_scan(sub, scan, true + np.array([0.0, 0.0, error_rad]))
        if r0 is None or r1 is None:
            missing += 1
            continue
        shift.append(r1.T_world_base[2] - r0.T_world_base[2])
    s = np.asarray(shift)
    s = s[np.abs(s) < np.radians(3)]
    return float(s.mean() / error_rad), missing
