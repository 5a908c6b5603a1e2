"""Simulator and store speed benchmark (one core): frames per second, cost split, load time.

    .venv/bin/python scripts/bench_simulator.py [--frames 400] [--out results/simulator_benchmark.md]

Runs each built-in environment ``--repeats`` times for ``--frames`` frames in this
process (one core) and keeps the median run, then reports the median over environments of frames per second for lidar + both radars
(detection level), the whole trial including motion planning, and the per-frame cost
of each stage; then saves and re-opens a 3,000-frame sequence to time the load.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import tempfile
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from ragnnarok.data import store  # noqa: E402
from ragnnarok.sim.builtin import BUILTIN, load_environment  # noqa: E402
from ragnnarok.sim.simulator import TrialSpec, simulate_trial  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--frames", type=int, default=400)
    ap.add_argument("--repeats", type=int, default=3, help="runs per environment; the median is reported")
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args()
    rows = []
    for env in BUILTIN:
        runs = []
        for _ in range(a.repeats):
            timing: dict[str, float] = {}
            t0 = time.perf_counter()
            simulate_trial(load_environment(env), TrialSpec(env, 0, a.frames, 11, 2), timing=timing)
            wall = time.perf_counter() - t0
            runs.append((timing["lidar"] + timing["radar"], wall, timing))
        runs.sort(key=lambda r: r[0])
        sensors, wall, timing = runs[len(runs) // 2]
        rows.append({"env": env, "fps_sensors": a.frames / sensors, "fps_total": a.frames / wall,
                     "lidar_ms": 1e3 * timing["lidar"] / a.frames, "radar_ms": 1e3 * timing["radar"] / a.frames,
                     "motion_ms": 1e3 * timing["motion"] / a.frames})
    env = BUILTIN[1]
    seq = simulate_trial(load_environment(env), TrialSpec(env, 0, 3000, 3, 2))
    with tempfile.TemporaryDirectory() as d:
        p = store.save(seq, Path(d) / "s")
        loads = []
        for _ in range(5):
            t0 = time.perf_counter()
            s = store.load(p)
            _ = s.frame(2999).radar_points_base()
            loads.append(time.perf_counter() - t0)
    lines = [f"# Simulator benchmark ({a.frames} frames per environment, median of {a.repeats} runs, one core, {platform.processor() or platform.machine()})",
             "", "Command: `.venv/bin/python scripts/bench_simulator.py`", "",
             "| environment | lidar+radars fps | whole trial fps | lidar ms/frame | radars ms/frame | motion ms/frame |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['env']} | {r['fps_sensors']:.0f} | {r['fps_total']:.0f} | {r['lidar_ms']:.2f} | "
                     f"{r['radar_ms']:.2f} | {r['motion_ms']:.2f} |")
    lines += ["", f"Median lidar+radars: {statistics.median(r['fps_sensors'] for r in rows):.0f} frames/s; "
                  f"median whole trial: {statistics.median(r['fps_total'] for r in rows):.0f} frames/s.",
              f"Load of a 3,000-frame sequence (memory-mapped, validated): median "
              f"{1e3 * statistics.median(loads):.1f} ms over 5 loads."]
    text = "\n".join(lines)
    print(text)
    if a.out:
        a.out.write_text(text + "\n")


if __name__ == "__main__":
    main()
