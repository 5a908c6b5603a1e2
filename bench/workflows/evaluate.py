"""Library functions behind ``eval-pointclouds`` and ``eval-trajectories``: a one-dataset matrix
through the benchmark runner (cached, resumable), then Table II or Table III written to a folder.

Every folder is explicit: ``out`` (the tables), ``cache_dir`` (the runner's cache) and
``maps_dir`` (reference maps); nothing is written into the working folder.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from bench.run.config import PROJECT_ROOT, MatrixConfig, parse_matrix
from bench.run.executors import make_executor
from bench.run.runner import RunSummary
from bench.workflows.matrix import run_matrix

#: Where the authors' checkpoints lie in a checkout with ``../shared`` beside it.
from bench.run.config import fixtures_dir  # noqa: E402

DEFAULT_AUTHORS_FOLDER = fixtures_dir() / "authors_checkpoints"

AUTHORS_CHECKPOINTS = {
    "authors_final": "RaGNNarok_final_RaGNNarok_ds.pth",
    "authors_paper_era": "Sage_10fp_20fh_0_50_th_5mRng_0_2_res.pth",
}


def authors_checkpoints(folder: str | Path | None) -> dict[str, Path]:
    """The authors' checkpoints found in ``folder`` (label -> path)."""
    if folder is None:
        return {}
    folder = Path(folder)
    return {k: folder / v for k, v in AUTHORS_CHECKPOINTS.items() if (folder / v).exists()}


def dataset_matrix(name: str, dataset: str | Path, frontends: list[str], authors_folder: str | Path | None,
                   backends: list[dict], out: str | Path, cache_dir: str | Path, maps_dir: str | Path,
                   figures: bool = False) -> MatrixConfig:
    """A one-dataset matrix over a simulated dataset folder (val = seen, test = unseen)."""
    fes: list[dict] = [{"name": n} for n in frontends]
    fes += [{"name": "ragnnarok", "label": f"ragnnarok[{label}]", "params": {"checkpoint": str(path)}}
            for label, path in authors_checkpoints(authors_folder).items()]
    return parse_matrix({"name": name, "results_dir": str(Path(out).resolve()), "figures": figures,
                         "cache_dir": str(Path(cache_dir).resolve()), "maps_dir": str(Path(maps_dir).resolve()),
                         "datasets": [{"name": Path(dataset).name, "kind": "native", "path": str(Path(dataset).resolve())}],
                         "frontends": fes, "backends": backends}, f"ragnnarok {name}")


@dataclass
class EvalResult:
    """A table written by an evaluation command, with the runner's summary and the table itself."""

    table: pd.DataFrame
    markdown: Path
    summary: RunSummary


def evaluate_pointclouds(dataset: str | Path, out: str | Path, frontends: list[str], cache_dir: str | Path,
                         maps_dir: str | Path, authors_folder: str | Path | None = None,
                         workers: int | None = None, progress: bool = True) -> EvalResult:
    """Table II (point-cloud quality, seen vs unseen) for ``frontends`` on a dataset folder."""
    import yaml

    from bench.report.write import pointcloud_records
    from ragnnarok.eval.table2 import aggregate, write_reports
    from ragnnarok.frontends.builtin import default_checkpoint_path

    cfg = dataset_matrix("eval-pointclouds", dataset, frontends, authors_folder, [], out, cache_dir, maps_dir)
    summary, runner = run_matrix(cfg, make_executor("local", workers), run_name="run", progress=progress)
    table, per_seq = aggregate(pointcloud_records(runner.records, runner.cache), [f.label or f.name for f in cfg.frontends])
    info_file = default_checkpoint_path().parent / "train_config.yaml"
    train_envs = ", ".join(yaml.safe_load(info_file.read_text()).get("train_environments", [])) if info_file.exists() else "?"
    out = Path(out)
    write_reports(table, per_seq, out, {"dataset": str(dataset), "command": f"ragnnarok eval-pointclouds --dataset {dataset} --out {out}",
                                        "train_environments": train_envs})
    return EvalResult(table, out / "table2.md", summary)


def evaluate_trajectories(dataset: str | Path, out: str | Path, frontends: list[str], icp_engines: list[str],
                          cache_dir: str | Path, maps_dir: str | Path, authors_folder: str | Path | None = None,
                          workers: int | None = None, progress: bool = True) -> EvalResult:
    """Table III (EKF + ICP per front end and engine, plus dead reckoning), its figures and TUM files."""
    from bench.report.write import trajectory_records
    from bench.analysis.table3 import aggregate, write_reports, write_trajectories
    from ragnnarok.data import store

    backends = [{"kind": "ekf", "params": {"icp": {"engine": e}}} for e in icp_engines]
    backends.append({"kind": "dead_reckoning"})
    cfg = dataset_matrix("eval-trajectories", dataset, frontends, authors_folder, backends, out, cache_dir, maps_dir)
    summary, runner = run_matrix(cfg, make_executor("local", workers), run_name="run", progress=progress)
    recs = trajectory_records(runner.records, runner.cache)
    table = aggregate(recs, [f.label or f.name for f in cfg.frontends])
    seqs = {r.sequence: store.load(next(x.path for x in runner.refs if x.name == r.sequence)) for r in recs}
    gt_of = {n: np.asarray(s.pose_gt) for n, s in seqs.items()}
    out = Path(out)
    write_reports(table, recs, out, {"dataset": str(dataset), "command": f"ragnnarok eval-trajectories --dataset {dataset} "
                                                                        f"--out {out} --icp {','.join(icp_engines)}"},
                  cfg.maps_dir, gt_of)
    write_trajectories(recs, {n: np.asarray(s.t) for n, s in seqs.items()}, gt_of, out)
    return EvalResult(table, out / "table3.md", summary)
