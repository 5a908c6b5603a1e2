"""Writes the real-radar Table II (the RadarHD authors' image pairs) and the realism comparison:
``<out>/table2.{md,csv}``, ``per_frame.csv.gz``, ``per_trajectory.csv``, ``realism.{md,csv}``,
``realism.png`` and ``config.yaml`` (what ran). Computation: :mod:`ragnnarok.eval.radarhd_real`."""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.eval import radarhd_real as rr
from ragnnarok.eval.table2 import CONVENTIONS, PAPER_TABLE2, fmt_number

_COLS = ("frames", "empty_frames", "avg_points", "chamfer_mean", "chamfer_p90", "hausdorff_mean", "hausdorff_p90")


def _orderings(per_traj: pd.DataFrame) -> list[str]:
    """Per trajectory (the unit of replication here: 2 seen, 2 unseen), which row has the lower
    mean Chamfer distance; with four trajectories no test can reach p < 0.05 two-sided except a
    4-of-4 sign (p = 0.125), so orderings are counts, marked not significant."""
    lines = []
    pairs = (("radarhd_authors", "naive"), ("radarhd_ours", "naive"), ("radarhd_ours", "radarhd_authors"),
             ("radarhd_ours_real", "radarhd_ours"), ("radarhd_ours_real", "radarhd_authors"))
    for a, b in pairs:
        pa = per_traj[per_traj.row == a].set_index("trajectory")["chamfer_mean"]
        pb = per_traj[per_traj.row == b].set_index("trajectory")["chamfer_mean"]
        both = pa.index.intersection(pb.index)
        if not len(both):
            continue
        wins = int((pa[both] < pb[both]).sum())
        lines.append(f"- {rr.ROW_LABELS[a]} lower mean Chamfer than {rr.ROW_LABELS[b]}: in {wins} of {len(both)} "
                     f"trajectories (not significant: {len(both)} trajectories cannot reach p < 0.05)")
    return lines


