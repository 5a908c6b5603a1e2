"""The paper's Table II (point-cloud quality) from per-sequence point-cloud records.

Groups: ``seen`` = the training environment's validation trials (same environment,
never trained on); ``unseen`` = the test trials (environments 1 and 3), as the paper
reports them separately. The records come from the benchmark runner (``bench``).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.eval.pointcloud import DetectionCounts, FrameMetrics, summarise

CONVENTIONS = ("One-way Chamfer = mean nearest-neighbour distance (m) from each output point to the current "
               "lidar scan (authors' code; the paper's equation has a 1/(2|S|) factor and a squared norm); "
               "one-way Hausdorff = maximum of those distances; base frame; mean and 90th percentile over "
               "frames; frames with an empty cloud are excluded from the distances and counted. Detection "
               "precision/recall: kept detections vs the simulator's truth (positive = valid static).")

#: The paper's Table II: avg points; Chamfer mean / 90 %; Hausdorff mean / 90 % (m).
PAPER_TABLE2 = {
    "RadarHD": (5651, 0.71, 1.17, 3.61, 6.31),
    "RadCloud": (65, 0.25, 0.42, 0.85, 1.54),
    "Naive": (65, 0.47, 0.71, 2.30, 4.02),
    "RaGNNarok (seen)": (109, 0.28, 0.41, 1.41, 2.13),
    "RaGNNarok (unseen)": (108, 0.30, 0.44, 1.11, 2.40),
}


@dataclass(frozen=True)
class PointCloudRecord:
    """One front end on one sequence: per-frame metrics, detection counts (or None), latency."""

    label: str
    sequence: str
    group: str
    environment: str
    frames: FrameMetrics
    counts: DetectionCounts | None
    latency_median_ms: float


def group_order(groups: list[str]) -> list[str]:
    """'seen', 'unseen' first, then other groups in order of appearance."""
    rest = [g for g in dict.fromkeys(groups) if g not in ("seen", "unseen")]
    return [g for g in ("seen", "unseen") if g in groups] + rest


#: A group's cell lists its environments up to this many; more are counted, and listed once below the table.
LISTED_ENVIRONMENTS = 3
#: How the line below a table that lists a counted group's environments begins.
GROUP_LIST_PREFIX = "Environments of **"


def _environments(environments: str) -> list[str]:
    """The names of an aggregated table's ``environments`` cell (comma-separated)."""
    return [e for e in str(environments).split(",") if e]


def group_cell(group: str, environments: str) -> str:
    """A table's group cell: ``unseen (env1_office, env3_hall)``, or ``unseen (36 environments)`` when
    there are more than :data:`LISTED_ENVIRONMENTS` (``environments``: comma-separated, as the
    aggregated tables store them)."""
    envs = _environments(environments)
    return f"{group} ({', '.join(envs)})" if len(envs) <= LISTED_ENVIRONMENTS else f"{group} ({len(envs)} environments)"


def group_lists(table: pd.DataFrame) -> list[str]:
    """The lines below a table: for each group whose cell counts its environments, the list, once
    (a blank line first; none when every cell lists its own)."""
    seen: dict[str, str] = {}
    for g, e in zip(table["group"], table["environments"]):
        envs = _environments(e)
        if len(envs) > LISTED_ENVIRONMENTS:
            seen.setdefault(str(g), ", ".join(envs))
    return [""] + [f"{GROUP_LIST_PREFIX}{g}**: {e}." for g, e in seen.items()] if seen else []


