"""How much odometry drift survives the SLAM's scan matching, on a real laser log (issue 13, item 2).

    .venv/bin/python scripts/scan_odometry_drift.py [--log intel] [--seeds 0,1,2] [--workers 2]
                                                    [--set scan.start_yaw_offsets_rad=[] ...]

Two measurements, both printed as one table row per setting (``--set`` may be given several
times and applies to every row; the first row is always the defaults, the second the defaults
with ``--set``):

1. **Start bias**: each keyframe's scan is matched against the five keyframes before it, all at
   their corrected poses, once from the true relative pose and once from it turned by the heading
   error one keyframe step of the matrix's twice-the-base drift puts there (0.015 rad); the mean
   difference of the two results' headings, as a share of the 0.015 rad, is how much of a start's
   heading error the scan factor keeps. It is the SLAM's own scan-factor matching
   (``PoseGraphSLAM.match_scan``, the config's ``scan.icp`` and start offsets), measured by
   ``localizers/backends/slam/diagnostics.start_error_kept``.
2. **Loop-free drift**: SLAM without loop closures (odometry and scan factors only) from the drifted
   odometry of ``bench/real.yaml`` (no drift, the base drift, twice it; each at the given seeds);
   the mean translational (m) and rotational (deg) error of relations 50 m of path apart, against
   the corrected poses. With the odometry's drift removed by the scan factors these are the same at
   every drift strength.
"""

from __future__ import annotations

import argparse
import json
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
LOGS = ROOT.parent / "shared" / "fixtures" / "real_lidar"
DRIFTS = ((0.0, 0.0), (0.02, 0.01), (0.04, 0.02))
START_ERROR_RAD = 0.015  # 0.02 rad/m of heading drift over a 0.75 m keyframe step


def _seq(log: str):
    import logging

    from ragnnarok.data import carmen

    logging.disable(logging.WARNING)
    return carmen.read(LOGS / f"{log}-corrected.log.gz")


def start_bias(log: str, overrides: dict) -> float:
    """Share of a start's heading error (START_ERROR_RAD) the scan-factor match keeps, mean over every
    second keyframe (``slam.diagnostics.start_error_kept``)."""
    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
    from localizers.backends.slam.diagnostics import start_error_kept

    seq = _seq(log)
    return start_error_kept(PoseGraphSLAM(SLAMConfig(**overrides)), seq.lidar, seq.pose_gt, START_ERROR_RAD, every=2)[0]


def loop_free_drift(args: tuple) -> tuple[float, float, float]:
    """(translational m, rotational deg) error of 50 m relations, and the wall time, of one loop-free run."""
    log, seed, scale, yaw, overrides = args
    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
    from ragnnarok.config import deep_merge
    from ragnnarok.geometry import relative
    from ragnnarok.odometry import drifted_odometry

    seq = _seq(log)
    odo = drifted_odometry(seq.odom_pose, np.random.default_rng(seed), scale, yaw)
    cfg = SLAMConfig(**deep_merge(overrides, {"loops": {"min_gap": 10 ** 9}, "optimiser": {"final_gnc": False},
                                              "revisits": {"enabled": False}}))
    res = PoseGraphSLAM(cfg).run_clouds(seq, seq.lidar, seq.pose_gt[0], odom_pose=odo)
    kf = np.asarray(res.diagnostics["keyframe_frames"])
    P, G = res.poses[kf], seq.pose_gt[kf]
    along = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(G[:, :2], axis=0).T))])
    et, er = [], []
    for i in range(0, len(kf), 5):
        j = int(np.searchsorted(along, along[i] + 50.0))
        if j >= len(kf):
            break
        e = relative(P[i], P[j]) - relative(G[i], G[j])
        et.append(float(np.hypot(e[0], e[1])))
        er.append(abs(float(np.degrees((e[2] + np.pi) % (2 * np.pi) - np.pi))))
    return float(np.mean(et)), float(np.mean(er)), float(res.metrics["scan_matching_s"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--log", default="intel")
    ap.add_argument("--seeds", default="0,1,2")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a SLAMConfig field for the second row, dotted (scan.good_fitness=0.5; value read as YAML)")
    a = ap.parse_args()
    from settings import settings_from_pairs  # this folder's helper

    try:
        overrides = settings_from_pairs(a.set)
    except ValueError as e:
        sys.exit(f"error: --set: {e}")
    seeds = [int(s) for s in a.seeds.split(",")]
    rows = [("defaults", {})] + ([("--set " + " ".join(a.set), overrides)] if overrides else [])
    print(f"{a.log}: start bias kept (share of a {START_ERROR_RAD} rad start error); loop-free 50 m relations "
          f"error (m / deg), mean over seeds {a.seeds}, per drift (scale, rad/m); scan-matching time (s)")
    with ProcessPoolExecutor(a.workers) as pool:
        for label, over in rows:
            bias = pool.submit(start_bias, a.log, over)
            jobs = [(a.log, s, sc, yw, over) for sc, yw in DRIFTS for s in seeds]
            out = list(pool.map(loop_free_drift, jobs))
            cells = []
            for d, (sc, yw) in enumerate(DRIFTS):
                v = np.array(out[d * len(seeds):(d + 1) * len(seeds)])
                cells.append(f"{sc:.2f}/{yw:.2f}: {v[:, 0].mean():.3f} m {v[:, 1].mean():.2f} deg")
            t = np.mean([o[2] for o in out])
            print(f"  {label}: bias kept {100 * bias.result():.1f} % | " + " | ".join(cells) + f" | {t:.1f} s",
                  flush=True)


if __name__ == "__main__":
    main()
