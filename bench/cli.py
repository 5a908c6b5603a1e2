"""The ``ragnnarok`` command line (typer). Subcommands only parse arguments and call the library."""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Optional

import typer

from bench.executors import ExecutorKind

app = typer.Typer(help="RaGNNarok radar localization and SLAM benchmarking suite.", no_args_is_help=True,
                  add_completion=False)


@app.command()
def simulate(
    preset: str = typer.Option("quick", help="Simulation preset: 'quick' (4 short trials, CI/demo) or 'paper' "
                                             "(33 trials, 57,641 frames)."),
    out: Path = typer.Option(Path("data"), help="Parent folder; the dataset goes to OUT/<preset>/."),
    seed: int = typer.Option(0, help="Base seed; each trial's seed derives from it, the environment and trial."),
    workers: Optional[int] = typer.Option(None, help="Parallel processes (default: all cores)."),
) -> None:
    """Simulate a preset into OUT/<preset>/ (resumable) and print its statistics."""
    from ragnnarok.sim.builtin import make_preset
    from ragnnarok.sim.dataset import dataset_stats, format_stats, generate, load_dataset
    from ragnnarok.data.atomic import atomic_write_text

    p = make_preset(preset, seed)
    root = out / preset
    typer.echo(f"{p.description}\n-> {root}")
    summary = generate(p, root, workers)
    seqs = load_dataset(root)
    stats = dataset_stats(seqs)
    atomic_write_text(root / "stats.json", json.dumps(stats, indent=1))
    typer.echo(format_stats(stats))
    sim_frames = sum(s.n_frames for s in p.trials if f"{s.environment}_t{s.trial:02d}" in summary["timings"])
    msg = f"simulated {summary['simulated']} trials, {summary['skipped']} already complete"
    if summary["simulated"]:
        msg += f"; {sim_frames / summary['wall_s']:.0f} frames/s with {summary['workers']} workers"
    typer.echo(msg)


@app.command()
def stats(dataset: Path = typer.Argument(..., help="A dataset folder written by `ragnnarok simulate`.")) -> None:
    """Print radar statistics of a dataset (detections per frame, invalid and multipath shares)."""
    from ragnnarok.sim.dataset import dataset_stats, format_stats, load_dataset

    typer.echo(format_stats(dataset_stats(load_dataset(dataset))))


@app.command()
def plot(
    sequence: Path = typer.Argument(..., help="A native sequence folder (.rseq)."),
    frame: int = typer.Option(0, help="Frame index."),
    out: Path = typer.Option(Path("frame.png"), help="Output PNG."),
) -> None:
    """Draw one frame as a PNG: walls, lidar, radar detections coloured by truth label, robot, people."""
    from ragnnarok.data import store
    from ragnnarok.plot import plot_frame
    from ragnnarok.sim.builtin import BUILTIN, load_environment
    from ragnnarok.sim.simulator import realise_layout

    seq = store.load(sequence)
    segs = None
    if seq.meta.source == "simulator" and seq.meta.environment in BUILTIN and seq.meta.seed is not None:
        segs = realise_layout(load_environment(seq.meta.environment), seq.meta.seed).seg
    typer.echo(str(plot_frame(seq, frame, out, segs)))


@app.command()
def convert(
    src: Path = typer.Argument(..., help="Input: a native .rseq folder, a trial folder in the authors' layout, "
                                         "a CARMEN log (.log/.log.gz) or a ROS bag."),
    dst: Path = typer.Argument(..., help="Output folder."),
    to: str = typer.Option("native", help="Output format: 'native' (.rseq) or 'cpsl' (the authors' layout)."),
    calibration: Optional[Path] = typer.Option(None, help="Radar extrinsics YAML for ROS bags."),
    repair: bool = typer.Option(False, help="Drop frames with NaN/inf or non-increasing time (logged) "
                                            "instead of failing."),
) -> None:
    """Convert between the native store, the authors' per-frame layout, CARMEN logs and ROS bags."""
    from ragnnarok.data import cpsl, store
    from ragnnarok.data.loaders import load_any

    seq = load_any(src, calibration=calibration, repair=repair)
    if to == "native":
        typer.echo(str(store.save(seq, dst)))
    elif to == "cpsl":
        typer.echo(str(cpsl.write(seq, dst)))
    else:
        raise typer.BadParameter(f"--to must be 'native' or 'cpsl', not {to!r}")


