"""A matrix from its config to its report: the runner with the report stage handed in."""

from __future__ import annotations

from pathlib import Path

from bench.run.config import MatrixConfig
from bench.run.executors import Executor
from bench.run.runner import Runner, RunSummary


def run_matrix(cfg: MatrixConfig, executor: Executor | None = None, run_name: str | None = None,
               progress: bool = True, wait_for_lock: bool = True) -> tuple[RunSummary, Runner]:
    """Run ``cfg`` (every missing cell, tidy tables) and write its ``report.md``; returns the run's
    summary and the runner (its ``records`` and ``refs``)."""
    from bench.report.write import write_report

    runner = Runner(cfg, executor, run_name=run_name, progress=progress, wait_for_lock=wait_for_lock,
                    report=write_report)
    return runner.run(), runner


#: What a run folder must hold for its report to be rebuilt (runs written before they were added
#: lack ``plan.json``, ``sequences.json``, ``artifacts.json``: rerunning the matrix, from the cache,
#: writes them).
REPORT_INPUTS = ("config.yaml", "run.json", "environment.json", "cells", "plan.json", "sequences.json",
                 "artifacts.json", "inputs")


def _base_of(run_dir: Path, results_dir: str) -> Path | None:
    """The matrix's folder a run's relative paths resolve against, from where the run folder lies
    (``<base>/<results_dir>/<run>``; None where the config's paths are absolute); a folder copied
    elsewhere needs ``base`` given."""
    rel = Path(results_dir)
    if rel.is_absolute():
        return None
    base = run_dir.parent
    for part in reversed(rel.parts):
        if part == "..":
            raise ValueError(f"{run_dir}: config.yaml's results_dir {results_dir} leaves the matrix's folder: "
                             "give the matrix's folder")
        if base.name != part:
            raise ValueError(f"{run_dir}: not under its config's results_dir ({results_dir}), so the matrix's "
                             "folder is unknown: give it (--base)")
        base = base.parent
    return base


def rebuild_report(run_dir: str | Path, base: str | Path | None = None, progress: bool = True) -> Path:
    """Write ``report.md`` and its tables and figures again from a finished run's folder alone: its
    cell records (``cells/``, in ``plan.json``'s order), config, sequences, front-end files, latency
    rows and summary, and what its report read beyond them (``inputs/``: per-frame arrays, ground
    truth, reference maps, training records; :mod:`bench.run.report_inputs`). No cache, dataset or
    maps folder is read; the folder is replaced whole (staging folder, then rename) and its manifest
    rewritten. ``base``: the matrix's folder its relative paths resolve against (default: inferred
    from where the folder lies under the config's ``results_dir``)."""
    import json
    import os
    import shutil

    from bench.records import CellRecord
    from bench.report.write import write_report
    from bench.run.config import parse_matrix
    from bench.run.datasets import SequenceRef
    from bench.run.manifest import check_manifest, refuse_edits, run_config, write_manifest
    from bench.run.report_inputs import FOLDER as INPUTS, FolderInputs
    from bench.run.runner import RUN_FILES, cell_tables, replace_folder, results_lock, staging_folder

    run_dir = Path(run_dir).resolve()
    missing = [n for n in REPORT_INPUTS if not (run_dir / n).exists()]
    if missing:
        raise FileNotFoundError(f"{run_dir}: no {', '.join(missing)}: not a finished run, or one written before "
                                "runs kept what their report reads (rerun its matrix; the cache makes that cheap)")
    _, problems = check_manifest(run_dir)
    refuse_edits(run_dir, [q for q in problems if q.split(":")[0].split("/")[0] in RUN_FILES],  # the report's are rewritten
                 "a report is rebuilt only from files as the run wrote them")
    doc = run_config(run_dir)
    doc.pop("expanded", None)
    root = Path(base).resolve() if base is not None else _base_of(run_dir, doc["results_dir"])
    cfg = parse_matrix({**doc, **({"base_dir": str(root)} if root is not None else {})}, str(run_dir / "config.yaml"))

    def at(p: str | None) -> str | None:
        return p if p is None or os.path.isabs(p) or root is None else os.path.normpath(os.path.join(root, p))

    refs = [SequenceRef(**{**r, "path": at(r["path"]), "environment_file": at(r.get("environment_file"))})
            for r in json.loads((run_dir / "sequences.json").read_text())]
    artifacts = {k: [Path(at(p)) for p in v] for k, v in json.loads((run_dir / "artifacts.json").read_text()).items()}
    from bench.run.runner import RunSummary

    summary = RunSummary(**json.loads((run_dir / "run.json").read_text())["summary"])
    by_id = {}
    for f in sorted((run_dir / "cells").glob("*.json")):
        try:
            doc = json.loads(f.read_text())
            # JSON has no NaN: a metric the cell could not compute was written as null
            doc["metrics"] = {k: float("nan") if v is None else v for k, v in doc.get("metrics", {}).items()}
            rec = CellRecord.model_validate(doc)
        except (ValueError, AttributeError) as e:
            raise ValueError(f"{f}: not a cell record: {str(e).splitlines()[0]}") from None
        by_id[rec.cell_id] = rec
    order = json.loads((run_dir / "plan.json").read_text())["cells"]
    unknown = sorted(set(by_id) ^ set(order))
    if unknown:
        raise ValueError(f"{run_dir}: cells/ and plan.json disagree on {len(unknown)} cells (e.g. {unknown[0]})")
    records = [by_id[c] for c in order]
    if cell_tables(records)[0].to_csv(index=False) != (run_dir / "cells.csv").read_text():
        raise ValueError(f"{run_dir}: the records in cells/ do not give its cells.csv (a record edited after "
                         "the run); a report is rebuilt only from files as the run wrote them")
    with results_lock(run_dir):
        stage = staging_folder(run_dir)
        try:  # the run's own files; the report's are all written anew
            for p in run_dir.iterdir():
                if p.name in RUN_FILES or p.name == INPUTS:
                    (shutil.copytree if p.is_dir() else shutil.copy2)(p, stage / p.name)
            write_report(stage, cfg, records, refs, FolderInputs(stage), summary, artifacts, progress=progress)
            write_manifest(stage)
            replace_folder(stage, run_dir)
        except BaseException:
            shutil.rmtree(stage, ignore_errors=True)
            raise
    return run_dir / "report.md"
