"""How often SLAM's scan matching fails between consecutive keyframes of a real log, at the truth.

    .venv/bin/python scripts/scan_factor_outliers.py [--logs intel csail ...] [--worst 3]

Per log, on SLAM's keyframes (``SLAMConfig().keyframes`` on the log's odometry): every keyframe's
scan matched as SLAM's scan factor does (``PoseGraphSLAM.match_scan``: against the five keyframes
before it, all five starts), but with the submap at the corrected poses
(``slam.diagnostics.scan_factor_at_truth``, as ``start_error_kept``) and started from the
corrected relative pose, so that the odometry's drift plays no part. Printed as a markdown table: the
factors whose heading is more than 1 and 5 deg off the corrected relation, those whose Mahalanobis
distance under the factor's own noise (ICP covariance plus ``scan.sigma``) exceeds the 0.99 chi-square
gate of 3 degrees of freedom (gtsam's GNC inlier threshold), and the worst ones. A scan factor that
far off is a failed match; the final GNC holds the scan factors as known inliers (README, issue 13:
a trial that made them GNC unknowns, not kept).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

LOGS = ("intel", "aces", "csail", "fhw", "freiburg-079")


def outliers(log_path: Path) -> list[tuple[int, float, float, float]]:
    """(keyframe, translation error m, heading error deg, Mahalanobis^2) of every scan factor of the log."""
    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
    from localizers.backends.slam.diagnostics import scan_factor_at_truth
    from ragnnarok.data import carmen
    from ragnnarok.geometry import wrap_angle

    seq = carmen.read(log_path)
    slam = PoseGraphSLAM(SLAMConfig())
    kf = slam.keyframes(seq.odom_pose)
    G = seq.pose_gt[kf]
    scans = [np.asarray(seq.lidar[i], float) for i in kf]
    out = []
    for k in range(1, len(kf)):
        sub, truth = scan_factor_at_truth(slam, scans, G, k)
        r = slam.match_scan(sub, scans[k], truth)
        if r is None:
            continue
        d = np.asarray(r.T_world_base, float) - truth
        d[2] = wrap_angle(d[2])
        C = np.diag(np.square(slam.cfg.scan.sigma)) + (0 if r.covariance is None else np.asarray(r.covariance))
        out.append((k, float(np.hypot(d[0], d[1])), float(np.degrees(d[2])), float(d @ np.linalg.solve(C, d))))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--logs", nargs="+", default=list(LOGS), choices=LOGS)
    ap.add_argument("--worst", type=int, default=3)
    ap.add_argument("--logs-dir", type=Path, default=ROOT.parent / "shared" / "fixtures" / "real_lidar")
    a = ap.parse_args()
    from scipy.stats import chi2

    gate = float(chi2.ppf(0.99, 3))
    print("| log | scan factors | > 1 deg off | > 5 deg off | beyond the 0.99 gate | worst (keyframe: deg, m) |")
    print("|---|---|---|---|---|---|")
    for name in a.logs:
        path = a.logs_dir / f"{name}-corrected.log.gz"
        if not path.exists():
            print(f"| {name} | missing: {path} | | | | |")
            continue
        E = np.array(outliers(path))
        worst = E[np.argsort(-np.abs(E[:, 2]))][: a.worst]
        print(f"| {name} | {len(E)} | {int((np.abs(E[:, 2]) > 1).sum())} | {int((np.abs(E[:, 2]) > 5).sum())} | "
              f"{int((E[:, 3] > gate).sum())} | " + ", ".join(f"{int(k)}: {th:+.1f}, {t:.2f}" for k, t, th, _ in worst)
              + " |", flush=True)


if __name__ == "__main__":
    main()
