"""Generate a preset's trials into a dataset folder (parallel, resumable) and summarise it.

A dataset folder holds one native sequence per trial (``<env>_tNN.rseq``) and a
``dataset.json`` index (preset, seed, trials with their split). Each trial is written
atomically; rerunning skips trials already complete with the same seed, frame count
and generator version, so a killed run resumes where it stopped.
"""

from __future__ import annotations

import json
import sys
import os
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from ragnnarok.data import store
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.data.errors import DataError
from ragnnarok.data.sequence import DetectionLabel, Sequence
from ragnnarok.sim.builtin import Preset, load_environment
from ragnnarok.sim.simulator import SimConfig, TrialSpec, generator_version, simulate_trial


def trial_name(spec: TrialSpec) -> str:
    return f"{spec.environment}_t{spec.trial:02d}"


def _is_complete(path: Path, spec: TrialSpec) -> bool:
    if not store.is_sequence_dir(path):
        return False
    try:
        meta = json.loads((path / "meta.json").read_text())
    except (OSError, json.JSONDecodeError):
        return False
    m = meta.get("meta", {})
    return (meta.get("n_frames") == spec.n_frames and m.get("seed") == spec.seed
            and m.get("generator_version") == generator_version())


def _run_one(spec: TrialSpec, out: str, env_file: str | None = None) -> tuple[str, dict[str, float], float]:
    timing: dict[str, float] = {}
    t0 = time.perf_counter()
    env = load_environment(env_file or spec.environment)
    try:
        seq = simulate_trial(env, spec, SimConfig(), timing)
    except ValueError as exc:  # numpy's message for a plan with no room for the robot ("argmax of an empty sequence")
        from ragnnarok.sim.reachability import reachability_warnings

        why = reachability_warnings(env, str(env_file or spec.environment))
        if why and "cannot be placed" in why[0]:
            raise DataError(why[0].split(": ", 1)[1], source=env_file or spec.environment) from exc
        raise
    store.save(seq, Path(out) / trial_name(spec))
    return trial_name(spec), timing, time.perf_counter() - t0


def generate(preset: Preset, out: str | Path, workers: int | None = None, progress: bool = True,
             env_files: dict[str, str] | None = None) -> dict[str, Any]:
    """Simulate every trial of ``preset`` into ``out``; returns a summary with timings. ``env_files``
    maps a trial's environment name to its floor-plan file (built-in names need none)."""
    env_files = env_files or {}
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    todo = [s for s in preset.trials if not _is_complete(out / f"{trial_name(s)}{store.SUFFIX}", s)]
    workers = workers or min(len(todo), os.cpu_count() or 1) or 1
    timings: dict[str, dict[str, float]] = {}
    t0 = time.perf_counter()
    bar = tqdm(total=sum(s.n_frames for s in todo), unit="frame", desc=f"simulate {preset.name}",
               disable=not progress or not sys.stderr.isatty())  # a log gets the summary line, not a bar
    if todo:
        if workers == 1:
            for s in todo:
                name, tm, _ = _run_one(s, str(out), env_files.get(s.environment))
                timings[name] = tm
                bar.update(s.n_frames)
        else:
            with ProcessPoolExecutor(workers) as ex:
                futs = {ex.submit(_run_one, s, str(out), env_files.get(s.environment)): s for s in todo}
                for f in as_completed(futs):
                    name, tm, _ = f.result()
                    timings[name] = tm
                    bar.update(futs[f].n_frames)
    bar.close()
    index = {"preset": preset.name, "description": preset.description, "generator_version": generator_version(),
             "trials": [dict(asdict(s), name=trial_name(s)) for s in preset.trials],
             "sim_config": SimConfig().to_dict()}
    if env_files:
        index["environment_files"] = {k: {"path": str(v), "sha256": environment_digest(v)} for k, v in env_files.items()}
    atomic_write_text(out / "dataset.json", json.dumps(index, indent=1, default=str))
    return {"simulated": len(todo), "skipped": len(preset.trials) - len(todo), "wall_s": time.perf_counter() - t0,
            "workers": workers, "timings": timings}


