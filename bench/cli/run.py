"""Benchmark commands: bench, reproduce, eval-pointclouds, eval-trajectories, eval-maps,
build-maps, slam, localize-log."""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Optional

import typer

from bench.cli import app
from bench.cli._paths import wd
from bench.workflows.evaluate import DEFAULT_AUTHORS_FOLDER
from bench.run.executors import ExecutorKind

FRONTENDS = "naive,ragnnarok_velocity,ragnnarok_grid,ragnnarok,lidar"


class SlamMode(str, Enum):
    ISAM2 = "isam2"
    BATCH = "batch"


class Robust(str, Enum):
    HUBER = "huber"
    CAUCHY = "cauchy"
    NONE = "none"


def _engines() -> dict[str, str]:
    from localizers.icp.base import ENGINES  # the one place ICP engines are named

    return {k.upper(): k for k in ENGINES}


#: ICP engines, from ``localizers.icp.base.ENGINES`` (the CLI adds none of its own).
Engine = Enum("Engine", _engines(), type=str)


def _split(s: str, what: str) -> list[str]:
    items = [x.strip() for x in s.split(",") if x.strip()]
    if not items:
        raise typer.BadParameter(f"give at least one {what}")
    return items


def _finish(summary) -> None:
    typer.echo(summary.line())
    for s in summary.skipped:
        typer.echo(f"skipped: {s}", err=True)
    from bench.run.config import fixtures_dir

    if summary.skipped and not fixtures_dir().is_dir():
        typer.echo(f"hint: the real fixtures' folder {fixtures_dir()} does not exist; name it with --fixtures DIR "
                   "or RAGNNAROK_FIXTURES (lookup order: docs/getting-started.md, 'Real fixtures')", err=True)
    if summary.failed:
        typer.echo(f"{summary.failed} cells failed; errors in {summary.run_dir}/cells/*.json and report.md", err=True)
        raise typer.Exit(1)


def _run_matrix(cfg, executor: ExecutorKind | str, workers: Optional[int], address: Optional[str],
                run_name: Optional[str] = None):
    from bench.run.executors import make_executor
    from bench.workflows.matrix import run_matrix

    summary, runner = run_matrix(cfg, make_executor(executor, workers, address), run_name=run_name)
    _finish(summary)
    return summary, runner


@app.command("bench")
def bench_cmd(
    matrix: str = typer.Argument(..., help="A matrix YAML file, or a shipped matrix by name: 'quick' (CI and demo), "
                                           "'paper' (the paper's tables), 'paper_core' (the same without RadCloud and "
                                           "RadarHD, about half the time), 'real' (the real laser logs), "
                                           "'baselines' (RadCloud and RadarHD beside RaGNNarok), 'generalisation' (the "
                                           "paper's claims over 36 floor plans), 'engines' (the baselines' inference "
                                           "engines against torch fp32)."),
    executor: ExecutorKind = typer.Option(ExecutorKind.LOCAL, help="'local' (processes on this machine) or 'ray' "
                                                                   "(a Ray cluster)."),
    workers: Optional[int] = typer.Option(None, min=1, help="Local: parallel processes (default: all cores); "
                                                            "ray: CPUs of a Ray instance started here."),
    address: Optional[str] = typer.Option(None, help="Ray: cluster address ('auto', 'host:6379', "
                                                     "'ray://host:10001'); default: start a local instance."),
    run_name: Optional[str] = typer.Option(None, help="Results go to <results_dir>/<run-name>/ (default: the matrix name)."),
    cache_dir: Optional[Path] = typer.Option(None, help="Override the matrix's cache folder."),
    results_dir: Optional[Path] = typer.Option(None, help="Override the matrix's results folder."),
    maps_dir: Optional[Path] = typer.Option(None, help="Override the matrix's reference-map folder."),
    data_root: Optional[Path] = typer.Option(None, help="Override the matrix's folder for simulated data."),
    check: bool = typer.Option(False, "--check", help="Validate and expand the matrix, print the plan (cells, "
                                                      "skips, missing inputs), run nothing; exit 1 if an input is missing."),
    show_config: bool = typer.Option(False, "--show-config", help="With --check: also print the expanded config."),
    quick: bool = typer.Option(False, "--quick", help="A shipped matrix's CI slice (<name>_quick), where it has one."),
) -> None:
    """Run a benchmark matrix: datasets x front ends x back ends, cached and resumable; writes
    results/<run>/ (tidy CSV/Parquet per cell, Tables I-III in Markdown/CSV/LaTeX next to the
    paper's, figures, report.md). An unchanged rerun does no work; a killed run resumes."""
    from bench.run.config import builtin_matrices, load_matrix, with_overrides

    if quick:
        if f"{matrix}_quick" not in builtin_matrices():
            raise typer.BadParameter(f"{matrix!r} has no quick slice; shipped slices: "
                                     f"{sorted(m[:-6] for m in builtin_matrices() if m.endswith('_quick'))}",
                                     param_hint="--quick")
        matrix = f"{matrix}_quick"
    cfg = with_overrides(load_matrix(matrix), cache_dir=cache_dir, results_dir=results_dir, maps_dir=maps_dir,
                         data_root=data_root)
    if check:
        from bench.run.plan_check import check_matrix, check_plan

        typer.echo(check_plan(cfg, show_config))
        raise typer.Exit(0 if check_matrix(cfg).ok else 1)
    _run_matrix(cfg, executor, workers, address, run_name=run_name)


