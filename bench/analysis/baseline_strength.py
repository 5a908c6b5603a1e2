"""Are the deep-learning baselines at their published strength? If not, they are labelled, not judged.

A baseline's own Table II quality relative to Naive is compared with what its paper's Table II
reports relative to Naive: points per frame and mean one-way Chamfer, each as a ratio to Naive's on
the same frames. A ratio off the published one by more than :data:`FACTOR` (either way) means the
baseline, as trained here, is not the published model. Every table row stays. Beside each line that
compares RaGNNarok with it, the report says "under-trained: N samples" (the training samples in its
checkpoint's ``summary.json``). The report's summary of where the paper's ordering holds draws no
verdict from it.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path

import pandas as pd

from bench.run.report_inputs import read_beside
from ragnnarok.eval.table2 import PAPER_TABLE2

#: How far (as a factor, either way) a baseline's ratio to Naive may be from its paper's and still
#: count as at its published strength.
FACTOR = 2.0
#: Front-end family -> its row in the paper's Table II.
BASELINE_ROWS = {"radcloud": "RadCloud", "radarhd": "RadarHD"}


def _train_samples(paths: list[Path], read: Callable[[Path, str], str | None] = read_beside) -> int | None:
    for p in paths:
        s = read(p, "summary.json")
        if s is not None:
            try:
                return int(json.loads(s).get("train_samples"))
            except (ValueError, TypeError):
                return None
    return None


def strength_labels(t2: pd.DataFrame | None, artifact_paths: dict[str, list[Path]],
                    read: Callable[[Path, str], str | None] = read_beside) -> dict[str, str]:
    """``{front-end label: "under-trained: N samples (why)"}`` for every baseline whose Table II
    quality relative to Naive is outside its paper's by more than :data:`FACTOR`. ``read(path,
    name)``: the text of the file ``name`` beside a model file (its training record), or None."""
    if t2 is None or t2.empty or "naive" not in set(t2.frontend):
        return {}
    naive_pts, naive_ch = PAPER_TABLE2["Naive"][0], PAPER_TABLE2["Naive"][1]
    out: dict[str, str] = {}
    for label in dict.fromkeys(t2.frontend):
        fam = str(label).split("[")[0]
        if fam not in BASELINE_ROWS:
            continue
        paper = PAPER_TABLE2[BASELINE_ROWS[fam]]
        want = {"points": paper[0] / naive_pts, "Chamfer": paper[1] / naive_ch}
        why = []
        for g in dict.fromkeys(t2.group):
            me = t2[(t2.frontend == label) & (t2.group == g)]
            nv = t2[(t2.frontend == "naive") & (t2.group == g)]
            if me.empty or nv.empty:
                continue
            have = {"points": float(me.avg_points.iloc[0]) / max(float(nv.avg_points.iloc[0]), 1e-9),
                    "Chamfer": float(me.chamfer_mean.iloc[0]) / max(float(nv.chamfer_mean.iloc[0]), 1e-9)}
            for k in want:
                if have[k] > 0 and abs(math.log(have[k] / want[k])) > math.log(FACTOR):
                    why.append(f"{g} {k} {have[k]:.2f}x Naive's, its paper {want[k]:.2f}x")
        if why:
            n = _train_samples(artifact_paths.get(label, []), read)
            out[label] = (f"under-trained: {n:,} samples" if n else "not at its published strength") + \
                f" ({'; '.join(why[:2])})"
    return out


def mark(line: str, labels: dict[str, str]) -> tuple[str, bool]:
    """``line`` with the label of every labelled baseline it names, and whether it names one."""
    named = False
    for label, why in labels.items():
        name = BASELINE_ROWS.get(str(label).split("[")[0], label)
        if f"{name}'s" in line or f" {label} " in line or f"{label}'s" in line:
            line = f"{line} [{name} {why.split(' (')[0]}: no verdict drawn]"
            named = True
    return line, named
