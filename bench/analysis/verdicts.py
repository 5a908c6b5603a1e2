"""The paper's headline claims as structured verdicts, drawn from a results folder's own files.

A :class:`Verdict` is one claim of RaGNNarok against Naive (Table II's clouds, tracking ATE,
re-acquisition from wrong starts; over trials and, where a dataset has three or more environments,
over environments), tested on the unit of replication, with one answer of :data:`ANSWERS`:

- ``yes``: the test is significant (p < 0.05) and favours the claim;
- ``no``: the test is significant and favours Naive;
- ``not significant``: p >= 0.05 (the line still says which side the test's statistic favours);
- ``not tested``: too few units to test (e.g. environments left after flagged reference maps).

The side a test favours is the side of its own statistic: for the sign test the side more units
favour (the mean difference breaks a tie), for the Wilcoxon signed-rank test the side with the
larger sum of signed ranks of the per-trial differences (the mean breaks a tie). Decision 0030.

Everything here is read from the folder a run wrote (``cells.csv``, each dataset's
``per_sequence.csv``, ``windows.csv.gz``, ``reference_maps.csv``, ``generalisation.csv``), so the
Summary of ``report.md`` and ``verdicts.csv`` are functions of the tidy results: ``rederive`` rewrites
them without a cache, and ``compare`` judges a run written before this module from its files.
Localization claims (tracking, re-acquisition) leave out the trials in reference maps flagged below
the stated quality, as the report's sections do; Table II's clouds do not use the map.
"""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.stats import rankdata

from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.stats import paired_comparison

#: The answers a verdict can give (module docstring).
ANSWERS = ("yes", "no", "not significant", "not tested")
#: The two sides of every headline claim: front-end labels and the names the lines give them.
REF, BASE = "ragnnarok", "naive"
NAMES = {REF: "RaGNNarok", BASE: "Naive", "neither": "neither"}
#: The group the headline claims are about (the paper's: floor plans the models never saw).
GROUP = "unseen"
#: Table II's metrics in the headline, with the words a line gives them.
CLOUD_METRICS = {"chamfer_mean": "Chamfer distance", "hausdorff_mean": "Hausdorff distance"}
ALPHA = 0.05


@dataclasses.dataclass(frozen=True)
class Verdict:
    """One claim's verdict. ``ref_better`` / ``base_better``: units whose difference favours each
    side; ``ref_value`` / ``base_value``: the two sides' means over the units (``value_unit``);
    ``context``: the back end and protocol (empty for Table II); ``note``: the power, and for an
    environment-level claim the verdict with flagged maps included."""

    dataset: str
    group: str
    unit: str  # "trials" or "environments"
    context: str
    claim: str
    answer: str
    favoured: str  # REF, BASE or "neither"
    ref_better: int
    base_better: int
    units: int
    test: str
    p: float
    ref_value: float = float("nan")
    base_value: float = float("nan")
    value_unit: str = ""
    note: str = ""
    pairs: int = 0  # paired observations behind the units (restarts of a re-acquisition claim)

    @property
    def key(self) -> tuple[str, str, str, str, str]:
        """What identifies the claim across runs: dataset, group, unit, context, claim."""
        return self.dataset, self.group, self.unit, self.context, self.claim

    @property
    def claim_text(self) -> str:
        """The claim without its counts (the same in any run): ``unseen, trials, ekf[p2p] tracking: ...``."""
        return f"{self.group}, {self.unit}{', ' + self.context if self.context else ''}: {self.claim}"

    @property
    def outcome(self) -> tuple[str, str]:
        """What a reproduction must repeat: the answer and the side the test favours."""
        return self.answer, self.favoured

    def evidence(self) -> str:
        """The counts, the means and the test, after the answer."""
        if self.answer == "not tested":
            return self.note
        verb = "ahead" if "re-acquires" in self.claim else "lower"
        fav, other = (self.favoured, BASE if self.favoured == REF else REF)
        if self.favoured == "neither":
            counts = f"no {self.unit[:-1]} favours either side (of {self.units})"
        elif "signed-rank" in self.test:
            counts = (f"{NAMES[fav]} {verb} by signed ranks over {self.units} {self.unit} ({self.unit} {verb}: "
                      f"RaGNNarok {self.ref_better}, Naive {self.base_better})")
        else:
            k, m = (self.ref_better, self.base_better) if fav == REF else (self.base_better, self.ref_better)
            counts = f"{NAMES[fav]} {verb} in {k} of {self.units} {self.unit} ({NAMES[other]} in {m})"
        means = ""
        if np.isfinite(self.ref_value) and np.isfinite(self.base_value):
            if self.value_unit == "%":
                means = (f", re-acquired {100 * self.ref_value:.0f} % vs {100 * self.base_value:.0f} %"
                         + (f" of {self.pairs} restarts" if self.pairs else ""))
            else:
                means = f", means {self.ref_value:.3f} vs {self.base_value:.3f}{' ' + self.value_unit if self.value_unit else ''}"
        note = f"; {self.note}" if self.note else ""
        return f"{counts}{means}, {self.test} p = {self.p:.2g}{note}"

    def line(self) -> str:
        """The Summary's line, in one fixed form:
        ``- `dataset` · group, N units[, context]: claim: answer, evidence``."""
        ctx = f", {self.context}" if self.context else ""
        return (f"- `{self.dataset}` · {self.group}, {self.units} {self.unit}{ctx}: {self.claim}: "
                f"{self.answer}, {self.evidence()}")

    def cell(self) -> str:
        """The answer, the favoured side and the test's p, for a table cell: ``no: Naive lower in 58
        of 70 trials, p = 2.2e-08``."""
        if self.answer == "not tested":
            return f"not tested: {self.note}".replace("|", "\\|")
        verb = "ahead" if "re-acquires" in self.claim else "lower"
        if self.favoured == "neither":
            side = f"no {self.unit[:-1]} favours either side"
        elif "signed-rank" in self.test:
            side = f"{NAMES[self.favoured]} {verb} by signed ranks over {self.units} {self.unit}"
        else:
            k = self.ref_better if self.favoured == REF else self.base_better
            side = f"{NAMES[self.favoured]} {verb} in {k} of {self.units} {self.unit}"
        return f"{self.answer}: {side}, p = {self.p:.2g}"


