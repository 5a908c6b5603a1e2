"""Point-to-line ICP: the compiled (numba) loop against the numpy loop, on real scans, in one run.

    .venv/bin/python scripts/bench_p2l_kernel.py [--pairs 200] [--log intel]

Scan pairs of a Radish log 1-3 scans apart, each scan aligned to the submap of its partner (five
scans at the corrected poses) from a start about 0.15 m and 3 deg off, with SLAM's closure ICP
settings. Both loops get the matcher with its line normals already computed; the compiled one's
time includes building its bucket grid. Prints the median time per alignment, the ratio, and how
many alignments agree (same flags, pairs and iterations; poses within 1e-9 m).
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
    ap.add_argument("--pairs", type=int, default=200)
    ap.add_argument("--log", default="intel")
    ap.add_argument("--logs-dir", type=Path, default=ROOT.parent / "shared" / "fixtures" / "real_lidar")
    a = ap.parse_args()
    from localizers.backends.slam import SLAMConfig
    from localizers.icp import make_matcher
    from ragnnarok.data import carmen
    from ragnnarok.geometry import relative, transform_points

    seq = carmen.read(a.logs_dir / f"{a.log}-corrected.log.gz")
    G, cfg = seq.pose_gt, SLAMConfig().loops.icp
    rng = np.random.default_rng(0)
    fast_t, slow_t, agree = [], [], 0
    for i in range(a.pairs + 1):
        c = int(rng.integers(5, seq.n_frames - 5))
        k = c + int(rng.integers(1, 4))
        m = make_matcher(cfg, np.concatenate([transform_points(relative(G[c], G[j]), seq.lidar[j])
                                              for j in range(c - 2, c + 3)]))
        _ = m.normals  # both loops use the same precomputed normals
        start = relative(G[c], G[k]) + np.r_[rng.normal(0, 0.15, 2), rng.normal(0, 0.05)]
        t = time.perf_counter()
        slow = m.align_numpy(seq.lidar[k], start)
        t1 = time.perf_counter()
        fast = m.align(seq.lidar[k], start)
        t2 = time.perf_counter()
        if i == 0:
            continue  # the first compiled call loads (or compiles) the kernel
        slow_t.append(t1 - t)
        fast_t.append(t2 - t1)
        agree += ((fast.ok, fast.n_pairs, fast.iterations) == (slow.ok, slow.n_pairs, slow.iterations)
                  and float(np.abs(fast.T_world_base - slow.T_world_base).max()) < 1e-9)
    s, f = statistics.median(slow_t) * 1e3, statistics.median(fast_t) * 1e3
    print(f"{a.pairs} alignments on {a.log}: numpy {s:.2f} ms, compiled {f:.2f} ms (median), {s / f:.1f}x; "
          f"{agree} of {a.pairs} agree")


if __name__ == "__main__":
    main()
