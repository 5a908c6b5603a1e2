"""The peer SLAM of the real-data matrix: PRBonn's kiss-slam on the same laser scans (z = 0).

kiss-slam pins numpy < 2.3 through map-closures, so it runs in its own environment (its versions
pinned in ``scripts/peer-requirements.txt``, this script's imports of the suite from the checkout):

    python3 -m venv .venv-peer && .venv-peer/bin/pip install -r scripts/peer-requirements.txt
    PYTHONPATH=. .venv-peer/bin/python scripts/peer_kiss_slam.py --out results/real_peer

For each Radish log it feeds every scan (2D points with z = 0; max range 30 m; odometry voxel
0.15 m; no deskewing) to ``KissSLAM.process_scan``, runs its fine-grained optimisation and writes
the trajectory as a TUM file at the scans' timestamps (kiss-slam starts at the identity; the
matrix's ``external`` back end anchors it at the first corrected pose, as every back end starts).
``ragnnarok bench real`` scores the files in the same tables as our SLAM (``external[kiss_slam]``,
``external[kiss_slam_odom]``). Two ways per log:

- ``none/<sequence>.tum``: kiss-slam as it ships; it registers each scan to the previous ones from
  a constant-velocity guess (one run: there is no odometry to drift);
- ``odometry/<dataset>.tum``: the same drifted odometry as the matrix dataset ``<dataset>`` of
  ``bench/real.yaml`` (every ``odometry_drift`` of a log: three seeds x two strengths) is its
  motion prior: before each scan the odometry increment since the previous scan replaces
  KISS-ICP's constant-velocity delta, so its initial guess is ``last_pose @ increment`` (KISS-ICP
  1.x computes ``initial_guess = last_pose @ last_delta``; nothing else changes).

Beside each file, ``<name>.json`` holds what the trajectory does not: loop closures, wall time,
kiss-slam's version and settings.
"""

from __future__ import annotations

import argparse
import ctypes
import json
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
    """Per log (``intel``, ...): the ``odometry_drift`` entries of its datasets in the matrix file,
    each with the dataset's name."""
    import yaml

    out: dict[str, list[dict]] = {}
    for ds in yaml.safe_load(matrix.read_text())["datasets"]:
        d = ds.get("odometry_drift")
        if ds.get("kind") == "carmen" and d:
            name = Path(ds["path"]).name.removesuffix(".log.gz").removesuffix("-corrected")
            out.setdefault(name, []).append({"dataset": ds["name"], "scale_error": float(d["scale_error"]),
                                             "yaw_drift_rad_per_m": float(d["yaw_drift_rad_per_m"]),
                                             "seed": int(d["seed"])})
    return out


def write_tum(path: Path, t: np.ndarray, poses: np.ndarray) -> None:
    """``poses`` (N x 3: x, y, yaw) at times ``t`` as a TUM file (``t x y z qx qy qz qw``), atomically."""
    h = 0.5 * poses[:, 2]
    z = np.zeros(len(poses))
    rows = np.column_stack([t, poses[:, 0], poses[:, 1], z, z, z, np.sin(h), np.cos(h)])
    tmp = path.with_suffix(".tum.tmp")
    np.savetxt(tmp, rows, fmt="%.9f")
    tmp.replace(path)


def _se3(T2: np.ndarray) -> np.ndarray:
    """A planar pose (x, y, yaw) as a 4x4 homogeneous transform."""
    c, s = np.cos(T2[2]), np.sin(T2[2])
    T = np.eye(4)
    T[:2, :2] = [[c, -s], [s, c]]
    T[:2, 3] = T2[:2]
    return T


def run_peer(seq, odom_pose: np.ndarray | None, overrides: dict | None = None) -> tuple[np.ndarray, int, float]:
    """kiss-slam on ``seq``'s scans; with ``odom_pose`` (N x 3) its increments are the motion prior.
    Returns the per-scan poses (N x 3, kiss-slam's frame: the first scan at the origin), the number
    of closures and the wall time (s). ``overrides``: dotted KissSLAMConfig fields and values."""
    from kiss_slam.config import KissSLAMConfig
    from kiss_slam.slam import KissSLAM

    from ragnnarok.geometry import relative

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
    return P, len(slam.get_closures()), wall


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

    from ragnnarok.data import carmen
    from ragnnarok.odometry import drifted_odometry

    drifts = drift_settings(a.matrix)
    version = metadata.version("kiss-slam")
    for name in a.logs:
        seq = carmen.read(a.fixtures / f"{name}-corrected.log.gz")
        runs = ([("none", seq.meta.name, None)] if "none" in a.priors else []) + (
            [("odometry", d["dataset"], d) for d in drifts.get(name, [])] if "odometry" in a.priors else [])
        for prior, stem, d in runs:
            odo = None if d is None else drifted_odometry(seq.odom_pose, np.random.default_rng(d["seed"]),
                                                          d["scale_error"], d["yaw_drift_rad_per_m"])
            est, n_closures, wall = run_peer(seq, odo, overrides)
            n = min(len(est), seq.n_frames)
            folder = a.out / prior
            folder.mkdir(parents=True, exist_ok=True)
            write_tum(folder / f"{stem}.tum", np.asarray(seq.t, float)[:n], est[:n])
            info = {"log": name, "prior": prior, "drift": d, "frames": int(n), "closures": n_closures,
                    "wall_s": wall, "kiss_slam": version,
                    "config": {"max_range": 30.0, "deskew": False, "odometry_voxel_m": 0.15,
                               **(PEER_SETTINGS if overrides is None else overrides)}}
            (folder / f"{stem}.json").write_text(json.dumps(info, indent=1) + "\n")
            print(f"{prior}/{stem}.tum: {n} poses, {n_closures} closures, {wall:.1f} s", flush=True)


if __name__ == "__main__":
    main()