def environment_digest(path: str | Path) -> str:
    """SHA-256 of a floor-plan file's bytes: an edited plan is simulated again."""
    import hashlib

    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def resolve_environments(entries: list[str]) -> dict[str, str]:
    """``{environment name: floor-plan file}`` for built-in names and YAML files or globs (sorted);
    a pattern that matches nothing, a file that is no floor plan, or two plans of one name are a
    :class:`DataError` naming the entry."""
    import glob

    from ragnnarok.sim.builtin import BUILTIN, builtin_path
    from ragnnarok.sim.environment import Environment

    out: dict[str, str] = {}
    for e in entries:
        files = [str(builtin_path(e))] if e in BUILTIN else sorted(glob.glob(e))
        if not files:
            raise DataError("no floor-plan file matches", source=e)
        for f in files:
            name = e if e in BUILTIN else Environment.load(f).name
            if e not in BUILTIN and name in BUILTIN:
                raise DataError(f"the floor plan is named {name!r}, a built-in environment's name; rename it (its "
                                "'name:' key) so its data and map do not take the built-in's place", source=f)
            if name in out and out[name] != f:
                raise DataError(f"two floor plans are named {name!r} ({out[name]} and {f})", source=e)
            out[name] = f
    return out


def simulate_environments(name: str, env_files: dict[str, str], trials: int, frames: int, out: str | Path,
                          seed: int = 0, people: int = 2, split: str = "test", workers: int | None = None,
                          progress: bool = True) -> dict[str, Any]:
    """Simulate ``trials`` trials of ``frames`` frames in each floor plan into ``out`` (resumable), with
    the paper preset's realism (the default :class:`SimConfig`). Trial ``i`` of plan ``e`` is seeded
    by ``trial_seed(seed, e, i)``; a plan whose file changed since its trials were simulated is
    simulated again."""
    import shutil

    from ragnnarok.sim.builtin import BUILTIN
    from ragnnarok.sim.simulator import trial_seed

    out = Path(out)
    index_file = out / "dataset.json"
    old = json.loads(index_file.read_text()).get("environment_files", {}) if index_file.exists() else {}
    for env, info in old.items():  # an edited plan: its trials are stale
        if env in env_files and info.get("sha256") != environment_digest(env_files[env]):
            for p in out.glob(f"{env}_t*{store.SUFFIX}"):
                shutil.rmtree(p, ignore_errors=True)
    specs = tuple(TrialSpec(env, i, frames, trial_seed(seed, env, i), people, split)
                  for env in env_files for i in range(trials))
    preset = Preset(name, specs, f"{name}: {len(env_files)} floor plans x {trials} trials x {frames} frames")
    files = {k: v for k, v in env_files.items() if k not in BUILTIN}
    return generate(preset, out, workers, progress, env_files=files or None)


def load_dataset(root: str | Path, split: str | None = None, environment: str | None = None) -> list[Sequence]:
    """Open a dataset folder's sequences, optionally filtered by split or environment."""
    root = Path(root)
    index_file = root / "dataset.json"
    if not index_file.exists():
        raise DataError("not a dataset folder (missing dataset.json); run `ragnnarok simulate` first", source=root)
    index = json.loads(index_file.read_text())
    seqs = []
    for t in index["trials"]:
        if split is not None and t["split"] != split:
            continue
        if environment is not None and t["environment"] != environment:
            continue
        seqs.append(store.load(root / f"{t['name']}{store.SUFFIX}"))
    return seqs


