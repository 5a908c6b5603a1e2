"""The report's "Registered metrics" section: every metric registered with :mod:`ragnnarok.metrics`.

A registered metric's values (``<name>.<key>`` in ``metrics.csv``) are averaged over the sequences
of each front end, back end and group, one table per metric kind (point clouds, trajectories,
maps), written as ``<dataset>/registered_metrics.csv`` and shown in the report. A dataset without
ground truth (a real radar recording) gets its trajectories drawn without a reference
(``<dataset>/label_free_trajectories.png``). Adding a metric needs no edit here.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from bench.records import POINTCLOUD, CellRecord
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.eval.table2 import fmt_number


def registered_table(records: list[CellRecord]) -> pd.DataFrame:
    """Tidy rows (frontend, backend, group, kind, metric, value, sequences) of the registered metrics,
    the mean over a group's sequences."""
    from ragnnarok.metrics import available_metrics

    kinds = {name: spec.kind.value for name, spec in available_metrics().items()}
    rows = [{"frontend": r.frontend, "backend": r.backend, "group": r.group, "sequence": r.sequence,
             "kind": kinds.get(k.split(".")[0]), "metric": k, "value": v}
            for r in records if r.ok for k, v in r.metrics.items() if k.split(".")[0] in kinds and "." in k]
    if not rows:
        return pd.DataFrame(columns=["frontend", "backend", "group", "kind", "metric", "value", "sequences"])
    df = pd.DataFrame(rows)
    keys = ["frontend", "backend", "group", "kind", "metric"]
    out = df.groupby(keys, sort=False).agg(value=("value", "mean"), sequences=("sequence", "nunique")).reset_index()
    # metrics in registration order, keys sorted: the same whether a record was computed or read back
    # from the cache (whose JSON keeps another order)
    rank = {name: i for i, name in enumerate(kinds)}
    out["_rank"] = [(rank[m.split(".")[0]], m) for m in out.metric]
    cells = {c: i for i, c in enumerate(dict.fromkeys(zip(out.frontend, out.backend, out.group)))}
    out["_cell"] = [cells[c] for c in zip(out.frontend, out.backend, out.group)]
    return out.sort_values(["_cell", "_rank"], kind="stable").drop(columns=["_rank", "_cell"]).reset_index(drop=True)


def _markdown(df: pd.DataFrame, kind: str) -> list[str]:
    sub = df[df.kind == kind]
    if sub.empty:
        return []
    wide = sub.pivot_table(index=["frontend", "backend", "group"], columns="metric", values="value", sort=False)
    cols = list(dict.fromkeys(sub.metric))
    lines = ["| front end | back end | group | " + " | ".join(f"`{c}`" for c in cols) + " |",
             "|---|---|---|" + "---|" * len(cols)]
    for (fe, be, g), r in wide.iterrows():
        be = "-" if be == POINTCLOUD else be
        lines.append(f"| {fe} | {be} | {g} | " + " | ".join(fmt_number(r.get(c, float("nan")), 3) for c in cols) + " |")
    return lines


def registered_section(records: list[CellRecord], out: Path, dataset: str, cache, figures: bool = True) -> list[str]:
    """The section's Markdown lines (empty where no registered metric produced a value)."""
    from ragnnarok.metrics import MetricKind, available_metrics

    df = registered_table(records)
    if df.empty:
        return []
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "registered_metrics.csv", df.to_csv(index=False))
    specs = available_metrics()
    lines = [f"### Registered metrics: [`csv`]({dataset}/registered_metrics.csv)", "",
             "Each metric registered with `ragnnarok.metrics` (built in, or from an installed package's "
             "`ragnnarok.metrics` entry point), the mean over each group's sequences. "
             + "; ".join(f"`{n}`: {s.description}" + (" (needs ground truth)" if s.needs_truth else " (label-free)")
                         for n, s in specs.items() if (df.metric.str.split(".").str[0] == n).any()) + ".", ""]
    titles = {MetricKind.POINTCLOUD.value: "Point clouds", MetricKind.TRAJECTORY.value: "Trajectories",
              MetricKind.MAP.value: "Maps"}
    for kind, title in titles.items():
        body = _markdown(df, kind)
        if body:
            lines += [f"**{title}**", ""] + body + [""]
    lines += doppler_verdicts(df)
    truthless = _truthless_cells(records, cache) if figures else []
    fig = _label_free_trajectories(truthless, out)
    if fig:
        lines += [f"Trajectories without ground truth (no reference to draw): ![trajectories]({dataset}/{fig})", ""]
    fig = _label_free_maps(truthless, out)
    if fig:
        lines += [f"Maps built without ground truth (occupancy probability; the back end's own poses in red): "
                  f"![maps]({dataset}/{fig})", ""]
    return lines


