"""Does a claim hold across floor plans? Verdicts with the environment as the unit of replication.

The trials of one environment share its floor plan, so a claim about unseen environments is tested
over environments: each environment's trials are averaged into one paired difference (RaGNNarok
minus the other front end), and the verdict is an exact sign test over environments with a
bootstrap interval that resamples environments (:func:`ragnnarok.stats.paired_comparison`). The
claims are the paper's: Table II's ordering (Chamfer), tracking (ATE), re-acquisition from
kidnapped starts by initial error (and pooled at 1 m or more), and perturbed starts.

Inputs are the per-trial tables the report already builds: Table II's per-sequence rows, Table
III's :func:`bench.table3.per_sequence` and the restart windows (:func:`bench.relocalization.window_table`),
each with a sequence-to-environment map.

A reference map flagged below the stated quality (``reference_maps.csv``'s ``flag``) measures the map
pipeline, not the front ends: its environments are left out of every verdict by default, and each
verdict with them included is given beside it (:func:`claims_with_maps`). Each claim states its
power: how many of its environments must favour one side for the sign test to reach 0.05, and,
for the map-dependent claims, how the per-environment difference follows the map's mapping error
(Spearman's rho over environments).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.stats import PairedComparison, needed_for_significance, paired_comparison

#: Fewer environments than this in a group: no environment-level section (a sign test over two
#: environments cannot reach 0.05).
MIN_ENVIRONMENTS = 3


@dataclass(frozen=True)
class Claim:
    """One claim tested over environments: ``diff`` holds the per-environment mean difference."""

    group: str
    claim: str
    metric: str
    higher_is_better: bool
    diff: pd.Series  # index: environment
    test: PairedComparison

    @property
    def holds(self) -> str:
        """The verdict in the direction of the test (the side more environments favour; the mean
        difference only breaks a tie, since one environment can dominate a mean)."""
        a, b, d = self.test.a_better, self.test.b_better, self.test.mean_diff
        if a == b:
            good = (d > 0) if self.higher_is_better else (d < 0)
            if d == 0:
                return "no difference"
        else:
            good = a > b
        if self.test.significant:
            return "holds" if good else "is reversed"
        return "points the paper's way, not significantly" if good else "does not hold, not significantly"


def _per_env(x: pd.DataFrame, value: str, env_of: dict[str, str]) -> pd.Series:
    e = x.sequence.map(env_of)
    return x.assign(environment=e).groupby("environment")[value].mean()


def _compare(group: str, claim: str, metric: str, a: pd.Series, b: pd.Series, higher: bool) -> Claim | None:
    j = a.index.intersection(b.index)
    if len(j) < MIN_ENVIRONMENTS:
        return None
    x, y = a.loc[j].to_numpy(float), b.loc[j].to_numpy(float)
    pc = paired_comparison(x, y, higher_is_better=higher, unit="environments")
    return Claim(group, claim, metric, higher, pd.Series(x - y, index=j), pc)


def environment_claims(env_of: dict[str, str], pc_per_seq: pd.DataFrame | None, traj_per_seq: pd.DataFrame | None,
                       win: pd.DataFrame | None, ref: str = "ragnnarok", base: str = "naive") -> list[Claim]:
    """Every claim of ``ref`` against ``base`` that has at least :data:`MIN_ENVIRONMENTS`
    environments in a group, tested over environments."""
    out: list[Claim] = []
    groups: list[str] = []
    for t in (pc_per_seq, traj_per_seq, win):
        if t is not None and len(t):
            groups += list(t.group)
    from ragnnarok.eval.table2 import group_order

    for g in group_order(groups):
        def lower(t: pd.DataFrame, claim: str, metric: str) -> None:
            """A claim that RaGNNarok's per-environment ``metric`` is below Naive's."""
            c = _compare(g, claim, metric, _per_env(t[t.frontend == ref], metric, env_of),
                         _per_env(t[t.frontend == base], metric, env_of), False)
            out.extend([c] if c else [])

        if pc_per_seq is not None and len(pc_per_seq):
            lower(pc_per_seq[pc_per_seq.group == g], "Table II: RaGNNarok's clouds are closer to the lidar than "
                  "Naive's", "chamfer_mean")
        if traj_per_seq is not None and len(traj_per_seq):
            t = traj_per_seq[traj_per_seq.group == g]
            for be in dict.fromkeys(t.backend):
                lower(t[t.backend == be], f"tracking ({be}): RaGNNarok's ATE is below Naive's", "ate_tr_mean")
        if win is not None and len(win):
            w = win[win.group == g]
            for be in dict.fromkeys(w.backend):
                wb = w[w.backend == be]
                proto = str(wb.protocol.iloc[0]) if "protocol" in wb else ""
                slices = [("all starts", wb)]
                if proto == "kidnapped":
                    slices += [(f"{m:g} m / {d:g} deg", s) for (m, d), s in wb.groupby(["magnitude_m", "magnitude_deg"])]
                    slices.append(("1 m or more", wb[wb.magnitude_m >= 1.0]))
                for name, s in slices:
                    if s.empty:
                        continue
                    env = lambda x: x.groupby("environment").success.mean()  # noqa: E731
                    c = _compare(g, f"{be}: RaGNNarok re-acquires more often than Naive ({name})", "success",
                                 env(s[s.frontend == ref]), env(s[s.frontend == base]), True)
                    out += [c] if c else []
    return out


def needs_text(n: int, untied: int) -> str:
    """The *needs* cell: ``24 of 35``; where environments tie (the sign test counts only the untied),
    also what the untied ones need: ``24 of 35; 10 of the 11 untied``. Where no count reaches p <
    0.05: ``not possible with 3``."""
    def of(m: int, the: str = "") -> str:
        k = needed_for_significance(m)
        return f"{k} of {the}{m}" if k is not None else f"not possible with {the}{m}"

    return of(n) if untied >= n else f"{of(n)}; {of(untied, 'the ')} untied"


def _detects(test: PairedComparison) -> str:
    """The *detects* cell: the smallest |mean difference| the test finds with 80 % power
    (:meth:`ragnnarok.stats.PairedComparison.detectable`), or why none."""
    d = test.detectable()
    return f"±{d:.2g}" if d is not None else f"nothing with {test.n_units}"


def map_flags(out: Path) -> pd.DataFrame | None:
    """The dataset's reference-map table (``reference_maps.csv``: environment, mapping ATE, flag)."""
    f = Path(out) / "reference_maps.csv"
    return pd.read_csv(f) if f.exists() else None