@app.command()
def reproduce(
    quick: bool = typer.Option(False, "--quick", help="The quick matrix (bench/quick.yaml; CI and demo)."),
    paper: bool = typer.Option(False, "--paper", help="The paper matrix (bench/paper.yaml; 57,641 frames)."),
    executor: ExecutorKind = typer.Option(ExecutorKind.LOCAL, help="'local' or 'ray'."),
    workers: Optional[int] = typer.Option(None, min=1, help="Parallel processes (default: all cores)."),
) -> None:
    """Reproduce the paper's tables end to end: simulate, load the shipped checkpoints, evaluate
    point clouds, localize, map, and write results/<quick|paper>/report.md (cached: a rerun
    is almost instant; a killed run resumes). Wall times on a 2-core machine: README."""
    if quick == paper:
        raise typer.BadParameter("pass exactly one of --quick or --paper")
    from bench.analysis.compare import committed_reference, compare_runs, reproduce_across_machines
    from bench.run.config import load_matrix

    summary, _ = _run_matrix(load_matrix("quick" if quick else "paper"), executor, workers, None)
    ref = committed_reference(summary.run_dir)
    if ref is not None:  # say whether this run reproduced the committed numbers, and its verdicts
        cmp = compare_runs(summary.run_dir, ref)
        typer.echo(cmp.line() if cmp.same else f"{cmp.line()} (list them: ragnnarok compare {summary.run_dir})")
        two = reproduce_across_machines(summary.run_dir, ref)
        typer.echo(two.line() if two.same else
                   f"{two.line()} (list them: ragnnarok compare {summary.run_dir} --across-machines)")
        if not two.same:
            raise typer.Exit(1)


@app.command()
def compare(
    run: Path = typer.Argument(..., help="A run folder (results/<run>/ of a bench run)."),
    reference: Optional[Path] = typer.Option(None, help="The run to compare with (default: the committed "
                                                        "results/<run name>/ of the checkout)."),
    rtol: float = typer.Option(0.0, min=0, help="Relative tolerance (default: exact)."),
    atol: float = typer.Option(0.0, min=0, help="Absolute tolerance (default: exact)."),
    limit: int = typer.Option(30, min=0, help="List at most this many differences of each kind."),
    across_machines: bool = typer.Option(False, "--across-machines", help="Two levels, for a run made on another "
                                         "CPU: every verdict of the reports identical, and every value within its "
                                         "tolerance (a share of its metric's spread over sequences; decision 0022)."),
) -> None:
    """Print every non-timing value that differs between a run and a reference run (or that they
    match); exit 1 when any differs."""
    from bench.analysis.compare import committed_reference, compare_runs, reproduce_across_machines

    ref = reference if reference is not None else committed_reference(run)
    if ref is None:
        raise typer.BadParameter(f"no committed reference for {run.name!r}; pass --reference", param_hint="--reference")
    cmp = reproduce_across_machines(run, ref) if across_machines else compare_runs(run, ref, rtol, atol)
    for line in cmp.lines(limit):
        typer.echo(line)
    if not cmp.same:
        raise typer.Exit(1)


