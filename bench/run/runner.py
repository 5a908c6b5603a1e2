"""The benchmark runner: a thin orchestrator over the stages.

``Runner(cfg).run()``: dataset stage (simulate / convert, digest) -> reference maps ->
plan the cells (content-addressed keys) -> run the tasks whose cells are not cached on
an executor -> write each cell's record atomically into ``results/<run>/cells/`` -> tidy
tables (CSV + Parquet), Table I's latency rows (``latency.json``), the cells in matrix order
(``plan.json``), the sequences and front-end files the cells read (``sequences.json``,
``artifacts.json``) -> the report stage the
caller hands in (``Runner(cfg, report=write_report)``: Tables I-III, figures, ``report.md``; the
run room imports no report code, so a runner without one writes the tidy results only). Rerunning an
unchanged matrix finds every cell in the cache; a changed front-end parameter changes
that front end's key and so reruns only its cells.
"""

from __future__ import annotations

import contextlib
import io
import json
import logging
import os
import platform
import re
import sys
import time
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Callable, Iterator

import pandas as pd

import ragnnarok
from bench.cache import Cache, file_digest, input_file_parts, key_of
from bench.run.cells import CellSpec, Task, cached_result, run_task, map_digest as digest_of_map
from bench.run.config import MatrixConfig, ResolvedBackend, ResolvedFrontEnd, dump_resolved, portable, resolve
from bench.run.datasets import SequenceRef, prepare_dataset
from bench.run.executors import Executor, LocalExecutor, sigterm_as_interrupt
from bench.run.provenance import environment_info
from ragnnarok.config import check_name
from ragnnarok.data.errors import DataError
from bench.records import ODOMETRY, POINTCLOUD, CellRecord
from ragnnarok.codehash import code_digest
from ragnnarok.config import selected_code
from ragnnarok.data.atomic import atomic_write_bytes, atomic_write_text
from ragnnarok.metrics import MetricKind, available_metrics, metric_code_roots

log = logging.getLogger(__name__)


@dataclass
class RunSummary:
    """What a run did. ``computed``: cells computed now; ``cached``: found in the cache."""

    run_dir: str
    cells: int = 0
    computed: int = 0
    cached: int = 0
    failed: int = 0
    not_applicable: int = 0
    skipped: list[str] = field(default_factory=list)
    wall_s: float = 0.0
    executor: str = "local"
    report: str | None = None

    def line(self) -> str:
        skipped = f", {len(self.skipped)} skipped" if self.skipped else ""
        na = f", {self.not_applicable} not applicable" if self.not_applicable else ""
        return (f"{self.cells} cells: {self.computed} computed, {self.cached} cached, {self.failed} failed{na}{skipped}; "
                f"{self.wall_s:.1f} s on {self.executor}; report: {self.report}")


def _safe(s: str) -> str:
    """A cell id as one file name: every character outside ``[A-Za-z0-9-_.=,[]~]`` percent-encoded
    (``/`` becomes ``%2F``), so distinct ids stay distinct files (``a/b_c`` and ``a_b/c`` once both
    became ``a_b_c``, and one cell's file replaced the other's)."""
    from urllib.parse import quote

    return quote(s, safe="-_.=,[]")


#: The suffix of a staging folder's name after ``.<run>.``: ``<pid>-<8 hex>.partial``.
_STAGE = re.compile(r"\d+-[0-9a-f]{8}\.partial")


def _cells_with(run_dir: Path, statuses: tuple[str, ...]) -> int:
    """Cells of a run folder's ``cells.csv`` with one of ``statuses`` (0 where there is none)."""
    f = run_dir / "cells.csv"
    if not f.exists():
        return 0
    try:
        return int(pd.read_csv(f, usecols=["status"]).status.isin(statuses).sum())
    except (ValueError, OSError, pd.errors.ParserError):
        return 0


