"""The ``ragnnarok`` command line (typer). Subcommands only parse arguments and call the library."""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Optional

import typer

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


@app.callback()
def _main(verbose: bool = typer.Option(False, "--verbose", "-v", help="Log at INFO level.")) -> None:
    logging.basicConfig(level=logging.INFO if verbose else logging.WARNING, format="%(levelname)s %(name)s: %(message)s")


if __name__ == "__main__":
    app()
