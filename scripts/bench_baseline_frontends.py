"""Per-frame cost of the two deep-learning baselines' front ends on a paper trial, one thread,
and what that makes for the paper matrix's evaluated frames.

    .venv/bin/python scripts/bench_baseline_frontends.py [--dataset data/paper] [--frames 20]

Times each stage on real frames of the first test trial: rendering the ADC cube from the
stored propagation paths, encoding it, and the model's forward pass (RadCloud on every frame;
RadarHD renders every frame into its 40-frame history and runs UNet1 on every ``--stride``-th).
Medians over the frames; the estimate multiplies by the evaluated frames of the paper preset
(the val and test trials of ``dataset.json``).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import torch  # noqa: E402


def _median_ms(fn, items) -> float:
    from bench_adc import _times  # this folder's ADC benchmark: per-item times in ms

    return float(np.median(_times(fn, items)))


def main() -> None:
    from ragnnarok.adc.render import RADARHD, RADCLOUD, render_cube
    from ragnnarok.sim.dataset import load_dataset
    from ragnnarok.frontends.baselines import RadarHDConfig, RadarHDFrontEnd, RadCloudConfig, RadCloudFrontEnd
    from ragnnarok.models.radarhd import HISTORY, encode_frame
    from ragnnarok.models.radcloud import encode_cube

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dataset", type=Path, default=Path("data/paper"))
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--stride", type=int, default=20, help="RadarHD's inference stride in the paper matrix")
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
    rc = RadCloudFrontEnd(RadCloudConfig())
    xs = [torch.from_numpy(np.ascontiguousarray(encode_cube(c).transpose(2, 0, 1)[None])) for c in rc_cubes]
    with torch.no_grad():
        rc_model = _median_ms(rc.model, xs)
    hd_render = _median_ms(lambda p: render_cube(p, RADARHD, rng), paths)
    hd_cubes = [render_cube(p, RADARHD, rng) for p in paths[:5]]
    hd_encode = _median_ms(lambda c: encode_frame(c, RADARHD.range_res_m), hd_cubes)
    hd = RadarHDFrontEnd(RadarHDConfig())
    x = torch.rand(1, HISTORY + 1, 256, 64)
    with torch.no_grad():
        hd_model = _median_ms(hd.model, [x] * 3)
    rc_frame = rc_render + rc_encode + rc_model
    hd_frame = hd_render + hd_encode + hd_model / a.stride
    print(f"Baseline front ends, one thread, median of {a.frames} frames of {seq.meta.name} (ms per frame):\n")
    print("| front end | render | encode | model | per frame | evaluated frames | core-minutes |")
    print("|---|---|---|---|---|---|---|")
    print(f"| RadCloud (every frame) | {rc_render:.1f} | {rc_encode:.1f} | {rc_model:.1f} | {rc_frame:.1f} | "
          f"{n_eval:,} | {rc_frame * n_eval / 6e4:.0f} |")
    print(f"| RadarHD (render every frame, UNet1 every {a.stride}th) | {hd_render:.1f} | {hd_encode:.1f} | "
          f"{hd_model:.1f} / {a.stride} | {hd_frame:.1f} | {n_eval:,} | {hd_frame * n_eval / 6e4:.0f} |")


if __name__ == "__main__":
    main()