def _refuse_empty_replacement(stage: Path, run_dir: Path, skipped: list[str] = ()) -> None:
    """:class:`NothingComputed` when the staged run ran no cell at all (none finished, none failed:
    every input skipped or not applicable) and ``run_dir`` holds a run that finished cells
    (``skipped``: the run's skip notes, the first of which says why). A run whose cells failed did
    run: it replaces the folder, its errors recorded."""
    if _cells_with(stage, ("ok", "failed")) == 0 and (held := _cells_with(run_dir, ("ok",))) > 0:
        cells = pd.read_csv(stage / "cells.csv", usecols=["status", "error"]) if (stage / "cells.csv").exists() \
            else pd.DataFrame(columns=["status", "error"])
        why = next((str(e) for e in cells.error.dropna() if str(e).strip()),
                   f"{len(skipped)} skipped, the first: {skipped[0]}" if skipped else "no cell ran")
        raise NothingComputed(f"{run_dir}: this run ran none of its {len(cells)} cells ({why}); the folder's "
                              f"previous run ({held} finished cells) is kept. Check the inputs (--fixtures, paths), "
                              "or remove the folder to start anew")


def first_line(e: BaseException) -> str:
    """``Type: message`` cut to its first line and 300 characters (torch's unpickling errors run to
    a dozen lines)."""
    text = str(e).strip().splitlines()
    line = f"{type(e).__name__}: {text[0] if text else ''}"
    return line if len(line) <= 300 else line[:299] + "…"


def label_free(kind: MetricKind) -> bool:
    """Whether a registered metric of ``kind`` needs no ground truth (so a cell runs without it)."""
    return any(not s.needs_truth for s in available_metrics(kind).values())


class ResultsFolderBusy(RuntimeError):
    """Another live run holds the results folder's lock (and this run was told not to wait)."""


class NothingComputed(ValueError):
    """A run produced no finished cell while its results folder holds a run that did: the folder is
    kept as it was (a run whose inputs all went missing must not replace real results)."""


class DiskFull(OSError):
    """The disk under the results or cache folder is full; the message names the folder and its free space."""


def _free_bytes(path: Path) -> int:
    """Free bytes on the disk of ``path`` (or of its nearest existing parent)."""
    import shutil

    p = Path(path)
    while not p.exists() and p != p.parent:
        p = p.parent
    return shutil.disk_usage(p).free


def _free(path: Path) -> str:
    free = _free_bytes(path)
    for unit in ("B", "kB", "MB", "GB", "TB"):
        if free < 1000 or unit == "TB":
            return f"{free:.0f} {unit}" if unit == "B" else f"{free:.1f} {unit}"
        free /= 1000
    return ""


def disk_full(folders: list[Path], filename: str | None = None) -> DiskFull:
    """A :class:`DiskFull` naming where the write failed (or the fullest of ``folders``) and the free space."""
    import errno

    where = Path(filename).parent if filename else min(folders, key=_free_bytes)
    return DiskFull(errno.ENOSPC, f"no space left on device writing to {where} ({_free(where)} free); "
                    "free some space and rerun: finished cells are kept")


def inside(folder: Path, path: Path) -> Path:
    """``path`` if it lies inside ``folder`` (symlinks resolved), else ``ValueError``: no output escapes."""
    f, p = Path(folder).resolve(), Path(path).resolve()
    if p != f and f not in p.parents:
        raise ValueError(f"{path} lies outside {folder}")
    return path


@contextlib.contextmanager
def results_lock(run_dir: Path, wait: bool = True) -> Iterator[None]:
    """One run at a time per results folder: an exclusive ``flock`` on ``<results>/.<run>.lock``.

    A second run on the same folder waits, saying once which process holds it (``wait=False``:
    refuses with one line). The lock dies with its process, so a killed run never blocks the next."""
    import fcntl

    lock = run_dir.parent / f".{run_dir.name}.lock"
    lock.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o666)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = os.pread(fd, 64, 0).decode(errors="replace").strip() or "another process"
            if not wait:
                raise ResultsFolderBusy(f"{run_dir}: another run ({holder}) is writing these results; "
                                        "wait for it or pick another --results-dir") from None
            print(f"waiting for the run writing {run_dir} ({holder}) to finish", file=sys.stderr, flush=True)
            fcntl.flock(fd, fcntl.LOCK_EX)
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"pid {os.getpid()} on {platform.node()}".encode(), 0)
        yield
    finally:
        os.close(fd)  # closing the descriptor releases the lock