def _answer(significant: bool, favoured: str) -> str:
    if not significant:
        return "not significant"
    return "yes" if favoured == REF else ("no" if favoured == BASE else "not significant")


def _side(first: int, second: int, mean_gain: float) -> str:
    """REF where ``first`` > ``second`` (a tie: where the mean gain is positive), BASE the other way."""
    if first != second:
        return REF if first > second else BASE
    return REF if mean_gain > 0 else (BASE if mean_gain < 0 else "neither")


def _trial_verdict(dataset: str, context: str, claim: str, x: pd.Series, y: pd.Series, higher: bool,
                   value_unit: str) -> Verdict | None:
    """RaGNNarok's per-trial values ``x`` against Naive's ``y`` (indexed by sequence): the sign test."""
    j = x.index.intersection(y.index)
    a, b = x.loc[j].to_numpy(float), y.loc[j].to_numpy(float)
    ok = np.isfinite(a) & np.isfinite(b)
    a, b = a[ok], b[ok]
    if len(a) == 0:
        return None
    if len(a) == 1:
        return Verdict(dataset, GROUP, "trials", context, claim, "not tested", "neither", 0, 0, 1, "sign test",
                       float("nan"), float(a[0]), float(b[0]), value_unit, "one trial only: no paired test")
    pc = paired_comparison(a, b, higher_is_better=higher, unit="trials")
    gain = float(np.mean(a - b)) * (1 if higher else -1)
    fav = _side(pc.a_better, pc.b_better, gain)
    return Verdict(dataset, GROUP, "trials", context, claim, _answer(pc.significant, fav), fav, pc.a_better,
                   pc.b_better, pc.n_units, pc.test, pc.p, float(a.mean()), float(b.mean()), value_unit,
                   pc.power_note("RaGNNarok", "Naive", unit=f" {value_unit}" if value_unit else "").strip("[]"))