class MapRouteKind(str, Enum):
    """The route of a reference map's mapping run (bench.reference_map.MapRoute)."""

    RANDOM = "random"
    COVERAGE = "coverage"


@app.command("build-maps")
def build_maps(
    out: Path = typer.Option(wd("maps"), help="Folder for <env>.yaml + <env>.pgm (ROS map_server)."),
    seed: int = typer.Option(0, help="Base seed of the mapping trials."),
    force: bool = typer.Option(False, help="Rebuild maps that exist."),
    env: Optional[list[str]] = typer.Option(None, "--env", help="Floor plans to map (YAML files, globs or built-in "
                                            "names; repeatable). Default: the built-in environments."),
    route: MapRouteKind = typer.Option(MapRouteKind.RANDOM, help="The mapping run's route: 'random' (a two-minute "
                                       "drive) or 'coverage' (a tour through every part of the plan; decision 0026)."),
) -> None:
    """Reference lidar maps per environment from a dedicated mapping trial (the paper's hector maps),
    each scored against the map of the same scans at the true poses, with the share of the plan its
    mapping run covered."""
    import json

    from bench.run.maps import build_reference_maps
    from bench.reference_map import map_quality
    from ragnnarok.sim.dataset import resolve_environments

    files = resolve_environments(list(env)) if env else None
    envs = tuple(files) if files else None
    kw = {"envs": envs, "env_files": files} if files else {}
    for name, p in build_reference_maps(out, seed, force=force, progress=True, route=route.value, **kw).items():
        info = json.loads(p.with_suffix(".json").read_text())
        q = info.get("quality") or {}
        flag = "; ".join(map_quality(info))
        typer.echo(f"{name}: {p} (F1 against the true-pose map {q.get('f1_vs_true_poses', float('nan')):.2f}, "
                   f"heading error {info.get('slam_heading_mean_deg', float('nan')):.2f} deg, "
                   f"coverage {info.get('coverage_share', float('nan')):.0%}"
                   + (f"; BELOW QUALITY: {flag})" if flag else ")"))


@app.command("eval-pointclouds")
def eval_pointclouds(
    dataset: Path = typer.Option(wd("data/quick"), help="Dataset folder (its 'val' trials are 'seen', "
                                                          "its 'test' trials 'unseen')."),
    out: Path = typer.Option(wd("results/table2_quick"), help="Output folder for table2.{md,csv,tex,json}."),
    frontends: str = typer.Option(FRONTENDS, help="Comma-separated registered front ends (see `ragnnarok frontends`)."),
    authors_checkpoints: Path = typer.Option(DEFAULT_AUTHORS_FOLDER, help="Folder with the authors' checkpoints; "
                                             "each found adds a 'ragnnarok' row with it. Missing: skipped."),
    cache_dir: Path = typer.Option(wd("cache"), help="The benchmark cache folder."),
    maps_dir: Path = typer.Option(wd("maps"), help="Reference maps folder (built on demand)."),
    workers: Optional[int] = typer.Option(None, min=1, help="Parallel processes (default: all cores)."),
) -> None:
    """Point-cloud quality per front end, seen vs unseen environments (the paper's Table II).
    Runs through the benchmark runner (cached; the run's cells and report go to OUT/run/)."""
    from bench.workflows.evaluate import evaluate_pointclouds

    res = evaluate_pointclouds(dataset, out, _split(frontends, "front end"), cache_dir, maps_dir,
                               authors_checkpoints, workers)
    _finish(res.summary)
    typer.echo(res.markdown.read_text())


