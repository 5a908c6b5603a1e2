"""Small, exact statistics for "A beats B" statements (pure numpy/scipy, seeded).

- :func:`sign_test`: the two-sided exact sign test of paired differences (ties dropped);
  for paired success/failure outcomes this is the exact McNemar test.
- :func:`bootstrap_mean_ci`: percentile bootstrap CI of a mean; with ``clusters`` the
  resampling draws whole clusters (trials), which respects the correlation of restarts
  within one trial.
- :func:`wilson_ci`: Wilson score interval of a proportion.
- :func:`signed_rank_test`: the two-sided Wilcoxon signed-rank test of paired differences.
- :func:`paired_comparison`: one sentence-ready verdict for "A lower than B" over pairs.
- :func:`detectable_difference`: the smallest mean difference such a test detects (its power).

The unit of replication decides the test. Restarts (or frames) of one trial share its map, path,
odometry errors and ghosts, so they are not independent: with ``clusters`` (the trial, or the
environment, of each pair) :func:`paired_comparison` averages the pairs of each cluster and tests
the per-cluster differences (signed-rank), and resamples whole clusters for the interval. The
pair-level counts stay in the result as description, never as the verdict.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.stats import binomtest, norm, wilcoxon


def sign_test(a: NDArray[np.floating], b: NDArray[np.floating]) -> tuple[int, int, float]:
    """``(n_a_lower, n_b_lower, p)`` for paired samples; ties (equal values) are dropped."""
    d = np.asarray(a, float) - np.asarray(b, float)
    d = d[np.isfinite(d)]
    lo, hi = int((d < 0).sum()), int((d > 0).sum())
    p = float(binomtest(lo, lo + hi, 0.5).pvalue) if lo + hi else 1.0
    return lo, hi, p


def signed_rank_test(d: NDArray[np.floating]) -> float:
    """Two-sided p of the Wilcoxon signed-rank test that the differences ``d`` are centred on zero
    (zeros dropped; exact for small samples, as scipy chooses). 1.0 when no difference is non-zero."""
    d = np.asarray(d, float)
    d = d[np.isfinite(d) & (d != 0)]
    if len(d) == 0:
        return 1.0
    return float(wilcoxon(d, zero_method="wilcox", alternative="two-sided").pvalue)


def bootstrap_mean_ci(x: NDArray[np.floating], clusters: NDArray | None = None, level: float = 0.95,
                      n_boot: int = 2000, seed: int = 0) -> tuple[float, float, float]:
    """``(mean, lo, hi)``: percentile bootstrap CI of the mean of ``x`` (NaNs dropped)."""
    x = np.asarray(x, float)
    keep = np.isfinite(x)
    x = x[keep]
    if len(x) == 0:
        return float("nan"), float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    if clusters is None:
        idx = rng.integers(0, len(x), (n_boot, len(x)))
        means = x[idx].mean(1)
    else:
        c = np.asarray(clusters)[keep]
        names, inv = np.unique(c, return_inverse=True)
        sums = np.bincount(inv, weights=x, minlength=len(names))
        counts = np.bincount(inv, minlength=len(names)).astype(float)
        pick = rng.integers(0, len(names), (n_boot, len(names)))
        means = sums[pick].sum(1) / np.maximum(counts[pick].sum(1), 1)
    a = (1 - level) / 2
    return float(x.mean()), float(np.quantile(means, a)), float(np.quantile(means, 1 - a))


def wilson_ci(successes: int, n: int, level: float = 0.95) -> tuple[float, float]:
    """Wilson score interval of ``successes / n``."""
    if n == 0:
        return float("nan"), float("nan")
    z = float(norm.ppf(0.5 + level / 2))
    p = successes / n
    den = 1 + z * z / n
    c = (p + z * z / (2 * n)) / den
    h = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return float(max(0.0, c - h)), float(min(1.0, c + h))


def needed_for_significance(n: int, alpha: float = 0.05) -> int | None:
    """The fewest of ``n`` units (no ties) that must favour one side for the two-sided exact sign
    test to reach ``alpha``; None where even all ``n`` cannot."""
    for k in range((n + 1) // 2, n + 1):
        if binomtest(k, n, 0.5).pvalue <= alpha:
            return k
    return None


#: Asymptotic relative efficiency of the signed-rank test to the paired t-test under normal differences
#: (Lehmann, *Nonparametrics*, ch. 4): how many t-test units one unit is worth.
WILCOXON_EFFICIENCY = 3 / np.pi


def detectable_difference(sd: float, n: int, test: str, power: float = 0.8, alpha: float = 0.05) -> float | None:
    """The smallest absolute mean difference that ``test`` over ``n`` units, whose differences are
    normal with standard deviation ``sd``, detects with probability ``power`` at two-sided ``alpha``.

    ``'sign test'``: exact. The test needs ``k`` of ``n`` on one side; the difference is the one at
    which ``P(Binomial(n, q) >= k) = power`` with ``q = Phi(difference / sd)``.
    ``'Wilcoxon signed-rank test'``: the normal approximation ``(z_{1 - alpha/2} + z_power) sd /
    sqrt(efficiency n)``. None where no outcome of the exact test over ``n`` units reaches ``alpha``
    (every unit on one side gives ``p = 2^(1 - n)``) or ``sd`` is not finite."""
    from scipy.optimize import brentq
    from scipy.stats import binom

    if n < 1 or 2.0 ** (1 - n) >= alpha or not np.isfinite(sd):
        return None
    if test == "sign test":
        k = needed_for_significance(n, alpha)
        q = brentq(lambda q: binom.sf(k - 1, n, q) - power, 0.5, 1 - 1e-12)
        return float(sd) * float(norm.ppf(q))
    z = float(norm.ppf(1 - alpha / 2) + norm.ppf(power))
    return z * float(sd) / float(np.sqrt(WILCOXON_EFFICIENCY * n))


@dataclass(frozen=True)
class PairedComparison:
    """A vs B over ``n`` pairs grouped into ``n_units`` units of replication.

    ``mean_diff``: the mean paired difference A - B (in the values' units) with its bootstrap CI
    (resampling units). ``a_better`` / ``b_better``: units whose mean difference favours each side.
    ``p``: the test over units (``test``): the sign test when each pair is its own unit, the
    Wilcoxon signed-rank test over per-unit mean differences when pairs are clustered.
    ``pairs_a_better`` / ``pairs_b_better``: pair-level counts, description only."""

    n: int
    mean_diff: float
    ci: tuple[float, float]
    a_better: int
    b_better: int
    p: float
    alpha: float = 0.05
    clusters: int | None = None  # distinct clusters (units) the test and the CI used; None: each pair is one
    unit: str = "pairs"
    test: str = "sign test"
    pairs_a_better: int | None = None
    pairs_b_better: int | None = None
    sd_units: float = float("nan")  # standard deviation of the per-unit differences (the test's noise)

    @property
    def n_units(self) -> int:
        return self.n if self.clusters is None else self.clusters

    @property
    def significant(self) -> bool:
        return self.p < self.alpha

    def _unit(self, n: int) -> str:
        return self.unit[:-1] if n == 1 and self.unit.endswith("s") else self.unit

    def detectable(self, power: float = 0.8) -> float | None:
        """:func:`detectable_difference` of this test (same units as :attr:`mean_diff`)."""
        return detectable_difference(self.sd_units, self.n_units, self.test, power, self.alpha)

    def power_note(self, a: str = "A", b: str = "B", scale: float = 1.0, unit: str = "") -> str:
        """``[power: 29 trials detect |A - B| >= 0.031 at 80 %]`` (the difference times ``scale``,
        followed by ``unit``), or ``[power: no outcome of 3 trials reaches p < 0.05]``."""
        d = self.detectable()
        n = f"{self.n_units} {self._unit(self.n_units)}"
        if d is None:
            return f"[power: no outcome of {n} reaches p < {self.alpha:g}]"
        return f"[power: {n} detect |{a} - {b}| >= {scale * d:.2g}{unit} at 80 %]"

    def verdict(self, a: str = "A", b: str = "B") -> str:
        """``"significant"`` or ``"not significant"`` with the numbers, for a report line; ``a`` and
        ``b`` name the two sides (the difference is ``a - b``)."""
        word = "significant" if self.significant else "not significant"
        ci = (f"[95% CI {self.ci[0]:+.3g}, {self.ci[1]:+.3g}]" if self.n_units > 1
              else f"(one {self.unit.rstrip('s')}: no CI)")
        pairs = ""
        if self.clusters is not None and self.pairs_a_better is not None:
            pairs = f"; pairs: {a} better in {self.pairs_a_better}, {b} in {self.pairs_b_better} of {self.n}"
        return (f"{word}: paired {self.test} over {self.n_units} {self._unit(self.n_units)} p = {self.p:.3g} ({a} better in "
                f"{self.a_better}, {b} in {self.b_better} {self.unit}{pairs}), mean difference {a} - {b} "
                f"{self.mean_diff:+.3g} {ci} {self.power_note(a, b)}")


def paired_comparison(a: NDArray[np.floating], b: NDArray[np.floating], clusters: NDArray | None = None,
                      alpha: float = 0.05, seed: int = 0, higher_is_better: bool = False,
                      unit: str | None = None) -> PairedComparison:
    """Compare paired values ``a`` and ``b`` (lower is better unless ``higher_is_better``); pairs with
    a NaN are dropped.

    Without ``clusters`` every pair is a unit of replication: an exact sign test over pairs. With
    ``clusters`` (the trial or environment of each pair) the unit is the cluster: each cluster's pairs
    are averaged, the per-cluster differences are tested with the Wilcoxon signed-rank test, and the
    CI resamples whole clusters. ``unit`` names the units in the verdict ("trials", "environments")."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    ok = np.isfinite(a) & np.isfinite(b)
    d = a[ok] - b[ok]
    sign = -1.0 if higher_is_better else 1.0  # positive "gain": A better
    if clusters is None:
        m, lo, hi = bootstrap_mean_ci(d, None, seed=seed)
        sa, sb = (-a[ok], -b[ok]) if higher_is_better else (a[ok], b[ok])
        n_a, n_b, p = sign_test(sa, sb)
        return PairedComparison(int(ok.sum()), m, (lo, hi), n_a, n_b, p, alpha, None, unit or "pairs", "sign test",
                                sd_units=float(np.std(d, ddof=1)) if len(d) > 1 else float("nan"))
    cl = np.asarray(clusters)[ok]
    m, lo, hi = bootstrap_mean_ci(d, cl, seed=seed)
    names, inv = np.unique(cl, return_inverse=True)
    per = np.bincount(inv, weights=d, minlength=len(names)) / np.maximum(np.bincount(inv, minlength=len(names)), 1)
    gain = -sign * per  # > 0 where A is better in that cluster
    p = signed_rank_test(per)
    pa = int((-sign * d > 0).sum())
    pb = int((-sign * d < 0).sum())
    return PairedComparison(int(ok.sum()), m, (lo, hi), int((gain > 0).sum()), int((gain < 0).sum()), p, alpha,
                            int(len(names)), unit or "trials", "Wilcoxon signed-rank test", pa, pb,
                            float(np.std(per, ddof=1)) if len(per) > 1 else float("nan"))