@dataclass(frozen=True)
class MapAdjusted:
    """The claims without the flagged maps' environments (the verdicts), the same claims with them,
    the flagged environments and why, and each environment's mapping ATE (m)."""

    claims: list[Claim]
    with_flagged: list[Claim]
    flagged: dict[str, str]
    mapping_ate: pd.Series


def flagged_maps(maps: pd.DataFrame | None) -> dict[str, str]:
    """The environments whose reference map is flagged below the stated quality, and why (a map
    built before map scoring is not flagged)."""
    return {} if maps is None else {str(r.environment): str(r.flag) for r in maps.itertuples() if r.flag != "ok"
                                    and not str(r.flag).startswith("not scored")}


def claims_with_maps(env_of: dict[str, str], maps: pd.DataFrame | None, pc_per_seq: pd.DataFrame | None,
                     traj_per_seq: pd.DataFrame | None, win: pd.DataFrame | None) -> MapAdjusted:
    """:func:`environment_claims` with the localization claims (tracking, re-acquisition: they run in
    the reference map) over the environments whose map is not flagged, and every claim over all
    environments. Table II's clouds do not use the map: its claim keeps every environment."""
    flagged = flagged_maps(maps)
    ate = pd.Series(dtype=float) if maps is None else maps.set_index("environment").mapping_ate_m.astype(float)
    everything = environment_claims(env_of, pc_per_seq, traj_per_seq, win)
    if not flagged:
        return MapAdjusted(everything, everything, {}, ate)
    bad_seq = {s for s, e in env_of.items() if e in flagged}
    tr = None if traj_per_seq is None else traj_per_seq[~traj_per_seq.sequence.isin(bad_seq)]
    w = None if win is None else win[~win.environment.isin(set(flagged))]
    return MapAdjusted(environment_claims(env_of, pc_per_seq, tr, w), everything, flagged, ate)


