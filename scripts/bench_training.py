"""Training step speed of the image baselines on this CPU: fp32, channels-last, bf16 autocast.

    .venv/bin/python scripts/bench_training.py [--threads 1] [--out results/training_benchmark.md]

Times one optimiser step (forward, loss, backward, Adam) of RadarHD's UNet1 (batch 6, input
41 x 256 x 64) and RadCloud's U-Net (batch 16, 40 x 64 x 48) on random inputs; median of
``--repeats`` steps after two warm-up steps, all variants in one run, ratios to fp32.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import torch


from ragnnarok.models.image_training import dice_bce  # noqa: E402
from ragnnarok.models.radarhd import RadarHDUNet  # noqa: E402
from ragnnarok.models.radcloud import RadCloudUNet  # noqa: E402


def step_time(model, x, y, variant: str, repeats: int) -> float:
    loss_fn = dice_bce(0.9, 0.1)
    if variant == "channels_last":
        model = model.to(memory_format=torch.channels_last)
        x = x.contiguous(memory_format=torch.channels_last)
    opt = torch.optim.Adam(model.parameters(), lr=1e-4)
    times = []
    for k in range(repeats + 2):
        t0 = time.perf_counter()
        opt.zero_grad()
        if variant == "bf16":
            with torch.autocast("cpu", dtype=torch.bfloat16):
                out = model(x)
            loss = loss_fn(out.float(), y)
        else:
            loss = loss_fn(model(x), y)
        loss.backward()
        opt.step()
        if k >= 2:
            times.append(time.perf_counter() - t0)
    return float(np.median(times))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args()
    torch.set_num_threads(a.threads)
    rows = []
    for name, make, xs, ys in (("RadarHD UNet1", RadarHDUNet, (6, 41, 256, 64), (6, 1, 256, 512)),
                               ("RadCloud U-Net", RadCloudUNet, (16, 40, 64, 48), (16, 1, 64, 48))):
        g = torch.Generator().manual_seed(0)
        x, y = torch.rand(xs, generator=g), (torch.rand(ys, generator=g) > 0.99).float()
        base = None
        for v in ("fp32", "channels_last", "bf16"):
            torch.manual_seed(0)
            t = step_time(make(), x, y, v, a.repeats)
            base = base or t
            rows.append((name, v, t, base / t))
    lines = [f"# Training step time on this CPU ({a.threads} thread(s), median of {a.repeats} steps)", "",
             f"Command: `.venv/bin/python scripts/bench_training.py --threads {a.threads}`", "",
             "| model | variant | s per step | speed-up vs fp32 |", "|---|---|---|---|"]
    lines += [f"| {n} | {v} | {t:.3f} | {r:.2f}x |" for n, v, t, r in rows]
    text = "\n".join(lines)
    print(text)
    if a.out:
        a.out.write_text(text + "\n")


if __name__ == "__main__":
    main()