@app.command("eval-radarhd-real")
def eval_radarhd_real(
    fixtures: Path = typer.Option(DEFAULT_AUTHORS_FOLDER.parent / "real_radarhd",
                                  help="Folder with the RadarHD archives (test_<traj>.tar.gz)."),
    out: Path = typer.Option(wd("results/real/radarhd"), help="Output folder: table2.{md,csv}, realism.{md,csv,png}."),
    stride: int = typer.Option(5, min=1, help="Score every n-th frame that has an output of the authors' model."),
    engine: str = typer.Option("onnx", help="How our RadarHD runs: onnx, torch, torch_bf16 or auto."),
    sim_frames: int = typer.Option(200, min=1, help="Simulated frames for the realism comparison."),
    real_checkpoint: Optional[Path] = typer.Option(None, help="A RadarHD checkpoint trained on the real training "
                                                   "archives (`ragnnarok train --model radarhd_real`): adds its row."),
) -> None:
    """Table II on real radar (the RadarHD authors' image pairs with lidar): lidar, Naive, our RadarHD
    and the authors' own model, seen and unseen buildings; and the realism of simulated radar images."""
    from bench.run.real_radarhd import evaluate

    md = evaluate(fixtures, out, stride, engine, sim_frames, progress=typer.echo, real_checkpoint=real_checkpoint)
    typer.echo(md.read_text())


@app.command("eval-ego-velocity")
def eval_ego_velocity(
    bag: Path = typer.Argument(..., help="A radar + IMU ROS bag that starts and ends at rest."),
    calibration: Optional[Path] = typer.Option(None, help="Its rio-style extrinsics YAML."),
    out: Path = typer.Option(wd("results/real/ti_radar_bag"), help="Output folder: ego_velocity.{md,csv}, loop_closure.csv."),
) -> None:
    """The radar's ego-velocity (REVE 3D and planar) against the recording's own IMU, and the loop
    closure of radar-inertial odometry under both motion models."""
    from bench.run.ego_velocity_check import write
    from ragnnarok.data.loaders import load_any

    typer.echo(write(load_any(bag, calibration=calibration), out).read_text())


@app.command("eval-trajectories")
def eval_trajectories(
    dataset: Path = typer.Option(wd("data/quick"), help="Dataset folder ('val' = seen, 'test' = unseen)."),
    out: Path = typer.Option(wd("results/table3_quick"), help="Output folder."),
    frontends: str = typer.Option(FRONTENDS, help="Comma-separated registered front ends."),
    icp: str = typer.Option("p2p", help="Comma-separated ICP engines for the EKF: p2p, kiss, open3d."),
    maps_dir: Path = typer.Option(wd("maps"), "--maps-dir", "--maps", help="Reference maps folder (built on demand)."),
    cache_dir: Path = typer.Option(wd("cache"), help="The benchmark cache folder."),
    authors_checkpoints: Path = typer.Option(DEFAULT_AUTHORS_FOLDER, help="Adds a RaGNNarok row per authors' checkpoint."),
    workers: Optional[int] = typer.Option(None, min=1, help="Parallel processes (default: all cores)."),
) -> None:
    """EKF + ICP localization of every front end in the reference maps, plus dead reckoning:
    the paper's Table III, ATE histogram (Figure 5) and trajectory plot (Figure 4). Runs through
    the benchmark runner (cached; the run's cells and report go to OUT/run/)."""
    from bench.workflows.evaluate import evaluate_trajectories

    engines = _split(icp, "ICP engine")
    bad = [e for e in engines if e not in {x.value for x in Engine}]
    if bad:
        raise typer.BadParameter(f"{bad} not allowed; allowed: {[x.value for x in Engine]}", param_hint="--icp")
    res = evaluate_trajectories(dataset, out, _split(frontends, "front end"), engines, cache_dir, maps_dir,
                                authors_checkpoints, workers)
    _finish(res.summary)
    typer.echo(res.markdown.read_text())


@app.command("eval-maps")
def eval_maps(
    dataset: Path = typer.Option(wd("data/quick"), help="Dataset folder."),
    sequence: Optional[str] = typer.Option(None, help="Trial name (default: the first test trial)."),
    out: Path = typer.Option(wd("results/maps_quick"), help="Output folder."),
    frontends: str = typer.Option("lidar,naive,ragnnarok", help="Comma-separated front ends."),
    maps_dir: Path = typer.Option(wd("maps"), "--maps-dir", "--maps", help="Reference maps folder."),
    cache_dir: Path = typer.Option(wd("cache"), help="The cache its cells share with the matrices."),
) -> None:
    """Maps from each front end's clouds (EKF poses and radar SLAM) vs the lidar reference (Figure 7)."""
    from bench.workflows.maps_eval import evaluate_maps
    from ragnnarok.data import store
    from ragnnarok.sim.dataset import load_dataset

    seq = store.load(dataset / f"{sequence}.rseq") if sequence else load_dataset(dataset, split="test")[0]
    evaluate_maps(dataset, seq.meta, _split(frontends, "front end"), out, maps_dir, cache_dir=cache_dir)
    typer.echo((out / "map_comparison.md").read_text())