def aggregate(records: list[PointCloudRecord], labels: list[str] | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """Pool frames per (front end, group): the table rows, and one row per sequence."""
    labels = labels or list(dict.fromkeys(r.label for r in records))
    per_seq, rows = [], []
    for label in labels:
        for g in group_order([r.group for r in records]):
            mine = [r for r in records if r.label == label and r.group == g]
            if not mine:
                continue
            s = summarise([r.frames for r in mine])
            counts, have = DetectionCounts(), False
            for r in mine:
                if r.counts is not None:
                    have = True
                    for k in counts.__dataclass_fields__:
                        setattr(counts, k, getattr(counts, k) + getattr(r.counts, k))
            s.update(counts.summary() if have else {})
            s["latency_median_ms"] = float(np.median([r.latency_median_ms for r in mine]))
            rows.append({"frontend": label, "group": g, "environments": ",".join(sorted({r.environment for r in mine})),
                         **s})
            for r in mine:
                per_seq.append({"frontend": label, "group": g, "sequence": r.sequence, **summarise([r.frames])})
    return pd.DataFrame(rows), pd.DataFrame(per_seq)


def fmt_number(v: Any, nd: int = 2) -> str:
    """A table cell: floats to ``nd`` decimals, ``-`` for NaN/inf, anything else as text."""
    if isinstance(v, float):
        return "-" if not np.isfinite(v) else f"{v:.{nd}f}"
    return str(v)


def write_reports(table: pd.DataFrame, per_seq: pd.DataFrame, out: str | Path, meta: dict[str, Any],
                  paper_rows: bool = True) -> Path:
    """``table2.md``, ``table2.csv``, ``table2.tex``, ``per_sequence.csv``, ``table2.json`` under ``out``
    (``paper_rows``: the paper's radar rows beside ours, for simulated radar data)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "table2.csv", table.to_csv(index=False))
    atomic_write_text(out / "per_sequence.csv", per_seq.to_csv(index=False))
    cols = ["avg_points", "chamfer_mean", "chamfer_p90", "hausdorff_mean", "hausdorff_p90"]
    head = "| front end | group | avg points | Chamfer mean | Chamfer 90% | Hausdorff mean | Hausdorff 90% | " \
           "det. precision | det. recall | det. F1 | ghosts removed | empty frames |"
    lines = ["# Point-cloud quality (the paper's Table II)", "", f"Dataset: `{meta.get('dataset')}`. "
             f"Command: `{meta.get('command')}`", "", CONVENTIONS, "",
             "Seen = the training environment's validation trials; unseen = the test environments. "
             f"Training environments of the shipped model: {meta.get('train_environments', '?')}.", "",
             "## Ours", "", head, "|" + "---|" * 12]
    for _, r in table.iterrows():
        lines.append(f"| {r['frontend']} | {group_cell(r['group'], r['environments'])} | {r['avg_points']:.0f} | "
                     + " | ".join(fmt_number(r[c]) for c in cols[1:]) + " | "
                     + " | ".join(fmt_number(r.get(c, float('nan'))) for c in ("det_precision", "det_recall", "det_f1",
                                                                        "ghosts_removed"))
                     + f" | {int(r['empty_frames'])} |")
    lines += group_lists(table)
    if paper_rows:
        lines += ["", "## The paper (real data, Table II)", "",
                  "| method | avg points | Chamfer mean | Chamfer 90% | Hausdorff mean | Hausdorff 90% |",
                  "|---|---|---|---|---|---|"]
        for k, v in PAPER_TABLE2.items():
            lines.append(f"| {k} | {v[0]} | " + " | ".join(f"{x:.2f}" for x in v[1:]) + " |")
    lines += ["", "## Ordering checks", ""] + [f"- {c}" for c in ordering_checks(table, per_seq)]
    atomic_write_text(out / "table2.md", "\n".join(lines) + "\n")
    tex = ["\\begin{tabular}{llrrrrr}", "\\hline",
           "Front end & Group & Points & CD mean & CD 90\\% & HD mean & HD 90\\% \\\\", "\\hline"]
    for _, r in table.iterrows():
        name = str(r["frontend"]).replace("_", r"\_")
        tex.append(f"{name} & {r['group']} & {r['avg_points']:.0f} & "
                   + " & ".join(fmt_number(r[c]) for c in cols[1:]) + " \\\\")
    tex.append("\\hline")
    for k, v in (PAPER_TABLE2.items() if paper_rows else ()):
        tex.append(f"Paper: {k} & & {v[0]} & " + " & ".join(f"{x:.2f}" for x in v[1:]) + " \\\\")
    tex += ["\\hline", "\\end{tabular}"]
    atomic_write_text(out / "table2.tex", "\n".join(tex) + "\n")
    atomic_write_text(out / "table2.json", json.dumps({"meta": meta, "conventions": CONVENTIONS,
                                                       "rows": table.to_dict(orient="records")}, indent=1, default=str))
    return out


#: The paper's baselines: front-end name -> name in the text. The paper has RaGNNarok ahead of each.
BASELINES = {"naive": "Naive", "radcloud": "RadCloud", "radarhd": "RadarHD"}


def _paired(per_seq: pd.DataFrame | None, a: str, b: str, g: str, c: str) -> str:
    """The paired test of ``a`` vs ``b`` on ``c`` over the group's sequences, as a clause."""
    from ragnnarok.stats import paired_comparison

    if per_seq is None or per_seq.empty:
        return ""
    x = per_seq[(per_seq.frontend == a) & (per_seq.group == g)].set_index("sequence")[c]
    y = per_seq[(per_seq.frontend == b) & (per_seq.group == g)].set_index("sequence")[c]
    j = x.index.intersection(y.index)
    if len(j) < 2:
        return f"; {len(j)} sequence{'s' if len(j) != 1 else ''} only: no paired test"
    return "; " + paired_comparison(x.loc[j].to_numpy(float), y.loc[j].to_numpy(float), unit="trials").verdict(a, b)


def ordering_checks(table: pd.DataFrame, per_seq: pd.DataFrame | None = None) -> list[str]:
    """Say plainly where our ordering differs from the paper's: RaGNNarok against every
    baseline present in the table (a line with "NOT" is a difference), each with a paired test
    over the sequences where ``per_seq`` (one row per front end and sequence) is given."""
    out = []

    def get(fe: str, g: str, c: str) -> float:
        m = table[(table.frontend == fe) & (table.group == g)]
        return float(m[c].iloc[0]) if len(m) else float("nan")

    for g in group_order(list(table.group)):
        for c in ("chamfer_mean", "hausdorff_mean"):
            for fe, name in BASELINES.items():
                a, b = get("ragnnarok", g, c), get(fe, g, c)
                if np.isfinite(a) and np.isfinite(b):
                    verdict = "below" if a < b else "NOT below"
                    out.append(f"{g}: RaGNNarok {c} {a:.3f} is {verdict} {name}'s {b:.3f} (paper: below)"
                               f"{_paired(per_seq, 'ragnnarok', fe, g, c)}.")
    a, b = get("ragnnarok", "seen", "chamfer_mean"), get("ragnnarok", "unseen", "chamfer_mean")
    if np.isfinite(a) and np.isfinite(b):
        out.append(f"Seen-to-unseen Chamfer gap of RaGNNarok: {b - a:+.3f} m (paper: +0.02 m).")
    return out
