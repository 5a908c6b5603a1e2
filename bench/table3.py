"""The paper's Table III (trajectory errors) and Figures 4 and 5 for front ends x back ends.

Each cell runs one front end over one sequence, then one back end: ``ekf`` (EKF + ICP
against the environment's reference map, ``maps/<env>.yaml``; engine by name) or
``dead_reckoning`` (the floor). Errors are the paper's per-frame ATE/RTE without
alignment (known map frame, start at the first ground-truth pose), pooled over the
frames of each group (seen = the training environment's validation trials, unseen = the
test environments). Trajectories are written as TUM files for evo.
"""

from __future__ import annotations

import json
import os
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from tqdm import tqdm

from bench.maps import reference_map
from localizers.backends import EKFConfig, EKFLocalizer, dead_reckoning
from localizers.core.metrics import PerFrameErrors, per_frame_errors, summarise
from localizers.icp import ICPConfig
from localizers.tools.tum import write_tum
from ragnnarok.data import store
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.eval.table2 import FrontEndEntry, fmt_number
from ragnnarok.frontends.registry import create_frontend
from ragnnarok.frontends.run import run_frontend

#: The paper's Table III: ATE trans (m), ATE rot (deg), RTE trans (m), RTE rot (deg).
PAPER_TABLE3 = {
    "Naive": (2.45, 4.22, 0.013, 0.056), "RadCloud": (0.32, 2.71, 0.016, 0.080),
    "RadarHD": (1.31, 6.21, 0.027, 0.111), "RaGNNarok (seen)": (0.16, 1.43, 0.004, 0.038),
    "RaGNNarok (unseen)": (0.20, 2.07, 0.004, 0.036),
}
CONVENTIONS = ("Per-frame errors without alignment (localization in a known map frame, started at the first "
               "ground-truth pose): ATE = |p_est - p_gt|, RTE = |(p_est,i - p_est,i-1) - (p_gt,i - p_gt,i-1)|, "
               "headings wrapped to (-pi, pi]; pooled over all frames of a group; mean, 90th percentile, RMSE.")


def _cell(entry: FrontEndEntry, backend: str, engine: str, seq_path: str, maps_dir: str, out: str):
    seq = store.load(seq_path)
    if backend == "dead_reckoning":
        res = dead_reckoning(seq)
    else:
        run = run_frontend(create_frontend(entry.name, entry.params), seq)
        m = reference_map(seq.meta.environment, maps_dir)
        res = EKFLocalizer(EKFConfig(icp=ICPConfig(engine=engine)), m.occupied_points()).run(seq, run.clouds)
    err = per_frame_errors(res.poses, seq.pose_gt)
    label = entry.label if backend != "dead_reckoning" else "odometry"
    tdir = Path(out) / "trajectories" / f"{label}__{backend}{'_' + engine if backend == 'ekf' else ''}"
    write_tum(tdir / f"{seq.meta.name}.tum", seq.t, res.poses)
    write_tum(Path(out) / "trajectories" / "ground_truth" / f"{seq.meta.name}.tum", seq.t, seq.pose_gt)
    return label, backend, engine, seq.meta.name, seq.meta.environment, err, res.diagnostics, res.lost, res.poses


