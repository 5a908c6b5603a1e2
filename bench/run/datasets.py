"""The dataset stage: every matrix dataset becomes native sequences with a content digest.

Simulator presets are simulated (resumably) into ``data_root/<preset>/``; folders of native
sequences are used where they are; the authors' layout, CARMEN logs and ROS bags are
converted once into the cache (keyed by the source's content digest and the conversion
options), optionally with seeded odometry drift for logs whose odometry is already
corrected. Downstream keys use each sequence's content digest, so regenerating a dataset
with other content reruns exactly what depends on it.
"""

from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bench.cache import Cache, file_digest, key_of
from bench.run.config import DatasetConfig, DatasetKind, MatrixConfig
from ragnnarok.data import store
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.data.errors import DataError
from ragnnarok.codehash import code_digest
from ragnnarok.data.sequence import Sequence


@dataclass(frozen=True)
class SequenceRef:
    """A native sequence of a matrix dataset, ready for the front-end stage."""

    dataset: str
    name: str
    path: str  # a native .rseq folder
    environment: str
    group: str  # report group: seen / unseen / real / ...
    digest: str  # SHA-256 of the sequence folder's content
    map_mode: str  # 'reference' or 'ground_truth'
    map_resolution_m: float
    has_ground_truth: bool
    has_lidar: bool = True
    simulated: bool = False  # simulated radar data (the paper's rows are comparable beside these)
    environment_file: str | None = None  # the floor plan a simulated sequence was made in (for its reference map)


def _refs_from_folder(ds: DatasetConfig, folder: Path, cache: Cache, groups: dict[str, str] | None,
                      env_files: dict[str, str] | None = None) -> list[SequenceRef]:
    index_file = folder / "dataset.json"
    if store.is_sequence_dir(folder):
        entries = [(folder, ds.group)]
    elif groups is not None and index_file.exists():
        index = json.loads(index_file.read_text())
        entries = [(folder / f"{t['name']}{store.SUFFIX}", groups[t["split"]]) for t in index["trials"]
                   if t["split"] in groups]
    else:
        entries = [(p, ds.group) for p in sorted(folder.glob(f"*{store.SUFFIX}"))]
    if not entries:
        raise DataError("no native sequences (*.rseq) found", source=folder)
    if ds.sequences is not None:
        import fnmatch

        entries = [(p, g) for p, g in entries if any(fnmatch.fnmatch(Path(p).name.removesuffix(store.SUFFIX), pat)
                                                     for pat in ds.sequences)]
        if not entries:
            raise DataError(f"no sequence matches {ds.sequences}", source=folder)
    out = []
    for path, group in entries:
        seq = store.load(path)
        if ds.max_frames is not None and seq.n_frames > ds.max_frames:
            path = _head(seq, Path(path), ds.max_frames, cache)
            seq = store.load(path)
        out.append(SequenceRef(ds.name, seq.meta.name, str(path), seq.meta.environment, group,
                               file_digest(path, cache.root), ds.map, ds.map_resolution_m, seq.pose_gt is not None,
                               bool(seq.lidar.values.shape[0]), seq.meta.source == "simulator",
                               (env_files or {}).get(seq.meta.environment)))
    return out


def _head(seq: Sequence, path: Path, n: int, cache: Cache) -> Path:
    """The first ``n`` frames of a sequence, stored once in the cache."""
    key = key_of("head", code_digest(store), file_digest(path, cache.root), n)
    out = cache.root / "datasets" / f"head-{key[:16]}" / path.name
    if not store.is_sequence_dir(out):
        store.save(seq.frames(0, n), out)
    return out


def _with_drift(seq: Sequence, ds: DatasetConfig) -> Sequence:
    """Re-integrate the odometry with seeded drift; wheel (v, w) from the drifted increments."""
    from ragnnarok.odometry import drifted_odometry, wheel_speeds_from_poses

    d = ds.odometry_drift
    if seq.odom_pose is None:
        raise DataError("odometry_drift needs odometry poses, the source has none", source=ds.path)
    odo = drifted_odometry(seq.odom_pose, np.random.default_rng(d.seed), d.scale_error, d.yaw_drift_rad_per_m)
    meta = dataclasses.replace(seq.meta, extra={**seq.meta.extra, "odometry_drift": d.model_dump()})
    return dataclasses.replace(seq, meta=meta, odom=wheel_speeds_from_poses(seq.t, odo), odom_pose=odo)


