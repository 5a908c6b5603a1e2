"""A log or a single sequence as a small matrix: the commands that run one back end on one input
(``slam``, ``localize-log``, ``eval-maps``) build it here and run it through the :class:`Runner`,
so they share its cache, its cell keys and its scoring with every matrix.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from bench.cache import Cache
from bench.run.config import BackendVariant, DatasetConfig, FrontEndVariant, MatrixConfig, workdir
from bench.records import CellRecord
from ragnnarok.data.errors import DataError
from ragnnarok.data.sequence import Ragged


@dataclass
class SmallRun:
    """The records of a small matrix's run and the cache that holds their arrays."""

    run_dir: Path
    records: list[CellRecord]
    cache: Cache

    def cell(self, frontend: str, backend: str) -> CellRecord:
        """The record of one cell; a cell that did not compute raises with its error."""
        for r in self.records:
            if r.frontend == frontend and r.backend == backend:
                if not r.ok:
                    raise DataError(f"{backend} on {frontend}: {r.status}: {r.error}", source=r.sequence)
                return r
        raise KeyError(f"no cell {frontend} x {backend} in {self.run_dir}")

    def poses(self, record: CellRecord) -> np.ndarray:
        """``(F, 3)`` ``T_world_base`` a cell's back end estimated."""
        arrays = self.cache.get_arrays("cells", record.key)
        if arrays is None or "poses" not in arrays:
            raise DataError("its trajectory is missing from the cache", source=record.cell_id)
        return np.asarray(arrays["poses"], float)

    def clouds(self, record: CellRecord) -> Ragged:
        """The front-end clouds a cell's back end consumed (base frame, per frame)."""
        arrays = self.cache.get_arrays("frontend", record.frontend_key or "")
        if arrays is None:
            raise DataError("its front end's clouds are missing from the cache", source=record.cell_id)
        return Ragged(arrays["values"], arrays["offsets"])


def run_small(name: str, dataset: DatasetConfig, frontends: list[FrontEndVariant], backends: list[BackendVariant],
              results_dir: str | Path, cache_dir: str | Path | None = None, maps_dir: str | Path | None = None,
              workers: int | None = None, progress: bool = False) -> SmallRun:
    """Run ``frontends x backends`` on ``dataset`` as the matrix ``name``; its run folder is
    ``results_dir/name`` (cells, config, tidy tables; no report), its cache ``cache_dir`` (default: the workdir's);
    ``workers``: processes (default: every core; 1 runs in this process)."""
    from bench.run.executors import LocalExecutor
    from bench.run.runner import Runner

    wd = workdir()
    cfg = MatrixConfig(name=name, datasets=[dataset], frontends=frontends, backends=backends,
                       cache_dir=str(cache_dir or wd / "cache"), maps_dir=str(maps_dir or wd / "maps"),
                       data_root=str(wd / "data"), results_dir=str(results_dir), figures=False)
    runner = Runner(cfg, executor=LocalExecutor(workers=workers), progress=progress)
    summary = runner.run()
    return SmallRun(Path(summary.run_dir), runner.records, runner.cache)


def backend(kind: str, label: str, params: dict[str, Any], preset: str | None = None) -> BackendVariant:
    return BackendVariant(kind=kind, label=label, params=params, preset=preset)
