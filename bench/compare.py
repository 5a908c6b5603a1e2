"""Compare a run with a reference run: every non-timing value, cell by cell.

A run's numbers are deterministic given its inputs, config, code and the locked environment; its
compute times are not. :func:`compare_runs` reads two runs' ``metrics.csv`` and ``cells.csv`` and
reports the values that differ (exactly, or beyond a tolerance), the cells whose status differs,
and the values only one of them has. ``ragnnarok compare`` prints it; ``reproduce`` runs it
against the committed reference of a checkout.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pandas as pd

#: Metrics that measure compute time (never equal between two runs): the one definition.
TIMING = r"latency|wall|_ms_per_frame$|_s$"


def non_timing(metrics: pd.DataFrame) -> pd.Series:
    """The deterministic values of a tidy ``metrics.csv`` frame, indexed by ``(cell_id, metric)``."""
    m = metrics[~metrics.metric.astype(str).str.contains(TIMING, regex=True)]
    return m.set_index(["cell_id", "metric"]).value.astype(float).sort_index()


def read_non_timing(run_dir: str | Path) -> pd.Series:
    """:func:`non_timing` of ``run_dir/metrics.csv`` (a clear error where the folder holds no run)."""
    p = Path(run_dir) / "metrics.csv"
    if not p.exists():
        raise FileNotFoundError(f"{run_dir}: not a run folder (no metrics.csv)")
    return non_timing(pd.read_csv(p))


@dataclasses.dataclass
class Comparison:
    """Two runs' non-timing values side by side; :attr:`same` when nothing differs."""

    run: Path
    reference: Path
    compared: int  # values present in both
    differ: pd.DataFrame  # cell_id, metric, run, reference
    status: pd.DataFrame  # cell_id, run, reference (cells whose status differs)
    only_run: list[tuple[str, str]]
    only_reference: list[tuple[str, str]]
    cells_only_run: list[str] = dataclasses.field(default_factory=list)  # cells (any status) one run lacks
    cells_only_reference: list[str] = dataclasses.field(default_factory=list)

    @property
    def same(self) -> bool:
        return (self.differ.empty and self.status.empty and not self.only_run and not self.only_reference
                and not self.cells_only_run and not self.cells_only_reference)

    def line(self) -> str:
        """One line: the verdict and the counts."""
        if self.same:
            return f"{self.run} matches {self.reference}: all {self.compared:,} non-timing values equal"
        parts = [f"{len(self.differ):,} of {self.compared:,} non-timing values differ"]
        if not self.status.empty:
            parts.append(f"{len(self.status)} cells' status differs")
        if self.only_run:
            parts.append(f"{len(self.only_run):,} values only in the run")
        if self.only_reference:
            parts.append(f"{len(self.only_reference):,} only in the reference")
        if self.cells_only_run:
            parts.append(f"{len(self.cells_only_run):,} cells only in the run")
        if self.cells_only_reference:
            parts.append(f"{len(self.cells_only_reference):,} cells only in the reference")
        return f"{self.run} against {self.reference}: " + "; ".join(parts)

    def lines(self, limit: int = 30) -> list[str]:
        """The verdict, then each difference (at most ``limit`` of each kind)."""
        out = [self.line()]
        for r in self.status.head(limit).itertuples(index=False):
            out.append(f"  {r.cell_id}: status {r.run} (reference {r.reference})")
        for r in self.differ.head(limit).itertuples(index=False):
            out.append(f"  {r.cell_id} {r.metric}: {r.run!r} (reference {r.reference!r})")
        for what, keys in (("only in the run", self.only_run), ("only in the reference", self.only_reference)):
            out += [f"  {c} {m}: {what}" for c, m in keys[:limit]]
        for what, cells in (("cell only in the run", self.cells_only_run),
                            ("cell only in the reference", self.cells_only_reference)):
            out += [f"  {c}: {what}" for c in cells[:limit]]
        kinds = (self.status, self.differ, self.only_run, self.only_reference, self.cells_only_run,
                 self.cells_only_reference)
        shown = sum(min(limit, len(k)) for k in kinds)
        total = sum(len(k) for k in kinds)
        if total > shown:
            out.append(f"  ... and {total - shown:,} more")
        return out


def _status(run_dir: Path) -> pd.Series:
    p = run_dir / "cells.csv"
    if not p.exists():
        return pd.Series(dtype=str)
    c = pd.read_csv(p, usecols=["cell_id", "status"])
    return c.set_index("cell_id").status.astype(str)


def compare_runs(run_dir: str | Path, reference_dir: str | Path, rtol: float = 0.0, atol: float = 0.0) -> Comparison:
    """Every non-timing value of ``run_dir`` against ``reference_dir``: equal when
    ``|a - b| <= atol + rtol * |b|`` (exact by default; two NaNs are equal)."""
    run, ref = Path(run_dir), Path(reference_dir)
    a, b = read_non_timing(run), read_non_timing(ref)
    both = a.index.intersection(b.index)
    x, y = a.loc[both].to_numpy(), b.loc[both].to_numpy()
    equal = (x == y) | (np.isnan(x) & np.isnan(y)) | (np.abs(x - y) <= atol + rtol * np.abs(y))
    bad = both[~equal]
    differ = pd.DataFrame({"cell_id": [i[0] for i in bad], "metric": [i[1] for i in bad],
                           "run": a.loc[bad].to_numpy(), "reference": b.loc[bad].to_numpy()})
    sa, sb = _status(run), _status(ref)
    common = sa.index.intersection(sb.index)
    changed = [c for c in common if sa[c] != sb[c]]
    status = pd.DataFrame({"cell_id": changed, "run": [sa[c] for c in changed], "reference": [sb[c] for c in changed]})
    return Comparison(run, ref, int(len(both)), differ, status,
                      [tuple(i) for i in a.index.difference(b.index)], [tuple(i) for i in b.index.difference(a.index)],
                      sorted(set(sa.index) - set(sb.index)), sorted(set(sb.index) - set(sa.index)))


def committed_reference(run_dir: str | Path) -> Path | None:
    """The committed reference of a run (``results/<run name>/`` of a checkout), where it exists and
    is not the run itself."""
    from bench.config import reference_dir

    root = reference_dir()
    if root is None:
        return None
    ref = root / "results" / Path(run_dir).name
    if not (ref / "metrics.csv").exists() or ref.resolve() == Path(run_dir).resolve():
        return None
    return ref