@app.command()
def slam(
    log: Path = typer.Argument(..., help="A CARMEN log (scans, odometry, corrected poses as reference)."),
    out: Path = typer.Option(wd("results/real_lidar"), help="Output folder."),
    mode: SlamMode = typer.Option(SlamMode.ISAM2, help="'isam2' (incremental) or 'batch' (Levenberg-Marquardt)."),
    robust: Robust = typer.Option(Robust.HUBER, help="'huber', 'cauchy' or 'none'."),
    drift: bool = typer.Option(True, help="Add seeded odometry drift (2 % scale, 0.01 rad/m): the fixtures' "
                                          "ODOM lines are already corrected."),
    seed: int = typer.Option(0, help="Seed of the drift noise."),
    cache_dir: Path = typer.Option(wd("cache"), help="The cache its cells share with the matrices."),
) -> None:
    """GTSAM pose-graph SLAM on a CARMEN log with the lidar as the front end; ATE against the corrected poses."""
    from bench.run.logs import slam_on_log
    from localizers.backends.slam import SLAMConfig

    r = slam_on_log(log, out, SLAMConfig(optimiser={"mode": mode.value, "robust": robust.value}), drift, seed,
                    cache_dir)
    typer.echo(f"{Path(r.log).name}: odometry ATE {r.odometry.ate_tr_mean:.3f} m -> {r.backend} "
               f"{r.estimate.ate_tr_mean:.3f} m (x{r.reduction:.1f}); {r.metrics}; map vs reference "
               f"{r.map_vs_reference}; files in {out}")


@app.command("localize-log")
def localize_log(
    log: Path = typer.Argument(..., help="A CARMEN log."),
    out: Path = typer.Option(wd("results/real_lidar"), help="Output folder."),
    icp: Engine = typer.Option(Engine.P2P, help="ICP engine: " + ", ".join(e.value for e in Engine) + "."),
    nn: str = typer.Option("kdtree", help="p2p nearest neighbours: 'grid' (precomputed field) or 'kdtree'."),
    drift: bool = typer.Option(True, help="Predict with drifted odometry (see `slam`)."),
    seed: int = typer.Option(0, help="Seed of the drift noise."),
    cache_dir: Path = typer.Option(wd("cache"), help="The cache its cells share with the matrices."),
) -> None:
    """EKF localization on a CARMEN log in a map built from its corrected poses (lidar front end)."""
    from bench.run.logs import SPARSE_LOG_EKF, localize_on_log

    if nn not in ("grid", "kdtree"):
        raise typer.BadParameter(f"{nn!r} not allowed; allowed: ['grid', 'kdtree']", param_hint="--nn")
    cfg = SPARSE_LOG_EKF.model_copy(update={"icp": SPARSE_LOG_EKF.icp.model_copy(update={"engine": icp.value, "nn": nn})})
    r = localize_on_log(log, out, cfg, drift, seed, cache_dir)
    typer.echo(f"{Path(r.log).name}: {r.backend} ATE {r.estimate.ate_tr_mean:.3f} m (p90 {r.estimate.ate_tr_p90:.3f}), "
               f"heading {r.estimate.ate_hd_mean_deg:.2f} deg; {r.metrics}")


@app.command("report")
def report_cmd(run_dir: Path = typer.Argument(..., help="A finished run's folder, e.g. work/results/quick."),
               base: Optional[Path] = typer.Option(None, help="The matrix's folder its relative paths resolve against "
                                                   "(default: inferred from where RUN_DIR lies under its config's "
                                                   "results_dir; give it for a folder copied elsewhere).")) -> None:
    """Write a finished run's report.md, tables and figures again from its folder alone (cell records,
    config, sequences, latency rows, and inputs/: what its report read); no cache, dataset or maps
    folder is read and no cell is computed."""
    from bench.workflows.matrix import rebuild_report

    typer.echo(f"wrote {rebuild_report(run_dir, base)}")