@app.command("import-map")
def import_map(
    map_yaml: Path = typer.Argument(..., help="ROS map_server YAML (with its PGM/PNG image)."),
    out: Path = typer.Argument(..., help="Output environment YAML."),
    material: str = typer.Option("concrete", help="Wall material for every occupied boundary."),
) -> None:
    """Turn a ROS map_server map into a simulator environment YAML."""
    from ragnnarok.sim.environment import Material, from_map_server

    env = from_map_server(map_yaml, Material[material.upper()])
    env.save(out)
    typer.echo(f"{out}: {sum(len(p) - 1 for _, p in env.walls)} wall segments")


@app.command()
def info(path: Path = typer.Argument(..., help="Any readable sequence source (see `convert`).")) -> None:
    """Print a sequence's metadata, frame count and per-stream sizes."""
    from ragnnarok.data.loaders import load_any

    seq = load_any(path)
    typer.echo(json.dumps({"meta": seq.meta.to_dict(), "frames": seq.n_frames,
                           "radars": {n: int(r.detections.values.shape[0]) for n, r in seq.radars.items()},
                           "lidar_points": int(seq.lidar.values.shape[0]), "imu_samples": int(seq.imu.values.shape[0]),
                           "ground_truth": seq.pose_gt is not None, "wheel_odometry": seq.odom is not None},
                          indent=1, default=str))


@app.command()
def train(
    dataset: Path = typer.Option(Path("data/paper"), help="Dataset folder from `ragnnarok simulate` (uses its "
                                                          "'train' and 'val' splits: environment 2 only)."),
    out: Path = typer.Option(..., help="Output folder: model.pth (best validation loss), training_log.csv, "
                                      "train_config.yaml, summary.json."),
    model: str = typer.Option("gnn", help="'gnn' (RaGNNarok), 'radcloud' or 'radarhd' (the baselines, within "
                                          "a CPU wall-time budget: see --budget-s)."),
    budget_s: float = typer.Option(840.0, help="radcloud/radarhd: wall-time budget in seconds."),
    stride: int = typer.Option(4, help="radcloud/radarhd: use every n-th frame of the trials (radarhd: 20 "
                                       "is a sensible choice)."),
    epochs: int = typer.Option(50, help="Epochs (authors' later code: 50; paper era: 13)."),
    seed: int = typer.Option(0, help="Seed for shuffling, augmentation and initialisation."),
    graph_mode: str = typer.Option("knn", help="'knn' (nearest 32 within 10 m) or 'full' radius graph."),
) -> None:
    """Train a model on the training environment's train split, validating on its val split."""
    from ragnnarok.models.gnn_data import GraphSet, LabelAgreement, build_graphs
    from ragnnarok.models.train_gnn import TrainConfig, train as train_gnn
    from ragnnarok.sim.dataset import load_dataset

    if model in ("radcloud", "radarhd"):
        from ragnnarok.data.atomic import atomic_write_text

        if model == "radcloud":
            from ragnnarok.models.train_radcloud import RadCloudTrainConfig as Cfg, train as train_img
        else:
            from ragnnarok.models.train_radarhd import RadarHDTrainConfig as Cfg, train as train_img
        summary = train_img(load_dataset(dataset, split="train"), load_dataset(dataset, split="val"), out,
                            Cfg(epochs=epochs, seed=seed, budget_s=budget_s, stride=stride))
        summary["command"] = (f"ragnnarok train --model {model} --dataset {dataset} --out {out} --epochs {epochs} "
                              f"--budget-s {budget_s:g} --stride {stride} --seed {seed}")
        atomic_write_text(out / "summary.json", json.dumps(summary, indent=1))
        typer.echo(json.dumps(summary, indent=1))
        return
    if model != "gnn":
        raise typer.BadParameter(f"--model {model!r} is not available; allowed: 'gnn', 'radcloud', 'radarhd'")
    sets, agree = {}, LabelAgreement()
    for split in ("train", "val"):
        gs = GraphSet()
        seqs = load_dataset(dataset, split=split)
        if not seqs:
            raise typer.BadParameter(f"{dataset} has no '{split}' trials")
        for s in seqs:
            gs.extend(build_graphs(s, agreement=agree))
        sets[split] = gs
        typer.echo(f"{split}: {len(seqs)} trials ({', '.join(sorted({s.meta.environment for s in seqs}))}), "
                   f"{len(gs)} graphs, {gs.valid_share():.1%} valid nodes")
    info = {"dataset": str(dataset), "train_environments": sorted({x.split('_t')[0] for x in sets['train'].source}),
            "label_agreement_with_truth": agree.summary(),
            "command": f"ragnnarok train --dataset {dataset} --out {out} --epochs {epochs} --seed {seed} "
                       f"--graph-mode {graph_mode}"}
    summary = train_gnn(sets["train"], sets["val"], out, TrainConfig(epochs=epochs, seed=seed, graph_mode=graph_mode),
                        info)
    typer.echo(json.dumps(summary, indent=1))


