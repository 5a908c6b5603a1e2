"""The real matrix's SLAM cells of two runs side by side, per log, paired over runs.

    .venv/bin/python scripts/compare_real_slam.py --before results/real --after work/results/real
        [--backend slam[isam2]] [--out FILE.md]

Each log's runs (the real matrix: three seeds at each of two drifts) are paired by dataset (the same
drifted odometry in both runs of the matrix). Per log and measure: the two means and the runs where
``after`` is lower. Over the held-out logs (every log but Intel, the development log) and over all:
an exact sign test over runs, and the Wilcoxon signed-rank test over the logs' mean differences
(``ragnnarok.stats.paired_comparison``; the log is the unit that a verdict about other logs needs).
Measures: the SE(2)-aligned ATE, the relative-relations error (translational mean), the unaligned
ATE (m) and the SLAM wall time (s; two cells share the machine, read the ratio).
"""

from __future__ import annotations

import argparse
import csv
from collections import defaultdict
from pathlib import Path

import numpy as np

MEASURES = {"ate_aligned_mean": "aligned ATE m", "rre_tr_mean": "RRE m", "ate_tr_mean": "unaligned ATE m",
            "slam_wall_s": "SLAM wall s"}
DEVELOPMENT = "intel"


def read(folder: Path, backend: str) -> dict[tuple[str, str], dict[str, float]]:
    """``(environment, dataset) -> {metric: value}`` of ``backend``'s ok cells in ``folder/metrics.csv``."""
    out: dict[tuple[str, str], dict[str, float]] = defaultdict(dict)
    path = folder / "metrics.csv"
    with path.open() as f:
        for r in csv.DictReader(f):
            if r["backend"] == backend and r["status"] == "ok" and r["metric"] in MEASURES:
                out[r["environment"], r["dataset"]][r["metric"]] = float(r["value"])
    if not out:
        raise SystemExit(f"{path}: no ok cells of back end {backend!r}")
    return out


def report(before: dict, after: dict, backend: str, command: str) -> str:
    from ragnnarok.stats import paired_comparison

    keys = sorted(set(before) & set(after))
    logs = sorted({e for e, _ in keys}, key=lambda e: (e != DEVELOPMENT, e))
    lines = [f"# {backend} on the real logs: after vs before", "", f"Command: `{command}`", "",
             f"{len(keys)} runs paired by dataset (the same drifted odometry in both). Per log: mean before / "
             "after (runs where after is lower).", "",
             "| log | " + " | ".join(MEASURES.values()) + " |", "|---|" + "---|" * len(MEASURES)]
    for log in logs:
        ks = [k for k in keys if k[0] == log]
        cells = []
        for m in MEASURES:
            b = np.array([before[k][m] for k in ks])
            a = np.array([after[k][m] for k in ks])
            cells.append(f"{b.mean():.4g} / {a.mean():.4g} ({int((a < b).sum())} of {len(ks)})")
        name = f"{log} (development)" if log == DEVELOPMENT else log
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines += ["", "| measure | runs | over runs (sign test) | over logs (signed-rank test) |", "|---|---|---|---|"]
    for scope, ks in (("held-out logs", [k for k in keys if k[0] != DEVELOPMENT]), ("all logs", keys)):
        if not ks:
            continue
        for m, name in MEASURES.items():
            a = np.array([after[k][m] for k in ks])
            b = np.array([before[k][m] for k in ks])
            runs = paired_comparison(a, b, unit="runs").verdict("after", "before")
            by_log = paired_comparison(a, b, clusters=np.array([k[0] for k in ks]), unit="logs")
            lines.append(f"| {name}, {scope} | {len(ks)} | {runs} | {by_log.verdict('after', 'before')} |")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--before", type=Path, required=True)
    ap.add_argument("--after", type=Path, required=True)
    ap.add_argument("--backend", default="slam[isam2]")
    ap.add_argument("--out", type=Path)
    a = ap.parse_args()
    command = (f".venv/bin/python scripts/compare_real_slam.py --before {a.before} --after {a.after}"
               + (f" --backend {a.backend}" if a.backend != "slam[isam2]" else ""))
    text = report(read(a.before, a.backend), read(a.after, a.backend), a.backend, command)
    print(text)
    if a.out:
        a.out.write_text(text + "\n")


if __name__ == "__main__":
    main()
