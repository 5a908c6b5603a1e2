"""Diagnostics of the pose-graph SLAM's parts on a log with reference poses (not used by a run)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from localizers.backends.slam import PoseGraphSLAM
from ragnnarok.data.sequence import Ragged
from ragnnarok.geometry import relative, transform_points


def start_error_kept(slam: PoseGraphSLAM, scans: Ragged, T_world_base: NDArray[np.floating],
                     error_rad: float = 0.015, every: int = 1, n_keyframes: int | None = None
                     ) -> tuple[float, int]:
    """How much of a start's heading error the scan factor's match keeps.

    Keyframes are taken on the reference poses ``T_world_base`` (N, 3) (``slam.keyframes``; the
    first ``n_keyframes`` of them); every ``every``-th keyframe's scan is matched
    (``slam.match_scan``) against the scans of the ``submap_keyframes`` before it, all at their
    reference poses, once from the true relative pose and once from it turned by ``error_rad``.
    Returns the mean heading difference of the two results as a share of ``error_rad`` (shifts
    of 3 deg or more, jumps to another minimum altogether, left out), and how many keyframes
    got no match from one of the two starts (left out too).
    """
    G = np.asarray(T_world_base, float)
    kf = slam.keyframes(G)[:n_keyframes]
    shift, missing = [], 0
    for k in range(1, len(kf), every):
        sub = np.concatenate([transform_points(relative(G[kf[k - 1]], G[kf[j]]), np.asarray(scans[kf[j]], float))
                              for j in range(max(0, k - slam.cfg.submap_keyframes), k)])
        true = relative(G[kf[k - 1]], G[kf[k]])
        scan = np.asarray(scans[kf[k]], float)
        r0 = slam.match_scan(sub, scan, true)
        r1 = slam.match_scan(sub, scan, true + np.array([0.0, 0.0, error_rad]))
        if r0 is None or r1 is None:
            missing += 1
            continue
        shift.append(r1.T_world_base[2] - r0.T_world_base[2])
    s = np.asarray(shift)
    s = s[np.abs(s) < np.radians(3)]
    return float(s.mean() / error_rad), missing
