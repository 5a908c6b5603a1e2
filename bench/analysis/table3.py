"""The paper's Table III (trajectory errors) and Figures 4 and 5 from trajectory records.

A record is one front end + one back end on one sequence (computed by the benchmark
runner, :mod:`bench.run.runner`). Errors are the paper's per-frame ATE/RTE without alignment
(known map frame, start at the first ground-truth pose), pooled over the frames of each
group (seen = the training environment's validation trials, unseen = the test
environments). Trajectories are written as TUM files for evo.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from bench.run.maps import reference_map
from localizers.core.metrics import PerFrameErrors, summarise
from localizers.tools.tum import write_tum
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.eval.table2 import BASELINES, fmt_number, group_cell, group_lists, group_order

#: The paper's Table III: ATE trans (m), ATE rot (deg), RTE trans (m), RTE rot (deg).
PAPER_TABLE3 = {
    "Naive": (2.45, 4.22, 0.013, 0.056), "RadCloud": (0.32, 2.71, 0.016, 0.080),
    "RadarHD": (1.31, 6.21, 0.027, 0.111), "RaGNNarok (seen)": (0.16, 1.43, 0.004, 0.038),
    "RaGNNarok (unseen)": (0.20, 2.07, 0.004, 0.036),
}
CONVENTIONS = ("Per-frame errors without alignment (localization in a known map frame, started at the first "
               "ground-truth pose): ATE = |p_est - p_gt|, RTE = |(p_est,i - p_est,i-1) - (p_gt,i - p_gt,i-1)| (the "
               "paper's, world-frame increments), RPE = evo's relative pose error with delta 1 frame (body-frame "
               "increments), headings wrapped to (-pi, pi]; pooled over all frames of a group; mean, 90th "
               "percentile, RMSE.")


@dataclass(frozen=True)
class TrajectoryRecord:
    """One front end + back end on one sequence: per-frame errors and the estimated poses."""

    label: str  # front end ('odometry' for dead reckoning)
    backend: str  # back-end label, e.g. 'ekf[p2p]'
    sequence: str
    environment: str
    group: str
    errors: PerFrameErrors
    poses: np.ndarray  # (N, 3) T_world_base
    lost: np.ndarray
    diagnostics: dict[str, Any]
    localizer: bool = False  # the back end localizes in a prior map (its spec's flag)


def aggregate(records: list[TrajectoryRecord], labels: list[str] | None = None) -> pd.DataFrame:
    """Pool frames per (front end, back end, group) into the table's rows."""
    labels = labels or list(dict.fromkeys(r.label for r in records))
    labels = labels + sorted({r.label for r in records} - set(labels))
    rows = []
    for label in labels:
        for backend in dict.fromkeys(r.backend for r in records if r.label == label):
            for g in group_order([r.group for r in records]):
                mine = [r for r in records if (r.label, r.backend, r.group) == (label, backend, g)]
                if not mine:
                    continue
                pooled = PerFrameErrors(*(np.concatenate([getattr(r.errors, f) for r in mine])
                                          for f in PerFrameErrors.FIELDS))

                def diag_mean(k: str) -> float:
                    v = [r.diagnostics.get(k, np.nan) for r in mine]
                    return float(np.nanmean(v)) if np.isfinite(v).any() else float("nan")

                rows.append({"frontend": label, "backend": backend, "group": g, "localizer": mine[0].localizer,
                             "environments": ",".join(sorted({r.environment for r in mine})), "sequences": len(mine),
                             **summarise(pooled).to_dict(),
                             "lost_share": float(np.concatenate([r.lost for r in mine]).mean()),
                             "gated_share": diag_mean("gated_share"), "icp_ms_per_frame": diag_mean("icp_ms_per_frame")})
    return pd.DataFrame(rows)


