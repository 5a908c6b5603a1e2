"""Data commands: simulate, stats, plot, convert, import-map, info."""

from __future__ import annotations

import json
from enum import Enum
from pathlib import Path
from typing import Optional

import typer

from bench.cli import app
from bench.cli._paths import wd


class OutputFormat(str, Enum):
    NATIVE = "native"
    CPSL = "cpsl"


class WallMaterial(str, Enum):
    CONCRETE = "concrete"
    PLASTERBOARD = "plasterboard"
    GLASS = "glass"
    METAL = "metal"
    WOOD = "wood"


@app.command()
def simulate(
    preset: str = typer.Option("quick", help="Simulation preset: 'quick' (4 short trials, CI/demo) or 'paper' "
                                             "(33 trials, 57,641 frames)."),
    out: Path = typer.Option(wd("data"), help="Parent folder; the dataset goes to OUT/<preset>/."),
    seed: int = typer.Option(0, help="Base seed; each trial's seed derives from it, the environment and trial."),
    workers: Optional[int] = typer.Option(None, min=1, help="Parallel processes (default: all cores)."),
    env: Optional[list[str]] = typer.Option(None, "--env", help="Simulate in these floor plans instead of a preset: "
                                            "environment YAML files, globs or built-in names (repeatable); the "
                                            "preset's realism settings apply."),
    trials: int = typer.Option(1, min=1, max=1000, help="With --env: trials per floor plan."),
    frames: int = typer.Option(600, min=20, max=10_000_000, help="With --env: frames per trial (20 Hz)."),
    name: str = typer.Option("custom", help="With --env: the dataset's folder name under OUT."),
) -> None:
    """Simulate a preset into OUT/<preset>/, or trials in your own floor plans (--env) into OUT/<name>/
    (resumable), and print the statistics."""
    from ragnnarok.data.atomic import atomic_write_text
    from ragnnarok.sim.builtin import PRESETS, make_preset
    from ragnnarok.sim.dataset import (dataset_stats, format_stats, generate, load_dataset, resolve_environments,
                                       simulate_environments)

    if env:
        from ragnnarok.config import check_name

        files = resolve_environments(list(env))
        from ragnnarok.sim.builtin import load_environment
        from ragnnarok.sim.reachability import reachability_warnings

        for f in files.values():
            for w in reachability_warnings(load_environment(f), str(f)):
                typer.echo(f"warning: {w}", err=True)
        root = out / check_name(name, "--name")
        typer.echo(f"{name}: {len(files)} floor plans x {trials} trials x {frames} frames\n-> {root}")
        summary = simulate_environments(name, files, trials, frames, root, seed, workers=workers)
        stats = dataset_stats(load_dataset(root))
        atomic_write_text(root / "stats.json", json.dumps(stats, indent=1))
        typer.echo(format_stats(stats))
        typer.echo(f"simulated {summary['simulated']} trials, {summary['skipped']} already complete")
        return
    if preset not in PRESETS:
        raise typer.BadParameter(f"{preset!r} is not a preset; allowed: {list(PRESETS)}", param_hint="--preset")
    p = make_preset(preset, seed)
    root = out / preset
    typer.echo(f"{p.description}\n-> {root}")
    summary = generate(p, root, workers)
    stats = dataset_stats(load_dataset(root))
    atomic_write_text(root / "stats.json", json.dumps(stats, indent=1))
    typer.echo(format_stats(stats))
    sim_frames = sum(s.n_frames for s in p.trials if f"{s.environment}_t{s.trial:02d}" in summary["timings"])
    msg = f"simulated {summary['simulated']} trials, {summary['skipped']} already complete"
    if summary["simulated"]:
        msg += f"; {sim_frames / summary['wall_s']:.0f} frames/s with {summary['workers']} workers"
    typer.echo(msg)


