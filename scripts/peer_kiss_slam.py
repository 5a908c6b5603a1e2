"""The peer SLAM of the real-data report: PRBonn's kiss-slam on the same laser scans (z = 0).

kiss-slam pins numpy < 2.3 through map-closures, so it runs in its own environment:

    python3 -m venv .venv-peer && .venv-peer/bin/pip install kiss-slam libusb-package pyyaml
    .venv-peer/bin/python scripts/peer_kiss_slam.py --out results/real_peer

For each Radish log it feeds every scan (2D points with z = 0; max range 30 m; odometry voxel
0.15 m; no deskewing) to ``KissSLAM.process_scan``, runs its fine-grained optimisation, anchors
the trajectory at the first corrected pose (kiss-slam starts at the identity) and scores it with
this suite's metrics: ATE without and with a rigid alignment, and the relative-relations error
(1 m). Two ways per log:

- ``prior: none``: kiss-slam as it ships; it registers each scan to the previous ones from a
  constant-velocity guess (one run: there is no odometry to drift);
- ``prior: odometry``: the same drifted odometry as ``ragnnarok bench real`` (every
  ``odometry_drift`` of a log in ``bench/real.yaml``: three seeds x two strengths) is its motion
  prior: before each scan the odometry increment since the previous scan replaces KISS-ICP's
  constant-velocity delta, so its initial guess is ``last_pose @ increment`` (KISS-ICP 1.x
  computes ``initial_guess = last_pose @ last_delta``; nothing else changes).

Results: ``<out>/<log>__<prior>[__<scale>_<yaw>_s<seed>].json`` and ``<out>/summary.md``.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

LOGS = ("intel", "aces", "csail", "fhw", "freiburg-079")

# kiss-slam's settings beyond its defaults, for indoor 2D scans, chosen on the Intel log only (as ours):
# local maps every 5 m instead of 100 m (Intel's corridors span about 30 m, so with 100 m no local map
# was ever closed and no closure searched) and density images at 0.2 m instead of 0.5 m. Mean ATE over
# Intel's three base-drift seeds with the odometry prior (--priors odometry --set ...): defaults 9.23 m;
# splitting 5 / 10 / 20 m with 0.5 m images 8.73 / 10.45 / 8.19 m; with 0.2 m 7.57 / 10.07 / 8.18 m; with
# 0.1 m 9.27 / 10.50 / 8.28 m.
PEER_SETTINGS: dict = {"local_mapper.splitting_distance": 5.0, "loop_closer.detector.density_map_resolution": 0.2}


def drift_settings(matrix: Path) -> dict[str, list[dict]]:
    """Per log (``intel``, ...): the ``odometry_drift`` entries of its datasets in the matrix file."""
    import yaml

    out: dict[str, list[dict]] = {}
    for ds in yaml.safe_load(matrix.read_text())["datasets"]:
        d = ds.get("odometry_drift")
        if ds.get("kind") == "carmen" and d:
            name = Path(ds["path"]).name.removesuffix(".log.gz").removesuffix("-corrected")
            out.setdefault(name, []).append({"scale_error": float(d["scale_error"]),
                                             "yaw_drift_rad_per_m": float(d["yaw_drift_rad_per_m"]),
                                             "seed": int(d["seed"])})
    return out


def _se3(T2: np.ndarray) -> np.ndarray:
    """A planar pose (x, y, yaw) as a 4x4 homogeneous transform."""
    c, s = np.cos(T2[2]), np.sin(T2[2])
    T = np.eye(4)
    T[:2, :2] = [[c, -s], [s, c]]
    T[:2, 3] = T2[:2]
    return T


def run_peer(seq, odom_pose: np.ndarray | None, overrides: dict | None = None) -> tuple[np.ndarray, int, float]:
    """kiss-slam on ``seq``'s scans; with ``odom_pose`` (N x 3) its increments are the motion prior.
    Returns the per-scan poses (N x 3, world frame anchored at the first corrected pose), the
    number of closures and the wall time (s). ``overrides``: dotted KissSLAMConfig fields and values."""
    from kiss_slam.config import KissSLAMConfig
    from kiss_slam.slam import KissSLAM

    from ragnnarok.geometry import compose, relative

    cfg = KissSLAMConfig()
    cfg.odometry.preprocessing.max_range = 30.0
    cfg.odometry.preprocessing.deskew = False
    cfg.odometry.mapping.voxel_size = 0.15
    for key, value in (overrides or PEER_SETTINGS).items():
        *path, leaf = key.split(".")
        obj = cfg
        for part in path:
            obj = getattr(obj, part)
        if not hasattr(obj, leaf):
            raise SystemExit(f"error: kiss-slam config has no field {key!r}")
        setattr(obj, leaf, type(getattr(obj, leaf))(value))
    slam = KissSLAM(cfg)
    # its closure validation registers the two local maps with Open3D's point-to-plane ICP, whose
    # 6x6 system is singular for points in one plane (z = 0): Open3D raises "Singular 6x6 linear
    # system". Point-to-point ICP (closed form per iteration) is defined there; nothing else changes.
    import open3d as o3d

    slam.closer.icp_algorithm = o3d.t.pipelines.registration.TransformationEstimationPointToPoint()
    t0 = time.perf_counter()
    for i in range(seq.n_frames):
        if odom_pose is not None and i > 0:
            slam.odometry.last_delta = _se3(relative(odom_pose[i - 1], odom_pose[i]))
        p = np.asarray(seq.lidar[i], float)
        slam.process_scan(np.column_stack([p, np.zeros(len(p))]), np.zeros(len(p)))
    poses, _ = slam.fine_grained_optimization()
    wall = time.perf_counter() - t0
    P = np.array([[T[0, 3], T[1, 3], np.arctan2(T[1, 0], T[0, 0])] for T in poses])[: seq.n_frames]
    return compose(np.broadcast_to(seq.pose_gt[0], P.shape), P), len(slam.get_closures()), wall


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fixtures", type=Path, default=ROOT.parent / "shared/fixtures/real_lidar")
    ap.add_argument("--matrix", type=Path, default=ROOT / "bench/real.yaml", help="where the drift settings come from")
    ap.add_argument("--out", type=Path, default=ROOT / "results/real_peer")
    ap.add_argument("--logs", nargs="*", default=list(LOGS))
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a kiss-slam config field instead of PEER_SETTINGS, e.g. local_mapper.splitting_distance=10")
    ap.add_argument("--priors", nargs="*", default=["none", "odometry"], choices=["none", "odometry"])
    a = ap.parse_args()
    overrides = None
    if a.set:
        import yaml

        overrides = {k: yaml.safe_load(v) for k, _, v in (item.partition("=") for item in a.set)}
    try:
        import libusb_package

        ctypes.CDLL(str(libusb_package.get_library_path()), mode=ctypes.RTLD_GLOBAL)
    except (ImportError, OSError):
        pass
    from importlib import metadata

    from localizers.core.metrics import aligned_ate, per_frame_errors, relative_relations_error
    from ragnnarok.data import carmen
    from ragnnarok.odometry import drifted_odometry

    drifts = drift_settings(a.matrix)
    a.out.mkdir(parents=True, exist_ok=True)
    version = metadata.version("kiss-slam")
    for name in a.logs:
        seq = carmen.read(a.fixtures / f"{name}-corrected.log.gz")
        done: list[tuple[str, dict]] = []  # this log's results, written once all its runs are done
        runs = ([("none", None)] if "none" in a.priors else []) + (
            [("odometry", d) for d in drifts.get(name, [])] if "odometry" in a.priors else [])
        for prior, d in runs:
            odo = None if d is None else drifted_odometry(seq.odom_pose, np.random.default_rng(d["seed"]),
                                                          d["scale_error"], d["yaw_drift_rad_per_m"])
            est, n_closures, wall = run_peer(seq, odo, overrides)
            n = min(len(est), seq.n_frames)
            e = per_frame_errors(est[:n], seq.pose_gt[:n])
            row = {"log": name, "prior": prior, "drift": d, "frames": int(n), "ate_tr_mean": float(e.ate_tr.mean()),
                   "ate_aligned_mean": float(aligned_ate(est[:n], seq.pose_gt[:n]).mean()),
                   **relative_relations_error(est[:n], seq.pose_gt[:n], 1.0), "closures": n_closures,
                   "wall_s": wall, "kiss_slam": version,
                   "config": {"max_range": 30.0, "deskew": False, "odometry_voxel_m": 0.15,
                              **(PEER_SETTINGS if overrides is None else overrides)}}
            stem = f"{name}__{prior}" + ("" if d is None else
                                         f"__{d['scale_error']:g}_{d['yaw_drift_rad_per_m']:g}_s{d['seed']}")
            done.append((stem, row))
            print(f"{stem}: ATE {row['ate_tr_mean']:.2f} m, aligned {row['ate_aligned_mean']:.2f} m, RRE "
                  f"{row['rre_tr_mean']:.3f} m / {row['rre_rot_mean_deg']:.2f} deg, {n_closures} closures, "
                  f"{wall:.1f} s", flush=True)
        # replace this log's files of the priors that ran (and an earlier layout's ``<log>.json``), nothing else
        stale = [f for prior in a.priors for f in a.out.glob(f"{name}__{prior}*.json")]
        for f in stale + ([a.out / f"{name}.json"] if "none" in a.priors else []):
            f.unlink(missing_ok=True)
        for stem, row in done:
            (a.out / f"{stem}.json").write_text(json.dumps(row, indent=1))
    rows = [json.loads(f.read_text()) for f in sorted(a.out.glob("*__*.json"))]  # the summary: every log's
    lines = ["# Peer: kiss-slam on the Radish logs", "",
             f"Command: `.venv-peer/bin/python scripts/peer_kiss_slam.py --out results/real_peer` (kiss-slam {version}; "
             "scans as 2D points with z = 0, max range 30 m, odometry voxel 0.15 m, no deskewing). `prior: none`: "
             "kiss-slam as it ships (no wheel odometry); `prior: odometry`: the drifted odometry of `bench/real.yaml` "
             "as its per-scan initial guess.", "",
             "| log | prior | drift (scale / heading, seed) | ATE m | aligned ATE m | RRE 1 m trans m / rot deg | "
             "closures | wall s |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        d = r["drift"]
        drift = "-" if d is None else f"{100 * d['scale_error']:g}% / {d['yaw_drift_rad_per_m']:g} rad/m, s{d['seed']}"
        lines.append(f"| {r['log']} | {r['prior']} | {drift} | {r['ate_tr_mean']:.3f} | {r['ate_aligned_mean']:.3f} | "
                     f"{r['rre_tr_mean']:.3f} / {r['rre_rot_mean_deg']:.2f} | {r['closures']} | {r['wall_s']:.1f} |")
    (a.out / "summary.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
