"""The report's ``## Summary``: the headline verdicts (:mod:`bench.analysis.verdicts`) in their fixed
form, the one figure that says most, and the same claims in the matrix's control run.

Drawn from the results folder alone, so ``report`` and ``rederive`` write the same Summary and
``verdicts.csv``."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from bench.analysis.verdicts import FILE, Verdict, dataset_verdicts, run_verdicts, summary_span, write_verdicts
from ragnnarok.data.atomic import atomic_write_text

INTRO = ("The paper's claims, RaGNNarok against Naive on floor plans the models never saw, as this run's tests "
         "judge them. Each line: the data, the units of replication (trials or environments) and the back end; "
         "the claim; the answer: **yes** or **no** where the test over those units is significant at p < 0.05 "
         "for or against the claim, **not significant**, or **not tested** (too few units); then the side the "
         "test's statistic favours, the means and the test ([`verdicts.csv`](verdicts.csv), decision 0030). "
         "Every other comparison is in the sections below and in \"What to know before citing these numbers\".")


def figure_line(run_dir: Path, datasets: list[str]) -> str | None:
    """The Summary's figure: the first dataset's convergence basin, where the report drew one."""
    ds = next((d for d in datasets if (Path(run_dir) / d / "basin.png").exists()), None)
    return f"![convergence basin]({ds}/basin.png)" if ds else None


def summary_lines(run_dir: Path, datasets: list[str], control: str | None,
                  cells: pd.DataFrame | None = None) -> list[str]:
    """The Summary section of the run in ``run_dir`` (its datasets' sections written), and its
    ``verdicts.csv``; no lines (and no file) where no dataset has a headline claim. ``cells``: its
    ``cells.csv``, where the caller has read it."""
    run_dir = Path(run_dir)
    cells = pd.read_csv(run_dir / "cells.csv", low_memory=False) if cells is None else cells
    verdicts = [v for ds in datasets if (run_dir / ds).is_dir() for v in dataset_verdicts(run_dir, ds, cells)]
    if not verdicts:
        return []
    write_verdicts(verdicts, run_dir / FILE)
    fig = figure_line(run_dir, datasets)
    return (["## Summary", "", INTRO, ""] + [v.line() for v in verdicts] + ([""] + [fig] if fig else [])
            + [""] + control_summary(verdicts, control, run_dir.parent))


def control_summary(verdicts: list[Verdict], control: str | None, results_dir: Path) -> list[str]:
    """The Summary's claims beside the same claims' verdicts in the control run ``control`` (a run in
    ``results_dir``, e.g. the same trials in true-pose maps): a table, not verdict lines (those stay
    this run's own), or one line saying the control run is missing."""
    if not control:
        return []
    ctl = Path(results_dir) / control
    if not (ctl / "report.md").exists():
        return [f"Control run `{control}`: not found beside this run ({ctl / 'report.md'}); its matrix puts each "
                "claim's verdict under the control condition here.", ""]
    theirs = {v.key: v for v in run_verdicts(ctl)}
    rows = [f"| {v.dataset} | {v.claim_text} | {v.cell()} | "
            f"{theirs[v.key].cell() if v.key in theirs else 'not in that run'} |" for v in verdicts]
    return ([f"The same claims in the control run `{control}` (its own tests; the two runs are not tested against "
             "each other):", "", f"| dataset | claim | this run | {control} |", "|---|---|---|---|"] + rows + [""])


def rewrite_summary(run_dir: Path, control: str | None) -> list[Path]:
    """Write a finished run's Summary and ``verdicts.csv`` again from its folder (its datasets in
    ``cells.csv``'s order), replacing the Summary of its ``report.md``; the files rewritten (none
    where the report has no Summary to replace)."""
    run_dir = Path(run_dir)
    report = run_dir / "report.md"
    text = report.read_text()
    start, end = summary_span(text)
    if start == end:
        return []
    cells = pd.read_csv(run_dir / "cells.csv", low_memory=False)
    lines = summary_lines(run_dir, list(dict.fromkeys(cells.dataset.astype(str))), control, cells)
    atomic_write_text(report, text[:start] + "\n".join(lines) + ("\n" if lines else "") + text[end:])
    return [report] + ([run_dir / FILE] if lines else [])
