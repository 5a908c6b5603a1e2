"""Where pose-graph SLAM's ICP iterations go on a real log: scan matching, closure verification, the
aliasing test's probes (told apart by their iteration limits in ``SLAMConfig``).

    .venv/bin/python scripts/slam_icp_breakdown.py [--log intel] [--seed 1]

Counts per kind the alignments, their iterations, the share that ran to the limit, and the share
(and iterations) of those whose fit fails the closure thresholds. Drift: the real matrix's base.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--log", default="intel")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--logs-dir", type=Path, default=ROOT.parent / "shared" / "fixtures" / "real_lidar")
    a = ap.parse_args()
    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
    from localizers.icp import p2l
    from ragnnarok.data import carmen
    from ragnnarok.odometry import drifted_odometry

    cfg = SLAMConfig()
    kinds = {cfg.scan.icp.max_iterations: "scan matching", cfg.loops.icp.max_iterations: "closure verification",
             12: "aliasing probes"}  # the aliasing test's probe runs loops.icp with max_iterations 12
    calls: list[tuple] = []
    align = p2l.PointToLineICP.align

    def counted(self, points, T):
        r = align(self, points, T)
        calls.append((self.cfg.max_iterations, r.iterations, r.fitness, r.rmse))
        return r

    p2l.PointToLineICP.align = counted
    seq = carmen.read(a.logs_dir / f"{a.log}-corrected.log.gz")
    odo = drifted_odometry(seq.odom_pose, np.random.default_rng(a.seed))
    res = PoseGraphSLAM(cfg).run_clouds(seq, seq.lidar, seq.pose_gt[0], odom_pose=odo)
    c = np.array(calls, float)
    print(f"{a.log} seed {a.seed}: {res.metrics['slam_wall_s']:.1f} s, {res.metrics['loop_closures']:.0f} closures, "
          f"{c[:, 1].sum():.0f} ICP iterations\n")
    print("| kind | alignments | iterations | ran to the limit | fail the closure fit | their iterations |")
    print("|---|---|---|---|---|---|")
    for limit, name in kinds.items():
        s = c[c[:, 0] == limit]
        if not len(s):
            continue
        fail = ~((s[:, 2] >= cfg.loops.min_fitness) & (s[:, 3] <= cfg.loops.max_rmse_m))
        print(f"| {name} | {len(s)} | {s[:, 1].sum():.0f} | {np.mean(s[:, 1] == limit):.0%} | {fail.mean():.0%} | "
              f"{s[fail, 1].sum():.0f} |")


if __name__ == "__main__":
    main()