def sequence_stats(seq: Sequence) -> dict[str, Any]:
    """Per-sequence radar statistics (counts per frame of both radars combined)."""
    n = sum(r.detections.counts() for r in seq.radars.values())
    labels = [r.labels for r in seq.radars.values() if r.labels is not None]
    lab = np.concatenate(labels) if labels else np.zeros(0, np.int8)
    total = max(len(lab), 1)
    share = {l.name.lower(): float((lab == l).sum() / total) for l in DetectionLabel if l >= 0}
    bnc = np.concatenate([r.bounces for r in seq.radars.values() if r.bounces is not None]) if labels else np.zeros(0)
    mp = lab == DetectionLabel.MULTIPATH
    return {
        "name": seq.meta.name, "environment": seq.meta.environment, "split": seq.meta.extra.get("split"),
        "labelled": bool((lab >= 0).any()), "ground_truth": seq.pose_gt is not None,
        "frames": seq.n_frames, "duration_s": float(seq.t[-1] - seq.t[0]) if seq.n_frames else 0.0,
        "distance_m": seq.path_length_m() if seq.pose_gt is not None else float("nan"),
        "detections_per_frame": float(np.mean(n)) if len(n) else 0.0,
        "detections_min": int(np.min(n)) if len(n) else 0, "detections_max": int(np.max(n)) if len(n) else 0,
        "invalid_share": share.get("multipath", 0.0) + share.get("clutter", 0.0),
        "multipath_share": share.get("multipath", 0.0), "clutter_share": share.get("clutter", 0.0),
        "dynamic_share": share.get("valid_dynamic", 0.0), "static_valid_share": share.get("valid_static", 0.0),
        "multipath_bounce2_share": float((bnc[mp] == 2).mean()) if mp.any() else 0.0,
        "lidar_points_per_frame": float(seq.lidar.counts().mean()) if seq.n_frames else 0.0,
    }


def dataset_stats(seqs: list[Sequence]) -> dict[str, Any]:
    """Per-sequence rows plus frame-weighted aggregates per environment and overall."""
    rows = [sequence_stats(s) for s in seqs]

    def agg(rs: list[dict[str, Any]]) -> dict[str, Any]:
        f = np.array([r["frames"] for r in rs], float)
        w = f / max(f.sum(), 1)
        keys = ["detections_per_frame", "invalid_share", "multipath_share", "clutter_share", "dynamic_share",
                "static_valid_share", "lidar_points_per_frame"]
        out = {k: float(sum(wi * r[k] for wi, r in zip(w, rs))) for k in keys}
        out.update(trials=len(rs), frames=int(f.sum()), distance_km=sum(r["distance_m"] for r in rs) / 1000,
                   duration_h=sum(r["duration_s"] for r in rs) / 3600,
                   labelled=all(r.get("labelled", True) for r in rs))
        return out

    envs = sorted({r["environment"] for r in rows})
    return {"sequences": rows, "environments": {e: agg([r for r in rows if r["environment"] == e]) for e in envs},
            "overall": agg(rows) if rows else {}}


def format_stats(stats: dict[str, Any]) -> str:
    """A plain-text table of :func:`dataset_stats` (per environment, then overall)."""
    head = f"{'environment':<16}{'trials':>7}{'frames':>8}{'km':>7}{'det/frm':>9}{'invalid':>9}" \
           f"{'multip.':>9}{'clutter':>9}{'dynamic':>9}{'lidar/frm':>10}"
    lines = [head, "-" * len(head)]
    items = list(stats["environments"].items()) + [("all", stats["overall"])]
    for name, a in items:
        shares = [f"{a[k]:>9.1%}" if a.get("labelled", True) else f"{'-':>9}"
                  for k in ("invalid_share", "multipath_share", "clutter_share", "dynamic_share")]
        km = f"{a['distance_km']:>7.3f}" if np.isfinite(a["distance_km"]) else f"{'-':>7}"
        lines.append(f"{name:<16}{a['trials']:>7}{a['frames']:>8}{km}{a['detections_per_frame']:>9.1f}"
                     + "".join(shares) + f"{a['lidar_points_per_frame']:>10.0f}")
    if not stats["overall"].get("labelled", True):
        lines.append("(-: no truth labels or ground-truth path in this recording)")
    return "\n".join(lines)
