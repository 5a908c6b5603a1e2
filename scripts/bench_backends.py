"""Back-end speed on this machine (one core): EKF + ICP per engine, the batched restart windows of
the localization protocols against filterpy window by window, and pose-graph SLAM on Intel.

    .venv/bin/python scripts/bench_backends.py [--dataset work/data/paper] [--out results/backend_benchmark.md]

All numbers of one table come from one run. "Filter-frames" are frames filtered by one filter:
a protocol with 60 restart windows of 580 frames is 34,800 filter-frames. The "before" column runs
those windows one by one through filterpy's EKF (``EKFLocalizer.run_clouds``, what a restart
costs without batching); "after" runs them batched (``ekf_batch.run_batch``); both give the same
poses (tested, ``tests/test_protocols.py``).
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from bench.run.maps import reference_map  # noqa: E402
from localizers.backends import BackEndInputs  # noqa: E402
from localizers.backends.ekf import EKFConfig, EKFLocalizer  # noqa: E402
from localizers.backends.slam import PoseGraphSLAM, SLAMConfig  # noqa: E402
from localizers.core.metrics import per_frame_errors, summarise  # noqa: E402
from localizers.icp import ICPConfig  # noqa: E402
from localizers.protocols import KidnappedProtocol, plan_windows  # noqa: E402
from ragnnarok.frontends import create_frontend, run_frontend  # noqa: E402
from ragnnarok.odometry import drifted_odometry  # noqa: E402
from ragnnarok.sim.dataset import load_dataset  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dataset", type=Path, default=Path("work/data/paper"))
    ap.add_argument("--maps", type=Path, default=Path("maps"))
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args()
    seq = load_dataset(a.dataset, split="test")[0]
    m = reference_map(seq.meta.environment, a.maps).occupied_points()
    lines = [f"# Back-end benchmark (one core, {seq.meta.name}, {seq.n_frames} frames, map {len(m)} points)", "",
             "Command: `.venv/bin/python scripts/bench_backends.py --out results/backend_benchmark.md`", "",
             "## EKF + ICP, tracking (one filter over the whole trial)", "",
             "p2p/kdtree is the exact nearest neighbour: the compiled bucket search (the default) and scipy's "
             "k-d tree (scipy, `nn_kernel: numpy`, the reference) give the same poses (tested).", "",
             "| front end | points/frame | ICP engine | EKF+ICP frames/s | ICP ms/frame | EKF ms/frame | ATE mean m | ATE p90 m |",
             "|---|---|---|---|---|---|---|---|"]
    runs = {fe: run_frontend(create_frontend(fe), seq) for fe in ("naive", "ragnnarok")}
    for fe, run in runs.items():
        for eng, nn, kernel in (("p2p", "kdtree", "numpy"), ("p2p", "kdtree", "compiled"), ("p2p", "grid", "compiled"),
                                ("p2l", "kdtree", "compiled"), ("kiss", "kdtree", "compiled"),
                                ("open3d", "kdtree", "compiled")):
            loc = EKFLocalizer(EKFConfig(icp=ICPConfig(engine=eng, nn=nn, nn_kernel=kernel)))
            # the first 50 frames first: numba compiles (or loads) its kernels outside the timing
            loc.run_clouds(seq.frames(0, 50), run.clouds.slice(0, 50), m, seq.pose_gt[0])
            t0 = time.perf_counter()
            res = loc.run_clouds(seq, run.clouds, m, seq.pose_gt[0])
            el = time.perf_counter() - t0
            s = summarise(per_frame_errors(res.poses, seq.pose_gt))
            lines.append(f"| {fe} | {run.clouds.counts().mean():.0f} | {eng}{'/' + nn if eng == 'p2p' else ''}{' (scipy)' if kernel == 'numpy' else ''} | "
                         f"{seq.n_frames / el:.0f} | {res.metrics['icp_ms_per_frame']:.3f} | "
                         f"{res.metrics['ekf_ms_per_frame']:.3f} | {s.ate_tr_mean:.3f} | {s.ate_tr_p90:.3f} |")
    proto = KidnappedProtocol(magnitudes=((0.25, 5), (0.5, 10), (1.0, 20), (1.5, 30), (2.0, 40)), directions=4, restarts=3)
    wins = plan_windows(seq.t, seq.pose_gt, seq.meta.name, proto)
    ff = sum(w.stop - w.start for w in wins)
    lines += ["", f"## Restart windows of the paper matrix's kidnapped protocol ({len(wins)} windows, {ff} filter-frames)",
              "", "filterpy window by window, then the batched filters with numpy's ICP (`nn_kernel: numpy`, the "
              "reference) and with the compiled one (`nn_kernel: compiled`, the default; the grid's batched ICP is "
              "one numba call per scan, the same poses to the last bit, tested): filter-frames per second.", "",
              "| front end | ICP | filterpy | batched, numpy | batched, compiled | compiled / filterpy | "
              "compiled / numpy | same poses |", "|---|---|---|---|---|---|---|---|"]
    for fe, run in runs.items():
        inputs = BackEndInputs(seq, run.clouds, m)
        for nn in ("kdtree", "grid"):
            cfg = EKFConfig(icp=ICPConfig(engine="p2p", nn=nn))
            t0 = time.perf_counter()
            for w in wins:
                EKFLocalizer(cfg).run_clouds(seq.frames(w.start, w.stop), run.clouds.slice(w.start, w.stop), m,
                                             w.T_world_start)
            before = ff / (time.perf_counter() - t0)
            rate, poses = {}, {}
            for kernel in ("numpy", "compiled", "numpy", "compiled"):  # alternately; the faster of two runs
                k_cfg = cfg.model_copy(update={"icp": cfg.icp.model_copy(update={"nn_kernel": kernel})})
                t0 = time.perf_counter()
                res = EKFLocalizer(k_cfg).run_windows(inputs, wins)
                rate[kernel] = max(rate.get(kernel, 0.0), ff / (time.perf_counter() - t0))
                poses[kernel] = np.concatenate([r.poses for r in res])
            same = "yes" if np.array_equal(poses["numpy"], poses["compiled"]) else "no"
            lines.append(f"| {fe} | p2p/{nn} | {before:.0f} | {rate['numpy']:.0f} | {rate['compiled']:.0f} | "
                         f"{rate['compiled'] / before:.1f}x | {rate['compiled'] / rate['numpy']:.2f}x | {same} |")
    from ragnnarok.data import carmen

    log = Path(__file__).resolve().parents[2] / "shared/fixtures/real_lidar/intel-corrected.log.gz"
    if log.exists():
        s = carmen.read(log)
        odo = drifted_odometry(s.odom_pose, np.random.default_rng(0))
        for mode in ("isam2", "batch"):
            res = PoseGraphSLAM(SLAMConfig(optimiser={"mode": mode})).run_clouds(s, s.lidar, s.pose_gt[0], odom_pose=odo)
            ate = summarise(per_frame_errors(res.poses, s.pose_gt)).ate_tr_mean
            lines += ["", f"Pose-graph SLAM on the Intel log ({mode}): {res.metrics['keyframes']:.0f} keyframes, "
                          f"{res.metrics['loop_closures']:.0f} loop closures, ATE {ate:.3f} m, "
                          f"{res.metrics['slam_wall_s']:.1f} s including scan matching."]
    import subprocess

    lines += ["", f"`uptime` at the end of the run: {subprocess.run(['uptime'], capture_output=True, text=True).stdout.strip()}"]
    text = "\n".join(lines)
    print(text)
    if a.out:
        a.out.write_text(text + "\n")


if __name__ == "__main__":
    main()