AUTHORS_CHECKPOINTS = {
    "authors_final": "RaGNNarok_final_RaGNNarok_ds.pth",
    "authors_paper_era": "Sage_10fp_20fh_0_50_th_5mRng_0_2_res.pth",
}
DEFAULT_FIXTURES = Path("../shared/fixtures/authors_checkpoints")


def _authors_checkpoints(folder: Path) -> dict[str, Path]:
    return {k: folder / v for k, v in AUTHORS_CHECKPOINTS.items() if (folder / v).exists()}


def _dataset_matrix(name: str, dataset: Path, frontends: str, authors_checkpoints: Path, backends: list[dict],
                    out: Path, figures: bool = False):
    """A one-dataset matrix over a simulated dataset folder (val = seen, test = unseen)."""
    from bench.config import parse_matrix

    fes: list[dict] = [{"name": n} for n in frontends.split(",") if n]
    fes += [{"name": "ragnnarok", "label": f"ragnnarok[{label}]", "params": {"checkpoint": str(path)}}
            for label, path in _authors_checkpoints(authors_checkpoints).items()]
    return parse_matrix({"name": name, "results_dir": str(out), "figures": figures,
                         "datasets": [{"name": dataset.name, "kind": "native", "path": str(dataset)}],
                         "frontends": fes, "backends": backends}, f"ragnnarok {name}")


@app.command("eval-pointclouds")
def eval_pointclouds(
    dataset: Path = typer.Option(Path("data/quick"), help="Dataset folder (its 'val' trials are 'seen', "
                                                          "its 'test' trials 'unseen')."),
    out: Path = typer.Option(Path("results/table2_quick"), help="Output folder for table2.{md,csv,tex,json}."),
    frontends: str = typer.Option("naive,ragnnarok_velocity,ragnnarok_grid,ragnnarok,lidar",
                                  help="Comma-separated registered front ends (see `ragnnarok frontends`)."),
    authors_checkpoints: Path = typer.Option(DEFAULT_FIXTURES, help="Folder with the authors' checkpoints; "
                                             "each found adds a 'ragnnarok' row with it. Missing: skipped."),
    workers: Optional[int] = typer.Option(None, help="Parallel processes (default: all cores)."),
) -> None:
    """Point-cloud quality per front end, seen vs unseen environments (the paper's Table II).
    Runs through the benchmark runner (cached; the run's cells and report go to OUT/run/)."""
    from bench.report import pointcloud_records
    from ragnnarok.eval.table2 import aggregate, write_reports
    from ragnnarok.frontends.builtin import default_checkpoint_path

    cfg = _dataset_matrix("eval-pointclouds", dataset, frontends, authors_checkpoints, [], out)
    summary, runner = _run_matrix(cfg, "local", workers, None, run_name="run")
    table, per_seq = aggregate(pointcloud_records(runner.records, runner.cache), [f.label or f.name for f in cfg.frontends])
    cmd = f"ragnnarok eval-pointclouds --dataset {dataset} --out {out}"
    info_file = default_checkpoint_path().parent / "train_config.yaml"
    train_envs = "?"
    if info_file.exists():
        import yaml

        train_envs = ", ".join(yaml.safe_load(info_file.read_text()).get("train_environments", []))
    write_reports(table, per_seq, out, {"dataset": str(dataset), "command": cmd, "train_environments": train_envs})
    typer.echo((out / "table2.md").read_text())


