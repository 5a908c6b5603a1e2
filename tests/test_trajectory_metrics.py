"""Trajectory metrics: the paper's definitions by hand, and equality with evo on TUM files."""

import numpy as np
import pytest

from localizers.core.metrics import per_frame_errors, rpe_se2, summarise
from localizers.tools.tum import read_tum, write_tum


def test_hand_computed_errors_and_wrapping():
    gt = np.array([[0.0, 0.0, 3.1], [1.0, 0.0, -3.1], [2.0, 0.0, -3.1]])
    est = np.array([[0.0, 1.0, -3.1], [1.0, 1.0, 3.1], [2.5, 1.0, -3.0]])
    e = per_frame_errors(est, gt)
    assert np.allclose(e.ate_tr, [1.0, 1.0, np.hypot(0.5, 1.0)])
    assert np.allclose(e.ate_hd, [2 * np.pi - 6.2, 2 * np.pi - 6.2, 0.1])  # wrapped, not 6.2 rad
    assert np.allclose(e.rte_tr, [0.0, 0.5])
    # gt turns +0.083 rad across +-pi while the estimate turns -0.083 rad: error 0.166 rad
    assert np.allclose(e.rte_hd, [2 * (2 * np.pi - 6.2), 0.1 + (2 * np.pi - 6.2)], atol=1e-9)
    s = summarise(e)
    assert np.isclose(s.ate_tr_rmse, np.sqrt(np.mean(e.ate_tr**2)))
    with pytest.raises(ValueError, match="must both be"):
        per_frame_errors(est[:2], gt)


def test_tum_roundtrip(tmp_path):
    t = np.arange(5) * 0.1
    poses = np.column_stack([np.arange(5.0), -np.arange(5.0), np.linspace(-3.1, 3.1, 5)])
    write_tum(tmp_path / "a.tum", t, poses)
    t2, p2 = read_tum(tmp_path / "a.tum")
    assert np.allclose(t, t2) and np.allclose(p2, poses)


def test_equal_to_evo(tmp_path):
    from evo.core import metrics as em
    from evo.tools import file_interface

    rng = np.random.default_rng(1)
    n = 300
    gt = np.cumsum(rng.normal(0, 0.05, (n, 3)), 0)
    est = gt + rng.normal(0, 0.1, (n, 3))
    t = np.arange(n) * 0.05
    write_tum(tmp_path / "gt.tum", t, gt)
    write_tum(tmp_path / "est.tum", t, est)
    ref = file_interface.read_tum_trajectory_file(str(tmp_path / "gt.tum"))
    es = file_interface.read_tum_trajectory_file(str(tmp_path / "est.tum"))
    ape = em.APE(em.PoseRelation.translation_part)
    ape.process_data((ref, es))  # no alignment: evo aligns only when asked
    ours = per_frame_errors(est, gt)
    assert np.allclose(ape.error, ours.ate_tr, atol=1e-7)
    assert np.isclose(ape.get_statistic(em.StatisticsType.rmse), summarise(ours).ate_tr_rmse, atol=1e-7)
    for rel, idx in ((em.PoseRelation.translation_part, 0), (em.PoseRelation.rotation_angle_rad, 1)):
        rpe = em.RPE(rel, delta=1, delta_unit=em.Unit.frames, all_pairs=False)
        rpe.process_data((ref, es))
        assert np.allclose(rpe.error, rpe_se2(est, gt)[idx], atol=1e-6)
    # the summaries carry evo's RPE under its own name, and it is not the paper's world-frame RTE
    assert np.allclose(ours.rpe_tr, rpe_se2(est, gt)[0]) and np.allclose(ours.rpe_hd, rpe_se2(est, gt)[1])
    assert np.isclose(summarise(ours).rpe_tr_mean, rpe_se2(est, gt)[0].mean())
    assert not np.allclose(ours.rpe_tr, ours.rte_tr, atol=1e-3)


def test_export_for_evo_reproduces_the_suites_ate_through_evos_api(tiny_dataset, tmp_path):
    """`ragnnarok export RUN --format evo`: evo's own APE (no alignment, translation part) on the exported
    files equals the ATE in the run's cells.csv, for every estimate."""
    import subprocess
    import sys
    from pathlib import Path

    import pandas as pd
    from evo.core import metrics, sync
    from evo.tools import file_interface

    from bench.run.config import parse_matrix
    from bench.run.executors import LocalExecutor
    from bench.run.runner import Runner
    from bench.report.write import write_report

    root = Path(__file__).resolve().parents[1]
    Runner(parse_matrix({"name": "ex", "cache_dir": str(tmp_path / "cache"), "results_dir": str(tmp_path / "results"),
                         "maps_dir": str(root / "maps"),
                         "datasets": [{"name": "tiny", "kind": "native", "path": str(tiny_dataset),
                                       "sequences": ["*_t00"]}],
                         "frontends": [{"name": "naive"}, {"name": "lidar"}],
                         "backends": [{"kind": "ekf"}, {"kind": "dead_reckoning"}]}),
           LocalExecutor(1), progress=False, report=write_report).run()
    out = tmp_path / "evo"
    p = subprocess.run([sys.executable, "-m", "bench.cli", "export", str(tmp_path / "results" / "ex"), "--out", str(out),
                        "--format", "evo"], cwd=root, capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    index = pd.read_csv(out / "index.csv")
    assert len(index) >= 3 and index.ate_tr_mean.notna().all()
    for r in index.itertuples():
        gt = file_interface.read_tum_trajectory_file(str(out / r.ground_truth_file))
        est = file_interface.read_tum_trajectory_file(str(out / r.estimate_file))
        gt, est = sync.associate_trajectories(gt, est)
        ape = metrics.APE(metrics.PoseRelation.translation_part)
        ape.process_data((gt, est))
        assert ape.get_statistic(metrics.StatisticsType.mean) == pytest.approx(r.ate_tr_mean, abs=1e-6), r.estimate
    assert (out / "evo_commands.sh").read_text().count("evo_ape tum") == len(index)