def _convert(ds: DatasetConfig, cache: Cache) -> Path:
    """Convert a non-native source into native sequences under the cache (once, verified on every
    reuse: a damaged conversion is quarantined and converted again); returns the folder."""
    src = Path(ds.path)
    if not src.exists():
        raise DataError("dataset path not found", source=src)
    calib = file_digest(ds.calibration) if ds.calibration else None
    from ragnnarok.data.readers import get_reader

    spec = get_reader(ds.kind)
    companions = [file_digest(c, cache.root) for c in (spec.companions(src) if spec.companions else [])]
    key = key_of("dataset", code_digest("ragnnarok.data.loaders", "ragnnarok.odometry", store, spec.read), ds.kind,
                 file_digest(src, cache.root), calib, ds.odometry_drift, ds.repair, ds.topics, *companions)
    folder = cache.root / "datasets" / f"{ds.name}-{key[:16]}"
    done = folder / "complete.json"
    with cache.lock("datasets", key):
        if done.exists():
            why = _converted_problem(folder, done)
            if why is None:
                return folder
            cache.quarantine(folder, why)
        return _convert_locked(ds, src, key, folder, done)


def _payload_digest(folder: Path) -> str:
    """SHA-256 of a converted dataset's sequences (names and bytes; no memo: this is the check)."""
    return key_of(sorted((p.name, file_digest(p)) for p in folder.iterdir() if p.name != "complete.json"))


def _converted_problem(folder: Path, done: Path) -> str | None:
    """Why a converted dataset in the cache cannot be trusted, or None."""
    try:
        info = json.loads(done.read_text())
        want = info["payload_sha256"]
    except (ValueError, KeyError, TypeError):
        return "its completion record is damaged or has no payload digest"
    try:
        return None if _payload_digest(folder) == want else "payload digest mismatch (edited or damaged)"
    except OSError as e:
        return f"unreadable ({e})"


def _convert_locked(ds: DatasetConfig, src: Path, key: str, folder: Path, done: Path) -> Path:
    from ragnnarok.data.loaders import load_any
    from ragnnarok.data.readers import get_reader

    sources = get_reader(ds.kind).recordings(src)
    for s in sources:
        seq = load_any(s, calibration=ds.calibration, repair=ds.repair, topics=ds.topics, kind=ds.kind)
        if ds.odometry_drift is not None:
            seq = _with_drift(seq, ds)
        store.save(seq, folder / f"{seq.meta.name}{store.SUFFIX}")
    atomic_write_text(done, json.dumps({"source": str(src), "key": key, "sequences": len(sources),
                                        "payload_sha256": _payload_digest(folder)}))
    return folder


def prepare_dataset(ds: DatasetConfig, cfg: MatrixConfig, cache: Cache, workers: int | None = None,
                    progress: bool = True) -> list[SequenceRef]:
    """Run the dataset stage for one dataset; returns its sequences to evaluate."""
    if ds.kind == DatasetKind.PRESET:
        from ragnnarok.sim.builtin import make_preset
        from ragnnarok.sim.dataset import generate

        root = Path(cfg.data_root) / ds.preset
        generate(make_preset(ds.preset, ds.seed), root, workers, progress=progress)
        from ragnnarok.sim.builtin import BUILTIN, builtin_path

        return _refs_from_folder(ds, root, cache, ds.groups, {e: str(builtin_path(e)) for e in BUILTIN})
    if ds.kind == DatasetKind.SIMULATE:
        from ragnnarok.sim.dataset import resolve_environments, simulate_environments

        env_files = resolve_environments(ds.environments)
        root = Path(cfg.data_root) / ds.name
        simulate_environments(ds.name, env_files, ds.trials, ds.frames, root, ds.seed, ds.people, ds.split, workers,
                              progress=progress)
        return _refs_from_folder(ds, root, cache, ds.groups, env_files)
    if ds.kind == DatasetKind.NATIVE:
        root = Path(ds.path)
        if not root.exists():
            raise DataError("dataset path not found", source=root)
        return _refs_from_folder(ds, root, cache, ds.groups)
    return _refs_from_folder(ds, _convert(ds, cache), cache, None)