@app.command("eval-gnn")
def eval_gnn(
    dataset: Path = typer.Option(Path("data/paper"), help="Dataset folder; its 'test' trials are used."),
    out: Path = typer.Option(Path("results/gnn_checkpoints"), help="Output folder."),
    authors_checkpoints: Path = typer.Option(DEFAULT_FIXTURES, help="Folder with the authors' checkpoints."),
) -> None:
    """Node-level precision/recall/F1 of our checkpoint and the authors' on the test environments,
    for both graph constructions, and how much the graph choice changes each one's decisions."""
    from ragnnarok.data.atomic import atomic_write_text
    from ragnnarok.eval.gnn_eval import evaluate_checkpoints
    from ragnnarok.frontends.builtin import default_checkpoint_path
    from ragnnarok.models.gnn_data import GraphSet, build_graphs
    from ragnnarok.sim.dataset import load_dataset

    graphs = GraphSet()
    for s in load_dataset(dataset, split="test"):
        graphs.extend(build_graphs(s))
    cks = {"ours_sim_env2": default_checkpoint_path(), **_authors_checkpoints(authors_checkpoints)}
    df = evaluate_checkpoints(cks, graphs)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "gnn_checkpoints.csv", df.to_csv(index=False))
    md = ["# GNN checkpoints on the simulated test environments (node level)", "",
          f"Command: `ragnnarok eval-gnn --dataset {dataset} --out {out}`. Targets: lidar-derived node labels "
          f"(a cell is valid if it holds a detection within 0.2 m of a lidar point); threshold 0.5; "
          f"{len(graphs)} graphs, {int(df['nodes'].iloc[0])} nodes.", "",
          "| checkpoint | graph | precision | recall | F1 | accuracy | kept | decisions flipped knn vs full |",
          "|---|---|---|---|---|---|---|---|"]
    for _, r in df.iterrows():
        md.append(f"| {r['checkpoint']} | {r['graph']} | {r['precision']:.3f} | {r['recall']:.3f} | {r['f1']:.3f} | "
                  f"{r['accuracy']:.3f} | {r['kept_share']:.1%} | {r['decision_flip_knn_vs_full']:.2%} |")
    atomic_write_text(out / "gnn_checkpoints.md", "\n".join(md) + "\n")
    typer.echo("\n".join(md))


def _run_matrix(cfg, executor: ExecutorKind | str, workers: Optional[int], address: Optional[str], progress: bool = True,
                run_name: Optional[str] = None):
    from bench.executors import make_executor
    from bench.runner import Runner

    runner = Runner(cfg, make_executor(executor, workers, address), run_name=run_name, progress=progress)
    summary = runner.run()
    typer.echo(summary.line())
    for s in summary.skipped:
        typer.echo(f"skipped: {s}")
    if summary.failed:
        typer.echo(f"{summary.failed} cells failed; errors in {summary.run_dir}/cells/*.json and report.md", err=True)
        raise typer.Exit(1)
    return summary, runner


@app.command("bench")
def bench_cmd(
    matrix: str = typer.Argument(..., help="A matrix YAML file, or a shipped matrix by name: 'quick' (CI and demo), "
                                           "'paper' (the paper's tables), 'real' (the real laser logs), "
                                           "'baselines' (RadCloud and RadarHD beside RaGNNarok)."),
    executor: ExecutorKind = typer.Option(ExecutorKind.LOCAL, help="'local' (processes on this machine) or 'ray' "
                                                                   "(a Ray cluster)."),
    workers: Optional[int] = typer.Option(None, help="Local: parallel processes (default: all cores); "
                                                     "ray: CPUs of a Ray instance started here."),
    address: Optional[str] = typer.Option(None, help="Ray: cluster address ('auto', 'host:6379', "
                                                     "'ray://host:10001'); default: start a local instance."),
    run_name: Optional[str] = typer.Option(None, help="Results go to <results_dir>/<run-name>/ (default: the matrix name)."),
    cache_dir: Optional[Path] = typer.Option(None, help="Override the matrix's cache folder."),
    results_dir: Optional[Path] = typer.Option(None, help="Override the matrix's results folder."),
    check: bool = typer.Option(False, "--check", help="Validate and expand the matrix, print it, run nothing."),
) -> None:
    """Run a benchmark matrix: datasets x front ends x back ends, cached and resumable; writes
    results/<run>/ (tidy CSV/Parquet per cell, Tables I-III in Markdown/CSV/LaTeX next to the
    paper's, figures, report.md). An unchanged rerun does no work; a killed run resumes."""
    from bench.config import ConfigError, dump_resolved, load_matrix

    try:
        cfg = load_matrix(matrix)
        over = {k: str(v) for k, v in (("cache_dir", cache_dir), ("results_dir", results_dir)) if v is not None}
        cfg = cfg.model_copy(update=over)
        if check:
            typer.echo(dump_resolved(cfg))
            return
    except ConfigError as e:
        typer.echo(str(e), err=True)
        raise typer.Exit(2)
    _run_matrix(cfg, executor, workers, address, run_name=run_name)


