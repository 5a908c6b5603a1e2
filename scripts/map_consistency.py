"""How self-consistent a SLAM trajectory's map is where the robot came back, and the reference's.

    .venv/bin/python scripts/map_consistency.py --run results/real/csail_s0 [--gap 30] [--radius 8] [--worst 5]

For each keyframe of the run's SLAM trajectory (at most ``--max-poses`` of its poses, evenly spaced) (its TUM file, ``trajectories/lidar__slam*/``), the
keyframe's scan is registered by point-to-line ICP to the map of the other keyframes' scans within
``--radius`` m that are more than ``--gap`` keyframes away (a revisit), placed at the same
trajectory's poses, starting from the keyframe's own pose: the correction ICP makes is that
trajectory's inconsistency there (no reference needed). The same is done with the log's corrected
poses at the same keyframes. Printed: median and mean correction (m, deg) of both over the
keyframes where both fit (fitness >= 0.5), then the ``--worst`` keyframes where our heading and the
corrected one differ most, with the RMSE at which the scan fits the corrected-pose map of all
other scans nearby from either pose.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--run", type=Path, required=True, help="a dataset folder of a real run, e.g. results/real/csail_s0")
    ap.add_argument("--gap", type=int, default=30, help="keyframes either side left out of a keyframe's map")
    ap.add_argument("--radius", type=float, default=8.0, help="map scans within this distance (m)")
    ap.add_argument("--worst", type=int, default=5)
    ap.add_argument("--max-poses", type=int, default=1000, help="use at most this many poses, evenly spaced")
    ap.add_argument("--logs-dir", type=Path, default=ROOT.parent / "shared" / "fixtures" / "real_lidar")
    a = ap.parse_args()
    from localizers.icp.base import ICPConfig
    from localizers.icp.p2l import PointToLineICP
    from ragnnarok.data import carmen
    from ragnnarok.geometry import transform_points, wrap_angle

    slam = sorted(a.run.glob("trajectories/lidar__slam*/*.tum"))
    if not slam:
        sys.exit(f"{a.run}: no SLAM trajectory (trajectories/lidar__slam*/*.tum)")
    log = a.logs_dir / f"{slam[0].stem}.log.gz"
    seq = carmen.read(log)
    tum = np.loadtxt(slam[0])
    tum = tum[np.unique(np.linspace(0, len(tum) - 1, min(len(tum), a.max_poses)).round().astype(int))]
    frames = np.searchsorted(seq.t, tum[:, 0] - 1e-6)
    if not np.allclose(seq.t[frames], tum[:, 0], atol=1e-4):
        sys.exit(f"{slam[0]}: timestamps do not match {log}'s scans")
    ours = np.column_stack([tum[:, 1], tum[:, 2], 2 * np.arctan2(tum[:, 6], tum[:, 7])])
    ref = np.asarray(seq.pose_gt, float)[frames]
    scans = [np.asarray(seq.lidar[i], float) for i in frames]
    cfg = ICPConfig(engine="p2l", max_correspondence_m=0.3, trim_ratio=0.8, min_pairs=30, max_iterations=30)

    def matcher(poses: np.ndarray, k: int, gap: int):
        near = np.hypot(*(poses[:, :2] - poses[k, :2]).T) < a.radius
        near[max(0, k - gap):k + gap + 1] = False
        idx = np.flatnonzero(near)
        if len(idx) < 3:
            return None
        return PointToLineICP(cfg, np.concatenate([transform_points(poses[j], scans[j]) for j in idx]))

    def corrections(poses: np.ndarray) -> np.ndarray:
        out = np.full((len(poses), 2), np.nan)
        for k in range(len(poses)):
            m = matcher(poses, k, a.gap)
            if m is None:
                continue
            r = m.align(scans[k], poses[k])
            if r.ok and r.fitness >= 0.5:
                d = r.T_world_base - poses[k]
                out[k] = np.hypot(d[0], d[1]), abs(np.degrees(wrap_angle(d[2])))
        return out

    c_ref, c_ours = corrections(ref), corrections(ours)
    both = np.isfinite(c_ref[:, 0]) & np.isfinite(c_ours[:, 0])
    print(f"{log.name}: {len(frames)} keyframes, {both.sum()} with a revisit map (gap {a.gap}, radius {a.radius:g} m)")
    for name, c in (("corrected poses", c_ref), ("our SLAM", c_ours)):
        print(f"  {name:16s} correction median {np.median(c[both, 0]):.3f} m / {np.median(c[both, 1]):.3f} deg, "
              f"mean {c[both, 0].mean():.3f} m / {c[both, 1].mean():.3f} deg")
    dyaw = np.abs(np.degrees(wrap_angle(ours[:, 2] - ref[:, 2])))
    print(f"  keyframes where our heading and the corrected one differ most (scan against the corrected-pose map "
          f"of the other scans within {a.radius:g} m):")
    for k in np.argsort(-dyaw)[:a.worst]:
        m = matcher(ref, int(k), 0)
        if m is None:
            continue
        r_ref, r_ours = m.align(scans[k], ref[k]), m.align(scans[k], ours[k])
        def fit(r) -> str:
            return f"RMSE {r.rmse:.3f} m" if r.ok else "no fit"

        print(f"    keyframe {k} (frame {frames[k]}): headings differ {dyaw[k]:.1f} deg; ICP from the corrected pose "
              f"{fit(r_ref)}, from ours {fit(r_ours)}")


if __name__ == "__main__":
    main()