def _map_dependence(c: Claim, ate: pd.Series) -> tuple[float, float]:
    """Spearman's rho (and p) of the claim's per-environment difference against the mapping ATE."""
    from scipy.stats import spearmanr

    j = c.diff.index.intersection(ate.index)
    if len(j) < 5 or c.claim.startswith("Table II"):  # point clouds do not use the map
        return float("nan"), float("nan")
    r = spearmanr(c.diff.loc[j].to_numpy(float), ate.loc[j].to_numpy(float))
    return float(r.statistic), float(r.pvalue)


def claims_table(claims: list[Claim], adjusted: MapAdjusted | None = None) -> pd.DataFrame:
    rows = []
    other = {(c.group, c.claim): c for c in (adjusted.with_flagged if adjusted else [])}
    for c in claims:
        untied = c.test.a_better + c.test.b_better
        row = {"group": c.group, "claim": c.claim, "metric": c.metric, "environments": c.test.n,
               "ragnnarok_better": c.test.a_better, "naive_better": c.test.b_better,
               "needed_for_p05": needed_for_significance(c.test.n),
               "untied": untied, "needed_of_untied_for_p05": needed_for_significance(untied),
               "mean_difference": c.test.mean_diff, "ci_lo": c.test.ci[0], "ci_hi": c.test.ci[1],
               "detectable_difference": c.test.detectable(), "sign_test_p": c.test.p, "verdict": c.holds}
        if adjusted is not None:
            o = other.get((c.group, c.claim))
            rho, p = _map_dependence(c, adjusted.mapping_ate)
            row.update({"environments_with_flagged_maps": o.test.n if o else float("nan"),
                        "verdict_with_flagged_maps": o.holds if o else "",
                        "spearman_vs_mapping_ate": rho, "spearman_p": p})
        rows.append(row)
    for o, k in untested_claims(claims, adjusted):  # after the tested ones: a writer zips those with its claims
        rows.append({"group": o.group, "claim": o.claim, "metric": o.metric, "environments": k,
                     "ragnnarok_better": float("nan"), "naive_better": float("nan"), "needed_for_p05": None,
                     "mean_difference": float("nan"), "ci_lo": float("nan"), "ci_hi": float("nan"),
                     "detectable_difference": float("nan"), "sign_test_p": float("nan"), "verdict": untested_verdict(k),
                     "environments_with_flagged_maps": o.test.n, "verdict_with_flagged_maps": o.holds,
                     "spearman_vs_mapping_ate": float("nan"), "spearman_p": float("nan")})
    return pd.DataFrame(rows)


def untested_claims(claims: list[Claim], adjusted: MapAdjusted | None) -> list[tuple[Claim, int]]:
    """The claims tested with the flagged maps' environments that have too few environments without
    them (:data:`MIN_ENVIRONMENTS`) to be tested, each with that count: shown, not silently dropped."""
    if adjusted is None:
        return []
    have = {(c.group, c.claim) for c in claims}
    return [(o, len(set(o.diff.index) - set(adjusted.flagged))) for o in adjusted.with_flagged
            if (o.group, o.claim) not in have]


def untested_verdict(k: int) -> str:
    return f"not tested: {k} environment(s) without a flagged map (a claim needs {MIN_ENVIRONMENTS})"


def _short(claim: str) -> str:
    """A claim as a figure's row label."""
    for long, short in (("RaGNNarok re-acquires more often than Naive", "re-acquisition"),
                        ("RaGNNarok's ATE is below Naive's", "ATE"),
                        ("RaGNNarok's clouds are closer to the lidar than Naive's", "Chamfer")):
        claim = claim.replace(long, short)
    return claim