@app.command()
def reproduce(
    quick: bool = typer.Option(False, "--quick", help="The quick matrix (bench/quick.yaml; CI and demo; under a "
                                                      "minute on a 2-core machine after set-up)."),
    paper: bool = typer.Option(False, "--paper", help="The paper matrix (bench/paper.yaml; 57,641 frames; about "
                                                      "12 minutes on a 2-core machine, 35 s when cached)."),
    executor: ExecutorKind = typer.Option(ExecutorKind.LOCAL, help="'local' or 'ray'."),
    workers: Optional[int] = typer.Option(None, help="Parallel processes (default: all cores)."),
) -> None:
    """Reproduce the paper's tables end to end: simulate, load the shipped checkpoints, evaluate
    point clouds, localize, map, and write results/<quick|paper>/report.md (cached: a rerun
    is almost instant; a killed run resumes)."""
    if quick == paper:
        raise typer.BadParameter("pass exactly one of --quick or --paper")
    from bench.config import load_matrix

    _run_matrix(load_matrix("quick" if quick else "paper"), executor, workers, None)


@app.command("build-maps")
def build_maps(
    out: Path = typer.Option(Path("maps"), help="Folder for <env>.yaml + <env>.pgm (ROS map_server)."),
    seed: int = typer.Option(0, help="Base seed of the mapping trials."),
    force: bool = typer.Option(False, help="Rebuild maps that exist."),
) -> None:
    """Reference lidar maps per environment from a dedicated mapping trial (the paper's hector maps)."""
    from bench.maps import build_reference_maps

    for env, p in build_reference_maps(out, seed, force=force).items():
        typer.echo(f"{env}: {p}")


@app.command("eval-trajectories")
def eval_trajectories(
    dataset: Path = typer.Option(Path("data/quick"), help="Dataset folder ('val' = seen, 'test' = unseen)."),
    out: Path = typer.Option(Path("results/table3_quick"), help="Output folder."),
    frontends: str = typer.Option("naive,ragnnarok_velocity,ragnnarok_grid,ragnnarok,lidar",
                                  help="Comma-separated registered front ends."),
    icp: str = typer.Option("p2p", help="Comma-separated ICP engines for the EKF: p2p, kiss, open3d."),
    maps: Path = typer.Option(Path("maps"), help="Reference maps folder (built on demand)."),
    authors_checkpoints: Path = typer.Option(DEFAULT_FIXTURES, help="Adds a RaGNNarok row per authors' checkpoint."),
    workers: Optional[int] = typer.Option(None, help="Parallel processes (default: all cores)."),
) -> None:
    """EKF + ICP localization of every front end in the reference maps, plus dead reckoning:
    the paper's Table III, ATE histogram (Figure 5) and trajectory plot (Figure 4). Runs through
    the benchmark runner (cached; the run's cells and report go to OUT/run/)."""
    import numpy as np

    from bench.report import trajectory_records
    from bench.table3 import aggregate, write_reports, write_trajectories
    from ragnnarok.data import store

    backends = [{"kind": "ekf", "params": {"icp": {"engine": e}}} for e in icp.split(",") if e]
    backends.append({"kind": "dead_reckoning"})
    cfg = _dataset_matrix("eval-trajectories", dataset, frontends, authors_checkpoints, backends, out)
    cfg = cfg.model_copy(update={"maps_dir": str(maps)})
    summary, runner = _run_matrix(cfg, "local", workers, None, run_name="run")
    recs = trajectory_records(runner.records, runner.cache)
    table = aggregate(recs, [f.label or f.name for f in cfg.frontends])
    seqs = {r.sequence: store.load(next(x.path for x in runner.refs if x.name == r.sequence)) for r in recs}
    gt_of = {n: np.asarray(s.pose_gt) for n, s in seqs.items()}
    write_reports(table, recs, out, {"dataset": str(dataset),
                                     "command": f"ragnnarok eval-trajectories --dataset {dataset} --out {out} --icp {icp}"},
                  maps, gt_of)
    write_trajectories(recs, {n: np.asarray(s.t) for n, s in seqs.items()}, gt_of, out)
    typer.echo((out / "table3.md").read_text())


