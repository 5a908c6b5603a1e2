"""The re-acquisition tables and figures: localizers restarted from wrong poses (Table III under a
discriminating protocol), the convergence basin, per-trial distributions, paired statistics.

Input: the runner's records of localizer cells whose protocol is not ``tracking``; each cell
stores one row per restart window (``win_*`` arrays). Restarts are paired across front ends:
every front end gets the same restart times and start poses on a sequence (the protocol's
seeds depend on the sequence only), so "A re-acquires more often than B" is tested on pairs
of the same restart, but the restarts of one trial share its map, path, odometry errors and ghosts,
so they are not independent: the trial is the unit of replication. Each verdict is a Wilcoxon
signed-rank test over the per-trial differences of the re-acquisition rate, with a bootstrap CI
of the mean paired difference that resamples whole trials; the restart-level counts are shown as
description only. Success-rate CIs resample trials too.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from bench.cache import Cache
from bench.records import POINTCLOUD, CellRecord
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.eval.table2 import BASELINES, fmt_number, group_order
from ragnnarok.stats import bootstrap_mean_ci, paired_comparison

CONVENTIONS = ("A restart window runs the localizer from a seeded wrong pose for its window; a frame is locked "
               "when its position error is within the protocol's lock distance and its heading error within the "
               "lock angle; a window is a success when every frame of its last settle seconds is locked; time to "
               "re-acquire = from the restart to the start of the final locked stretch (successes only); ATE while "
               "locked pools the locked frames, ATE overall all frames (frame-weighted means). 95 % CIs: bootstrap "
               "over trials. Verdicts: Wilcoxon signed-rank test over trials (each trial's restarts pooled into "
               "its re-acquisition rate; the trial is the unit of replication), restart counts as description.")

#: The rows a reader compares RaGNNarok with (baselines, ablations, references), in table order.
COMPARE = {**BASELINES, "ragnnarok_velocity": "the velocity-only ablation", "ragnnarok_grid": "the grid-only ablation",
           "oracle": "the ghost-free oracle", "lidar": "lidar"}


def window_table(records: list[CellRecord], cache: Cache) -> pd.DataFrame:
    """One row per restart window of every protocol cell."""
    rows = []
    for r in records:
        if not r.ok or r.backend == POINTCLOUD or r.protocol == "tracking":
            continue
        a = cache.get_arrays("cells", r.key)
        if a is None or "win_success" not in a:
            continue
        n = len(a["win_success"])
        df = pd.DataFrame({k[4:]: a[k] for k in a if k.startswith("win_") and a[k].ndim == 1 and len(a[k]) == n})
        df.insert(0, "restart_id", np.arange(n))
        for k, v in (("frontend", r.frontend), ("backend", r.backend), ("protocol", r.protocol),
                     ("sequence", r.sequence), ("group", r.group), ("environment", r.environment),
                     ("dataset", r.dataset)):
            df.insert(0, k, v)
        rows.append(df)
    return pd.concat(rows, ignore_index=True) if rows else pd.DataFrame()


def _ci(r) -> str:
    """A success-rate CI for a table cell ("one trial" where a trial bootstrap cannot give one)."""
    if r.get("trials", 2) < 2:
        return "one trial"
    return f"{r.success_lo:.0%}-{r.success_hi:.0%}"


def _wmean(x: pd.Series, w: pd.Series) -> float:
    ok = np.isfinite(x) & (w > 0)
    return float((x[ok] * w[ok]).sum() / w[ok].sum()) if ok.any() else float("nan")


def aggregate(win: pd.DataFrame, labels: list[str] | None = None) -> pd.DataFrame:
    """Rows per (front end, back end, group): success rate with a trial-bootstrap CI, median time to
    re-acquire, ATE/RTE while locked and overall, lost share."""
    if win.empty:
        return pd.DataFrame()
    labels = labels or list(dict.fromkeys(win.frontend))
    rows = []
    for (fe, be, g), d in sorted(win.groupby(["frontend", "backend", "group"]),
                                 key=lambda kv: (labels.index(kv[0][0]) if kv[0][0] in labels else 99, kv[0][1],
                                                 group_order(list(win.group)).index(kv[0][2]))):
        m, lo, hi = bootstrap_mean_ci(d.success.to_numpy(), d.sequence.to_numpy())
        succ = d.success > 0.5
        rows.append({"frontend": fe, "backend": be, "group": g, "trials": d.sequence.nunique(), "windows": len(d),
                     "success_rate": m, "success_lo": lo, "success_hi": hi,
                     "reacquire_s_median": float(d.reacquire_s[succ].median()) if succ.any() else float("nan"),
                     "ate_locked_m": _wmean(d.ate_locked_m, d.locked_frames), "ate_all_m": _wmean(d.ate_all_m, d.frames),
                     "rte_all_m": _wmean(d.rte_all_m, d.frames - 1), "locked_share": float(d.locked_frames.sum() / d.frames.sum()),
                     "lost_share": _wmean(d.lost_share, d.frames)})
    return pd.DataFrame(rows)


def basin(win: pd.DataFrame) -> pd.DataFrame:
    """Success rate (trial-bootstrap CI) per front end, back end, group and initial error magnitude."""
    rows = []
    for (fe, be, g, mm, md), d in win.groupby(["frontend", "backend", "group", "magnitude_m", "magnitude_deg"]):
        m, lo, hi = bootstrap_mean_ci(d.success.to_numpy(), d.sequence.to_numpy())
        rows.append({"frontend": fe, "backend": be, "group": g, "magnitude_m": mm, "magnitude_deg": md,
                     "windows": len(d),
                     "trials": d.sequence.nunique(),
                     "success_rate": m, "success_lo": lo, "success_hi": hi})
    return pd.DataFrame(rows)


def _pairs(win: pd.DataFrame, a: str, b: str, backend: str, group: str, col: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    key = ["sequence", "restart_id"]
    da = win[(win.frontend == a) & (win.backend == backend) & (win.group == group)].set_index(key)[col]
    db = win[(win.frontend == b) & (win.backend == backend) & (win.group == group)].set_index(key)[col]
    j = da.index.intersection(db.index)
    return da.loc[j].to_numpy(float), db.loc[j].to_numpy(float), np.asarray([s for s, _ in j])


def paired_checks(win: pd.DataFrame, ref: str = "ragnnarok") -> list[str]:
    """"RaGNNarok re-acquires more often than X" for every X present, per back end and group, with
    the paired test's verdict (a line with "NOT" is a difference from the paper's ordering)."""
    out = []
    if win.empty or ref not in set(win.frontend):
        return out
    for be in dict.fromkeys(win.backend):
        for g in group_order(list(win.group)):
            for fe, name in COMPARE.items():
                if fe == ref or fe not in set(win.frontend):
                    continue
                a, b, cl = _pairs(win, ref, fe, be, g, "success")
                if len(a) == 0:
                    continue
                pc = paired_comparison(a, b, cl, higher_is_better=True)
                better = a.mean() > b.mean()
                word = "above" if better else ("equal to" if a.mean() == b.mean() else "NOT above")
                paper = " (paper: above)" if fe in BASELINES else ""
                out.append(f"{g}, {be}: RaGNNarok's re-acquisition rate {a.mean():.1%} is {word} {name}'s "
                           f"{b.mean():.1%}{paper}; {pc.verdict('RaGNNarok', name)}.")
    return out


def verdict(win: pd.DataFrame, ref: str = "ragnnarok", base: str = "naive") -> list[str]:
    """Plain answers to "does the paper's ordering (RaGNNarok re-acquires more often than Naive)
    appear?", per back end and group, with the paired test over the same restarts and the split by
    initial error (an asterisk marks a magnitude where the paired test over trials is significant at
    0.05)."""
    if win.empty or not {ref, base} <= set(win.frontend):
        return []
    out = []
    for be in dict.fromkeys(win.backend):
        for g in group_order(list(win.group)):
            a, b, cl = _pairs(win, ref, base, be, g, "success")
            if len(a) == 0:
                continue
            pc = paired_comparison(a, b, cl, higher_is_better=True)
            d = float(a.mean() - b.mean())
            if pc.significant:
                word = "appears (significant)" if d > 0 else "is reversed (significant): Naive re-acquires more often"
            elif d > 0:
                word = "points the paper's way but is not significant"
            elif d < 0:
                word = "is reversed, not significantly"
            else:
                word = "does not appear: no difference"
            split = []
            w = win[(win.backend == be) & (win.group == g)]
            for (mm, md), wm in w.groupby(["magnitude_m", "magnitude_deg"]):
                x, y, c = _pairs(wm, ref, base, be, g, "success")
                if len(x):
                    star = "*" if paired_comparison(x, y, c, higher_is_better=True).significant else ""
                    split.append(f"{mm:g} m / {md:g} deg {x.mean():.0%} vs {y.mean():.0%}{star}")
            out.append(f"{g}, {be}: RaGNNarok re-acquires {a.mean():.0%} of {len(a)} restarts, Naive {b.mean():.0%} "
                       f"({100 * d:+.0f} points; Wilcoxon signed-rank test over {pc.n_units} {pc._unit(pc.n_units)} "
                       f"p = {pc.p:.2g}, "
                       f"RaGNNarok ahead in {pc.a_better} trials, Naive in {pc.b_better}; restarts: "
                       f"{pc.pairs_a_better} vs {pc.pairs_b_better} discordant): the paper's ordering {word} "
                       f"{pc.power_note('RaGNNarok', 'Naive', 100, ' points')}. "
                       "By initial error (* significant over trials): " + "; ".join(split) + ".")
    return out


def write_relocalization(win: pd.DataFrame, out: Path, labels: list[str], figures: bool = True,
                         per_trial_ate: pd.DataFrame | None = None, weak: dict[str, str] | None = None,
                         verdict_win: pd.DataFrame | None = None) -> list[str]:
    """``relocalization.{md,csv,tex}``, ``basin.csv``, ``windows.csv.gz`` and the figures; returns the
    report's lines for this section (empty when there are no protocol cells). The tables describe
    every restart of ``win``; the verdicts test ``verdict_win`` where given (the restarts in maps not
    flagged below quality)."""
    if win.empty:
        return []
    out.mkdir(parents=True, exist_ok=True)
    t = aggregate(win, labels)
    b = basin(win)
    atomic_write_text(out / "relocalization.csv", t.to_csv(index=False))
    atomic_write_text(out / "basin.csv", b.to_csv(index=False))
    win.to_csv(out / "windows.csv.gz", index=False, compression={"method": "gzip", "mtime": 0})  # same bytes per rerun
    protos = ", ".join(sorted(set(win.protocol)))
    head = ("| front end | back end | group | trials / restarts | re-acquired (95 % CI) | median time to "
            "re-acquire s | ATE while locked m | ATE overall m | RTE overall m/frame | locked | lost |")
    lines = [head, "|" + "---|" * 11]
    for _, r in t.iterrows():
        lines.append(f"| {r.frontend} | {r.backend} | {r.group} | {r.trials} / {r.windows} | "
                     f"{r.success_rate:.1%} ({_ci(r)}) | {fmt_number(r.reacquire_s_median, 1)} | "
                     f"{fmt_number(r.ate_locked_m, 3)} | {fmt_number(r.ate_all_m, 3)} | {fmt_number(r.rte_all_m, 4)} | "
                     f"{r.locked_share:.1%} | {r.lost_share:.1%} |")
    mags = sorted(set(zip(b.magnitude_m, b.magnitude_deg)))
    bl = ["| front end | back end | group | " + " | ".join(f"{m:g} m / {d:g} deg" for m, d in mags) + " |",
          "|---|---|---|" + "---|" * len(mags)]
    order = group_order(list(b.group))
    for (fe, be, g), d in sorted(b.groupby(["frontend", "backend", "group"]),
                                 key=lambda kv: (labels.index(kv[0][0]) if kv[0][0] in labels else 99, kv[0][1],
                                                 order.index(kv[0][2]))):
        cells = []
        for m, dd in mags:
            x = d[(d.magnitude_m == m) & (d.magnitude_deg == dd)]
            cells.append(f"{x.success_rate.iloc[0]:.0%} ({_ci(x.iloc[0])})" if len(x) else "-")
        bl.append(f"| {fe} | {be} | {g} | " + " | ".join(cells) + " |")
    from bench.baseline_strength import mark

    vw = win if verdict_win is None else verdict_win  # the verdicts' restarts (flagged maps left out)
    checks = [mark(c, weak or {})[0] for c in paired_checks(vw)] if not vw.empty else []
    answer = verdict(vw) if not vw.empty else []
    md = ["# Re-acquisition (Table III under a discriminating protocol)", "", f"Protocols: {protos}.", "",
          CONVENTIONS, ""]
    if answer:
        md += ["## Does the paper's ordering appear?", ""] + [f"- {x}" for x in answer] + [""]
    md += ["## Re-acquisition", ""] + lines + ["", "## Convergence basin: re-acquired share by initial "
                                                               "error, per group (95 % CI over trials)", ""] + bl
    md += ["", "## Paired comparisons", ""] + [f"- {c}" for c in checks]
    atomic_write_text(out / "relocalization.md", "\n".join(md) + "\n")
    tex = ["\\begin{tabular}{lllrrrrr}", "\\hline",
           "Front end & Back end & Group & Re-acq. & 95\\% CI & t s & ATE lock m & ATE all m \\\\", "\\hline"]
    for _, r in t.iterrows():
        tex.append(f"{str(r.frontend).replace('_', chr(92) + '_')} & {str(r.backend).replace('_', chr(92) + '_')} & "
                   f"{r.group} & {100 * r.success_rate:.0f}\\% & {100 * r.success_lo:.0f}--{100 * r.success_hi:.0f}\\% & "
                   f"{fmt_number(r.reacquire_s_median, 1)} & {fmt_number(r.ate_locked_m, 3)} & "
                   f"{fmt_number(r.ate_all_m, 3)} \\\\")
    tex += ["\\hline", "\\end{tabular}"]
    atomic_write_text(out / "relocalization.tex", "\n".join(tex) + "\n")
    if figures:
        basin_figure(b, out / "basin", labels)
        per_trial_figure(win, out / "per_trial", labels, per_trial_ate)
    report = ["Restart windows from seeded wrong poses; every front end gets the same restarts on a trial "
              "(paired). " + CONVENTIONS, ""]
    if answer:
        report += ["**Does the paper's ordering (RaGNNarok re-acquires more often than Naive) appear?**", ""] + \
            [f"- {x}" for x in answer] + [""]
    report += lines + ["", "Convergence basin (re-acquired share by initial error, per group, "
                                                          "95 % CI over trials):", ""] + bl
    report += ["", "Paired comparisons (same restarts):", ""] + [f"- {c}" for c in checks]
    return report


def _colors(labels: list[str]) -> dict[str, Any]:
    from bench.palette import colors

    return colors(labels)


def _save(fig, stem: Path) -> None:
    from bench.palette import save_figure

    save_figure(fig, stem)


def basin_figure(b: pd.DataFrame, stem: Path, labels: list[str]) -> None:
    """Re-acquired share vs initial error: one panel per back end, one line per front end (95 % CI)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    bes = list(dict.fromkeys(b.backend))
    groups = group_order(list(b.group)) if "group" in b else [None]
    col = _colors(labels + sorted(set(b.frontend) - set(labels)))
    fig, axes = plt.subplots(len(groups), len(bes), figsize=(5.2 * len(bes), 3.8 * len(groups)), squeeze=False,
                             sharey=True)
    for ax, (g, be) in zip(axes.ravel(), [(g, be) for g in groups for be in bes]):
        d = b[(b.backend == be) & ((b.group == g) if g is not None else True)]
        ticks = sorted(set(zip(d.magnitude_m, d.magnitude_deg)))
        pos = {m: k for k, (m, _) in enumerate(ticks)}  # evenly spaced levels; front ends dodged sideways
        fes_here = [x for x in col if x in set(d.frontend)]
        for j, fe in enumerate(fes_here):
            x = d[d.frontend == fe].sort_values("magnitude_m")
            off = (j - (len(fes_here) - 1) / 2) * 0.6 / max(len(fes_here), 1)
            ax.errorbar([pos[m] + off for m in x.magnitude_m], x.success_rate,
                        yerr=[x.success_rate - x.success_lo, x.success_hi - x.success_rate],
                        marker="o", ms=4, capsize=2, lw=1.2, color=col[fe], label=fe)
        ax.set_xticks(range(len(ticks)), [f"{m:g} m\n{dd:g} deg" for m, dd in ticks], fontsize=8)
        trials = int(d.trials.max()) if "trials" in d and len(d) else 0
        ax.set_title(f"{be}" + (f", {g} ({trials} trial{'s' if trials != 1 else ''})" if g is not None else ""),
                     fontsize=10)
        ax.set_xlabel("initial error")
        ax.set_ylim(-0.02, 1.02)
        ax.grid(alpha=0.3)
    for row in axes:
        row[0].set_ylabel("re-acquired share")
    axes[0][-1].legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    _save(fig, stem)
    plt.close(fig)