def claims_figure(claims: list[Claim], stem: Path) -> None:
    """Per-environment differences (RaGNNarok - Naive), one row per claim: the spread across plans."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bench.palette import save_figure

    fig, ax = plt.subplots(figsize=(8.5, 0.42 * len(claims) + 1.2))
    rng = np.random.default_rng(0)
    for k, c in enumerate(claims):
        d = c.diff.to_numpy(float)
        sign = 1.0 if c.higher_is_better else -1.0  # plot "RaGNNarok better" to the right
        scale = np.nanmax(np.abs(d)) or 1.0
        y = k + rng.uniform(-0.15, 0.15, len(d))
        ax.scatter(sign * d / scale, y, s=10, c=np.where(sign * d > 0, "tab:green", "tab:red"), alpha=0.8)
        ax.plot([sign * c.test.mean_diff / scale], [k], "k|", ms=14)
    ax.axvline(0, color="0.4", lw=0.8)
    ax.set_yticks(range(len(claims)), [f"{c.group}: {_short(c.claim)} (p = {c.test.p:.2g})" for c in claims], fontsize=7)
    ax.set_xlabel("per-environment difference, scaled per row (right: RaGNNarok better; |: mean)")
    ax.invert_yaxis()
    ax.grid(alpha=0.3, axis="x")
    fig.tight_layout()
    save_figure(fig, stem, dpi=110)
    plt.close(fig)


def write_generalisation(claims: list[Claim] | MapAdjusted, out: Path, dataset: str, figures: bool = True,
                         control: str | None = None, control_at: Path | None = None) -> list[str]:
    """``generalisation.{csv,md}`` (and the figure); returns the report's lines (empty without claims).
    With a :class:`MapAdjusted`, the verdicts leave the flagged maps' environments out and the table
    gives the verdict with them beside each, and the difference's dependence on the mapping error."""
    adjusted = claims if isinstance(claims, MapAdjusted) else None
    claims = adjusted.claims if adjusted is not None else claims
    if not claims and not untested_claims(claims, adjusted):
        return []
    t = claims_table(claims, adjusted)
    atomic_write_text(out / "generalisation.csv", t.to_csv(index=False))
    lines = ["Each environment's trials are averaged into one paired difference (RaGNNarok - Naive); the "
             "verdict is an exact sign test over environments (the unit of replication for a claim about unseen "
             "floor plans), with a bootstrap 95 % CI of the mean difference that resamples environments. "
             "*needs*: how many of the environments must favour one side for p < 0.05 (the test's power: a "
             "claim with fewer environments cannot be significant); where some environments tie, also how many "
             "of the untied ones must (the sign test counts only those). *detects*: the smallest mean difference "
             "(in the claim's units) the sign test over these environments finds with 80 % power at p < 0.05, "
             "from the spread of the per-environment differences (exact for the sign test under normal "
             "differences; ragnnarok.stats.detectable_difference).", ""]
    if adjusted is not None and adjusted.flagged:
        lines += [f"**Reference maps flagged below the stated quality are left out of the localization verdicts** "
                  "(tracking, re-acquisition; Table II's clouds do not use the map): "
                  + "; ".join(f"{e} ({why})" for e, why in sorted(adjusted.flagged.items()))
                  + ". The verdict with them included is in the last columns.", ""]
    with_maps = adjusted is not None and adjusted.flagged
    head = ("| group | claim | environments | RaGNNarok / Naive better | needs | mean difference [95 % CI] | detects (80 % "
            "power) | sign test p | verdict |")
    rule = "|---|---|---|---|---|---|---|---|---|"
    if adjusted is not None:
        head += " difference vs mapping ATE (Spearman rho, p) |"
        rule += "---|"
    if with_maps:
        head += " with flagged maps (environments: verdict) |"
        rule += "---|"
    lines += [head, rule]
    for c, r in zip(claims, t.itertuples()):
        row = (f"| {c.group} | {c.claim} | {c.test.n} | {c.test.a_better} / {c.test.b_better} | "
               f"{needs_text(c.test.n, c.test.a_better + c.test.b_better)} | "
               f"{c.test.mean_diff:+.3g} [{c.test.ci[0]:+.3g}, {c.test.ci[1]:+.3g}] | {_detects(c.test)} | "
               f"{c.test.p:.2g} | {c.holds} |")
        if adjusted is not None:
            row += (" - |" if not np.isfinite(r.spearman_vs_mapping_ate)
                    else f" {r.spearman_vs_mapping_ate:+.2f}, {r.spearman_p:.2g} |")
        if with_maps:
            row += (f" {int(r.environments_with_flagged_maps)}: {r.verdict_with_flagged_maps} |"
                    if r.verdict_with_flagged_maps else " - |")
        lines.append(row)
    for o, k in untested_claims(claims, adjusted):
        lines.append(f"| {o.group} | {o.claim} | {k} | - | - | - | - | - | {untested_verdict(k)} | - |"
                     + (f" {o.test.n}: {o.holds} |" if with_maps else ""))
    lines += control_lines(t, control, control_at)
    atomic_write_text(out / "generalisation.md", "\n".join(["# Generalisation across environments", ""] + lines) + "\n")
    if figures:
        claims_figure(claims, out / "generalisation")
        lines += ["", f"![per-environment differences]({dataset}/generalisation.png) "
                      f"([svg]({dataset}/generalisation.svg))"]
    return lines


