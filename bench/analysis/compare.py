"""Compare a run with a reference run: every non-timing value, cell by cell.

A run's numbers are deterministic given its inputs, config, code, the locked environment and the
CPU's kind; its compute times are not. :func:`compare_runs` reads two runs' ``metrics.csv`` and
``cells.csv`` and reports the values that differ (exactly, or beyond a tolerance), the cells whose
status differs, and the values only one of them has: the same-machine regression check.

Across machines (another CPU kind: numpy's, oneDNN's and open3d's vector kernels round
differently), :func:`reproduce_across_machines` answers at two levels: (a) every verdict of the
report identical (:func:`summary_verdicts` and :func:`verdict_lines`: each claim's answer and direction), (b) every value
within its tolerance (:func:`spread_tolerance`, decision 0022). ``ragnnarok compare`` prints
either; ``reproduce`` runs the two-level one against the committed reference.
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
    try:
        m = pd.read_csv(p)
    except (pd.errors.ParserError, UnicodeDecodeError, pd.errors.EmptyDataError) as e:
        raise ValueError(f"{p}: not a readable metrics table ({type(e).__name__})") from None
    missing = {"cell_id", "metric", "value"} - set(m.columns)
    if missing:
        raise ValueError(f"{p}: no column(s) {sorted(missing)}")
    dup = m.duplicated(["cell_id", "metric"])
    if dup.any():
        r = m[dup].iloc[0]
        raise ValueError(f"{p}: {int(dup.sum())} repeated row(s), first {r.cell_id} {r.metric} (line {int(dup.idxmax()) + 2})")
    return non_timing(m)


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
    # files of either run edited, removed or added after it ran (its manifest.json; bench/run/manifest.py)
    edited: list[str] = dataclasses.field(default_factory=list)

    @property
    def same(self) -> bool:
        return (self.differ.empty and self.status.empty and not self.only_run and not self.only_reference
                and not self.cells_only_run and not self.cells_only_reference and not self.edited)

    def line(self) -> str:
        """One line: the verdict and the counts."""
        if self.same:
            return (f"{self.run} matches {self.reference}: all {self.compared:,} non-timing values equal "
                    "(metrics.csv; every other file checked against its run's manifest)")
        parts = [f"{len(self.differ):,} of {self.compared:,} non-timing values differ"]
        if self.edited:
            parts.insert(0, f"{len(self.edited)} file(s) changed after their run ({self.edited[0]})")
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
        out += [f"  {e}" for e in self.edited[:limit]]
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
    from bench.run.manifest import check_manifest

    edited = [f"run {e}" for e in check_manifest(run)[1]] + [f"reference {e}" for e in check_manifest(ref)[1]]
    return Comparison(run, ref, int(len(both)), differ, status,
                      [tuple(i) for i in a.index.difference(b.index)], [tuple(i) for i in b.index.difference(a.index)],
                      sorted(set(sa.index) - set(sb.index)), sorted(set(sb.index) - set(sa.index)), edited)


#: The committed references an installed package carries (``bench/reference/<run>/``: the
#: tables a two-level comparison reads, from ``results/<run>/`` when the wheel is built).
PACKAGED_REFERENCES = ("quick",)


def committed_reference(run_dir: str | Path) -> Path | None:
    """The committed reference of a run: ``results/<run name>/`` of a checkout, or, for an installed
    package, the copy the wheel carries (``bench/reference/<run name>/``: its ``report.md``,
    ``metrics.csv``, ``cells.csv`` and ``config.yaml``); None where there is none or it is the run itself."""
    from importlib import resources

    from bench.run.config import reference_dir

    root = reference_dir()
    name = Path(run_dir).name
    if root is not None:
        ref = root / "results" / name
    elif name in PACKAGED_REFERENCES:
        ref = Path(str(resources.files("bench") / "reference" / name))
    else:
        return None
    if not (ref / "metrics.csv").exists() or ref.resolve() == Path(run_dir).resolve():
        return None
    return ref



# --- Reproduction across machines: verdicts, then numbers within tolerances ------------------------

#: A verdict line of a report: a bullet that states a claim's direction and significance.
_VERDICT_MARKERS = (" significant", "(paper:", "ordering", " holds", " reversed")
#: A verdict's power note (``[power: ...]``, ragnnarok.stats.PairedComparison.power_note): description of
#: the test, not part of the verdict, so runs written before it compare with runs written after.
_POWER = __import__("re").compile(r" ?\[power: [^\]]*\]")
_NUMBER = __import__("re").compile(r"[-+]?\d[\d,]*(?:\.\d+)?(?:e[-+]?\d+)?%?")

#: Cross-machine tolerance (decision 0022): a value may differ by this much relative to itself
#: (float rounding of numpy's, oneDNN's and open3d's vector kernels; measured at most 5e-8) ...
RTOL_FLOOR = 1e-6
#: ... and, in the chains of front ends whose output is known to depend on the CPU (a thresholded
#: network output flips, and the EKF then follows another path), by this share of the spread of
#: its metric over the reference run's sequences (same dataset, front end, back end, protocol).
CPU_SENSITIVE_FRONTENDS = ("radcloud", "radarhd")
SENSITIVE_SPREAD_SHARE = 2.0
#: The share for every other front end: none (rounding only).
SPREAD_SHARE = 0.0


def verdict_lines(report: str, summary: bool = False) -> list[str]:
    """The report's verdicts outside its Summary (each claim's direction and significance), numbers
    replaced by ``#``: two runs that draw the same conclusions give the same list, whatever their
    digits. The Summary's verdicts are compared structured (:func:`summary_verdicts`); ``summary``:
    its lines too (a folder with neither ``verdicts.csv`` nor the tables they are drawn from)."""
    from bench.analysis.verdicts import summary_span

    start, end = (0, 0) if summary else summary_span(report)
    out = []
    for line in (report[:start] + report[end:]).splitlines():
        s = line.strip()
        if s.startswith("- ") and any(m in s for m in _VERDICT_MARKERS):
            out.append(_NUMBER.sub("#", _POWER.sub("", s)))
    return out


def summary_verdicts(run_dir: str | Path) -> list[str]:
    """The headline verdicts of a run (``verdicts.csv``, or drawn from the folder's files for a run
    written before it: :func:`bench.analysis.verdicts.run_verdicts`), each as its claim, answer and
    favoured side: what a reproduction must repeat, without counts or digits."""
    from bench.analysis.verdicts import NAMES, run_verdicts

    return [f"`{v.dataset}` · {v.claim_text}: {v.answer}, favours {NAMES.get(v.favoured, v.favoured)}"
            for v in run_verdicts(run_dir)]


@dataclasses.dataclass
class VerdictComparison:
    """The verdicts of two reports: :attr:`same` when every verdict of each is in the other."""

    compared: int
    only_run: list[str]
    only_reference: list[str]

    @property
    def same(self) -> bool:
        return not self.only_run and not self.only_reference


def compare_verdicts(run_dir: str | Path, reference_dir: str | Path) -> VerdictComparison:
    """:func:`summary_verdicts` and :func:`verdict_lines` of both runs (their ``report.md``), as multisets."""
    from collections import Counter

    def of(d: Path) -> Counter:
        structured = summary_verdicts(d)  # none: a folder without the files they come from; its Summary's lines
        return Counter(structured + verdict_lines((Path(d) / "report.md").read_text(), summary=not structured))

    a, b = of(Path(run_dir)), of(Path(reference_dir))
    return VerdictComparison(sum((a & b).values()), sorted((a - b).elements()), sorted((b - a).elements()))


def spread_tolerance(reference_dir: str | Path, share: float = SPREAD_SHARE, rtol_floor: float = RTOL_FLOOR,
                     sensitive_share: float = SENSITIVE_SPREAD_SHARE) -> pd.Series:
    """Per ``(cell_id, metric)`` of the reference's non-timing values, the absolute tolerance of a
    cross-machine comparison: ``share`` (``sensitive_share`` for a front end of
    :data:`CPU_SENSITIVE_FRONTENDS`) times the standard deviation of that metric over the
    reference's sequences with the same front end and back end (the spread a verdict's test over
    trials already absorbs), and at least ``rtol_floor`` times the value."""
    ref = Path(reference_dir)
    m = pd.read_csv(ref / "metrics.csv")
    m = m[~m.metric.astype(str).str.contains(TIMING, regex=True)].copy()
    keys = [k for k in ("dataset", "frontend", "backend", "protocol", "metric") if k in m.columns]
    sd = m.groupby(keys, dropna=False).value.transform(lambda v: float(np.nanstd(v.astype(float))) if len(v) > 1 else 0.0)
    k = np.where(m.frontend.astype(str).str.split("[").str[0].isin(CPU_SENSITIVE_FRONTENDS), sensitive_share, share) \
        if "frontend" in m.columns else share
    tol = np.maximum(k * sd.fillna(0.0).to_numpy(), rtol_floor * np.abs(m.value.astype(float).to_numpy()))
    return pd.Series(tol, index=pd.MultiIndex.from_arrays([m.cell_id, m.metric])).sort_index()


@dataclasses.dataclass
class Reproduction:
    """Two levels: :attr:`verdicts` (each claim's direction and significance identical) and
    :attr:`numbers` (every value within its :func:`spread_tolerance`)."""

    verdicts: VerdictComparison
    numbers: Comparison
    #: Metrics one run records for no cell at all (code of another version: a metric added or
    #: removed), with their value counts; not compared, always reported. A metric both runs record
    #: but one lacks for some cell still fails (a lost value).
    metrics_only_run: dict[str, int] = dataclasses.field(default_factory=dict)
    metrics_only_reference: dict[str, int] = dataclasses.field(default_factory=dict)
    #: Front ends the two runs configure otherwise (label -> what differs): their cells are not
    #: compared at the number level (another computation), always reported.
    configured_otherwise: dict[str, str] = dataclasses.field(default_factory=dict)

    @property
    def same(self) -> bool:
        return self.verdicts.same and self.numbers.same

    def line(self) -> str:
        v = (f"verdicts: all {self.verdicts.compared} identical" if self.verdicts.same else
             f"verdicts: {len(self.verdicts.only_run) + len(self.verdicts.only_reference)} differ")
        n = self.numbers
        num = (f"numbers: all {n.compared:,} within tolerance" if n.same else
               f"numbers: {len(n.differ):,} of {n.compared:,} beyond tolerance"
               + (f", {len(n.status)} cells' status differs" if not n.status.empty else "")
               + (f", {len(n.only_run) + len(n.only_reference):,} values in one run only"
                  if n.only_run or n.only_reference else ""))
        extra = "".join(f"; {len(d)} metric(s) only the {who} records, not compared ({', '.join(sorted(d))})"
                        for who, d in (("run", self.metrics_only_run), ("reference", self.metrics_only_reference)) if d)
        if self.configured_otherwise:
            extra += (f"; {', '.join(self.configured_otherwise)} configured otherwise, their numbers not compared "
                      "(" + "; ".join(f"{k}: {v}" for k, v in self.configured_otherwise.items()) + ")")
        return (f"{n.run} against {n.reference}: {v}; {num}{extra} "
                f"({'reproduced' if self.same else 'NOT reproduced'})")

    def lines(self, limit: int = 30) -> list[str]:
        out = [self.line()]
        for who, d in (("run", self.metrics_only_run), ("reference", self.metrics_only_reference)):
            out += [f"  metric only the {who} records: {k} ({n:,} values)" for k, n in sorted(d.items())]
        out += [f"  verdict only in the run: {x}" for x in self.verdicts.only_run[:limit]]
        out += [f"  verdict only in the reference: {x}" for x in self.verdicts.only_reference[:limit]]
        out += self.numbers.lines(limit)[1:]
        return out


def _frontend(cell_id: str) -> str:
    """The front-end label of a cell id (``dataset/sequence/frontend/backend...``)."""
    parts = str(cell_id).split("/")
    return parts[2] if len(parts) > 2 else ""


def configured_otherwise(run_dir: str | Path, reference_dir: str | Path) -> dict[str, str]:
    """The front ends (labels) both runs have but with other parameters (their ``config.yaml``'s
    expanded front ends), each with what differs (``engine onnx_int8, reference onnx``): their cells
    are other computations, so their numbers are no reproduction of each other."""
    from bench.run.manifest import run_config

    def params(d: Path) -> dict[str, dict]:
        fes = (run_config(d).get("expanded") or {}).get("frontends") or []
        return {fe["label"]: fe.get("params") or {} for fe in fes if isinstance(fe, dict) and "label" in fe}

    a, b = params(Path(run_dir)), params(Path(reference_dir))
    out = {}
    for label in sorted(set(a) & set(b)):
        keys = sorted(k for k in set(a[label]) | set(b[label]) if a[label].get(k) != b[label].get(k))
        if keys:
            out[label] = "; ".join(f"{k} {a[label].get(k)}, reference {b[label].get(k)}" for k in keys)
    return out


def reproduce_across_machines(run_dir: str | Path, reference_dir: str | Path, share: float = SPREAD_SHARE
                              ) -> Reproduction:
    """The two-level comparison of a run made on another machine (module docstring). The cells of
    front ends the two runs configure otherwise (:func:`configured_otherwise`, e.g. another
    inference engine) are left out of the number level and named; the verdicts are compared in full."""
    run, ref = Path(run_dir), Path(reference_dir)
    tol = spread_tolerance(ref, share)
    a, b = read_non_timing(run), read_non_timing(ref)
    other = configured_otherwise(run, ref)
    if other:
        a = a[[_frontend(c) not in other for c in a.index.get_level_values(0)]]
        b = b[[_frontend(c) not in other for c in b.index.get_level_values(0)]]
    both = a.index.intersection(b.index)
    x, y = a.loc[both].to_numpy(), b.loc[both].to_numpy()
    t = tol.reindex(both).fillna(0.0).to_numpy()
    equal = (x == y) | (np.isnan(x) & np.isnan(y)) | (np.abs(x - y) <= t)
    exact = compare_runs(run, ref)
    if other:  # the exact comparison without those front ends' cells, as the number level
        exact = dataclasses.replace(
            exact, compared=len(both), only_run=[k for k in exact.only_run if _frontend(k[0]) not in other],
            only_reference=[k for k in exact.only_reference if _frontend(k[0]) not in other],
            status=exact.status[[_frontend(c) not in other for c in exact.status.cell_id]])
    bad = both[~equal]
    differ = pd.DataFrame({"cell_id": [i[0] for i in bad], "metric": [i[1] for i in bad],
                           "run": a.loc[bad].to_numpy(), "reference": b.loc[bad].to_numpy()})
    # values of a metric the other run records nowhere: another code version's metric set, set apart
    names_a, names_b = set(a.index.get_level_values(1)), set(b.index.get_level_values(1))
    new_a = [k for k in exact.only_run if k[1] not in names_b]
    new_b = [k for k in exact.only_reference if k[1] not in names_a]
    numbers = dataclasses.replace(exact, differ=differ,
                                  only_run=[k for k in exact.only_run if k[1] in names_b],
                                  only_reference=[k for k in exact.only_reference if k[1] in names_a])
    from collections import Counter

    return Reproduction(compare_verdicts(run, ref), numbers, dict(Counter(m for _, m in new_a)),
                        dict(Counter(m for _, m in new_b)), other)
