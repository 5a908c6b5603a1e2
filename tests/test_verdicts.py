"""The Summary's verdicts, drawn from a results folder's files: the answer follows the test over the
unit of replication, the favoured side follows the test's statistic, flagged maps' trials are left
out of the localization claims, and the Summary ``rederive`` writes is the one the report wrote."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from bench.analysis.verdicts import dataset_verdicts, read_verdicts, run_verdicts, summary_span, write_verdicts

ROOT = Path(__file__).resolve().parents[1]
QUICK = ROOT / "results" / "quick"


def _folder(tmp: Path, ate_naive: list[float], ate_ref: list[float], chamfer_gap: float = -0.2,
            envs: list[str] | None = None) -> Path:
    """A results folder with one dataset ``d``: tracking ATE per trial (cells.csv) and Table II's
    per-sequence Chamfer (per_sequence.csv)."""
    n = len(ate_naive)
    envs = envs or [f"env{i}" for i in range(n)]
    seqs = [f"s{i:02d}" for i in range(n)]
    rows = []
    for fe, ate in (("naive", ate_naive), ("ragnnarok", ate_ref)):
        rows += [{"cell_id": f"d/{s}/{fe}/ekf[p2p]", "dataset": "d", "sequence": s, "environment": e, "group": "unseen",
                  "frontend": fe, "backend": "ekf[p2p]", "protocol": "tracking", "status": "ok", "ate_tr_mean": a}
                 for s, e, a in zip(seqs, envs, ate)]
    (tmp / "d").mkdir(parents=True)
    pd.DataFrame(rows).to_csv(tmp / "cells.csv", index=False)
    ps = [{"frontend": fe, "group": "unseen", "sequence": s, "chamfer_mean": 0.5 + (chamfer_gap if fe == "ragnnarok" else 0)
           + 0.01 * i, "hausdorff_mean": 3.0 + 0.1 * i} for fe in ("naive", "ragnnarok") for i, s in enumerate(seqs)]
    pd.DataFrame(ps).to_csv(tmp / "d" / "per_sequence.csv", index=False)
    return tmp


def _by_claim(vs):
    return {(v.context, v.claim): v for v in vs}


def test_answers_follow_the_test_over_trials(tmp_path):
    naive = [0.10] * 10
    ref = [0.20] * 9 + [0.05]  # Naive lower in 9 of 10 trials: significant against the claim
    v = _by_claim(dataset_verdicts(_folder(tmp_path, naive, ref), "d"))
    ate = v[("ekf[p2p] tracking", "RaGNNarok lower ATE than Naive")]
    assert (ate.answer, ate.favoured, ate.base_better, ate.ref_better, ate.units) == ("no", "naive", 9, 1, 10)
    assert ate.p == pytest.approx(2 * 11 / 1024)  # the exact sign test, 9 of 10
    assert ": no, Naive lower in 9 of 10 trials (RaGNNarok in 1), means 0.185 vs 0.100 m, sign test p = 0.021" in ate.line()
    cd = v[("", "RaGNNarok lower Chamfer distance than Naive")]
    assert (cd.answer, cd.favoured, cd.ref_better) == ("yes", "ragnnarok", 10)
    hd = v[("", "RaGNNarok lower Hausdorff distance than Naive")]  # identical values: every trial ties
    assert (hd.answer, hd.favoured) == ("not significant", "neither")


def test_few_trials_are_not_significant_and_one_trial_is_not_tested(tmp_path):
    two = _by_claim(dataset_verdicts(_folder(tmp_path / "a", [0.1, 0.1], [0.05, 0.05]), "d"))
    ate = two[("ekf[p2p] tracking", "RaGNNarok lower ATE than Naive")]
    assert (ate.answer, ate.favoured) == ("not significant", "ragnnarok")
    assert "no outcome of 2 trials reaches p < 0.05" in ate.line()
    one = _by_claim(dataset_verdicts(_folder(tmp_path / "b", [0.1], [0.05]), "d"))
    assert one[("ekf[p2p] tracking", "RaGNNarok lower ATE than Naive")].answer == "not tested"


def test_trials_in_flagged_reference_maps_are_left_out_of_localization_claims(tmp_path):
    naive = [0.10] * 8
    ref = [0.05] * 6 + [0.30, 0.30]
    envs = ["a"] * 6 + ["bad", "bad"]
    d = _folder(tmp_path, naive, ref, envs=envs)
    pd.DataFrame({"environment": ["a", "bad"], "flag": ["ok", "F1 0.27 below 0.6"]}).to_csv(
        d / "d" / "reference_maps.csv", index=False)
    v = _by_claim(dataset_verdicts(d, "d"))
    ate = v[("ekf[p2p] tracking", "RaGNNarok lower ATE than Naive")]
    assert (ate.units, ate.ref_better, ate.answer) == (6, 6, "yes")
    assert v[("", "RaGNNarok lower Chamfer distance than Naive")].units == 8  # Table II does not use the map


def test_a_signed_rank_verdict_favours_the_side_of_the_ranks_not_of_the_counts(tmp_path):
    """Five trials of 10 restarts: RaGNNarok re-acquires one restart more in three trials, Naive five
    more in two. More trials favour RaGNNarok; the signed ranks (and the mean) favour Naive."""
    rows = []
    for t, (ref_ok, naive_ok) in enumerate([(6, 5), (6, 5), (6, 5), (2, 7), (2, 7)]):
        for fe, k in (("ragnnarok", ref_ok), ("naive", naive_ok)):
            rows += [{"dataset": "d", "environment": f"e{t}", "group": "unseen", "sequence": f"s{t}",
                      "backend": "ekf[p2p/grid]/kidnapped", "frontend": fe, "restart_id": i, "success": float(i < k)}
                     for i in range(10)]
    d = _folder(tmp_path, [0.1] * 5, [0.1] * 5)
    pd.DataFrame(rows).to_csv(d / "d" / "windows.csv.gz", index=False)
    v = _by_claim(dataset_verdicts(d, "d"))[("ekf[p2p/grid]/kidnapped", "RaGNNarok re-acquires more often than Naive")]
    assert (v.ref_better, v.base_better, v.favoured, v.answer, v.pairs) == (3, 2, "naive", "not significant", 50)
    assert "Naive ahead by signed ranks over 5 trials (trials ahead: RaGNNarok 3, Naive 2)" in v.line()
    assert "re-acquired 44 % vs 58 % of 50 restarts" in v.line()


def test_environment_level_claims_come_from_generalisation_csv_and_say_when_untested(tmp_path):
    d = _folder(tmp_path, [0.1] * 3, [0.2] * 3)
    pd.DataFrame([
        {"group": "unseen", "claim": "tracking (ekf[p2p]): RaGNNarok's ATE is below Naive's", "environments": 35,
         "ragnnarok_better": 2, "naive_better": 33, "mean_difference": 0.04, "detectable_difference": 0.08,
         "sign_test_p": 3.7e-8, "verdict": "is reversed", "environments_with_flagged_maps": 36,
         "verdict_with_flagged_maps": "does not hold, not significantly"},
        {"group": "unseen", "claim": "ekf[kiss]/perturbed_start: RaGNNarok re-acquires more often than Naive "
         "(all starts)", "environments": 2, "ragnnarok_better": 0, "naive_better": 0, "mean_difference": np.nan,
         "detectable_difference": np.nan, "sign_test_p": np.nan, "verdict": "not tested: 2 environments without a "
         "flagged map", "environments_with_flagged_maps": np.nan, "verdict_with_flagged_maps": ""},
    ]).to_csv(d / "d" / "generalisation.csv", index=False)
    env = [v for v in dataset_verdicts(d, "d") if v.unit == "environments"]
    assert [(v.context, v.answer, v.favoured) for v in env] == [
        ("ekf[p2p] tracking", "no", "naive"), ("ekf[kiss]/perturbed_start, all starts", "not tested", "neither")]
    assert "Naive lower in 33 of 35 environments (RaGNNarok in 2)" in env[0].line()
    assert "with the flagged maps' environments included (36): not significant" in env[0].line()
    assert env[1].line().endswith(": not tested, 2 environments without a flagged map")


def test_verdicts_csv_round_trips_and_names_a_missing_column(tmp_path):
    vs = run_verdicts(QUICK)
    assert len(vs) >= 6
    write_verdicts(vs, tmp_path / "v.csv")
    assert [v.line() for v in read_verdicts(tmp_path / "v.csv")] == [v.line() for v in vs]
    pd.read_csv(tmp_path / "v.csv").drop(columns="answer").to_csv(tmp_path / "w.csv", index=False)
    with pytest.raises(ValueError, match=r"w\.csv: not a verdicts table \(missing column\(s\) answer\)"):
        read_verdicts(tmp_path / "w.csv")


def test_rederive_writes_the_summary_the_report_wrote(tmp_path):
    """The committed quick report's Summary and verdicts.csv, written again from the folder alone."""
    from bench.report.summary import rewrite_summary

    run = tmp_path / "quick"
    shutil.copytree(QUICK, run)
    want, want_csv = (run / "report.md").read_text(), (run / "verdicts.csv").read_text()
    start, end = summary_span(want)
    assert end > start
    (run / "report.md").write_text(want[:start] + "## Summary\n\n- stale\n\n" + want[end:])
    (run / "verdicts.csv").unlink()
    assert rewrite_summary(run, None) == [run / "report.md", run / "verdicts.csv"]
    assert (run / "report.md").read_text() == want
    assert (run / "verdicts.csv").read_text() == want_csv