@app.command("rederive")
def rederive(run_dir: Path = typer.Argument(..., help="A finished run's folder, e.g. results/paper."),
             control: str = typer.Option(None, help="The control run beside RUN_DIR whose environment-level "
                                         "claims are shown beside the run's (default: its matrix's `control`).")) -> None:
    """Rewrite a finished run's verdicts from its own files (windows.csv.gz, per_sequence.csv,
    cells.csv): the re-acquisition and environment-level sections, the Summary and verdicts.csv (no
    cache needed, no cell recomputed): brings an old run to the current statistics."""
    from bench.analysis.relocalization import rederive_report

    if not (run_dir / "report.md").exists():
        raise FileNotFoundError(f"{run_dir}: not a finished run (no report.md)")
    from bench.analysis.generalisation import rederive_generalisation
    from bench.run.manifest import check_manifest, refuse_edits, update_manifest

    # verdicts drawn from an edited windows.csv.gz or cells.csv would be the edit's, not the run's
    refuse_edits(run_dir, check_manifest(run_dir)[1], "rederive reads only files as the run wrote them")
    from bench.analysis.generalisation import run_control
    from bench.report.summary import rewrite_summary

    control = control or run_control(run_dir)
    written = rederive_report(run_dir) + rederive_generalisation(run_dir, control)
    written += rewrite_summary(run_dir, control)
    written = list(dict.fromkeys(written))
    update_manifest(run_dir, written)
    typer.echo(f"{run_dir}: {len(written)} files rewritten" if written else f"{run_dir}: no windows.csv.gz to derive from")


@app.command("cache-verify")
def cache_verify(cache_dir: Path = typer.Option(wd("cache"), help="The cache folder to check."),
                 quarantine: bool = typer.Option(False, help="Move every bad entry to <cache>/quarantine/.")) -> None:
    """Check every entry of a cache against its payload digest; list the bad ones (exit 1 if any)."""
    from bench.cache import Cache, verify_entry

    cache = Cache(cache_dir)
    n, bad = 0, 0
    for p in cache.entries():
        n += 1
        why = verify_entry(p)
        if why is not None:
            bad += 1
            moved = cache.quarantine(p, why) if quarantine else None
            typer.echo(f"{p}: {why}" + (" (could not be moved aside)" if quarantine and moved is None else ""))
    typer.echo(f"{cache_dir}: {n} entries, {bad} bad")
    if bad:
        raise typer.Exit(1)


class ExportFormat(str, Enum):
    EVO = "evo"


@app.command("export")
def export(run_dir: Path = typer.Argument(..., help="A finished run's folder, e.g. results/quick."),
           out: Path = typer.Option(..., help="Folder for the exported files."),
           format: ExportFormat = typer.Option(ExportFormat.EVO, help="'evo': TUM files, index.csv, evo_ape commands.")) -> None:
    """Export a run's trajectories for the ecosystem: ground truth and every estimate as evo-ready TUM
    files, with the evo_ape commands that reproduce the suite's ATE."""
    from bench.run.export import export_evo

    index = export_evo(run_dir, out)
    typer.echo(f"{index}: {sum(1 for _ in open(index)) - 1} trajectories; evo commands in {out / 'evo_commands.sh'}")


@app.command("cache-gc")
def cache_gc(cache_dir: Path = typer.Option(wd("cache"), help="The cache folder."),
             results_dir: list[Path] = typer.Option(wd("results", many=True), "--results-dir",
                                                    help="Results folders whose runs' cells are kept (repeatable)."),
             dry_run: bool = typer.Option(False, "--dry-run", help="Say what would go, remove nothing.")) -> None:
    """Remove the cache's cell and front-end entries that no run in the results folders uses, with sizes."""
    from bench.cache import Cache, CacheBusy, collect_garbage

    try:
        kept, removed, size = collect_garbage(Cache(cache_dir), list(results_dir), dry_run)
    except CacheBusy as e:
        typer.echo(f"error: {e}", err=True)
        raise typer.Exit(1) from None
    verb = "would remove" if dry_run else "removed"
    typer.echo(f"{cache_dir}: kept {kept} entries, {verb} {removed} ({size / 1e6:.1f} MB)")
