"""Pose-graph SLAM speed on a real laser log, this checkout against another commit, in one run.

    .venv/bin/python scripts/bench_slam.py [--against HEAD~1] [--log intel] [--seed 1] [--repeats 3]
                                           [--set loops.every=3 ...] [--set-this KEY=VALUE ...]
                                           [--out results/slam_benchmark.md]

Each repeat runs SLAM per version, alternately (this checkout, the other, this, ...), each in a
fresh one-thread process, so both versions see the same machine load. The process runs SLAM twice
on the same input: ``first_run_s`` is the first run, which also loads the compiled kernels from
numba's cache and imports GTSAM (once per process; a matrix worker pays it once for all its cells);
``wall_s`` and the split are the second run's, SLAM's own cost, and the two runs must give the same
poses. The table gives the medians per version, the ratio of ``wall_s``, and whether the two
versions' poses are identical. The other version is a temporary ``git worktree`` of ``--against``
(removed afterwards).
Without ``--against`` only this checkout runs. The log's drifted odometry is the real matrix's
(``bench/real.yaml``: scale 2 %, 0.01 rad/m, the given seed; ``--drift 0.04,0.02`` for another). ``--set key=value`` overrides a
``SLAMConfig`` field (the value read as YAML) in every version's run, ``--set-this`` in this
checkout's only (a field the other version lacks, e.g. to run both with the same settings); ``--out``
writes the table with the command and the load average; the table also gives the
mean ATE against the log's corrected poses (no alignment, as ``ragnnarok bench real``), and after
an SE(2) alignment (``localizers.core.metrics.aligned_ate``: the map's shape, blind to a rigid offset)
with the alignment's turn (deg): how far the whole map is turned against the corrected poses, the
rigid part of ATE that an error at the first keyframes leaves; and the relative-relations error (RRE, 1 m
relations, translational mean, as ``ragnnarok bench real``).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
LOGS = ROOT.parent / "shared" / "fixtures" / "real_lidar"

# one SLAM run in the checkout given as argv[1]; prints its metrics as JSON and saves the poses
_RUN = """
import json, sys, time
import numpy as np
from ragnnarok.odometry import drifted_odometry
from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
from ragnnarok.data import carmen
seq = carmen.read(sys.argv[2])
scale, yaw = (float(v) for v in sys.argv[6].split(","))
odo = drifted_odometry(seq.odom_pose, np.random.default_rng(int(sys.argv[3])), scale, yaw)
cfg = SLAMConfig(**json.loads(sys.argv[5]))
t = time.perf_counter()
first = PoseGraphSLAM(cfg).run_clouds(seq, seq.lidar, seq.pose_gt[0], odom_pose=odo)
first_s = time.perf_counter() - t
t = time.perf_counter()
res = PoseGraphSLAM(cfg).run_clouds(seq, seq.lidar, seq.pose_gt[0], odom_pose=odo)
wall = time.perf_counter() - t
if not np.array_equal(np.asarray(first.poses), np.asarray(res.poses)):
    sys.exit("error: the second SLAM run in one process gave other poses than the first")
np.save(sys.argv[4], np.asarray(res.poses, float))
ate = float(np.hypot(*(np.asarray(res.poses)[:, :2] - seq.pose_gt[:, :2]).T).mean())
from localizers.core.metrics import align_se2, aligned_ate, relative_relations_error
aligned = float(aligned_ate(res.poses, seq.pose_gt).mean())
turn = float(np.degrees(align_se2(res.poses, seq.pose_gt)[2]))
rre = relative_relations_error(res.poses, seq.pose_gt, 1.0)["rre_tr_mean"]
import localizers
print(json.dumps({"code": localizers.__file__, "first_run_s": first_s, "wall_s": wall, "ate_m": ate, "ate_aligned_m": aligned, "align_turn_deg": turn, "rre_m": rre,
                  **{k: float(v) for k, v in res.metrics.items() if k != "slam_wall_s"}}))