def staging_folder(run_dir: Path) -> Path:
    """A new, empty staging folder beside ``run_dir`` (``.<run>.<pid>-<8 hex>.partial``: a later run
    of that name removes it if this process dies)."""
    import secrets

    parent = run_dir.parent
    stage = inside(parent, parent / f".{run_dir.name}.{os.getpid()}-{secrets.token_hex(4)}.partial")
    stage.mkdir(parents=True)
    return stage


def replace_folder(stage: Path, run_dir: Path) -> None:
    """Put the finished ``stage`` in ``run_dir``'s place (two renames; the previous folder, if any,
    removed after), so the folder always holds one complete run."""
    import shutil

    old = run_dir.parent / f".{run_dir.name}.{os.getpid()}.old"
    if run_dir.exists():
        os.replace(run_dir, old)
    os.replace(stage, run_dir)
    shutil.rmtree(old, ignore_errors=True)


def _row_source(be: ResolvedBackend) -> str:
    """The front-end column of a back end that takes no clouds: ``odometry``, or what its spec names
    (an external back end's estimate)."""
    return be.spec.row_source(be.config) if be.spec.row_source is not None else ODOMETRY


#: What the run itself writes into its folder (everything else is the report stage's).
RUN_FILES = frozenset({"cells", "cells.csv", "cells.parquet", "metrics.csv", "metrics.parquet", "config.yaml",
                       "environment.json", "run.json", "latency.json", "plan.json", "sequences.json",
                       "artifacts.json"})

#: The report stage a caller hands the runner: ``(run_dir, cfg, records, refs, cache, summary,
#: artifact_paths, progress=) -> report path`` (:func:`bench.report.write.write_report`).
ReportStage = Callable[..., Path]


