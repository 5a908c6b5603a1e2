"""Per-frame cost of the two deep-learning baselines' front ends on a paper trial, one thread, per
inference engine, and what that makes for the paper matrix's evaluated frames.

    .venv/bin/python scripts/bench_baseline_frontends.py [--dataset work/data/paper] [--frames 20] \
        [--out results/baseline_benchmark.md]

Times each stage on real frames of the first test trial: rendering the ADC cube from the stored
propagation paths, encoding it, and the network's forward pass on each engine
(``ragnnarok.models.engine``: torch fp32, the reference, and ONNX Runtime fp32), the engines
alternating input by input so that both see the same machine load. RadCloud runs on every frame;
RadarHD renders every frame into its 40-frame history and runs UNet1 on every ``--stride``-th.
Medians over the frames; the estimate multiplies by the evaluated frames of the paper preset (the
val and test trials of ``dataset.json``). ``uptime`` is printed beside the table.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import torch  # noqa: E402

ENGINES = ("torch", "onnx")


def _median_ms(fn, items) -> float:
    out = []
    for x in items:
        t0 = time.perf_counter()
        fn(x)
        out.append(time.perf_counter() - t0)
    return float(np.median(1e3 * np.array(out)))


def _interleaved_ms(nets: dict, items) -> dict[str, float]:
    """Median ms per input of each engine, the engines taking turns on every input (after a warm-up)."""
    for net in nets.values():
        net(items[0])
    times: dict[str, list[float]] = {k: [] for k in nets}
    for x in items:
        for k, net in nets.items():
            t0 = time.perf_counter()
            net(x)
            times[k].append(time.perf_counter() - t0)
    return {k: float(np.median(1e3 * np.array(v))) for k, v in times.items()}


def main() -> None:
    from ragnnarok.adc.render import RADARHD, RADCLOUD, render_cube
    from ragnnarok.frontends.baselines import _load, default_radarhd_checkpoint, default_radcloud_checkpoint
    from ragnnarok.models.engine import LazyEngine
    from ragnnarok.models.radarhd import HISTORY, N_AZ, N_R, RadarHDUNet, encode_frame
    from ragnnarok.models.radcloud import N_ANGLE, N_CHIRPS, N_RANGE, RadCloudUNet, encode_cube
    from ragnnarok.sim.dataset import load_dataset

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", type=Path, default=Path("work/data/paper"))
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--stride", type=int, default=20, help="RadarHD's inference stride in the paper matrix")
    ap.add_argument("--out", type=Path, default=None, help="also write the table here (Markdown)")
    a = ap.parse_args()
    torch.set_num_threads(1)
    index = a.dataset / "dataset.json"
    if not index.exists():
        sys.exit(f"error: {index}: no simulated dataset (run `ragnnarok simulate --preset paper` first)")
    meta = json.loads(index.read_text())
    n_eval = sum(t["n_frames"] for t in meta["trials"] if t["split"] in ("val", "test"))
    seq = load_dataset(a.dataset, split="test")[0]  # the first test trial, as scripts/bench_adc.py
    radar = seq.radars["front"] if "front" in seq.radars else next(iter(seq.radars.values()))
    frames = range(100, 100 + a.frames)
    rng = np.random.default_rng(0)
    paths = [radar.paths[i] for i in frames]

    rc_render = _median_ms(lambda p: render_cube(p, RADCLOUD, rng), paths)
    rc_cubes = [render_cube(p, RADCLOUD, rng) for p in paths]
    rc_encode = _median_ms(encode_cube, rc_cubes)
    rc_x = [np.ascontiguousarray(encode_cube(c).transpose(2, 0, 1)[None]) for c in rc_cubes]
    rc_net = _load(RadCloudUNet(), default_radcloud_checkpoint(), "radcloud")
    rc_model = _interleaved_ms({e: LazyEngine(rc_net, e, (N_CHIRPS, N_RANGE, N_ANGLE)) for e in ENGINES}, rc_x)

    hd_render = _median_ms(lambda p: render_cube(p, RADARHD, rng), paths)
    hd_imgs = [encode_frame(render_cube(p, RADARHD, rng), RADARHD.range_res_m) for p in paths]
    hd_encode = _median_ms(lambda c: encode_frame(c, RADARHD.range_res_m), [render_cube(p, RADARHD, rng) for p in paths[:5]])
    hist = [hd_imgs[0]] * HISTORY + hd_imgs
    hd_x = [(np.stack(hist[i:i + HISTORY + 1]).astype(np.float32) / 255.0)[None] for i in range(0, len(hd_imgs), 4)]
    hd_net = _load(RadarHDUNet(), default_radarhd_checkpoint(), "radarhd")
    hd_model = _interleaved_ms({e: LazyEngine(hd_net, e, (HISTORY + 1, N_R, N_AZ)) for e in ENGINES}, hd_x)

    up = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    lines = [f"Baseline front ends, one thread, median of {a.frames} frames of {seq.meta.name} (ms per frame; "
             f"RadarHD's model over {len(hd_x)} inputs), engines interleaved input by input.", "",
             f"`uptime`: {up}", "",
             "| front end | engine | render | encode | model | per frame | evaluated frames | core-minutes |",
             "|---|---|---|---|---|---|---|---|"]
    for e in ENGINES:
        rc = rc_render + rc_encode + rc_model[e]
        lines.append(f"| RadCloud (every frame) | {e} | {rc_render:.1f} | {rc_encode:.1f} | {rc_model[e]:.1f} | "
                     f"{rc:.1f} | {n_eval:,} | {rc * n_eval / 6e4:.0f} |")
    for e in ENGINES:
        hd = hd_render + hd_encode + hd_model[e] / a.stride
        lines.append(f"| RadarHD (render every frame, UNet1 every {a.stride}th) | {e} | {hd_render:.1f} | "
                     f"{hd_encode:.1f} | {hd_model[e]:.1f} / {a.stride} | {hd:.1f} | {n_eval:,} | "
                     f"{hd * n_eval / 6e4:.0f} |")
    lines += ["", f"Model speed-up of onnx over torch: RadCloud {rc_model['torch'] / rc_model['onnx']:.2f}x, "
              f"RadarHD {hd_model['torch'] / hd_model['onnx']:.2f}x.",
              "", "Written by `scripts/bench_baseline_frontends.py`."]
    text = "\n".join(lines) + "\n"
    if a.out:
        a.out.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