def _restart_verdict(dataset: str, context: str, w: pd.DataFrame) -> Verdict | None:
    """Re-acquisition of the same restarts: the Wilcoxon signed-rank test over trials."""
    key = ["sequence", "restart_id"]
    da = w[w.frontend == REF].set_index(key).success
    db = w[w.frontend == BASE].set_index(key).success
    j = da.index.intersection(db.index)
    if len(j) == 0:
        return None
    a, b = da.loc[j].to_numpy(float), db.loc[j].to_numpy(float)
    trials = np.asarray([s for s, _ in j])
    pc = paired_comparison(a, b, trials, higher_is_better=True)
    names, inv = np.unique(trials, return_inverse=True)
    per = np.bincount(inv, weights=a - b, minlength=len(names)) / np.bincount(inv, minlength=len(names))
    nz = per[per != 0]
    ranks = rankdata(np.abs(nz))  # midranks: sums in halves, compared as integers
    fav = _side(int(round(ranks[nz > 0].sum() * 2)), int(round(ranks[nz < 0].sum() * 2)), float(per.mean()))
    note = pc.power_note("RaGNNarok", "Naive", 100, " points").strip("[]")
    return Verdict(dataset, GROUP, "trials", context, "RaGNNarok re-acquires more often than Naive",
                   _answer(pc.significant, fav), fav, pc.a_better, pc.b_better, pc.n_units, pc.test, pc.p,
                   float(a.mean()), float(b.mean()), "%", note, len(a))


#: An environment-level claim of ``generalisation.csv`` -> (context, claim).
_ENV_CLAIMS = (
    (re.compile(r"^Table II: RaGNNarok's clouds are closer to the lidar than Naive's$"),
     lambda m: ("", "RaGNNarok lower Chamfer distance than Naive")),
    (re.compile(r"^tracking \((.+)\): RaGNNarok's ATE is below Naive's$"),
     lambda m: (f"{m[1]} tracking", "RaGNNarok lower ATE than Naive")),
    (re.compile(r"^(.+): RaGNNarok re-acquires more often than Naive \((.+)\)$"),
     lambda m: (f"{m[1]}, {m[2]}", "RaGNNarok re-acquires more often than Naive")),
)
#: The environment-level verdict words (bench.analysis.generalisation.Claim.holds) as answers.
_HOLDS = {"holds": "yes", "is reversed": "no", "points the paper's way, not significantly": "not significant",
          "does not hold, not significantly": "not significant", "no difference": "not significant"}


def _env_verdicts(dataset: str, t: pd.DataFrame) -> list[Verdict]:
    out = []
    for r in t[t.group == GROUP].itertuples():
        for pattern, words in _ENV_CLAIMS:
            m = pattern.match(str(r.claim))
            if m:
                context, claim = words(m)
                break
        else:  # a claim of another kind: not a headline
            continue
        n = int(r.environments)
        if not np.isfinite(r.sign_test_p):
            out.append(Verdict(dataset, GROUP, "environments", context, claim, "not tested", "neither", 0, 0, n,
                               "sign test", float("nan"), note=str(r.verdict).removeprefix("not tested: ")))
            continue
        higher = "re-acquires" in claim
        gain = float(r.mean_difference) * (1 if higher else -1)
        fav = _side(int(r.ragnnarok_better), int(r.naive_better), gain)
        note = []
        if np.isfinite(getattr(r, "detectable_difference", np.nan)):
            note.append(f"power: {n} environments detect |RaGNNarok - Naive| >= "
                        f"{(100 if higher else 1) * r.detectable_difference:.2g}{' points' if higher else ' m'} at 80 %")
        flagged = getattr(r, "environments_with_flagged_maps", np.nan)
        with_flagged = getattr(r, "verdict_with_flagged_maps", None)
        if isinstance(with_flagged, str) and np.isfinite(flagged) and int(flagged) != n:
            note.append(f"with the flagged maps' environments included ({int(flagged)}): "
                        f"{_HOLDS.get(with_flagged, with_flagged)}")
        out.append(Verdict(dataset, GROUP, "environments", context, claim, _answer(r.sign_test_p < ALPHA, fav), fav,
                           int(r.ragnnarok_better), int(r.naive_better), n, "sign test", float(r.sign_test_p),
                           note="; ".join(note)))
    return out