@app.command()
def stats(dataset: Path = typer.Argument(..., help="A dataset folder written by `ragnnarok simulate`, or any "
                                                    "readable recording (a .rseq folder, a ROS bag, a CARMEN log, ...)."),
          calibration: Optional[Path] = typer.Option(None, help="Radar extrinsics YAML for ROS bags."),
          out: Optional[Path] = typer.Option(None, help="Also write the statistics as JSON (per environment and "
                                                        "overall) to this file.")) -> None:
    """Print radar statistics of a dataset or a recording (detections per frame; the invalid and
    multipath shares where the detections carry truth labels)."""
    from ragnnarok.data.atomic import atomic_write_text
    from ragnnarok.data.loaders import load_any
    from ragnnarok.sim.dataset import dataset_stats, format_stats, load_dataset

    seqs = load_dataset(dataset) if (dataset / "dataset.json").exists() else [load_any(dataset, calibration=calibration)]
    st = dataset_stats(seqs)
    if out is not None:
        atomic_write_text(out, json.dumps({"dataset": str(dataset), "command": f"ragnnarok stats {dataset} --out {out}",
                                           "environments": st["environments"], "overall": st["overall"]}, indent=1))
    typer.echo(format_stats(st))


@app.command()
def plot(
    source: Path = typer.Argument(..., help="Any readable sequence source (a native .rseq folder, a trial in the "
                                            "authors' layout, a CARMEN log, a ROS bag)."),
    frame: int = typer.Option(0, min=0, help="Frame index (0 to frames - 1)."),
    out: Path = typer.Option(Path("frame.png"), help="Output PNG."),
    calibration: Optional[Path] = typer.Option(None, help="Radar extrinsics YAML for ROS bags."),
) -> None:
    """Draw one frame as a PNG: walls, lidar, radar detections coloured by truth label, robot, people."""
    from ragnnarok.data.loaders import load_any
    from ragnnarok.plot import plot_frame
    from ragnnarok.sim.builtin import BUILTIN, load_environment
    from ragnnarok.sim.simulator import realise_layout

    seq = load_any(source, calibration=calibration)
    if frame >= seq.n_frames:
        raise typer.BadParameter(f"{frame} is out of range: {source} has {seq.n_frames} frames (0 to "
                                 f"{seq.n_frames - 1})", param_hint="--frame")
    segs = None
    if seq.meta.source == "simulator" and seq.meta.environment in BUILTIN and seq.meta.seed is not None:
        segs = realise_layout(load_environment(seq.meta.environment), seq.meta.seed).seg
    typer.echo(str(plot_frame(seq, frame, out, segs)))


@app.command()
def convert(
    src: Path = typer.Argument(..., help="Input: a native .rseq folder, a trial folder in the authors' layout, "
                                         "a CARMEN log (.log/.log.gz) or a ROS bag."),
    dst: Path = typer.Argument(..., help="Output folder (native: must end in .rseq)."),
    to: OutputFormat = typer.Option(OutputFormat.NATIVE, help="Output format: 'native' (.rseq) or 'cpsl' "
                                                              "(the authors' layout)."),
    calibration: Optional[Path] = typer.Option(None, help="Radar extrinsics YAML for ROS bags."),
    repair: Optional[bool] = typer.Option(None, "--repair/--no-repair", help="Drop frames with NaN/inf or "
                                          "non-increasing time (each drop logged) instead of failing (default: the "
                                          "reader's own; refused with the reason by readers that cannot repair)."),
) -> None:
    """Convert between the native store, the authors' per-frame layout, CARMEN logs and ROS bags."""
    from ragnnarok.data import cpsl, store
    from ragnnarok.data.loaders import load_any

    if to == OutputFormat.NATIVE and dst.suffix != store.SUFFIX:
        raise typer.BadParameter(f"{dst}: a native sequence folder is named <name>{store.SUFFIX}; "
                                 f"give e.g. {dst.with_name(dst.name + store.SUFFIX)}", param_hint="DST")
    seq = load_any(src, calibration=calibration, repair=repair)
    typer.echo(str(store.save(seq, dst) if to == OutputFormat.NATIVE else cpsl.write(seq, dst)))