def per_trial_figure(win: pd.DataFrame, stem: Path, labels: list[str], per_trial_ate: pd.DataFrame | None) -> None:
    """Per-trial distributions: re-acquired share per trial (each protocol back end) and, where given,
    the tracking protocol's per-trial mean ATE; one box per front end, the same colours."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = [("success", be, win[win.backend == be].groupby(["frontend", "sequence"]).success.mean())
              for be in dict.fromkeys(win.backend)]
    if per_trial_ate is not None and not per_trial_ate.empty:
        for be in dict.fromkeys(per_trial_ate.backend):
            panels.append(("ate", be, per_trial_ate[per_trial_ate.backend == be].set_index(["frontend", "sequence"]).ate_tr_mean))
    col = _colors(labels + sorted(set(win.frontend) - set(labels)))
    fig, axes = plt.subplots(1, len(panels), figsize=(max(4.5, 0.55 * len(col)) * len(panels) / 1.4, 4.0), squeeze=False)
    for ax, (kind, be, s) in zip(axes[0], panels):
        fes = [fe for fe in col if fe in set(s.index.get_level_values(0))]
        data = [s.loc[fe].to_numpy() for fe in fes]
        bp = ax.boxplot(data, patch_artist=True, widths=0.6)
        for patch, fe in zip(bp["boxes"], fes):
            patch.set_facecolor(col[fe])
            patch.set_alpha(0.6)
        for k, (fe, d) in enumerate(zip(fes, data), start=1):
            ax.scatter(np.full(len(d), k) + np.random.default_rng(k).uniform(-0.15, 0.15, len(d)), d, s=6, c="k", zorder=3)
        ax.set_xticks(range(1, len(fes) + 1), fes, rotation=45, ha="right", fontsize=8)
        ax.set_title(f"{be}:\n{'re-acquired share per trial' if kind == 'success' else 'tracking ATE per trial (m)'}",
                     fontsize=9)
        if kind == "ate":
            ax.set_yscale("log")
        ax.grid(alpha=0.3, axis="y")
    _save(fig, stem)
    plt.close(fig)


def _weak_of(out: Path) -> dict[str, str]:
    """Baselines below their published strength in a finished run's dataset folder (its Table II on
    simulated radar, the shipped checkpoints' training samples)."""
    from bench.baseline_strength import BASELINE_ROWS, strength_labels

    t2 = out / "table2.csv"
    if not t2.exists() or "The paper (real data" not in (out / "table2.md").read_text():
        return {}
    ckpt = Path(__file__).resolve().parents[1] / "ragnnarok" / "models" / "checkpoints"
    table = pd.read_csv(t2)
    paths = {lab: [ckpt / f"{str(lab).split('[')[0]}_sim_paper" / "model"] for lab in set(table.frontend)
             if str(lab).split("[")[0] in BASELINE_ROWS}
    return strength_labels(table, paths)