def dataset_verdicts(run_dir: str | Path, dataset: str, cells: pd.DataFrame | None = None) -> list[Verdict]:
    """The headline verdicts of one dataset of a results folder (module docstring), in the Summary's
    order: Table II, tracking per EKF back end, re-acquisition per protocol, then over environments."""
    from bench.analysis.generalisation import flagged_maps, map_flags

    run_dir = Path(run_dir)
    out_dir = run_dir / dataset
    cells = pd.read_csv(run_dir / "cells.csv", low_memory=False) if cells is None else cells
    mine = cells[(cells.dataset == dataset) & (cells.status == "ok")]
    flagged = set(flagged_maps(map_flags(out_dir)))
    out: list[Verdict] = []
    ps = out_dir / "per_sequence.csv"
    if ps.exists():
        t = pd.read_csv(ps)
        t = t[t.group == GROUP]
        for metric, words in CLOUD_METRICS.items():
            if metric in t:
                v = _trial_verdict(dataset, "", f"RaGNNarok lower {words} than Naive",
                                   t[t.frontend == REF].set_index("sequence")[metric],
                                   t[t.frontend == BASE].set_index("sequence")[metric], False, "m")
                out += [v] if v else []
    if "ate_tr_mean" in mine:
        tr = mine[(mine.protocol == "tracking") & mine.backend.astype(str).str.startswith("ekf")
                  & (mine.group == GROUP) & ~mine.environment.isin(flagged)]
        for be in dict.fromkeys(tr.backend):
            b = tr[tr.backend == be]
            v = _trial_verdict(dataset, f"{be} tracking", "RaGNNarok lower ATE than Naive",
                               b[b.frontend == REF].set_index("sequence").ate_tr_mean,
                               b[b.frontend == BASE].set_index("sequence").ate_tr_mean, False, "m")
            out += [v] if v else []
    wf = out_dir / "windows.csv.gz"
    if wf.exists():
        win = pd.read_csv(wf)
        win = win[(win.group == GROUP) & ~win.environment.isin(flagged)] if "environment" in win else win[win.group == GROUP]
        for be in dict.fromkeys(win.backend):
            v = _restart_verdict(dataset, str(be), win[win.backend == be])
            out += [v] if v else []
    g = out_dir / "generalisation.csv"
    if g.exists():
        out += _env_verdicts(dataset, pd.read_csv(g))
    return out


def run_verdicts(run_dir: str | Path) -> list[Verdict]:
    """Every dataset's headline verdicts: ``verdicts.csv`` where the run wrote one, otherwise drawn
    from the folder's files (a run written before verdicts were structured)."""
    run_dir = Path(run_dir)
    f = run_dir / FILE
    if f.exists():
        return read_verdicts(f)
    if not (run_dir / "cells.csv").exists():
        return []
    cells = pd.read_csv(run_dir / "cells.csv", low_memory=False)
    return [v for ds in dict.fromkeys(cells.dataset.astype(str)) if (run_dir / ds).is_dir()
            for v in dataset_verdicts(run_dir, ds, cells)]


#: The structured verdicts' file in a run folder.
FILE = "verdicts.csv"
_FIELDS = [f.name for f in dataclasses.fields(Verdict)]


def write_verdicts(verdicts: list[Verdict], path: str | Path) -> Path:
    """``verdicts.csv``: one row per verdict, the columns of :class:`Verdict`."""
    frame = pd.DataFrame([dataclasses.asdict(v) for v in verdicts], columns=_FIELDS)
    atomic_write_text(Path(path), frame.to_csv(index=False))
    return Path(path)


def read_verdicts(path: str | Path) -> list[Verdict]:
    """The verdicts of a ``verdicts.csv``, as written (one clear error naming a missing column)."""
    t = pd.read_csv(path, keep_default_na=False, na_values={"p": [""], "ref_value": [""], "base_value": [""]})
    missing = [c for c in _FIELDS if c not in t.columns]
    if missing:
        raise ValueError(f"{path}: not a verdicts table (missing column(s) {', '.join(missing)})")
    out = []
    for r in t[_FIELDS].to_dict("records"):
        for k in ("ref_better", "base_better", "units", "pairs"):
            r[k] = int(r[k])
        for k in ("p", "ref_value", "base_value"):
            r[k] = float(r[k])
        out.append(Verdict(**{k: (str(v) if isinstance(v, str) else v) for k, v in r.items()}))
    return out


def summary_span(text: str) -> tuple[int, int]:
    """Where a report's ``## Summary`` section (the headline verdicts) starts (its heading) and ends
    (the next ``## ``); an empty span where it has none."""
    if "\n## Summary\n" not in text:
        return 0, 0
    start = text.index("\n## Summary\n") + 1
    end = text.find("\n## ", start + 3)
    return start, len(text) if end < 0 else end + 1