def control_lines(own: pd.DataFrame, control: str | None, control_csv: Path | None) -> list[str]:
    """The environment-level claims of this run (``own``: its ``generalisation.csv``) beside the same
    claims in the control run ``control`` (its ``generalisation.csv`` at ``control_csv``): a table, or
    one line saying the control run is missing."""
    if not control:
        return []
    if control_csv is None or not control_csv.exists():
        return ["", f"**Control** `{control}`: no run beside this one ({control_csv}); its matrix gives this "
                "section the same claims under the control condition.", ""]
    other = pd.read_csv(control_csv)
    ctl = {(r.group, r.claim): r for r in other.itertuples()}

    def cell(r) -> str:
        if not np.isfinite(r.sign_test_p):
            return r.verdict
        return f"{r.verdict}, {int(r.ragnnarok_better)} / {int(r.naive_better)}, p = {r.sign_test_p:.2g}"

    lines = ["", f"**Control: the same claims in `{control}`** (that run's own verdicts, the same environments' "
             "trials under the control condition; the two runs are not tested against each other):", "",
             f"| group | claim | this run: verdict, RaGNNarok / Naive better, p | {control} |", "|---|---|---|---|"]
    for r in own.itertuples():
        c = ctl.get((r.group, r.claim))
        lines.append(f"| {r.group} | {r.claim} | {cell(r)} | {cell(c) if c is not None else 'not in that run'} |")
    return lines + [""]


def control_csv(results_dir: Path, control: str | None, dataset: str) -> Path | None:
    """Where the control run's environment-level claims of ``dataset`` are (None without a control)."""
    return Path(results_dir) / control / dataset / "generalisation.csv" if control else None


def run_control(run_dir: Path) -> str | None:
    """The ``control`` of the matrix a finished run ran (its dumped ``config.yaml``)."""
    from bench.manifest import run_config

    return run_config(run_dir).get("control")


def rederive_generalisation(run_dir: str | Path, control: str | None = None) -> list[Path]:
    """Rewrite a finished run's environment-level claims (``generalisation.{csv,md}`` and the figure)
    from its own committed tables: Table II's ``per_sequence.csv``, the tracking cells' ATE in
    ``cells.csv`` and the restart windows. No cache is needed. ``control``: the control run beside
    it (default: the run's matrix's ``control``)."""
    run_dir = Path(run_dir)
    cells = pd.read_csv(run_dir / "cells.csv")
    control = control or run_control(run_dir)
    written: list[Path] = []
    for g in sorted(run_dir.glob("*/generalisation.csv")):
        out = g.parent
        ds = out.name
        mine = cells[(cells.dataset == ds) & (cells.status == "ok")]
        env_of = dict(zip(mine.sequence, mine.environment))
        pc = pd.read_csv(out / "per_sequence.csv") if (out / "per_sequence.csv").exists() else None
        tr = mine[(mine.protocol == "tracking") & mine.backend.str.startswith("ekf") & mine.ate_tr_mean.notna()]
        tps = tr[["frontend", "backend", "group", "sequence", "ate_tr_mean"]]
        win = pd.read_csv(out / "windows.csv.gz") if (out / "windows.csv.gz").exists() else None
        lines = write_generalisation(claims_with_maps(env_of, map_flags(out), pc, tps, win), out, ds,
                                     figures=(out / "generalisation.png").exists(), control=control,
                                     control_at=control_csv(run_dir.parent, control, ds))
        written += [out / "generalisation.csv", out / "generalisation.md", out / "generalisation.png",
                    out / "generalisation.svg"]
        report = run_dir / "report.md"
        if lines and report.exists():  # the report's section, as the report writes it
            text = report.read_text()
            head = f"### Generalisation across environments (the environment as the unit): [`md`]({ds}/generalisation.md)"
            start = text.find(head)
            if start >= 0:
                body = text.index("\n\n", start) + 2
                ends = [i for i in (text.find("\n### ", body), text.find("\n## ", body)) if i >= 0]
                end = min(ends) if ends else len(text)
                text = text[:body] + "\n".join(lines + [""]) + text[end:]
                atomic_write_text(report, text)
                written.append(report)
    return [w for w in dict.fromkeys(written) if w.exists()]