def rederive_report(run_dir: str | Path) -> list[Path]:
    """Rewrite a finished run's re-acquisition section from its own ``windows.csv.gz`` files.

    The section (``relocalization.{md,csv,tex}``, ``basin.csv`` and its part of ``report.md``) is a
    function of the restart windows and the dataset's reference-map flags alone
    (``reference_maps.csv``: the verdicts leave out the restarts in flagged maps, as the run's report
    does), so a change to how verdicts are drawn reaches a run's results without recomputing a cell
    or needing its cache. The figures are left as they are (they
    show rates, which do not change), except the convergence basin's, which is drawn from the windows
    alone. Returns the files rewritten."""
    from bench.generalisation import flagged_maps, map_flags

    run_dir = Path(run_dir)
    report = run_dir / "report.md"
    text = report.read_text() if report.exists() else None
    written: list[Path] = []
    for wfile in sorted(run_dir.glob("*/windows.csv.gz")):
        out = wfile.parent
        win = pd.read_csv(wfile)
        old = out / "relocalization.csv"
        labels = list(dict.fromkeys(pd.read_csv(old).frontend)) if old.exists() else list(dict.fromkeys(win.frontend))
        # as the run's report: the verdicts leave out the restarts in flagged reference maps, the tables keep them
        flagged = set(flagged_maps(map_flags(out)))
        verdict_win = win[~win.environment.isin(flagged)] if flagged and "environment" in win else None
        lines = write_relocalization(win, out, labels, figures=False, weak=_weak_of(out), verdict_win=verdict_win)
        written += [out / f"relocalization.{x}" for x in ("md", "csv", "tex")] + [out / "basin.csv"]
        if (out / "basin.png").exists():  # the basin figure shows the windows alone; the per-trial one needs the cache
            basin_figure(basin(win), out / "basin", labels)
            written += [out / "basin.png", out / "basin.svg"]
        if text is None:
            continue
        head = f"### Re-acquisition from wrong starts (Table III, discriminating protocol): [`md`]({out.name}/"
        start = text.find(head)
        if start < 0:
            continue
        body = text.index("\n\n", start) + 2
        ends = [i for i in (text.find(f"![convergence basin]({out.name}/", body), text.find("\n### ", body),
                            text.find("\n## ", body)) if i >= 0]
        end = min(ends) if ends else len(text)
        if text[end] == "\n":
            end += 1
        text = text[:body] + "\n".join(lines + [""]) + "\n" + text[end:]
    if text is not None and written:
        atomic_write_text(report, text)
        written.append(report)
    return written
