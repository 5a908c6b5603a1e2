"""The one-input commands (``slam``, ``localize-log``) run through the runner: on a real log they give
the values of the real matrix's committed cells, and a second call is served from the cache."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from bench.analysis.compare import TIMING, read_non_timing

ROOT = Path(__file__).resolve().parents[1]


def _committed(cell: str) -> dict[str, float]:
    """The committed real matrix's non-timing values of one cell (from its tracked ``metrics.csv``)."""
    values = read_non_timing(ROOT / "results" / "real")
    cell_id = cell.replace("_s0_", "_s0/").replace("-corrected_lidar_", "-corrected/lidar/")
    got = values.xs(cell_id, level="cell_id")
    assert len(got), cell_id
    return {k: float(v) for k, v in got.items()}


def _same(got: dict[str, float], want: dict[str, float]) -> None:
    got = {k: v for k, v in got.items() if not re.search(TIMING, k)}
    assert set(got) == set(want)
    for k, v in want.items():
        assert got[k] == pytest.approx(v, rel=1e-9, abs=1e-12), k


@pytest.fixture(scope="module")
def intel():
    from conftest import fixture_path

    return fixture_path("real_lidar", "intel-corrected.log.gz")


def test_slam_on_a_log_is_the_real_matrix_cell_and_cached(intel, tmp_path):
    from bench.run.logs import slam_on_log
    from localizers.backends.slam import SLAMConfig

    cfg = SLAMConfig(optimiser={"mode": "isam2", "robust": "huber"})
    r = slam_on_log(intel, tmp_path / "out", cfg, drift=True, seed=0, cache_dir=tmp_path / "cache")
    _same(r.metrics, _committed("intel_s0_intel-corrected_lidar_slam[isam2]"))
    assert r.estimate.ate_tr_mean == pytest.approx(r.metrics["ate_tr_mean"], rel=1e-9)
    assert r.reduction > 5  # SLAM removes most of the drift it was given
    for f in r.files:
        assert Path(f).exists(), f
    run = json.loads((Path(r.files[-2]) / "run.json").read_text())["summary"]
    assert run["computed"] > 0 and run["failed"] == 0
    again = slam_on_log(intel, tmp_path / "out", cfg, drift=True, seed=0, cache_dir=tmp_path / "cache")
    run = json.loads((Path(again.files[-2]) / "run.json").read_text())["summary"]
    assert run["computed"] == 0 and run["cached"] == run["cells"]
    assert again.metrics == r.metrics


def test_localize_on_a_log_is_the_real_matrix_cell(intel, tmp_path):
    from bench.run.logs import SPARSE_LOG_EKF, localize_on_log

    r = localize_on_log(intel, tmp_path / "out", SPARSE_LOG_EKF, drift=True, seed=0, cache_dir=tmp_path / "cache")
    _same(r.metrics, _committed("intel_s0_intel-corrected_lidar_ekf[p2p]"))
    assert r.odometry.ate_tr_mean > 3 * r.estimate.ate_tr_mean