def write_reports(table: pd.DataFrame, results: list[TrajectoryRecord], out: str | Path, meta: dict[str, Any],
                  maps_dir: str | Path = "maps", gt_of: dict[str, np.ndarray] | None = None,
                  map_of: dict[str, Any] | None = None, figures: bool = True, paper_rows: bool = True,
                  labels: list[str] | None = None) -> Path:
    """``table3.{md,csv,tex}`` and (with ``gt_of``, the ground truth per sequence) the figures.
    ``paper_rows``: the paper's rows beside ours (simulated radar data; not beside laser logs)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "table3.csv", table.to_csv(index=False))
    head = ("| front end | back end | group | ATE trans m (mean / p90 / RMSE) | ATE rot deg (mean / p90) | "
            "RTE trans m (mean) | RTE rot deg (mean) | RPE trans m (evo) | lost | gated |")
    lines = ["# Trajectory errors (the paper's Table III)", "", f"Dataset: `{meta.get('dataset')}`. Command: "
             f"`{meta.get('command')}`. Reference maps: `{meta.get('maps_shown', maps_dir)}/<env>.yaml` (lidar with ground-truth poses, "
             "lidar SLAM on one mapping trial per environment) or, for logs, the map at their corrected poses.", "",
             CONVENTIONS, "", "## Ours", "", head, "|" + "---|" * 10]
    for _, r in table.iterrows():
        lines.append(f"| {r['frontend']} | {r['backend']} | {group_cell(r['group'], r['environments'])} | "
                     f"{fmt_number(r['ate_tr_mean'], 3)} / {fmt_number(r['ate_tr_p90'], 3)} / {fmt_number(r['ate_tr_rmse'], 3)} | "
                     f"{fmt_number(r['ate_hd_mean_deg'], 2)} / {fmt_number(r['ate_hd_p90_deg'], 2)} | {fmt_number(r['rte_tr_mean'], 4)} | "
                     f"{fmt_number(r['rte_hd_mean_deg'], 3)} | {fmt_number(r['rpe_tr_mean'], 4)} | {r['lost_share']:.1%} | "
                     f"{'-' if not np.isfinite(r['gated_share']) else format(r['gated_share'], '.1%')} |")
    lines += group_lists(table)
    if paper_rows:
        lines += ["", "## The paper (real data, Table III)", "",
                  "| method | ATE trans m | ATE rot deg | RTE trans m | RTE rot deg |", "|---|---|---|---|---|"]
        for k, v in PAPER_TABLE3.items():
            lines.append(f"| {k} | {v[0]} | {v[1]} | {v[2]} | {v[3]} |")
    lines += ["", "## Ordering checks", ""] + [f"- {c}" for c in ordering_checks(table, per_sequence(results))]
    lines += ["", "Figures: `ate_histogram.png` (the paper's Figure 5), `trajectories.png` (Figure 4). "
              "Trajectories (TUM, for evo): `trajectories/<front end>__<back end>/<sequence>.tum`."]
    atomic_write_text(out / "table3.md", "\n".join(lines) + "\n")
    tex = ["\\begin{tabular}{lllrrrr}", "\\hline", "Front end & Back end & Group & ATE m & ATE deg & RTE m & RTE deg \\\\", "\\hline"]
    for _, r in table.iterrows():
        name = str(r["frontend"]).replace("_", r"\_")
        backend = str(r["backend"]).replace("_", r"\_")
        tex.append(f"{name} & {backend} & {r['group']} & {fmt_number(r['ate_tr_mean'], 3)} & "
                   f"{fmt_number(r['ate_hd_mean_deg'], 2)} & {fmt_number(r['rte_tr_mean'], 4)} & {fmt_number(r['rte_hd_mean_deg'], 3)} \\\\")
    tex.append("\\hline")
    for k, v in (PAPER_TABLE3.items() if paper_rows else ()):
        tex.append(f"Paper: {k} & & & {v[0]} & {v[1]} & {v[2]} & {v[3]} \\\\")
    tex += ["\\hline", "\\end{tabular}"]
    atomic_write_text(out / "table3.tex", "\n".join(tex) + "\n")
    if figures and gt_of is not None and results:
        _figures(results, gt_of, out, maps_dir, map_of, labels)
    return out


def per_sequence(records: list[TrajectoryRecord]) -> pd.DataFrame:
    """Mean ATE per front end, back end and sequence (the pairs of the paired tests, and the
    per-trial distributions)."""
    return pd.DataFrame([{"frontend": r.label, "backend": r.backend, "group": r.group, "sequence": r.sequence,
                          "ate_tr_mean": float(np.mean(r.errors.ate_tr))} for r in records])


def odometry_floor(backends: list[str]) -> str | None:
    """Which of the sequence-level back ends (front end ``odometry``) is "odometry alone": dead
    reckoning where it ran, else the first (a matrix may also run radar-inertial odometry)."""
    backends = list(dict.fromkeys(backends))
    return "dead_reckoning" if "dead_reckoning" in backends else (backends[0] if backends else None)


def _paired(ps: pd.DataFrame | None, a: str, b: str, g: str, backend: str) -> str:
    from ragnnarok.stats import paired_comparison

    if ps is None or ps.empty:
        return ""
    sel = ps[(ps.group == g)]
    x = sel[(sel.frontend == a) & (sel.backend == backend)].set_index("sequence").ate_tr_mean
    floor = odometry_floor(list(sel[sel.frontend == "odometry"].backend))
    y = sel[(sel.frontend == b) & (sel.backend == (floor if b == "odometry" else backend))].set_index("sequence").ate_tr_mean
    j = x.index.intersection(y.index)
    if len(j) < 2:
        return f"; {len(j)} sequence{'s' if len(j) != 1 else ''} only: no paired test"
    return "; " + paired_comparison(x.loc[j].to_numpy(float), y.loc[j].to_numpy(float), unit="trials").verdict(a, b)


def ordering_checks(table: pd.DataFrame, per_seq: pd.DataFrame | None = None) -> list[str]:
    """RaGNNarok's ATE against every baseline present and against odometry alone, per group and
    localizer back end (a line with "NOT" is a difference from the paper), each with a paired test
    over the trials where ``per_seq`` (:func:`per_sequence`) is given."""
    out = []

    def get(fe: str, g: str, backend: str) -> float:
        m = table[(table.frontend == fe) & (table.group == g) & (table.backend == backend)]
        return float(m["ate_tr_mean"].iloc[0]) if len(m) else float("nan")

    ekfs = list(dict.fromkeys(table.loc[table["localizer"], "backend"])) if len(table) else []
    from ragnnarok.eval.table2 import group_order

    for g in group_order(list(table.group)) if len(table) else []:
        o = table[(table.frontend == "odometry") & (table.group == g)]
        o = o[o.backend == odometry_floor(list(o.backend))]
        for backend in ekfs:
            a = get("ragnnarok", g, backend)
            for fe, name in BASELINES.items():
                b = get(fe, g, backend)
                if np.isfinite(a) and np.isfinite(b):
                    out.append(f"{g}, {backend} (tracking): RaGNNarok ATE {a:.3f} m is {'below' if a < b else 'NOT below'} "
                               f"{name}'s {b:.3f} m (paper: below){_paired(per_seq, 'ragnnarok', fe, g, backend)}.")
            if len(o) and np.isfinite(a):
                od = float(o["ate_tr_mean"].iloc[0])
                out.append(f"{g}, {backend} (tracking): RaGNNarok ATE {a:.3f} m vs odometry alone {od:.3f} m "
                           f"({'beats' if a < od else 'does NOT beat'} the floor)"
                           f"{_paired(per_seq, 'ragnnarok', 'odometry', g, backend)}.")
    return out


def write_trajectories(results: list[TrajectoryRecord], t_of: dict[str, np.ndarray], gt_of: dict[str, np.ndarray],
                       out: Path) -> None:
    """TUM files for evo: ``trajectories/<front end>__<back end>/<seq>.tum`` and ``ground_truth/``."""
    for r in results:
        name = f"{r.label}__{r.backend}".replace("/", "_")
        write_tum(out / "trajectories" / name / f"{r.sequence}.tum", t_of[r.sequence], r.poses)
    for seq, gt in gt_of.items():
        write_tum(out / "trajectories" / "ground_truth" / f"{seq}.tum", t_of[seq], gt)


def _figures(results: list[TrajectoryRecord], gt_of: dict[str, np.ndarray], out: Path, maps_dir: str | Path,
             map_of: dict[str, Any] | None = None, labels: list[str] | None = None) -> None:
    """The ATE distribution (``ate_histogram``: one panel per back end, each front end's ECDF) and the trajectories of one
    (unseen, if any) sequence as small multiples (one panel per front end, its back ends in colours
    that are the same in every panel); PNG and SVG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bench.palette import colors, save_figure

    every = list(dict.fromkeys((labels or []) + [r.label for r in results]))
    fcol = colors(every)  # from the matrix's whole list: a front end has one colour in every figure
    fes = [f for f in every if any(r.label == f for r in results)]
    bes = list(dict.fromkeys(r.backend for r in results))
    bcol = colors(bes, "Dark2")
    fig, axes = plt.subplots(1, len(bes), figsize=(4.6 * len(bes), 3.6), squeeze=False, sharey=True)
    for ax, be in zip(axes[0], bes):  # ECDFs: one line per front end reads where ten histograms overlap
        for fe in fes:
            e = [r.errors.ate_tr for r in results if (r.label, r.backend) == (fe, be)]
            if not e:
                continue
            e = np.sort(np.concatenate(e))
            ax.step(np.r_[0.0, e], np.r_[0.0, np.arange(1, len(e) + 1) / len(e)], where="post", color=fcol[fe],
                    lw=1.2, label=f"{fe} (p90 {np.percentile(e, 90):.2f} m)")
        ax.set_xlim(0, 1.0)
        ax.set_ylim(0, 1.0)
        ax.grid(alpha=0.3)
        ax.set_title(be, fontsize=9)
        ax.set_xlabel("ATE per frame (m)")
        ax.legend(fontsize=7, loc="lower right")
    axes[0][0].set_ylabel("share of frames with a smaller error")
    save_figure(fig, out / "ate_histogram")
    plt.close(fig)
    order = sorted({(r.group != "unseen", r.sequence) for r in results})
    if not order:
        return
    name = order[0][1]
    mine = [r for r in results if r.sequence == name]
    m = (map_of or {}).get(name)
    if m is None:
        try:  # a background only: a trajectory file's environment has no floor plan to map
            m = reference_map(mine[0].environment, maps_dir)
        except FileNotFoundError:
            m = None
    occ = m.occupied_points() if m is not None else np.zeros((0, 2))
    gt = gt_of[name]
    panels = [f for f in fes if any(r.label == f for r in mine)]
    cols = min(4, len(panels))
    rows = int(np.ceil(len(panels) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(3.8 * cols, 3.3 * rows), squeeze=False)
    pad = 1.0
    lo, hi = gt[:, :2].min(0) - pad, gt[:, :2].max(0) + pad
    for ax, fe in zip(axes.ravel(), panels):
        ax.scatter(occ[:, 0], occ[:, 1], s=0.2, c="0.75", rasterized=True)  # thousands of cells: an image in the SVG
        ax.plot(gt[:, 0], gt[:, 1], "k-", lw=1.6, label="ground truth")
        for r in mine:
            if r.label == fe:
                ax.plot(r.poses[:, 0], r.poses[:, 1], lw=0.9, color=bcol[r.backend], label=r.backend)
        ax.set_title(fe, fontsize=9)
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_aspect("equal")
        ax.tick_params(labelsize=7)
    for ax in axes.ravel()[len(panels):]:
        ax.axis("off")
    handles = [plt.Line2D([], [], color="k", lw=1.6, label="ground truth")] + \
        [plt.Line2D([], [], color=bcol[b], lw=1.2, label=b) for b in bes if any(r.backend == b for r in mine)]
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 6), fontsize=8, frameon=False,
               bbox_to_anchor=(0.5, -0.02))
    fig.suptitle(f"{name}: trajectories over the map (m)", fontsize=10)
    save_figure(fig, out / "trajectories")
    plt.close(fig)