class Runner:
    """Plans and runs a matrix. ``progress=False`` silences the bars (tests); ``report``: the stage
    that writes ``report.md`` from the run's results (none: tidy results and tables only)."""

    def __init__(self, cfg: MatrixConfig, executor: Executor | None = None, run_name: str | None = None,
                 progress: bool = True, wait_for_lock: bool = True, report: ReportStage | None = None) -> None:
        self.cfg = cfg
        self.report = report
        self.executor = executor or LocalExecutor()
        self.run_dir = Path(cfg.results_dir) / check_name(cfg.name if run_name is None else run_name, "run name")
        self.wait_for_lock = wait_for_lock
        self.cache = Cache(cfg.cache_dir)
        self.progress = progress
        self.records: list[CellRecord] = []  # every cell's record after run()
        self.refs: list[SequenceRef] = []  # every evaluated sequence after run()
        self.artifact_paths: dict[str, list[Path]] = {}  # per front-end label: the files it depends on
        self._report_key: str | None = None

    # ------------------------------------------------------------------ planning
    def _frontend_artifacts(self, fe: ResolvedFrontEnd) -> list[str]:
        """Digests of the files ``fe`` depends on (its paths are kept in ``artifact_paths``)."""
        from ragnnarok.frontends.base import RuntimeDependent, UsesFiles
        from ragnnarok.frontends.discovery import create_frontend

        inst = create_frontend(fe.name, fe.params)
        paths = [Path(p) for p in inst.artifact_paths()] if isinstance(inst, UsesFiles) else []
        self.artifact_paths[fe.label] = paths
        digests = [file_digest(p, self.cache.root) for p in paths]
        if isinstance(inst, RuntimeDependent):  # e.g. the inference engine `auto` resolved to here
            digests.append(key_of("runtime", inst.runtime_identity()))
        return digests

    @staticmethod
    def frontend_code(fe: ResolvedFrontEnd) -> str:
        """Digest of the code that computes a front end's clouds (its class's modules and the runner loop)."""
        from ragnnarok.frontends.discovery import get_spec

        return code_digest(get_spec(fe.name).cls, "ragnnarok.frontends.run", "ragnnarok.data.store")

    def _input_files_digest(self, be: ResolvedBackend, ref: SequenceRef) -> tuple[str, ...]:
        """For a back end that reads files of its own (``spec.input_files``), the digest of what one
        cell reads: each file's content, or that it is missing (so a file written later, or
        rewritten, is scored again). Nothing for the others, whose keys stay as they were."""
        if be.spec.input_files is None:
            return ()
        try:
            files = be.spec.input_files(be.config, ref.dataset, ref.name)
        except DataError as exc:  # refused (a path outside its folder): the cell fails with it, the rest runs
            return (key_of("input_files_refused", str(exc)),)
        return (key_of("input_files", input_file_parts(files)),)

    @staticmethod
    def backend_roots(be: ResolvedBackend) -> list:
        """Where the code that computes and scores a back end's cell starts (its imports follow)."""
        roots = [be.spec.cls, "bench.scoring", "localizers.tools.map_server", *selected_code(be.config),
                 *metric_code_roots()]
        if be.spec.localizer and be.protocol.kind != "tracking":
            roots.append("localizers.protocols")
        return roots

    @staticmethod
    def backend_code(be: ResolvedBackend) -> str:
        """Digest of the code that computes and scores a back end's cell."""
        return code_digest(*Runner.backend_roots(be))

    def _frontend_files(self, fes: list[ResolvedFrontEnd], summary: RunSummary
                        ) -> tuple[dict[str, list[str]], dict[str, str]]:
        """Each usable front end's files (their digests key its cells), and why each broken one fails
        (a bad or missing non-optional file); an optional one with a bad file is skipped with a note."""
        artifacts: dict[str, list[str]] = {}
        broken: dict[str, str] = {}
        for fe in fes:
            try:
                artifacts[fe.label] = self._frontend_artifacts(fe)
            except (FileNotFoundError, ValueError, OSError) as e:
                why = first_line(e)
                if fe.optional:
                    summary.skipped.append(f"front end {fe.label}: {why}")
                else:
                    broken[fe.label] = why
        return artifacts, broken

    def _prepare_datasets(self, summary: RunSummary) -> tuple[list[SequenceRef], list[CellRecord]]:
        """Every dataset's sequences; a dataset that fails is one failed record (an absent optional
        one is skipped with a note), and the others go on."""
        from bench.run.progress import progress as bar

        failed: list[CellRecord] = []
        refs: list[SequenceRef] = []
        for ds in self.cfg.datasets:
            try:
                # a heartbeat in logs: simulating a dataset's trials can take minutes, and its own bar is a TTY's
                with bar(1, f"dataset {ds.name}", enabled=self.progress and not sys.stderr.isatty()) as b:
                    refs += prepare_dataset(ds, self.cfg, self.cache, progress=self.progress)
                    b.update()
            except Exception as e:  # noqa: BLE001  (one bad dataset must not stop the others)
                why = f"{type(e).__name__}: {e}"
                if ds.optional and ds.path and not Path(ds.path).exists():
                    summary.skipped.append(f"dataset {ds.name}: {why}")
                else:
                    failed.append(CellRecord(cell_id=f"{ds.name}/*", key="-", dataset=ds.name, sequence="*",
                                             environment="-", group="-", frontend="*", backend="*",
                                             backend_kind="dataset", status="failed", error=why))
        return refs, failed

    def plan(self, summary: RunSummary) -> tuple[list[Task], list[CellRecord], list[SequenceRef]]:
        """Tasks still to run, records of cells found in the cache (or not applicable), and every sequence."""
        cfg = self.cfg
        self.plan_order: dict[str, int] = {}  # cell id -> its place in the plan (matrix order)
        fes, bes = resolve(cfg)
        artifacts, broken = self._frontend_files(fes, summary)
        refs, failed_early = self._prepare_datasets(summary)
        map_digest: dict[str, str] = {}
        ref_envs = sorted({r.environment for r in refs if r.map_mode == "reference"})
        if ref_envs:
            from bench.run.maps import build_reference_maps

            env_files = {r.environment: r.environment_file for r in refs
                         if r.map_mode == "reference" and r.environment_file}
            build_reference_maps(cfg.maps_dir, cfg.seed, envs=tuple(sorted(env_files)), progress=bool(self.progress),
                                 env_files=env_files, workers=getattr(self.executor, "workers", None),
                                 source=cfg.map_source, route=cfg.map_route)
            for env in ref_envs:
                if (Path(cfg.maps_dir) / f"{env}.yaml").exists():
                    map_digest[env] = digest_of_map(cfg.maps_dir, env)
        fe_code = {fe.label: self.frontend_code(fe) for fe in fes if fe.label in artifacts}
        be_code = {be.label: self.backend_code(be) for be in bes}
        pc_code = code_digest("bench.scoring", "ragnnarok.eval.pointcloud", *metric_code_roots())
        tasks, cached = [], []
        by_ds = {d.name: d for d in cfg.datasets}
        for ref in refs:
            ds = by_ds[ref.dataset]
            map_id = (key_of("ground_truth", ref.digest, ref.map_resolution_m) if ref.map_mode == "ground_truth"
                      else map_digest.get(ref.environment))
            mine_be = [b for b in bes if (ds.backends is None or b.family in ds.backends) and b.applies_to(ref.name)]
            reads = {b.label: self._input_files_digest(b, ref) for b in mine_be}  # once per sequence, not per front end

            def template(cell_id: str, key: str, frontend: str, be: ResolvedBackend | None,
                         fe: ResolvedFrontEnd | None, fe_key: str | None) -> CellRecord:
                self.plan_order.setdefault(cell_id, len(self.plan_order))
                return CellRecord(cell_id=cell_id, key=key, dataset=ref.dataset, sequence=ref.name,
                                  environment=ref.environment, group=ref.group, frontend=frontend,
                                  frontend_name=fe.name if fe else None, frontend_key=fe_key,
                                  backend=be.label if be else POINTCLOUD, backend_kind=be.name if be else POINTCLOUD,
                                  protocol=be.protocol.kind if be else "tracking", status="ok")

            for fe in fes:
                if ds.frontends is not None and fe.family not in ds.frontends:
                    continue
                if fe.label not in artifacts and fe.label not in broken:  # optional and skipped
                    continue
                if fe.label in broken:  # every cell of this front end fails with the reason; the rest runs
                    for be in [None] + [b for b in mine_be if b.spec.needs_clouds]:
                        cid = f"{ref.dataset}/{ref.name}/{fe.label}/{be.label if be else POINTCLOUD}"
                        failed_early.append(template(cid, "-", fe.label, be, fe, None).model_copy(
                            update={"status": "failed", "error": broken[fe.label]}))
                    continue
                fe_key = key_of("frontend", fe_code[fe.label], ref.digest, fe.name, fe.params, artifacts[fe.label])
                cells = [CellSpec(template(f"{ref.dataset}/{ref.name}/{fe.label}/{POINTCLOUD}",
                                           key_of(POINTCLOUD, pc_code, fe_key), fe.label, None, fe, fe_key), None)]
                for be in mine_be:
                    if not be.spec.needs_clouds:
                        continue
                    key = key_of("backend", be.name, be_code[be.label], fe_key, be.config, be.protocol, map_id,
                                 cfg.map_tolerance_m, *reads[be.label])
                    cells.append(CellSpec(template(f"{ref.dataset}/{ref.name}/{fe.label}/{be.label}", key, fe.label,
                                                   be, fe, fe_key), be, reads[be.label]))
                self._add_task(tasks, cached, Task(ref, fe, fe_key, tuple(cells), str(self.cache.source), cfg.maps_dir,
                                                   cfg.map_tolerance_m, map_digest.get(ref.environment)
                                                   if ref.map_mode == "reference" else None))
            dr = [CellSpec(template(f"{ref.dataset}/{ref.name}/{_row_source(be)}/{be.label}",
                                    key_of("backend", be.name, be_code[be.label], ref.digest, be.config, be.protocol,
                                           *reads[be.label]),
                                    _row_source(be), be, None, None), be, reads[be.label])
                  for be in mine_be if not be.spec.needs_clouds]
            if dr:
                self._add_task(tasks, cached, Task(ref, None, None, tuple(dr), str(self.cache.source), cfg.maps_dir,
                                                   cfg.map_tolerance_m))
        return tasks, cached + failed_early, refs

    @staticmethod
    def _not_applicable(task: Task, cell: CellSpec) -> str | None:
        """Why a cell cannot be computed on this sequence (decided before running), or None."""
        be = cell.backend
        if be is None:
            return None if task.seq.has_lidar or label_free(MetricKind.POINTCLOUD) else \
                "no lidar scans to score the clouds against, and no label-free metric applies"
        if be.spec.trajectory and not task.seq.has_ground_truth and (be.spec.localizer or not label_free(
                MetricKind.TRAJECTORY)):
            return "no ground truth to start a localizer at and score it against" if be.spec.localizer else \
                "no ground truth to score a trajectory against, and no label-free metric applies"
        return None

    def _add_task(self, tasks: list[Task], cached: list[CellRecord], task: Task) -> None:
        todo = []
        for c in task.cells:
            why = self._not_applicable(task, c)
            if why is not None:
                cached.append(c.record.model_copy(update={"status": "not_applicable", "error": why}))
                continue
            res = cached_result(self.cache, c.key)
            if res is not None and c.backend is None and task.frontend_key is not None \
                    and self.cache.get_arrays("frontend", task.frontend_key) is None:
                res = None  # the report draws the clouds: a point-cloud cell needs its verified front-end output
            if res is not None:
                cached.append(c.record.with_result(res, cached=True))
            else:
                todo.append(c)
        if todo:
            tasks.append(replace(task, cells=tuple(todo)))

    # ------------------------------------------------------------------ running
    def _write_cell(self, out_dir: Path, rec: CellRecord) -> None:
        atomic_write_text(out_dir / "cells" / f"{_safe(rec.cell_id)}.json", rec.model_dump_json(indent=1))

    def run(self) -> RunSummary:
        """Plan, run every missing cell, write tables and the report.

        Everything goes to a staging folder of this process next to ``results/<run>/``
        (``.<run>.<pid>-<random>.partial``) that replaces it only when the run has finished, so the
        folder always describes exactly one run (a run that fails while planning, or is killed,
        leaves the previous results as they were). One run at a time writes a results folder
        (:func:`results_lock`); runs that share a cache compute each cell once (``Cache.lock``)."""
        import shutil

        t0 = time.perf_counter()
        summary = RunSummary(str(self.run_dir), executor=self.executor.name)
        parent = self.run_dir.parent
        with sigterm_as_interrupt(), results_lock(self.run_dir, self.wait_for_lock), self.cache.lease() as lease:
            self._lease = lease  # cache-gc keeps every entry this run plans to use
            # staging folders left by killed runs of this name (their lock is gone, so they are dead)
            for left in parent.glob(f".{self.run_dir.name}.*.partial"):
                if _STAGE.fullmatch(left.name[len(self.run_dir.name) + 2:]):  # not run `t.x`'s for run `t`
                    shutil.rmtree(left, ignore_errors=True)
            stage = staging_folder(self.run_dir)
            try:  # SIGTERM unwinds like Ctrl-C: the staging folder is removed
                try:
                    self._run_into(stage, summary)
                except OSError as e:
                    if e.errno == 28 and not isinstance(e, DiskFull):
                        raise disk_full([parent, Path(self.cfg.cache_dir)], e.filename) from None
                    raise
                summary.wall_s = time.perf_counter() - t0
                atomic_write_text(stage / "run.json", json.dumps({"report_key": self._report_key,
                                                                  "summary": portable(asdict(summary), self.cfg.base_dir)}, indent=1))
                from bench.run.manifest import write_manifest

                write_manifest(stage)  # last: every file the run wrote, so a later edit to any table is found
                _refuse_empty_replacement(stage, self.run_dir, summary.skipped)
                replace_folder(stage, self.run_dir)
            except BaseException:
                shutil.rmtree(stage, ignore_errors=True)
                raise
        return summary

    def _run_into(self, out: Path, summary: RunSummary) -> None:
        atomic_write_text(out / "config.yaml", dump_resolved(self.cfg))
        env = environment_info()
        atomic_write_text(out / "environment.json", json.dumps(env, indent=1))
        tasks, records, refs = self.plan(summary)
        if getattr(self, "_lease", None) is not None:
            self._lease.claim({k for r in records for k in (r.key, r.frontend_key) if k}
                              | {k for t in tasks for k in (t.frontend_key, *(c.record.key for c in t.cells)) if k})
        for rec in records:
            self._write_cell(out, rec)
        summary.failed += sum(r.status == "failed" for r in records)
        n_todo = sum(len(t.cells) for t in tasks)
        summary.cells = len(records) + n_todo
        summary.cached = sum(r.cached for r in records)
        summary.not_applicable = sum(r.status == "not_applicable" for r in records)
        from bench.run.progress import progress

        bar_all = progress(summary.cells, "cells", self.progress, initial=len(records))
        bar_fe = progress(sum(t.frontend is not None for t in tasks), "front ends", self.progress, position=1, leave=False)
        bar_be = progress(sum(c.backend is not None for t in tasks for c in t.cells), "back ends", self.progress,
                          position=2, leave=False)
        for i, result, error in self.executor.map_unordered(run_task, tasks):
            if error is not None:  # the worker itself died: every cell of the task failed
                result = [c.record.model_copy(update={"status": "failed", "error": error}) for c in tasks[i].cells]
            for rec in result:
                if rec.status == "failed" and "[Errno 28]" in (rec.error or ""):  # a full disk: stop, say it once
                    raise disk_full([out.parent, Path(self.cfg.cache_dir)])
                self._write_cell(out, rec)
                records.append(rec)
                summary.failed += rec.status == "failed"
                summary.computed += rec.status == "ok" and not rec.cached
                summary.cached += rec.status == "ok" and rec.cached  # computed meanwhile by a run sharing the cache
                summary.not_applicable += rec.status == "not_applicable"
            bar_fe.update(tasks[i].frontend is not None)
            bar_be.update(sum(c.backend is not None for c in tasks[i].cells))
            bar_all.update(len(result))
        for b in (bar_be, bar_fe, bar_all):
            b.close()
        # matrix order, not completion order: a fresh run and a cached rerun write the same tables
        records.sort(key=lambda r: self.plan_order.get(r.cell_id, len(self.plan_order)))
        self._write_tables(out, records)
        if self.cfg.latency.enabled:
            from bench.run.latency import cached_rows

            atomic_write_text(out / "latency.json", json.dumps({"rows": cached_rows(self.cfg.latency, self.cache, env)},
                                                               indent=1))
        self.records, self.refs = records, refs
        base = self.cfg.base_dir
        atomic_write_text(out / "plan.json", json.dumps({"cells": [r.cell_id for r in records]}, indent=1))
        atomic_write_text(out / "sequences.json", json.dumps(portable([asdict(r) for r in refs], base), indent=1))
        atomic_write_text(out / "artifacts.json", json.dumps(
            portable({k: [str(p) for p in v] for k, v in self.artifact_paths.items()}, base), indent=1))
        if self.report is None:
            return
        # what the report shows beyond the cells' values: this run's counts and each cell's recorded
        # times (a cell computed again under the same key has new times for the compute-time table)
        shown = (summary.cells, summary.computed, summary.cached, summary.failed, summary.not_applicable,
                 sorted((r.key, r.wall_s, r.frontend_wall_s) for r in records if r.ok))
        self._report_key = key_of("report", code_digest(self.report), self.cfg.model_dump(mode="json"),
                                  [asdict(r) for r in refs], env["git"], summary.skipped, self._control_files(), shown)
        state_file = self.run_dir / "run.json"
        old = json.loads(state_file.read_text()) if state_file.exists() else {}
        if (old.get("report_key") == self._report_key and (self.run_dir / "report.md").exists()
                and not summary.failed):
            self._reuse_report(out)
        else:
            from bench.run.progress import progress as bar

            with bar(1, "report", enabled=self.progress and not sys.stderr.isatty()) as b:  # a heartbeat in logs
                self.report(out, self.cfg, records, refs, self.cache, summary, self.artifact_paths,
                            progress=self.progress)
                b.update()
        summary.report = str(self.run_dir / "report.md")

    def _control_files(self) -> list[str]:
        """Digests of what the report reads from the matrix's control run (its report and its
        environment-level tables): a control run finished or rerun after this one rewrites the report."""
        if not self.cfg.control:
            return []
        ctl = self.run_dir.parent / self.cfg.control
        files = [ctl / "report.md", ctl / "verdicts.csv", *sorted(ctl.glob("*/generalisation.csv"))]
        return [f"{f.relative_to(ctl)}:{file_digest(f)}" for f in files if f.is_file()]

    def _reuse_report(self, out: Path) -> None:
        """Copy the previous run's report files (tables, figures) into ``out``: nothing they show changed."""
        import shutil

        for p in self.run_dir.iterdir():
            if p.name in RUN_FILES:
                continue
            if p.is_dir():
                shutil.copytree(p, out / p.name, dirs_exist_ok=True)
            else:
                shutil.copy2(p, out / p.name)

    def _write_tables(self, out: Path, records: list[CellRecord]) -> None:
        """``cells.csv/.parquet`` (one row per cell) and ``metrics.csv/.parquet`` (tidy: one row per
        cell and metric)."""
        for name, frame in zip(("cells", "metrics"), cell_tables(records)):
            atomic_write_text(out / f"{name}.csv", frame.to_csv(index=False))
            buf = io.BytesIO()
            frame.astype({c: "string" for c in ("error",) if c in frame.columns}).to_parquet(buf, index=False)
            atomic_write_bytes(out / f"{name}.parquet", buf.getvalue())


def cell_tables(records: list[CellRecord]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """A run's per-cell table (one row per cell, sorted by cell id) and its tidy metrics table."""
    base = ["cell_id", "dataset", "sequence", "environment", "group", "frontend", "backend", "backend_kind",
            "protocol", "status", "cached", "wall_s", "error"]
    wide = []
    for r in sorted(records, key=lambda r: r.cell_id):
        d = r.model_dump()
        wide.append({**{k: d.get(k) for k in base}, **r.metrics})
    df = pd.DataFrame(wide, columns=None if wide else base)
    tidy = df.melt(id_vars=[c for c in base if c in df.columns], var_name="metric", value_name="value")
    tidy = tidy[tidy["value"].notna()].copy()
    tidy["value"] = tidy["value"].astype(float)
    return df, tidy


def load_cells(run_dir: str | Path) -> pd.DataFrame:
    """A run's per-cell table (the inverse of what the runner writes), from its Parquet file."""
    return pd.read_parquet(Path(run_dir) / "cells.parquet")
