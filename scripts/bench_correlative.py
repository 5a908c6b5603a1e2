"""Correlative window search: branch and bound against scoring every pose, on real scans, in one run.

    .venv/bin/python scripts/bench_correlative.py [--pairs 60] [--windows 3 6] [--log intel]

Scan pairs of a Radish log a few scans apart, each scan matched against the submap of its
partner (five scans in the partner's frame, at the corrected poses, as SLAM builds them), from
a prediction about 2 m and 6 deg off; per window half-width, the median time per search of
``CorrelativeGrid.search`` (every pose), ``search_bnb`` as numpy loop (``compiled=False``) and
compiled (numba), the ratios, and how many searches found the same best score (they must all) and
how many compiled ones returned the numpy loop's very pose.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pairs", type=int, default=60)
    ap.add_argument("--windows", type=float, nargs="+", default=[3.0, 6.0], help="half-widths (m)")
    ap.add_argument("--log", default="intel")
    ap.add_argument("--logs-dir", type=Path, default=ROOT.parent / "shared" / "fixtures" / "real_lidar")
    a = ap.parse_args()
    from localizers.icp.correlative import CorrelativeGrid
    from ragnnarok.data import carmen
    from ragnnarok.geometry import relative, transform_points

    seq = carmen.read(a.logs_dir / f"{a.log}-corrected.log.gz")
    G = seq.pose_gt
    rng = np.random.default_rng(0)
    names = ("search", "bnb_numpy", "bnb_compiled")
    times: dict[float, dict[str, list[float]]] = {w: {n: [] for n in names} for w in a.windows}
    same = {w: 0 for w in a.windows}
    same_pose = {w: 0 for w in a.windows}
    for i in range(a.pairs + 1):
        c = int(rng.integers(5, seq.n_frames - 5))
        k = c + int(rng.integers(-3, 4))
        grid = CorrelativeGrid(np.concatenate([transform_points(relative(G[c], G[j]), seq.lidar[j])
                                               for j in range(c - 2, c + 3)]), 0.1, 0.3)
        pred = relative(G[c], G[k]) + np.r_[rng.normal(0, 2.0, 2), rng.normal(0, 0.1)]
        calls = {"search": lambda w: grid.search(seq.lidar[k], pred, w, 0.3, step_m=0.3, yaw_step_rad=0.05),
                 "bnb_numpy": lambda w: grid.search_bnb(seq.lidar[k], pred, w, 0.3, step_m=0.3, yaw_step_rad=0.05,
                                                        compiled=False),
                 "bnb_compiled": lambda w: grid.search_bnb(seq.lidar[k], pred, w, 0.3, step_m=0.3, yaw_step_rad=0.05)}
        for w in a.windows:
            res = {}
            for name in names:
                t = time.perf_counter()
                res[name] = calls[name](w)
                if i > 0:  # the first pair loads (or compiles) the kernel
                    times[w][name].append(time.perf_counter() - t)
            if i > 0:
                same[w] += abs(res["search"].score - res["bnb_compiled"].score) < 1e-12
                same_pose[w] += bool(np.array_equal(res["bnb_numpy"].T_map_base, res["bnb_compiled"].T_map_base))
    print(f"{a.pairs} scan pairs of {a.log}, +/- 0.3 rad at 0.05 rad, 0.3 m steps; median ms per search:\n")
    print("| half-width m | every pose | branch and bound, numpy | compiled | every pose / compiled | numpy / compiled "
          "| same best score | compiled = numpy pose |")
    print("|---|---|---|---|---|---|---|---|")
    for w in a.windows:
        full, bnb, comp = (statistics.median(times[w][n]) * 1e3 for n in names)
        print(f"| {w:g} | {full:.2f} | {bnb:.2f} | {comp:.2f} | {full / comp:.1f}x | {bnb / comp:.1f}x | "
              f"{same[w]} of {a.pairs} | {same_pose[w]} of {a.pairs} |")


if __name__ == "__main__":
    main()
