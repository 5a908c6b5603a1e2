"""Worker side of the runner: one task = one sequence x one front-end variant x its back ends.

A task runs the front end once (or loads its clouds from the cache), evaluates the clouds
against the lidar (the point-cloud cell), then runs every back end whose cell is not cached
yet. Each finished cell's result is stored atomically in the cache the moment it is done,
so a run killed halfway loses at most the cells in flight. A failing back end is recorded
as a failed cell with its error; the task's other cells still run. Tasks of back ends that
take no clouds (dead reckoning) have no front end.
"""

from __future__ import annotations

import time
import traceback
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from bench.cache import Cache, file_digest, key_of
from bench.run.config import ResolvedBackend, ResolvedFrontEnd
from bench.run.datasets import SequenceRef
from bench.records import CellRecord, CellResult
from bench.scoring import NotApplicable, backend_cell, pointcloud_cell
from ragnnarok.data.errors import MissingInput
from ragnnarok.data.sequence import Ragged, Sequence
from ragnnarok.frontends.run import FrontEndRun


@dataclass(frozen=True)
class CellSpec:
    """A cell to compute: its record template (labels from the plan), its key and back end."""

    record: CellRecord
    backend: ResolvedBackend | None  # None: the point-cloud cell
    # for a back end that reads files of its own: the digest of those files at planning (part of the
    # key); the cell checks the bytes it used against it before anything is stored
    reads: tuple[str, ...] = ()

    @property
    def key(self) -> str:
        return self.record.key

    @property
    def cell_id(self) -> str:
        return self.record.cell_id


@dataclass(frozen=True)
class Task:
    seq: SequenceRef
    frontend: ResolvedFrontEnd | None  # None: back ends without clouds
    frontend_key: str | None
    cells: tuple[CellSpec, ...]
    cache_dir: str
    maps_dir: str
    map_tolerance_m: float = 0.2
    map_digest: str | None = None  # the reference map's digest the cells' keys hold (reference map mode)


def _frontend_run(task: Task, seq: Sequence, cache: Cache) -> FrontEndRun:
    """The front end's clouds: from the cache where a verified entry exists, else computed and stored
    (under the entry's lock, so runs sharing the cache compute it once)."""
    with cache.lock("frontend", task.frontend_key):
        return _frontend_run_locked(task, seq, cache)


def _frontend_run_locked(task: Task, seq: Sequence, cache: Cache) -> FrontEndRun:
    from ragnnarok.frontends.discovery import create_frontend
    from ragnnarok.frontends.run import run_frontend

    got = cache.get_arrays("frontend", task.frontend_key)
    if got is not None:
        keep = got["keep"] if got["has_keep"].item() else None
        ev = got.get("evaluated")
        return FrontEndRun(task.frontend.name, seq.meta.name, Ragged(got["values"], got["offsets"]), keep,
                           got["latency_s"], None if ev is None or ev.all() else ev)
    run = run_frontend(create_frontend(task.frontend.name, task.frontend.params), seq)
    cache.put_arrays("frontend", task.frontend_key, values=run.clouds.values, offsets=run.clouds.offsets,
                     keep=run.keep if run.keep is not None else np.zeros(0, bool),
                     has_keep=np.array(run.keep is not None), latency_s=run.latency_s,
                     evaluated=run.evaluated if run.evaluated is not None else np.ones(run.clouds.n_frames, bool))
    return run


def _maps_for(task: Task, seq: Sequence):
    """``(map_points_world, reference OccupancyMap)`` of the sequence, or ``(None, None)`` where it has none."""
    from localizers.mapping.occupancy import MapperConfig, build_map
    from localizers.tools.map_server import load_map

    if task.seq.map_mode == "ground_truth":
        if seq.pose_gt is None:
            return None, None
        m = build_map(seq.pose_gt, [seq.lidar[i] for i in range(seq.n_frames)],
                      MapperConfig(resolution=task.seq.map_resolution_m))
        return m.occupied_points(), m
    p = Path(task.maps_dir) / f"{seq.meta.environment}.yaml"
    if not p.exists():
        return None, None
    check = task.map_digest is not None
    before = map_digest(task.maps_dir, seq.meta.environment) if check else None
    m = load_map(p)
    if check and not before == map_digest(task.maps_dir, seq.meta.environment) == task.map_digest:
        raise RuntimeError(f"{p}: the reference map changed after this run planned its cells (another run rebuilt "
                           "it in the same maps folder?); its cells are not computed on a map their keys do not name: "
                           "rerun, or give each matrix its own maps_dir")
    return m.occupied_points(), m


def map_digest(maps_dir: str | Path, env: str) -> str:
    """The identity of ``env``'s reference map in ``maps_dir``: its ``.yaml`` and image bytes."""
    p = Path(maps_dir) / f"{env}.yaml"
    image = yaml.safe_load(p.read_text()).get("image")
    return key_of(file_digest(p), file_digest(p.parent / image) if image else None)


