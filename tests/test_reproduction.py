"""Results that reproduce across machines: the committed quick run against the same commit's run
made on an AVX-512 CPU (``../shared/reference_runs/quick_avx512``), at the verdict level and within
the documented tolerances; a changed verdict or a number beyond tolerance fails."""

from __future__ import annotations

import dataclasses
import shutil
from pathlib import Path

import pandas as pd
import pytest

from bench.analysis.compare import compare_runs, reproduce_across_machines, verdict_lines

ROOT = Path(__file__).resolve().parents[1]
OTHER = ROOT.parent / "shared" / "reference_runs" / "quick_avx512"
QUICK = ROOT / "results" / "quick"


@pytest.fixture
def other():
    if not (OTHER / "metrics.csv").exists():
        pytest.skip(f"the other machine's run is not available: {OTHER}")
    return OTHER


def _copy(src: Path, dst: Path) -> Path:
    """A run's folder without its per-cell records and its manifest (the tests edit its tables)."""
    shutil.copytree(src, dst, ignore=shutil.ignore_patterns("cells", "trajectories", "manifest.json"))
    return dst


def test_the_avx512_run_reproduces_the_committed_quick_run_at_both_levels(other):
    exact = compare_runs(other, QUICK)
    assert not exact.same and len(exact.differ) > 1000  # the same-machine check sees the rounding
    r = reproduce_across_machines(other, QUICK)
    assert r.verdicts.same and r.verdicts.compared > 50, r.lines()
    assert r.numbers.same, r.lines()
    assert "reproduced" in r.line() and "NOT" not in r.line()


def test_a_changed_verdict_fails_the_reproduction(other, tmp_path):
    """A verdict line of the report's sections, or one headline verdict of the Summary (its
    verdicts.csv, here written for a run made before it had one), changed: not reproduced."""
    from bench.analysis.verdicts import FILE, run_verdicts, summary_span, write_verdicts

    run = _copy(other, tmp_path / "run")
    text = (run / "report.md").read_text()
    body = text[summary_span(text)[1]:]
    line = next(x for x in body.splitlines() if " is below Naive's " in x and "(paper: below)" in x)
    (run / "report.md").write_text(text.replace(line, line.replace(" is below ", " is NOT below ")))
    r = reproduce_across_machines(run, QUICK)
    assert not r.verdicts.same and not r.same and "NOT reproduced" in r.line()
    assert len(r.verdicts.only_run) == 1 and "NOT below" in r.verdicts.only_run[0]

    (run / "report.md").write_text(text)
    vs = run_verdicts(run)  # drawn from the folder's files: the old run has no verdicts.csv
    assert reproduce_across_machines(run, QUICK).same
    i = next(k for k, v in enumerate(vs) if v.answer == "not significant")
    vs[i] = dataclasses.replace(vs[i], answer="yes")
    write_verdicts(vs, run / FILE)
    r = reproduce_across_machines(run, QUICK)
    assert not r.same and len(r.verdicts.only_run) == len(r.verdicts.only_reference) == 1
    assert r.verdicts.only_run[0] == r.verdicts.only_reference[0].replace(": not significant, ", ": yes, ")


def test_a_number_beyond_its_tolerance_fails_the_reproduction(other, tmp_path):
    run = _copy(other, tmp_path / "run")
    m = pd.read_csv(run / "metrics.csv")
    i = m.index[(m.frontend == "ragnnarok") & (m.metric == "ate_tr_mean")][0]
    m.loc[i, "value"] *= 1.2  # a fifth more ATE on one trial: far beyond rounding, within no spread share
    m.to_csv(run / "metrics.csv", index=False)
    r = reproduce_across_machines(run, QUICK)
    assert r.verdicts.same and not r.numbers.same
    assert list(r.numbers.differ.metric) == ["ate_tr_mean"]


def test_verdict_lines_keep_direction_and_significance_and_drop_digits():
    """The report's verdict lines outside its Summary (the Summary's are compared structured)."""
    a = "- `quick`: unseen: RaGNNarok chamfer_mean 0.236 is below Naive's 0.603 (paper: below): not significant (p = 0.5)"
    b = "- `quick`: unseen: RaGNNarok chamfer_mean 0.241 is below Naive's 0.598 (paper: below): not significant (p = 0.25)"
    c = a.replace("not significant", "significant")
    assert verdict_lines(a) == verdict_lines(b) != verdict_lines(c)
    assert verdict_lines("| table | row 0.5 |\nplain text significant") == []
    assert verdict_lines(f"# r\n\n## Summary\n\n{a}\n\n## Dataset\n\n{c}\n") == verdict_lines(c)
    assert verdict_lines(f"# r\n\n## Summary\n\n{a}\n\n## Dataset\n\n{c}\n", summary=True) == verdict_lines(a + "\n" + c)


def test_a_metric_one_run_never_records_is_reported_apart_and_a_lost_value_fails(other, tmp_path):
    run = _copy(other, tmp_path / "run")
    m = pd.read_csv(run / "metrics.csv")
    extra = m[m.metric == "ate_tr_mean"].assign(metric="a_metric_of_a_newer_version")
    pd.concat([m, extra]).to_csv(run / "metrics.csv", index=False)
    r = reproduce_across_machines(run, QUICK)
    compared = extra[~extra.frontend.isin(list(r.configured_otherwise))]  # another engine's cells are not compared
    assert r.metrics_only_run == {"a_metric_of_a_newer_version": len(compared)} and len(compared) > 50
    assert "a_metric_of_a_newer_version" in r.line() and "not compared" in r.line()
    assert r.same == reproduce_across_machines(other, QUICK).same
    # one value of a metric both runs record, lost from one cell: a failure, not a version difference
    m.drop(index=m.index[m.metric == "ate_tr_mean"][0]).to_csv(run / "metrics.csv", index=False)
    lost = reproduce_across_machines(run, QUICK)
    assert not lost.same and "ate_tr_mean" not in lost.metrics_only_reference
    assert [k[1] for k in lost.numbers.only_reference] == ["ate_tr_mean"]


def test_front_ends_configured_otherwise_are_named_and_their_numbers_not_compared(tmp_path):
    """Two runs whose RadCloud ran on other engines are other computations there: its numbers far
    apart do not fail the number level once the configs say so (and are named in the line); with the
    same config they do. The verdicts are compared either way."""
    import yaml

    a = _copy(QUICK, tmp_path / "a")
    b = _copy(QUICK, tmp_path / "b")
    m = pd.read_csv(b / "metrics.csv")
    m.loc[m.frontend == "radcloud", "value"] *= 1.5
    m.to_csv(b / "metrics.csv", index=False)
    r = reproduce_across_machines(a, b)
    assert not r.numbers.same and set(r.numbers.differ.cell_id.str.split("/").str[2]) == {"radcloud"}
    doc = yaml.safe_load((b / "config.yaml").read_text())
    fe = next(f for f in doc["expanded"]["frontends"] if f["label"] == "radcloud")
    fe["params"]["engine"] = "torch" if fe["params"]["engine"] != "torch" else "onnx"
    (b / "config.yaml").write_text(yaml.safe_dump(doc, sort_keys=False))
    r = reproduce_across_machines(a, b)
    assert r.same and list(r.configured_otherwise) == ["radcloud"], r.lines()
    assert "radcloud configured otherwise, their numbers not compared (radcloud: engine " in r.line()
    assert r.verdicts.compared > 50