"""

SPLIT = ("first_run_s", "wall_s", "scan_matching_s", "loop_search_s", "revisit_s", "optimisation_s")


def _run(tree: Path, log: Path, seed: int, poses: Path, overrides: dict, drift: str) -> dict:
    # the version's own code first on the path (ahead of this checkout's editable install)
    env = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1",
           "PYTHONPATH": str(tree)}
    out = subprocess.run([sys.executable, "-c", _RUN, str(tree), str(log), str(seed), str(poses),
                          json.dumps(overrides), drift],
                         capture_output=True, text=True, env=env, cwd=tempfile.gettempdir(), check=True)
    r = json.loads(out.stdout.strip().splitlines()[-1])
    if not Path(r.pop("code")).resolve().is_relative_to(Path(tree).resolve()):
        sys.exit(f"error: the run meant for {tree} imported another checkout's code")
    return r


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--against", help="a commit to compare with (e.g. HEAD~1)")
    ap.add_argument("--log", default="intel", help="intel, aces, csail, fhw or freiburg-079")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--logs-dir", type=Path, default=LOGS, help="folder of the CARMEN logs")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a SLAMConfig field for every version's run, dotted, e.g. loops.every=3 (value read as YAML)")
    ap.add_argument("--set-this", action="append", default=[], metavar="KEY=VALUE",
                    help="a SLAMConfig field for this checkout's runs only")
    ap.add_argument("--out", type=Path, help="write the table here (markdown)")
    ap.add_argument("--drift", default="0.02,0.01", metavar="SCALE,YAW",
                    help="odometry drift: scale error and heading drift in rad/m (default: the real matrix's base)")
    a = ap.parse_args()
    try:
        scale, yaw = (float(v) for v in a.drift.split(","))
    except ValueError:
        sys.exit(f"error: --drift {a.drift!r}: expected SCALE,YAW, e.g. 0.04,0.02")

    from ragnnarok.config import deep_merge
    from settings import settings_from_pairs  # this folder's helper

    try:
        overrides = settings_from_pairs(a.set)  # nested, as SLAMConfig takes them
        this_only = settings_from_pairs(a.set_this)
    except ValueError as e:
        sys.exit(f"error: --set: {e}")
    log = a.logs_dir / f"{a.log}-corrected.log.gz"
    if not log.exists():
        sys.exit(f"error: {log}: no such log")
    from worktree import worktree  # this folder's helper

    with tempfile.TemporaryDirectory() as tmp, \
            (worktree(a.against, Path(tmp) / "other") if a.against else contextlib.nullcontext()) as other:
        trees = {"this checkout": ROOT, **({a.against: other} if a.against else {})}
        runs: dict[str, list[dict]] = {name: [] for name in trees}
        poses = {name: Path(tmp) / f"poses-{i}.npy" for i, name in enumerate(trees)}  # each version's last run
        for rep in range(a.repeats):
            for name, tree in trees.items():
                ov = deep_merge(overrides, this_only) if name == "this checkout" else overrides
                r = _run(tree, log, a.seed, poses[name], ov, f"{scale},{yaw}")
                runs[name].append(r)
                print(f"repeat {rep + 1}/{a.repeats} {name}: {r['first_run_s']:.1f} s, then {r['wall_s']:.1f} s",
                      file=sys.stderr, flush=True)
        same = None
        if a.against:
            P, Q = np.load(poses["this checkout"]), np.load(poses[a.against])
            same = (float(np.hypot(*(P[:, :2] - Q[:, :2]).T).max()),  # position, and heading wrapped
                    float(np.degrees(np.abs(np.angle(np.exp(1j * (P[:, 2] - Q[:, 2]))))).max()))
    lines: list[str] = []

    def say(text: str = "") -> None:
        print(text)
        lines.append(text)

    given = "".join(f", {k}={v}" for k, v in overrides.items()) + "".join(
        f", this checkout {k}={v}" for k, v in this_only.items())
    say(f"SLAM on {a.log} (seed {a.seed}, drift {scale:g} / {yaw:g} rad/m{given}), median of {a.repeats} alternating runs, one thread each:\n")
    say("| version | " + " | ".join(SPLIT) + " | loop closures | ATE m | aligned ATE m | alignment turn deg | RRE m |")
    say("|---" * (len(SPLIT) + 6) + "|")
    med = {name: {k: statistics.median(r.get(k, 0.0) for r in rs) for k in SPLIT} for name, rs in runs.items()}
    for name, rs in runs.items():
        say(f"| {name} | " + " | ".join(f"{med[name][k]:.1f}" for k in SPLIT) + f" | {rs[0]['loop_closures']:.0f} | {rs[0]['ate_m']:.3f} |"
              f" {rs[0].get('ate_aligned_m', float('nan')):.3f} | {rs[0].get('align_turn_deg', float('nan')):+.3f} |"
              f" {rs[0].get('rre_m', float('nan')):.4f} |")
    if a.against:
        ratio = med[a.against]["wall_s"] / med["this checkout"]["wall_s"]
        say(f"\nspeed-up of this checkout over {a.against}: {ratio:.2f}x; largest pose difference "
              f"{same[0]:.3g} m, {same[1]:.3g} deg")

    if a.out:
        load = ", ".join(f"{v:.2f}" for v in os.getloadavg())
        command = "scripts/bench_slam.py " + " ".join(sys.argv[1:])
        a.out.write_text(f"# Pose-graph SLAM speed\n\nCommand: `.venv/bin/python {command}`; load average {load} "
                         "(1 / 5 / 15 min) when it finished.\n\n" + "\n".join(lines) + "\n")

if __name__ == "__main__":
    main()