@app.command("eval-maps")
def eval_maps(
    dataset: Path = typer.Option(Path("data/quick"), help="Dataset folder."),
    sequence: Optional[str] = typer.Option(None, help="Trial name (default: the first test trial)."),
    out: Path = typer.Option(Path("results/maps_quick"), help="Output folder."),
    frontends: str = typer.Option("lidar,naive,ragnnarok", help="Comma-separated front ends."),
    maps: Path = typer.Option(Path("maps"), help="Reference maps folder."),
) -> None:
    """Maps from each front end's clouds (EKF poses and radar SLAM) vs the lidar reference (Figure 7)."""
    from bench.maps_eval import evaluate_maps
    from ragnnarok.data import store
    from ragnnarok.sim.dataset import load_dataset

    seq = store.load(dataset / f"{sequence}.rseq") if sequence else load_dataset(dataset, split="test")[0]
    evaluate_maps(seq, [f for f in frontends.split(",") if f], out, maps)
    typer.echo((out / "map_comparison.md").read_text())


@app.command()
def slam(
    log: Path = typer.Argument(..., help="A CARMEN log (scans, odometry, corrected poses as reference)."),
    out: Path = typer.Option(Path("results/real_lidar"), help="Output folder."),
    mode: str = typer.Option("isam2", help="'isam2' (incremental) or 'batch' (Levenberg-Marquardt)."),
    robust: str = typer.Option("huber", help="'huber', 'cauchy' or 'none'."),
    drift: bool = typer.Option(True, help="Add seeded odometry drift (2 % scale, 0.01 rad/m): the fixtures' "
                                          "ODOM lines are already corrected."),
    seed: int = typer.Option(0, help="Seed of the drift noise."),
) -> None:
    """GTSAM pose-graph SLAM on a CARMEN log with the lidar as the front end; ATE against the corrected poses."""
    import numpy as np

    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig, drifted_odometry
    from localizers.core.metrics import per_frame_errors, summarise
    from localizers.mapping.occupancy import MapperConfig, build_map
    from localizers.tools.map_server import save_map
    from localizers.tools.tum import write_tum
    from ragnnarok.data import carmen
    from ragnnarok.data.atomic import atomic_write_text
    from ragnnarok.geometry import compose, invert

    seq = carmen.read(log)
    odo = drifted_odometry(seq.odom_pose, np.random.default_rng(seed)) if drift else np.asarray(seq.odom_pose)
    odo_w = compose(np.broadcast_to(compose(seq.pose_gt[0], invert(odo[0])), odo.shape), odo)
    name = seq.meta.name
    out.mkdir(parents=True, exist_ok=True)
    res = PoseGraphSLAM(SLAMConfig(mode=mode, robust=robust)).run(seq, seq.lidar, odom_pose=odo,
                                                                   g2o_path=out / f"{name}_{mode}.g2o")
    s_odo = summarise(per_frame_errors(odo_w, seq.pose_gt))
    s_slam = summarise(per_frame_errors(res.poses, seq.pose_gt))
    write_tum(out / f"{name}_gt.tum", seq.t, seq.pose_gt)
    write_tum(out / f"{name}_odometry.tum", seq.t, odo_w)
    write_tum(out / f"{name}_slam_{mode}.tum", seq.t, res.poses)
    scans = [seq.lidar[i] for i in range(seq.n_frames)]
    ref = build_map(seq.pose_gt, scans, MapperConfig(resolution=0.05))
    est = build_map(res.poses, scans, MapperConfig(resolution=0.05), template=ref)
    save_map(est, out / f"{name}_slam_{mode}.yaml")
    from localizers.mapping.occupancy import compare_maps

    cmp = compare_maps(est, ref)
    report = {"log": str(log), "frames": seq.n_frames, "drift": drift, "seed": seed, "odometry": s_odo.to_dict(),
              "slam": s_slam.to_dict(), "diagnostics": res.diagnostics, "map_vs_reference": cmp,
              "ate_reduction_factor": s_odo.ate_tr_mean / s_slam.ate_tr_mean}
    atomic_write_text(out / f"{name}_slam_{mode}.json", json.dumps(report, indent=1))
    typer.echo(f"{name}: odometry ATE {s_odo.ate_tr_mean:.3f} m -> SLAM ({mode}) {s_slam.ate_tr_mean:.3f} m "
               f"(x{report['ate_reduction_factor']:.1f}); {res.diagnostics}; map vs reference {cmp}")