def write(per_frame: pd.DataFrame, summary: pd.DataFrame, realism: rr.Realism, out: str | Path,
          meta: dict) -> Path:
    """Write every file of the module docstring under ``out``; returns ``out/table2.md``."""
    import yaml

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    per_frame.to_csv(out / "per_frame.csv.gz", index=False)
    per_traj = rr.summarise(per_frame, ("trajectory", "group", "row"))
    atomic_write_text(out / "per_trajectory.csv", per_traj.to_csv(index=False))
    atomic_write_text(out / "table2.csv", summary.to_csv(index=False))
    lines = ["# Table II on real radar: the RadarHD authors' image pairs", "",
             f"Real TI AWR1843 range-azimuth images and the lidar of the same instant "
             f"(`fixtures/real_radarhd`); every {meta['stride']}-th frame with an output of the authors' model "
             f"(frames 40 on). Seen: trajectories {', '.join(rr.SEEN)} (buildings the authors trained in); "
             f"unseen: {', '.join(rr.UNSEEN)}. {CONVENTIONS.split(' Detection')[0].replace('base frame', 'radar frame')} "
             "The lidar image's pixels are the reference points; an empty frame (no output point) "
             "counts in `empty` and has no distance, so a row that outputs little is scored on fewer frames. "
             "One-way distances (output to lidar) reward a sparse output and do not see what a row misses: "
             "read them beside the points per frame.", "",
             "| group | row | frames | empty | avg points | Chamfer mean | Chamfer 90 % | Hausdorff mean | Hausdorff 90 % |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for _, r in summary.iterrows():
        lines.append(f"| {r['group']} | {rr.ROW_LABELS[r['row']]} | {int(r['frames'])} | {int(r['empty_frames'])} | "
                     + " | ".join(fmt_number(r[c], 0 if c == "avg_points" else 2) for c in _COLS[2:]) + " |")
    lines += ["", "The paper's Table II (its own dataset, radar and front ends; for scale, not comparable row by row):", "",
              "| row | avg points | Chamfer mean | Chamfer 90 % | Hausdorff mean | Hausdorff 90 % |",
              "|---|---:|---:|---:|---:|---:|"]
    for k in ("RadarHD", "Naive"):
        v = PAPER_TABLE2[k]
        lines.append(f"| {k} (paper) | {v[0]:,} | " + " | ".join(f"{x:.2f}" for x in v[1:]) + " |")
    if meta.get("real_training"):
        t = meta["real_training"]
        lines += ["", f"Ours fine-tuned on real data: from the simulator checkpoint, {t['train_samples']} samples of "
                      f"trajectories {', '.join(t['train_trajectories'])} (validated on {', '.join(t['val_trajectories'])}), "
                      f"{t['epochs_run']} epochs{' (the last partial)' if t.get('partial_last_epoch') else ''} in "
                      f"{t['wall_s'] / 60:.0f} min on this CPU, stopped by {t['stopped_by']} "
                      f"({'plateaued' if t['plateaued'] else 'not plateaued: under-trained'}); its output threshold "
                      f"{t['output_threshold']} was chosen on the validation trajectory (RadarHD's 2 leaves most "
                      "pixels on). The authors' model trained 120 epochs on a GPU. Command: `" + str(t["command"]) + "`."]
    lines += ["", "## Orderings, per trajectory", ""] + _orderings(per_traj)
    lines += ["", "Per trajectory: [`per_trajectory.csv`](per_trajectory.csv); per frame: `per_frame.csv.gz`.", ""]
    atomic_write_text(out / "table2.md", "\n".join(lines))
    rt = realism.table()
    atomic_write_text(out / "realism.csv", rt.to_csv(index=False))
    rl = ["# Realism of the simulator's RadarHD-format radar images against the real ones", "",
          f"Simulated: {meta['sim_frames']} frames of one simulated trial (env1_office, seed 11), rendered and encoded "
          "as the `radarhd` front end does. Real: the test archives' radar images (same stride).", "",
          "| source | images | occupied share mean | p10 | p90 | range profile peak (m) | mean non-zero value |",
          "|---|---:|---:|---:|---:|---:|---:|"]
    for _, r in rt.iterrows():
        rl.append(f"| {r['source']} | {int(r['images'])} | {r['occupied_share_mean']:.3f} | {r['occupied_share_p10']:.3f} | "
                  f"{r['occupied_share_p90']:.3f} | {r['range_profile_peak_m']:.2f} | {r['nonzero_value_mean']:.1f} |")
    if "range_profile_correlation" in rt.attrs:
        rl += ["", f"Range profiles' correlation: {rt.attrs['range_profile_correlation']:.3f}; total variation "
                   f"distance between the non-zero value histograms: {rt.attrs['histogram_total_variation']:.3f} "
                   "(0 identical, 1 disjoint).", "", "![realism](realism.png)", ""]
    atomic_write_text(out / "realism.md", "\n".join(rl))
    _figure(realism, out / "realism.png")
    atomic_write_text(out / "config.yaml", yaml.safe_dump(meta, sort_keys=False))
    return out / "table2.md"


def _figure(realism: rr.Realism, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 3, figsize=(12, 3.4))
    r = rr.GEOMETRY.ranges()
    centres = np.linspace(1, 256, 17)[:-1] + 255 / 32
    for k, c in (("sim", "tab:orange"), ("real", "tab:blue")):
        ax[0].hist(realism.occupied[k], bins=30, alpha=0.6, color=c, label=k, density=True)
        ax[1].plot(r, realism.range_profile[k], color=c, label=k)
        ax[2].plot(centres, realism.histogram[k], "o-", color=c, label=k, ms=3)
    ax[0].set(xlabel="occupied share per image", ylabel="density", title="occupied pixels")
    ax[1].set(xlabel="range (m)", ylabel="mean pixel value", title="range profile")
    ax[2].set(xlabel="pixel value (non-zero)", ylabel="share", title="intensity histogram")
    for a in ax:
        a.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def simulated_images(n_frames: int = 200, environment: str = "env1_office", seed: int = 11) -> NDArray[np.uint8]:
    """RadarHD-format radar images of one simulated trial (the RadarHD capture rendered from its
    front radar's propagation paths, encoded as the RadarHD front end does)."""
    import ragnnarok.sim.builtin as b
    from ragnnarok.adc.render import RADARHD, render_cube
    from ragnnarok.models.radarhd import encode_frame
    from ragnnarok.sim.simulator import TrialSpec, simulate_trial

    seq = simulate_trial(b.load_environment(environment), TrialSpec(environment, 0, n_frames, seed, 2, "test"))
    rng = np.random.default_rng(seed)
    r = seq.radars["front"]
    return np.stack([encode_frame(render_cube(r.paths[i], RADARHD, rng), RADARHD.range_res_m)
                     for i in range(seq.n_frames)])


def evaluate(root: str | Path, out: str | Path, stride: int = 5, engine: str = "onnx",
             sim_frames: int = 200, progress: Callable[[str], None] | None = None,
             real_checkpoint: str | Path | None = None) -> Path:
    """Score every test archive under ``root`` and write the results under ``out``."""
    import json

    per_frame, summary, realism = rr.run(root, simulated_images(sim_frames), stride, engine, progress=progress,
                                         real_checkpoint=real_checkpoint)
    trained = None
    if real_checkpoint:
        sj = Path(real_checkpoint).with_name("summary.json")
        if sj.exists():
            s = json.loads(sj.read_text())
            trained = {k: s.get(k) for k in ("command", "init", "train_samples", "val_samples", "train_trajectories",
                                             "val_trajectories", "epochs_run", "partial_last_epoch", "best_epoch",
                                             "best_val_loss", "wall_s", "plateaued", "stopped_by")}
    if trained is not None:
        trained["output_threshold"] = rr.validation_threshold(real_checkpoint)
    meta = {"fixtures": str(root), "stride": stride, "engine": engine, "sim_frames": sim_frames,
            "real_checkpoint": str(real_checkpoint) if real_checkpoint else None, "real_training": trained,
            "rows": list(rr.ROWS), "output_threshold": rr.OUTPUT_THRESHOLD, "seen": list(rr.SEEN),
            "unseen": list(rr.UNSEEN)}
    return write(per_frame, summary, realism, out, meta)