def evaluate(dataset: str | Path, entries: list[FrontEndEntry], out: str | Path, maps_dir: str | Path = "maps",
             engines: tuple[str, ...] = ("p2p",), workers: int | None = None, progress: bool = True):
    index = json.loads((Path(dataset) / "dataset.json").read_text())
    groups = {t["name"]: ("seen" if t["split"] == "val" else "unseen") for t in index["trials"]
              if t["split"] in ("val", "test")}
    paths = {n: str(Path(dataset) / f"{n}{store.SUFFIX}") for n in groups}
    jobs = [(e, "ekf", eng, p) for e in entries for eng in engines for p in paths.values()]
    jobs += [(FrontEndEntry("odometry", "naive"), "dead_reckoning", "-", p) for p in paths.values()]
    workers = workers or min(len(jobs), os.cpu_count() or 1)
    results = []
    with ProcessPoolExecutor(workers) as ex:
        futs = [ex.submit(_cell, e, b, g, p, str(maps_dir), str(out)) for e, b, g, p in jobs]
        for f in tqdm(futs, desc="localize", disable=not progress):
            results.append(f.result())
    rows = []
    keys = sorted({(r[0], r[1], r[2]) for r in results}, key=lambda k: [e.label for e in entries + [FrontEndEntry("odometry", "")]].index(k[0]))
    for label, backend, engine in keys:
        for g in ("seen", "unseen"):
            mine = [r for r in results if (r[0], r[1], r[2]) == (label, backend, engine) and groups[r[3]] == g]
            if not mine:
                continue
            pooled = PerFrameErrors(*(np.concatenate([getattr(r[5], f) for r in mine])
                                      for f in ("ate_tr", "ate_hd", "rte_tr", "rte_hd")))
            s = summarise(pooled).to_dict()
            diag = [r[6] for r in mine]
            rows.append({"frontend": label, "backend": backend if backend != "ekf" else f"ekf[{engine}]", "group": g,
                         "environments": ",".join(sorted({r[4] for r in mine})), "sequences": len(mine), **s,
                         "lost_share": float(np.concatenate([r[7] for r in mine]).mean()),
                         "gated_share": float(np.nanmean([d.get("gated_share", np.nan) for d in diag])) if backend == "ekf" else float("nan"),
                         "icp_ms_per_frame": float(np.mean([d.get("icp_ms_per_frame", np.nan) for d in diag])) if backend == "ekf" else float("nan")})
    return pd.DataFrame(rows), results


def write_reports(table: pd.DataFrame, results: list, out: str | Path, meta: dict[str, Any], maps_dir: str | Path = "maps") -> Path:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "table3.csv", table.to_csv(index=False))
    head = ("| front end | back end | group | ATE trans m (mean / p90 / RMSE) | ATE rot deg (mean / p90) | "
            "RTE trans m (mean) | RTE rot deg (mean) | lost | gated |")
    lines = ["# Trajectory errors (the paper's Table III)", "", f"Dataset: `{meta.get('dataset')}`. Command: "
             f"`{meta.get('command')}`. Reference maps: `{maps_dir}/<env>.yaml` (lidar with ground-truth poses, "
             "one mapping trial per environment).", "", CONVENTIONS, "", "## Ours", "", head, "|" + "---|" * 9]
    for _, r in table.iterrows():
        lines.append(f"| {r['frontend']} | {r['backend']} | {r['group']} ({r['environments']}) | "
                     f"{fmt_number(r['ate_tr_mean'], 3)} / {fmt_number(r['ate_tr_p90'], 3)} / {fmt_number(r['ate_tr_rmse'], 3)} | "
                     f"{fmt_number(r['ate_hd_mean_deg'], 2)} / {fmt_number(r['ate_hd_p90_deg'], 2)} | {fmt_number(r['rte_tr_mean'], 4)} | "
                     f"{fmt_number(r['rte_hd_mean_deg'], 3)} | {r['lost_share']:.1%} | "
                     f"{'-' if not np.isfinite(r['gated_share']) else format(r['gated_share'], '.1%')} |")
    lines += ["", "## The paper (real data, Table III)", "", "| method | ATE trans m | ATE rot deg | RTE trans m | RTE rot deg |",
              "|---|---|---|---|---|"]
    for k, v in PAPER_TABLE3.items():
        lines.append(f"| {k} | {v[0]} | {v[1]} | {v[2]} | {v[3]} |")
    lines += ["", "## Ordering checks", ""] + [f"- {c}" for c in ordering_checks(table)]
    lines += ["", "Figures: `ate_histogram.png` (the paper's Figure 5), `trajectories.png` (Figure 4)."]
    atomic_write_text(out / "table3.md", "\n".join(lines) + "\n")
    tex = ["\\begin{tabular}{lllrrrr}", "\\hline", "Front end & Back end & Group & ATE m & ATE deg & RTE m & RTE deg \\\\", "\\hline"]
    for _, r in table.iterrows():
        name = str(r["frontend"]).replace("_", r"\_")
        backend = str(r["backend"]).replace("_", r"\_")
        tex.append(f"{name} & {backend} & {r['group']} & {fmt_number(r['ate_tr_mean'], 3)} & "
                   f"{fmt_number(r['ate_hd_mean_deg'], 2)} & {fmt_number(r['rte_tr_mean'], 4)} & {fmt_number(r['rte_hd_mean_deg'], 3)} \\\\")
    tex.append("\\hline")
    for k, v in PAPER_TABLE3.items():
        tex.append(f"Paper: {k} & & & {v[0]} & {v[1]} & {v[2]} & {v[3]} \\\\")
    tex += ["\\hline", "\\end{tabular}"]
    atomic_write_text(out / "table3.tex", "\n".join(tex) + "\n")
    _figures(results, out, maps_dir)
    return out