@app.command("import-map")
def import_map(
    map_yaml: Path = typer.Argument(..., help="ROS map_server YAML (with its PGM/PNG image)."),
    out: Path = typer.Argument(..., help="Output environment YAML."),
    material: WallMaterial = typer.Option(WallMaterial.CONCRETE, help="Wall material for every occupied boundary."),
    allow_outside: bool = typer.Option(False, help="Read an `image:` that resolves outside the YAML's folder."),
) -> None:
    """Turn a ROS map_server map into a simulator environment YAML."""
    from ragnnarok.sim.environment import Material, from_map_server

    env = from_map_server(map_yaml, Material[material.value.upper()], allow_outside=allow_outside)
    env.save(out)
    typer.echo(f"{out}: {sum(len(p) - 1 for _, p in env.walls)} wall segments")


@app.command()
def info(path: Path = typer.Argument(..., help="Any readable sequence source (see `convert`)."),
         calibration: Optional[Path] = typer.Option(None, help="Radar extrinsics YAML for ROS bags.")) -> None:
    """Print a sequence's metadata, frame count and per-stream sizes."""
    from ragnnarok.data.loaders import describe

    typer.echo(json.dumps(describe(path, calibration), indent=1, default=str))


class PlanStyle(str, Enum):
    """A floor plan style of :mod:`ragnnarok.sim.floorplan`."""

    OFFICES = "offices"
    ROOMS = "rooms"
    HALL = "hall"
    WAREHOUSE = "warehouse"


@app.command("generate-plans")
def generate_plans_cmd(
    n: int = typer.Option(30, min=1, max=10_000, help="How many floor plans."),
    seed: int = typer.Option(0, min=0, help="Base seed: plan i comes from the seed sequence (seed, i)."),
    out: Path = typer.Option(Path("plans"), help="Folder for <prefix>_<i>.yaml (+ .png and index.csv)."),
    prefix: str = typer.Option("plan", help="Name prefix of the plans."),
    figures: bool = typer.Option(True, help="Also draw each plan as a PNG."),
    force: bool = typer.Option(False, help="Replace the plans already in --out (the files its index.csv lists)."),
    style: Optional[PlanStyle] = typer.Option(None, help="Only this style (default: offices, rooms and halls "
                                              "in the generator's shares; warehouses only when named)."),
) -> None:
    """Generate seeded procedural floor plans (offices, rooms, halls, warehouses) in the simulator's format: files
    you can open, plot, edit and simulate (`simulate --env`, a matrix's `kind: simulate`)."""
    import pandas as pd

    from ragnnarok.config import check_name
    from ragnnarok.data.atomic import atomic_write_text
    from ragnnarok.plot import plot_environment
    from ragnnarok.sim.floorplan import generate_plans, plan_stats

    check_name(prefix, "--prefix")
    if out.exists() and not out.is_dir():
        raise typer.BadParameter(f"{out} is a file; give a folder", param_hint="--out")
    old = sorted(out.glob("*.yaml")) + ([out / "index.csv"] if (out / "index.csv").exists() else [])
    if old and not force:  # an edited plan would be overwritten, a stale one left beside a wrong index.csv
        raise typer.BadParameter(f"{out} already holds {len(old)} plan file(s) (e.g. {old[0].name}); choose an "
                                 "empty folder or pass --force to replace them", param_hint="--out")
    if old:
        listed = set(pd.read_csv(out / "index.csv")["name"].astype(str)) if (out / "index.csv").exists() else set()
        for p in out.iterdir():
            if p.suffix in (".yaml", ".png") and (p.stem in listed or p.stem.startswith(f"{prefix}_")):
                p.unlink()
        (out / "index.csv").unlink(missing_ok=True)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    from ragnnarok.sim.floorplan import FloorPlanConfig

    cfg = FloorPlanConfig(styles=(style.value,), style_shares=(1.0,)) if style is not None else None
    for env in generate_plans(n, seed, prefix, cfg):
        env.save(out / f"{env.name}.yaml")
        if figures:
            plot_environment(env, out / f"{env.name}.png", title=f"{env.name}: {env.description}")
        rows.append({"name": env.name, "description": env.description, **plan_stats(env)})
    atomic_write_text(out / "index.csv", pd.DataFrame(rows).round(2).to_csv(index=False))
    typer.echo(f"{n} floor plans in {out} (index.csv lists their sizes and materials)")
