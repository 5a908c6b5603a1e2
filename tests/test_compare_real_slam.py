"""scripts/compare_real_slam.py, the held-out check of a SLAM decision, on the committed real matrix."""

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _script():
    spec = importlib.util.spec_from_file_location("compare_real_slam", ROOT / "scripts" / "compare_real_slam.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_runs_pair_by_dataset_and_intel_stays_out_of_the_held_out_verdicts():
    """A run whose FHW RRE halves in every run and whose Intel aligned ATE doubles: FHW's row and the
    held-out RRE verdict count six better runs of 24 (the unchanged runs are ties, dropped); the
    held-out aligned ATE has no changed run, while over all logs Intel's six are worse."""
    mod = _script()
    before = mod.read(ROOT / "results" / "real", "slam[isam2]")
    assert len(before) == 30 and {e for e, _ in before} == {"intel", "aces", "csail", "fhw", "freiburg"}
    after = {k: dict(v) for k, v in before.items()}
    for (env, _), m in after.items():
        if env == "fhw":
            m["rre_tr_mean"] *= 0.5
        if env == "intel":
            m["ate_aligned_mean"] *= 2.0
    text = mod.report(before, after, "slam[isam2]", "cmd").splitlines()
    fhw = next(line for line in text if line.startswith("| fhw |")).split(" | ")
    assert fhw[2].endswith("(6 of 6)") and fhw[1].endswith("(0 of 6)")  # RRE lower in all six, aligned ATE in none
    row = {line.split(" | ")[0][2:]: line for line in text if line.startswith("| ") and ", " in line.split(" | ")[0]}
    assert "after better in 6, before in 0 runs" in row["RRE m, held-out logs"]
    assert "after better in 0, before in 0 runs" in row["aligned ATE m, held-out logs"]
    assert "after better in 0, before in 6 runs" in row["aligned ATE m, all logs"]