def ordering_checks(table: pd.DataFrame) -> list[str]:
    out = []

    def get(fe: str, g: str) -> float:
        m = table[(table.frontend == fe) & (table.group == g) & (table.backend.str.startswith("ekf"))]
        return float(m["ate_tr_mean"].iloc[0]) if len(m) else float("nan")

    for g in ("seen", "unseen"):
        a, b = get("ragnnarok", g), get("naive", g)
        o = table[(table.frontend == "odometry") & (table.group == g)]
        if np.isfinite(a) and np.isfinite(b):
            out.append(f"{g}: RaGNNarok ATE {a:.3f} m is {'below' if a < b else 'NOT below'} Naive's {b:.3f} m (paper: below).")
        if len(o) and np.isfinite(a):
            od = float(o["ate_tr_mean"].iloc[0])
            out.append(f"{g}: RaGNNarok ATE {a:.3f} m vs odometry alone {od:.3f} m ({'beats' if a < od else 'does NOT beat'} the floor).")
    return out


def _figures(results: list, out: Path, maps_dir: str | Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    labels = sorted({(r[0], r[2]) for r in results if r[1] == "ekf"})
    bins = np.linspace(0, 1.0, 41)
    for label, eng in labels:
        e = np.concatenate([r[5].ate_tr for r in results if (r[0], r[2]) == (label, eng) and r[1] == "ekf"])
        ax.hist(np.clip(e, 0, 1.0), bins=bins, histtype="step", density=True, label=f"{label} (p90 {np.percentile(e, 90):.2f} m)")
    ax.set_xlabel("ATE translation per frame (m), clipped at 1 m")
    ax.set_ylabel("density")
    ax.set_title("ATE histogram, EKF + ICP, all evaluated frames")
    ax.legend(fontsize=7)
    fig.savefig(out / "ate_histogram.png", dpi=120, bbox_inches="tight")
    plt.close(fig)
    # trajectories of the first unseen sequence over its map
    names = sorted({r[3] for r in results})
    if not names:
        return
    name = names[0]
    mine = [r for r in results if r[3] == name]
    env = mine[0][4]
    m = reference_map(env, maps_dir)
    fig, ax = plt.subplots(figsize=(8, 6))
    occ = m.occupied_points()
    ax.scatter(occ[:, 0], occ[:, 1], s=0.5, c="0.5")
    from localizers.tools.tum import read_tum

    _, gt = read_tum(out / "trajectories" / "ground_truth" / f"{name}.tum")
    ax.plot(gt[:, 0], gt[:, 1], "k-", lw=2, label="ground truth")
    for r in mine:
        ax.plot(r[8][:, 0], r[8][:, 1], lw=1, label=f"{r[0]} {r[1]}{'[' + r[2] + ']' if r[1] == 'ekf' else ''}")
    ax.set_aspect("equal")
    ax.set_title(f"{name}: trajectories over the reference map")
    ax.legend(fontsize=7)
    fig.savefig(out / "trajectories.png", dpi=120, bbox_inches="tight")
    plt.close(fig)
