"""How many trials per floor plan the generalisation matrix needs: the power of its sign tests.

    .venv/bin/python scripts/generalisation_power.py [--run results/generalisation] [--out results/generalisation_power.md]

Reads the committed run alone (its per-trial tables, no cache). For each environment-level claim,
the per-trial difference RaGNNarok - Naive is split into the environment's own effect and the
trial-to-trial noise (the two trials of each plan). The spread of the environments' means
includes that noise, so the environments' true effects are shrunk towards their median by the
noise's share (robust spreads: the errors have heavy tails). The power is then simulated: ``m``
trials per plan give each environment its effect plus the mean of ``m`` residuals drawn from the
committed trials' own, and the exact sign test runs over the environments with unflagged maps.
The environments are resampled each time, so the power carries the uncertainty of the effect
distribution (2,000 draws, seed 0). The cost of a trial per plan comes from the run's
compute_time.csv. Decision 0024 cites the output.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.stats import binomtest

ROOT = Path(__file__).resolve().parents[1]


def per_trial(run: Path) -> dict[str, pd.DataFrame]:
    """Each claim's per-trial rows: environment, sequence, difference RaGNNarok - Naive (and whether
    higher is better)."""
    ds = run / "generalisation"
    cells = pd.read_csv(run / "cells.csv")
    cells = cells[(cells.group == "unseen") & (cells.status == "ok")]
    env_of = dict(zip(cells.sequence, cells.environment))
    out = {}

    def diff(t: pd.DataFrame, value: str) -> pd.DataFrame:
        p = t.pivot_table(index="sequence", columns="frontend", values=value, aggfunc="mean")
        d = (p["ragnnarok"] - p["naive"]).dropna()
        return pd.DataFrame({"sequence": d.index, "environment": d.index.map(env_of), "diff": d.to_numpy()})

    pc = pd.read_csv(ds / "per_sequence.csv")
    out["Table II (Chamfer, lower)"] = diff(pc[pc.group == "unseen"], "chamfer_mean")
    tr = cells[(cells.protocol == "tracking") & (cells.backend == "ekf[p2p]")]
    out["tracking ATE (lower)"] = diff(tr, "ate_tr_mean")
    w = pd.read_csv(ds / "windows.csv.gz")
    w = w[w.group == "unseen"]
    k = w[w.protocol == "kidnapped"]
    out["kidnapped, all starts (higher)"] = diff(k, "success")
    out["kidnapped, 1 m or more (higher)"] = diff(k[k.magnitude_m >= 1.0], "success")
    out["kidnapped, 2 m / 40 deg (higher)"] = diff(k[k.magnitude_m == 2.0], "success")
    out["perturbed starts (higher)"] = diff(w[w.protocol == "perturbed_start"], "success")
    return out


def _mad_sd(x: np.ndarray) -> float:
    """A robust standard deviation (1.4826 x the median absolute deviation): the trials' errors have
    heavy tails (a few lost tracks), which a plain variance would let dominate."""
    x = np.asarray(x, float)
    return float(1.4826 * np.median(np.abs(x - np.median(x)))) if len(x) else 0.0


def power(rows: pd.DataFrame, trials: int, draws: int = 2000, seed: int = 0) -> tuple[float, float, float]:
    """``(power, sd between environments, sd between trials)`` of the two-sided sign test (0.05) over
    the rows' environments with ``trials`` trials each, in the direction the committed data lean.
    Trial noise is resampled from the committed trials' own residuals (heavy tails kept); the
    environments' effects are their means shrunk by the noise's share of their robust spread."""
    rng = np.random.default_rng(seed)
    g = rows.groupby("environment")["diff"]
    means = g.mean()
    pairs = rows[rows.groupby("environment")["diff"].transform("size") == 2]
    resid = (pairs["diff"] - pairs.environment.map(means)).to_numpy() * np.sqrt(2.0)  # one trial's noise
    sd_w = _mad_sd(resid)
    sd_m = _mad_sd(means.to_numpy())
    shrink = np.sqrt(max(0.0, 1.0 - (sd_w ** 2 / 2) / sd_m ** 2)) if sd_m > 0 else 0.0
    true = (means.median() + (means - means.median()) * shrink).to_numpy()
    sign = np.sign(means.median()) or np.sign(means.mean()) or 1.0
    n = len(true)
    hits = 0
    for _ in range(draws):
        mu = rng.choice(true, n, replace=True)
        obs = mu + rng.choice(resid, (n, trials), replace=True).mean(axis=1)
        a, b = int((sign * obs > 0).sum()), int((sign * obs < 0).sum())
        if a + b and a > b and binomtest(a, a + b, 0.5).pvalue <= 0.05:
            hits += 1
    return hits / draws, sd_m * shrink, sd_w


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", type=Path, default=ROOT / "results" / "generalisation")
    ap.add_argument("--out", type=Path, default=ROOT / "results" / "generalisation_power.md")
    a = ap.parse_args()
    maps = pd.read_csv(a.run / "generalisation" / "reference_maps.csv")
    flagged = set(maps[maps.flag != "ok"].environment)
    cost = pd.read_csv(a.run / "compute_time.csv").core_s.sum() / 60
    cells = pd.read_csv(a.run / "cells.csv")
    per_plan = cells[cells.group == "unseen"].groupby("environment").sequence.nunique().median()
    lines = [f"# Power of the generalisation matrix's sign tests against trials per plan", "",
             f"Command: `.venv/bin/python scripts/generalisation_power.py` (reads `{a.run.relative_to(ROOT)}` only). "
             f"Environments: the unseen plans with unflagged reference maps (flagged: {', '.join(sorted(flagged))}); "
             "Table II keeps every plan. Power: the share of 2,000 simulated reruns (environments resampled, "
             "seed 0) whose exact sign test reaches p < 0.05 in the direction the committed data lean.", "",
             f"Cost: the committed run took {cost:.0f} core-minutes at {int(per_plan)} trials per plan, so about "
             f"{cost / per_plan:.0f} core-minutes per extra trial per plan.", "",
             "| claim | environments | robust sd between environments | robust sd between trials | power, 1 trial | "
             "2 trials (committed) | 4 trials | 8 trials |", "|---|---|---|---|---|---|---|---|"]
    for claim, rows in per_trial(a.run).items():
        if not claim.startswith("Table II"):
            rows = rows[~rows.environment.isin(flagged)]
        res = [power(rows, m) for m in (1, 2, 4, 8)]
        lines.append(f"| {claim} | {rows.environment.nunique()} | {res[0][1]:.3g} | {res[0][2]:.3g} | "
                     + " | ".join(f"{p:.2f}" for p, _, _ in res) + " |")
    a.out.write_text("\n".join(lines) + "\n")
    print(a.out.read_text())


if __name__ == "__main__":
    main()