def _failed(cell: CellSpec, e: BaseException, wall_s: float = 0.0) -> CellRecord:
    return cell.record.model_copy(update={"status": "failed", "error": f"{type(e).__name__}: {e}",
                                          "traceback": traceback.format_exc(), "wall_s": wall_s})


def run_task(task: Task) -> list[CellRecord]:
    """Compute every cell of ``task`` (each result stored in the cache when done); returns the records.

    Never raises for a cell's own failure: that cell's record has status 'failed' and the
    error with its traceback; a cell the data cannot support is 'not_applicable' with the reason."""
    import torch

    from ragnnarok.data import store

    torch.set_num_threads(1)  # one task per core; the executor provides the parallelism
    cache = Cache(task.cache_dir)
    out: list[CellRecord] = []
    fe_s = None
    try:
        seq = store.load(task.seq.path)
        run = None
        if task.frontend is not None:
            t0 = time.perf_counter()
            run = _frontend_run(task, seq, cache)
            fe_s = time.perf_counter() - t0
        needs = any(c.backend is not None and (c.backend.spec.needs_map or c.backend.spec.builds_map)
                    for c in task.cells)
        map_points, ref_map = _maps_for(task, seq) if needs else (None, None)
    except MissingInput as e:  # the front end needs a stream this source lacks: nothing here applies
        return [c.record.model_copy(update={"status": "not_applicable", "error": str(e)}) for c in task.cells]
    except Exception as e:  # the whole task fails: every cell records why
        return [_failed(c, e) for c in task.cells]
    for cell in task.cells:
        t0 = time.perf_counter()
        try:
            with cache.lock("cells", cell.key):
                done = cached_result(cache, cell.key)  # another run sharing the cache computed it meanwhile
                if done is not None:
                    out.append(cell.record.with_result(done, cached=True))
                    continue
                out.append(_compute_cell(cell, run, seq, cache, map_points, ref_map, task, fe_s, t0))
        except (NotApplicable, MissingInput) as e:
            out.append(cell.record.model_copy(update={"status": "not_applicable", "error": str(e)}))
        except Exception as e:
            out.append(_failed(cell, e, time.perf_counter() - t0))
    return out


def _compute_cell(cell: CellSpec, run: FrontEndRun | None, seq: Sequence, cache: Cache, map_points, ref_map,
                  task: Task, fe_s: float | None, t0: float) -> CellRecord:
    """Compute one cell, store its arrays and then its result (the result's presence means complete)."""
    if cell.backend is None:
        result, arrays = pointcloud_cell(run, seq)
    else:
        result, arrays = backend_cell(cell.backend, seq, run.clouds if run is not None else None,
                                      map_points, ref_map, task.map_tolerance_m, task.seq.dataset)
        if cell.reads:
            _check_reads(cell, result, task)
    result = result.model_copy(update={"wall_s": time.perf_counter() - t0, "frontend_wall_s": fe_s})
    cache.put_arrays("cells", cell.key, **arrays)
    cache.put_json("cells", cell.key, result.model_dump(mode="json"))  # last: its presence means complete
    return cell.record.with_result(result, cached=False)


def _check_reads(cell: CellSpec, result: CellResult, task: Task) -> None:
    """Refuse to store a cell whose back end read other bytes than the plan keyed it by (a file
    rewritten between planning and the worker's read): the entry would hold one file's values under
    another's key. The back end reports the digests of the bytes it used (``input_files`` in its
    diagnostics, ``name:sha256`` each); one that does not is checked against the files as they are
    now."""
    from bench.cache import input_file_parts
    from ragnnarok.data.errors import DataError

    used = result.diagnostics.get("input_files")
    if used is None:
        be = cell.backend
        used = input_file_parts(be.spec.input_files(be.config, task.seq.dataset, task.seq.name))
    if key_of("input_files", list(used)) != cell.reads[0]:
        raise DataError(f"{cell.cell_id}: its input file changed between planning and reading "
                        f"({', '.join(u.split(':')[0] for u in used)}); nothing was stored, rerun the matrix")


def cached_result(cache: Cache, key: str) -> CellResult | None:
    """The stored result of a cell, or None: absent, failing its digest, not a valid cell record
    (an entry written by older code, or one missing its metrics), or without its verified arrays.
    A bad entry is quarantined by the cache and the cell is recomputed."""
    doc = cache.get_json("cells", key)
    if doc is None:
        return None
    try:
        res = CellResult.model_validate(doc)
    except Exception as e:  # noqa: BLE001  (an unreadable entry is recomputed)
        cache.quarantine(cache.path("cells", key, "json"), f"not a cell record: {type(e).__name__}")
        return None
    if "metrics" not in doc:
        cache.quarantine(cache.path("cells", key, "json"), "a cell record without its metrics")
        return None
    if cache.get_arrays("cells", key) is None:  # the report reads them: a result without them is incomplete
        cache.quarantine(cache.path("cells", key, "json"), "its arrays are missing or damaged")
        return None
    return res