@app.command("localize-log")
def localize_log(
    log: Path = typer.Argument(..., help="A CARMEN log."),
    out: Path = typer.Option(Path("results/real_lidar"), help="Output folder."),
    icp: str = typer.Option("p2p", help="ICP engine: p2p, kiss, open3d."),
    nn: str = typer.Option("kdtree", help="p2p nearest neighbours: 'grid' (precomputed field) or 'kdtree'."),
    drift: bool = typer.Option(True, help="Predict with drifted odometry (see `slam`)."),
    seed: int = typer.Option(0, help="Seed of the drift noise."),
) -> None:
    """EKF localization on a CARMEN log in a map built from its corrected poses (lidar front end)."""
    import numpy as np

    from localizers.backends import EKFConfig, EKFLocalizer
    from localizers.backends.slam import drifted_odometry
    from localizers.core.metrics import per_frame_errors, summarise
    from localizers.icp import ICPConfig
    from localizers.mapping.occupancy import MapperConfig, build_map
    from localizers.tools.tum import write_tum
    from ragnnarok.data import carmen
    from ragnnarok.data.atomic import atomic_write_text
    from ragnnarok.data.sequence import Sequence
    from ragnnarok.geometry import compose, invert

    seq = carmen.read(log)
    odo = drifted_odometry(seq.odom_pose, np.random.default_rng(seed)) if drift else np.asarray(seq.odom_pose)
    inc = compose(invert(odo[:-1]), odo[1:])
    dt = np.diff(seq.t)
    v = np.r_[0.0, np.hypot(inc[:, 0], inc[:, 1]) * np.sign(inc[:, 0] + 1e-12) / dt]
    w = np.r_[0.0, inc[:, 2] / dt]
    s2 = Sequence(seq.meta, seq.t, np.column_stack([v, w]), seq.imu, seq.lidar, {}, seq.pose_gt, None, odo)
    m = build_map(seq.pose_gt, [seq.lidar[i] for i in range(seq.n_frames)], MapperConfig(resolution=0.05))
    # one scan every ~3 s: motion-proportional process noise and more ICP iterations than at 20 Hz
    cfg = EKFConfig(icp=ICPConfig(engine=icp, max_correspondence_m=0.5, trim_ratio=0.8, min_pairs=20, max_iterations=20, nn=nn),
                    yaw_rate_source="wheel", q_motion=(0.2, 0.2), r_sigma=(0.1, 0.1, 0.05),
                    motion_model="odometry_increment")
    res = EKFLocalizer(cfg, m.occupied_points()).run(s2, seq.lidar)
    s = summarise(per_frame_errors(res.poses, seq.pose_gt))
    out.mkdir(parents=True, exist_ok=True)
    write_tum(out / f"{seq.meta.name}_ekf_{icp}.tum", seq.t, res.poses)
    atomic_write_text(out / f"{seq.meta.name}_ekf_{icp}.json",
                      json.dumps({"log": str(log), "icp": icp, "drift": drift, "summary": s.to_dict(),
                                  "diagnostics": res.diagnostics}, indent=1))
    typer.echo(f"{seq.meta.name}: EKF[{icp}] ATE {s.ate_tr_mean:.3f} m (p90 {s.ate_tr_p90:.3f}), "
               f"heading {s.ate_hd_mean_deg:.2f} deg; {res.diagnostics}")


@app.command("bench-latency")
def bench_latency(out: Path = typer.Option(Path("results/table1_latency.md"), help="Markdown output.")) -> None:
    """Per-frame inference time of RaGNNarok and RadCloud (the paper's Table I), one and all threads."""
    from bench.latency import measure, report
    from ragnnarok.data.atomic import atomic_write_text

    text = report(measure())
    atomic_write_text(out, text + "\n")
    typer.echo(text)


@app.command("frontends")
def frontends_cmd() -> None:
    """List registered front ends (built-in and from installed packages' entry points)."""
    from ragnnarok.frontends.registry import available_frontends

    for name, spec in available_frontends().items():
        typer.echo(f"{name:<22} {spec.source:<28} {spec.cls.__module__}.{spec.cls.__name__}")


@app.callback()
def _main(verbose: bool = typer.Option(False, "--verbose", "-v", help="Log at INFO level.")) -> None:
    logging.basicConfig(level=logging.INFO if verbose else logging.WARNING, format="%(levelname)s %(name)s: %(message)s")


if __name__ == "__main__":
    app()
