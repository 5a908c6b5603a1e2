"""Raw ADC rendering speed (one core): frames per second per capture, on real simulated paths.

    .venv/bin/python scripts/bench_adc.py [--dataset data/paper] [--frames 200] [--out results/adc_benchmark.md]

Takes the front radar's stored propagation paths of the first ``--frames`` frames of the
first test trial, renders each frame's raw cube for the RadCloud, RadarHD and IWR1843
captures (with thermal noise), and reports the median and 90th percentile per frame,
frames per second, and the cost of each baseline's input encoding on the rendered cubes.
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from ragnnarok.adc.render import IWR1843, RADARHD, RADCLOUD, render_cube  # noqa: E402
from ragnnarok.data.atomic import atomic_write_text  # noqa: E402
from ragnnarok.models import radarhd, radcloud  # noqa: E402
from ragnnarok.sim.dataset import load_dataset  # noqa: E402


def _times(fn, items) -> np.ndarray:
    out = []
    for x in items:
        t0 = time.perf_counter()
        fn(x)
        out.append(time.perf_counter() - t0)
    return 1e3 * np.array(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dataset", type=Path, default=Path("data/paper"))
    ap.add_argument("--frames", type=int, default=200)
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args()
    seq = load_dataset(a.dataset, split="test")[0]
    paths = [np.asarray(seq.radars["front"].paths[i]) for i in range(min(a.frames, seq.n_frames))]
    rng = np.random.default_rng(0)
    rows = []
    cubes = {}
    for cfg in (RADCLOUD, RADARHD, IWR1843):
        render_cube(paths[0], cfg, rng)  # warm-up
        t = _times(lambda p: render_cube(p, cfg, rng), paths)
        cubes[cfg.name] = [render_cube(p, cfg, rng) for p in paths[:20]]
        rows.append((f"render {cfg.name} cube {tuple(cubes[cfg.name][0].shape)}", t))
    rows.append(("RadCloud encoding (heatmaps 64 x 48 x 40)", _times(radcloud.encode_cube, cubes[RADCLOUD.name])))
    rows.append(("RadarHD encoding (8-bit 256 x 64 image)",
                 _times(lambda c: radarhd.encode_frame(c, RADARHD.range_res_m), cubes[RADARHD.name])))
    n_paths = np.array([len(p) for p in paths])
    lines = ["# Raw ADC rendering speed (one core)", "",
             f"Command: `.venv/bin/python scripts/bench_adc.py --dataset {a.dataset} --frames {a.frames}`. Paths: the "
             f"front radar of `{seq.meta.name}`, first {len(paths)} frames (median {np.median(n_paths):.0f} paths per "
             "frame). Rendering includes thermal noise.", "",
             "| step | median ms | p90 ms | frames/s (median) |", "|---|---|---|---|"]
    for name, t in rows:
        lines.append(f"| {name} | {np.median(t):.2f} | {np.percentile(t, 90):.2f} | {1e3 / np.median(t):.0f} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if a.out:
        atomic_write_text(a.out, text)


if __name__ == "__main__":
    main()