def doppler_verdicts(df: pd.DataFrame) -> list[str]:
    """One line per front end with a ``doppler`` score on moving frames: whether its kept detections
    are more IMU-consistent than a trivial Doppler gate's on the same frames (a front end at or
    below the gate is not shown to clean more than a gate), with the share of moving detections it
    keeps. Where rest frames all score the same, the line says so."""
    kept = df[df.metric == "doppler.consistent_share_kept_moving"]
    if kept.empty:
        return []
    gate = df[df.metric == "doppler.trivial_gate_consistent_share_kept_moving"].set_index(["frontend", "group"]).value
    share = df[df.metric == "doppler.kept_share_moving"].set_index(["frontend", "group"]).value
    rest = df[df.metric == "doppler.consistent_share_kept_rest"].value
    lines = ["**Doppler consistency against the IMU's motion, moving frames, beside a trivial Doppler gate** "
             "(one recording: no test; a front end that keeps few detections can score high):", ""]
    for _, r in kept.iterrows():
        g = gate.get((r.frontend, r.group), float("nan"))
        k = share.get((r.frontend, r.group), float("nan"))
        word = "above" if r.value > g else "NOT above"
        lines.append(f"- {r.frontend} ({r.group}): {fmt_number(r.value, 3)} of its kept detections consistent, "
                     f"{word} the trivial gate's {fmt_number(g, 3)}; it keeps {fmt_number(100 * k, 1)} % of the "
                     "moving frames' detections")
    if len(rest) and float(rest.min()) == float(rest.max()):
        lines.append(f"- rest frames: every front end scores {fmt_number(float(rest.iloc[0]), 3)} (at rest every "
                     "static return reads 0 m/s); they rank nothing")
    return lines + [""]


def _truthless_cells(records: list[CellRecord], cache) -> list[tuple[CellRecord, dict]]:
    """Every finished tracking back-end cell scored without ground truth, with its stored arrays
    (read once for both figures)."""
    rows = []
    for r in records:
        if not r.ok or r.backend == POINTCLOUD or r.protocol != "tracking":
            continue
        a = cache.get_arrays("cells", r.key)
        if a is not None and "ate_tr" not in a:
            rows.append((r, a))
    return rows


def _label_free_maps(truthless: list[tuple[CellRecord, dict]], out: Path) -> str | None:
    """The map of every map-building cell of ``truthless``, one panel per front end and back end,
    with its trajectory."""
    rows = [(r, a) for r, a in truthless if "map_log_odds" in a]
    if not rows:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bench.palette import draw_occupancy, occupancy_from_arrays, save_figure

    fig, axes = plt.subplots(1, len(rows), figsize=(4.0 * len(rows), 4.0), squeeze=False)
    for ax, (r, a) in zip(axes[0], rows):
        draw_occupancy(ax, occupancy_from_arrays(a), unknown=0.5)
        if "poses" in a:
            p = np.asarray(a["poses"], float)
            ax.plot(p[:, 0], p[:, 1], lw=0.8, color="tab:red")
        ax.set_title(f"{r.frontend} / {r.backend}\n{r.sequence}", fontsize=8)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    save_figure(fig, out / "label_free_maps")
    plt.close(fig)
    return "label_free_maps.png"


def _label_free_trajectories(truthless: list[tuple[CellRecord, dict]], out: Path) -> str | None:
    """The poses of every trajectory cell of ``truthless``, one panel per sequence."""
    rows = [(r, np.asarray(a["poses"], float)) for r, a in truthless if "poses" in a]
    if not rows:
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bench.palette import colors, save_figure

    seqs = list(dict.fromkeys(r.sequence for r, _ in rows))
    names = list(dict.fromkeys(f"{r.frontend} / {r.backend}" for r, _ in rows))
    col = colors(names)
    fig, axes = plt.subplots(1, len(seqs), figsize=(4.5 * len(seqs), 4.0), squeeze=False)
    for ax, s in zip(axes[0], seqs):
        for r, p in rows:
            if r.sequence == s:
                name = f"{r.frontend} / {r.backend}"
                ax.plot(p[:, 0], p[:, 1], lw=1.0, color=col[name], label=name)
                ax.plot(p[:1, 0], p[:1, 1], "k.", ms=5)
        ax.set_title(s, fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.legend(fontsize=7)
    save_figure(fig, out / "label_free_trajectories")
    plt.close(fig)
    return "label_free_trajectories.png"
