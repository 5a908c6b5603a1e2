"""Model commands: train, eval-gnn, bench-latency, frontends, backends."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from bench.cli import app
from bench.cli._paths import wd
from bench.workflows.evaluate import DEFAULT_AUTHORS_FOLDER as DEFAULT_FIXTURES
from bench.workflows.evaluate import authors_checkpoints as _authors_checkpoints


@app.command()
def train(
    dataset: Path = typer.Option(wd("data/paper"), help="Dataset folder from `ragnnarok simulate` (uses its "
                                                          "'train' and 'val' splits: environment 2 only)."),
    out: Path = typer.Option(..., help="Output folder: model.pth (best validation loss), training_log.csv, "
                                      "train_config.yaml, summary.json."),
    model: str = typer.Option("gnn", help="'gnn' (RaGNNarok), 'radcloud' or 'radarhd' (the baselines, within "
                                          "a CPU wall-time budget: see --budget-s), or 'radarhd_real' (RadarHD "
                                          "fine-tuned from the simulator checkpoint on the RadarHD authors' real "
                                          "training archives in --dataset; the last archive validates)."),
    budget_s: float = typer.Option(3600.0, help="radcloud/radarhd: training wall-time budget in seconds (summed over "
                                                "resumed runs)."),
    min_train_s: float = typer.Option(0.0, min=0, help="radcloud/radarhd: no plateau stop before this much training "
                                                       "(s, summed over resumed runs)."),
    stride: int = typer.Option(4, min=1, help="radcloud/radarhd: use every n-th frame of the trials (radarhd: 20 "
                                              "is a sensible choice)."),
    epochs: int = typer.Option(50, min=1, help="Epochs at most (GNN: the authors' later code trains 50; the "
                                               "baselines stop earlier at a validation plateau)."),
    seed: int = typer.Option(0, help="Seed for shuffling, augmentation and initialisation."),
    graph_mode: str = typer.Option("knn", help="'knn' (nearest 32 within 10 m) or 'full' radius graph."),
    resume: bool = typer.Option(False, help="radcloud/radarhd: continue from OUT/train_state.pt (a killed run resumes "
                                            "after its last finished epoch)."),
    cache_dir: Path = typer.Option(wd("cache"), help="radarhd: where rendered input frames are cached."),
) -> None:
    """Train a model on the training environment's train split, validating on its val split."""
    from ragnnarok.models.gnn_data import GraphSet, LabelAgreement, build_graphs
    from ragnnarok.models.train_gnn import TrainConfig, train as train_gnn
    from ragnnarok.sim.dataset import load_dataset

    if model in ("radcloud", "radarhd"):
        from ragnnarok.data.atomic import atomic_write_text

        cmd = (f"ragnnarok train --model {model} --dataset {dataset} --out {out} --epochs {epochs} "
               f"--budget-s {budget_s:g} --stride {stride} --seed {seed}"
               + (f" --min-train-s {min_train_s:g}" if min_train_s else ""))
        resumed = resume and (out / "train_state.pt").exists()
        tr, va = load_dataset(dataset, split="train"), load_dataset(dataset, split="val")
        if model == "radcloud":
            from ragnnarok.models.train_radcloud import RadCloudTrainConfig, train as train_rc

            summary = train_rc(tr, va, out, RadCloudTrainConfig(epochs=epochs, seed=seed, budget_s=budget_s, min_train_s=min_train_s,
                                                                stride=stride), resume=resume)
        else:
            from ragnnarok.models.train_radarhd import RadarHDTrainConfig, train as train_hd

            summary = train_hd(tr, va, out, RadarHDTrainConfig(epochs=epochs, seed=seed, budget_s=budget_s, min_train_s=min_train_s,
                                                               stride=stride), resume=resume, cache_dir=cache_dir)
        summary["command"] = cmd + (" (resumed with --resume)" if resumed else "")
        summary["dataset"] = str(dataset)
        atomic_write_text(out / "summary.json", json.dumps(summary, indent=1))
        typer.echo(json.dumps(summary, indent=1))
        return
    if model == "radarhd_real":  # the RadarHD authors' real archives: DATASET is their folder
        from ragnnarok.data.atomic import atomic_write_text
        from ragnnarok.frontends.baselines import default_radarhd_checkpoint
        from ragnnarok.models.train_radarhd import RadarHDTrainConfig, train_real

        archives = sorted(Path(dataset).glob("train_*.tar.gz"))
        if len(archives) < 2:
            raise typer.BadParameter(f"{dataset} holds {len(archives)} train_<traj>.tar.gz archives; need 2 or more "
                                     "(the last one validates)")
        summary = train_real(archives[:-1], archives[-1:], out,
                             RadarHDTrainConfig(epochs=epochs, seed=seed, budget_s=budget_s, min_train_s=min_train_s,
                                                stride=stride, min_epochs=1), init=default_radarhd_checkpoint(),
                             resume=resume)
        summary["command"] = (f"ragnnarok train --model radarhd_real --dataset {dataset} --out {out} --epochs {epochs} "
                              f"--budget-s {budget_s:g} --stride {stride} --seed {seed}")
        atomic_write_text(out / "summary.json", json.dumps(summary, indent=1))
        typer.echo(json.dumps(summary, indent=1))
        return
    if model != "gnn":
        raise typer.BadParameter(f"--model {model!r} is not available; allowed: 'gnn', 'radcloud', 'radarhd', "
                                 "'radarhd_real'")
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


@app.command("eval-gnn")
def eval_gnn(
    dataset: Path = typer.Option(wd("data/paper"), help="Dataset folder; its 'test' trials are used."),
    out: Path = typer.Option(wd("results/gnn_checkpoints"), help="Output folder."),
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


@app.command("bench-latency")
def bench_latency(out: Path = typer.Option(wd("results/table1_latency.md"), help="Markdown output.")) -> None:
    """Per-frame inference time of RaGNNarok and RadCloud (the paper's Table I), one and all threads."""
    from bench.run.latency import measure
    from bench.report.table1 import report
    from ragnnarok.data.atomic import atomic_write_text

    text = report(measure())
    atomic_write_text(out, text + "\n")
    typer.echo(text)


@app.command("frontends")
def frontends_cmd() -> None:
    """List registered front ends (built-in and from installed packages' entry points)."""
    from ragnnarok.frontends.discovery import available_frontends

    for name, spec in available_frontends().items():
        typer.echo(f"{name:<22} {spec.source:<28} {spec.cls.__module__}.{spec.cls.__name__}")




@app.command("metrics")
def metrics_cmd() -> None:
    """List registered metrics (built-in and from installed packages' entry points): kind, whether
    each needs ground truth, what it measures."""
    from ragnnarok.metrics import available_metrics

    for name, spec in available_metrics().items():
        typer.echo(f"{name:<14} {spec.kind.value:<11} {'needs truth' if spec.needs_truth else 'label-free':<12} "
                   f"{spec.source:<28} {spec.description}")


@app.command("backends")
def backends_cmd() -> None:
    """List registered back ends (built-in and from installed packages' entry points) and what each needs."""
    from localizers.backends.discovery import available_backends

    for name, spec in available_backends().items():
        needs = [k for k in ("needs_clouds", "needs_map") if getattr(spec, k)]
        yields = [k for k in ("trajectory", "builds_map", "localizer") if getattr(spec, k)]
        typer.echo(f"{name:<16} {spec.source:<28} {spec.cls.__module__}.{spec.cls.__name__}  "
                   f"needs: {','.join(needs) or '-'}; yields: {','.join(yields) or '-'}")
