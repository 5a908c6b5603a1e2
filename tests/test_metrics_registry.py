"""Registered metrics: one function reaches metrics.csv, the tables and the report; the label-free
ones give numbers on a real radar recording without ground truth."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from bench.run.config import parse_matrix
from bench.run.executors import LocalExecutor
from bench.run.runner import Runner, load_cells
from bench.report.write import write_report
from ragnnarok import codehash

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def metric_registry():
    from conftest import restored_registries

    from ragnnarok import metrics

    with restored_registries((metrics._REGISTRY, metrics.DISCOVERY)):
        yield metrics


def _matrix(dataset: Path, tmp: Path, **kw) -> dict:
    return {"name": "t", "cache_dir": str(tmp / "cache"), "results_dir": str(tmp / "results"),
            "maps_dir": str(ROOT / "maps"), "datasets": [{"name": "tiny", "kind": "native", "path": str(dataset)}],
            "frontends": [{"name": "naive"}], "backends": [{"kind": "dead_reckoning"}], **kw}


def test_a_plugin_metric_reaches_metrics_csv_and_the_report(tiny_dataset, tmp_path, monkeypatch, metric_registry):
    from test_seams import _demo_source, _install

    from ragnnarok.data import store

    _install(tmp_path, monkeypatch, groups=("ragnnarok.metrics",))
    assert "end_error" in metric_registry.DISCOVERY.load_entry_points()
    spec = metric_registry.available_metrics()["end_error"]
    assert spec.kind.value == "trajectory" and spec.needs_truth and spec.source == "entry-point:ragnnarok-plugin-demo"
    Runner(parse_matrix(_matrix(tiny_dataset, tmp_path)), LocalExecutor(1), progress=False, report=write_report).run()
    run = tmp_path / "results" / "t"
    m = pd.read_csv(run / "metrics.csv")
    got = m[m.metric == "end_error.m"].set_index("sequence").value
    traj = sorted((run / "tiny" / "trajectories" / "odometry__dead_reckoning").glob("*.tum"))
    assert len(got) == len(traj) > 0
    for f in traj:  # the metric equals the distance computed from the written trajectory and the truth
        est = np.loadtxt(f)[-1, 1:3]
        gt = np.asarray(store.load(tiny_dataset / f"{f.stem}.rseq").pose_gt)[-1, :2]
        assert got[f.stem] == pytest.approx(float(np.hypot(*(est - gt))), abs=1e-6)
    report = (run / "report.md").read_text()
    assert "`end_error.m`" in report and "distance between the last estimated and true positions" in report
    reg = pd.read_csv(run / "tiny" / "registered_metrics.csv")
    assert set(reg[reg.metric == "end_error.m"].backend) == {"dead_reckoning"}

    # the metric's code is part of the cells' keys: an edited metric recomputes them, with its new values
    changed = _demo_source().replace('return {"m": float(np.hypot(d[0], d[1]))}',
                                     'return {"m": 2 * float(np.hypot(d[0], d[1]))}')
    assert changed != _demo_source()
    sys.modules.pop("ragnnarok_plugin_demo", None)
    metric_registry._REGISTRY.pop("end_error")
    _install(tmp_path, monkeypatch, changed, groups=("ragnnarok.metrics",))
    metric_registry.DISCOVERY.load_entry_points()
    codehash.clear_caches()
    s = Runner(parse_matrix(_matrix(tiny_dataset, tmp_path)), LocalExecutor(1), progress=False, report=write_report).run()
    assert s.computed > 0
    m2 = pd.read_csv(run / "metrics.csv")
    again = m2[m2.metric == "end_error.m"].set_index("sequence").value
    assert np.allclose(again.sort_index(), 2 * got.sort_index())


def test_a_metric_that_breaks_its_contract_is_named(metric_registry):
    spec = metric_registry.MetricSpec("bad_one", metric_registry.MetricKind.TRAJECTORY, lambda x: [1.0])
    with pytest.raises(TypeError, match="metric 'bad_one'.*returned list"):
        spec.compute(None)
    spec = metric_registry.MetricSpec("bad_two", metric_registry.MetricKind.TRAJECTORY, lambda x: {"Bad Key": 1.0})
    with pytest.raises(TypeError, match="key 'Bad Key'"):
        spec.compute(None)
    for bad in (float("nan"), float("inf"), -float("inf")):  # NaN no longer slips through to vanish from metrics.csv
        spec = metric_registry.MetricSpec("bad_three", metric_registry.MetricKind.TRAJECTORY, lambda x, b=bad: {"v": b})
        with pytest.raises(TypeError, match="metric 'bad_three'.*v = .* is not finite"):
            spec.compute(None)
    with pytest.raises(TypeError, match="a name is lower-case"):
        metric_registry.MetricSpec("Bad", metric_registry.MetricKind.MAP, lambda x: {}).check()
    with pytest.raises(ValueError, match="registered twice"):
        metric_registry.register_metric("cloud", "pointcloud")(lambda x: {})


def test_the_real_radar_bag_gives_label_free_numbers_through_the_runner(tmp_path):
    """The TI bag (radar + IMU, no wheels, no truth): point-cloud cells and radar-inertial odometry
    run and are scored without ground truth; what needs truth is not applicable, never failed."""
    from conftest import fixture_path

    bag = fixture_path("real_radar/ti_mmwave_rospkg_demo.bag")
    calib = fixture_path("real_radar/calib_ti_mmwave_rospkg_dataset.yaml")
    doc = _matrix(bag, tmp_path, datasets=[{"name": "bag", "kind": "rosbag", "path": str(bag),
                                            "calibration": str(calib), "group": "real"}],
                  frontends=[{"name": "naive"}, {"name": "ragnnarok", "label": "rg",
                                                 "params": {"motion_source": "radar_doppler_imu"}}],
                  backends=[{"kind": "rio"}, {"kind": "dead_reckoning"}, {"kind": "mapping"}, {"kind": "ekf"}])
    s = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()
    cells = load_cells(tmp_path / "results" / "t").set_index("cell_id")
    assert s.failed == 0, cells[cells.status == "failed"].error.tolist()
    pc = cells[cells.backend == "pointcloud"]
    assert (pc.status == "ok").all() and len(pc) == 2
    na = cells[cells.status == "not_applicable"]
    assert set(na.backend_kind) == {"dead_reckoning", "mapping", "ekf"}  # wheels, truth, a start pose
    m = pd.read_csv(tmp_path / "results" / "t" / "metrics.csv").pivot_table(index="frontend", columns="metric",
                                                                            values="value")
    naive, rg = m.loc["naive"], m.loc["rg"]
    assert naive["cloud.points_per_detection"] == 1.0 and naive["doppler.kept_share_moving"] == 1.0
    # the IMU criterion: at rest nearly everything is consistent, moving it is not; the trivial gate's
    # row sits beside every front end, and RaGNNarok keeps fewer moving detections than it was given
    assert naive["doppler.consistent_share_in_rest"] > 0.9
    assert naive["doppler.consistent_share_in_moving"] < naive["doppler.trivial_gate_consistent_share_kept_moving"]
    assert rg["doppler.kept_share_moving"] < 1.0 and 0.0 <= rg["doppler.empty_moving_frames_share"] <= 1.0
    rio = m.loc["odometry"]
    assert rio["motion.path_length_m"] > 1.0 and "ate_tr_mean" not in m.columns
    assert (tmp_path / "results" / "t" / "bag" / "label_free_trajectories.png").stat().st_size > 5000
    report = (tmp_path / "results" / "t" / "report.md").read_text()
    assert "Registered metrics" in report
    # the report says where a front end stands against the trivial gate, and that rest frames rank nothing
    assert "beside a trivial Doppler gate" in report and "- naive (real): " in report
    assert "rest frames: every front end scores 1.000" in report


def test_the_trivial_doppler_gate_separates_moving_from_static_detections(tiny_dataset):
    """On the simulator, where truth labels exist: static reflectors fit the frame's own ego-motion,
    walking people mostly do not (docs/decisions/0014-label-free-metrics.md)."""
    from ragnnarok.data import DetectionLabel, store
    from ragnnarok.metrics.label_free import trivial_gate

    seq = store.load(tiny_dataset / "env3_hall_t00.rseq")  # people walk through it
    inl = trivial_gate(seq)
    lab = np.concatenate([seq.frame(i).radar_labels() for i in range(seq.n_frames)])
    moving = lab == DetectionLabel.VALID_DYNAMIC
    assert moving.sum() >= 20
    assert inl[lab == DetectionLabel.VALID_STATIC].mean() > 0.95
    assert inl[moving].mean() < 0.5


def test_map_entropy_rises_when_the_map_is_smeared(tiny_dataset):
    from localizers.mapping.occupancy import MapperConfig, build_map
    from ragnnarok.data import store
    from ragnnarok.metrics.label_free import occupancy
    from ragnnarok.metrics import MapInputs

    seq = store.load(next(iter(sorted(tiny_dataset.glob("*.rseq")))))
    scans = [seq.lidar[i] for i in range(seq.n_frames)]
    gt = np.asarray(seq.pose_gt, float)
    drift = gt.copy()
    drift[:, 2] += np.linspace(0, np.deg2rad(8), len(gt))  # a heading that drifts by 8 deg
    sharp = occupancy(MapInputs(build_map(gt, scans, MapperConfig()), None, seq))
    smeared = occupancy(MapInputs(build_map(drift, scans, MapperConfig()), None, seq))
    assert smeared["entropy_mean_bits"] > sharp["entropy_mean_bits"]
    assert smeared["occupied_cells"] > sharp["occupied_cells"]


def test_motion_counts_the_jumps_of_a_trajectory():
    from ragnnarok.metrics.label_free import JUMP_M, motion
    from ragnnarok.metrics import TrajectoryInputs

    p = np.zeros((50, 3))
    p[:, 0] = np.arange(50) * 0.05
    p[30:, 1] += 2 * JUMP_M  # one jump
    out = motion(TrajectoryInputs(p, None, np.arange(50) * 0.05, None))
    assert out["jumps"] == 1 and out["max_step_m"] == pytest.approx(np.hypot(0.05, 2 * JUMP_M))
    assert out["path_length_m"] == pytest.approx(49 * 0.05 + np.hypot(0.05, 2 * JUMP_M) - 0.05)
    assert out["end_to_start_m"] == pytest.approx(np.hypot(49 * 0.05, 2 * JUMP_M))
    assert out["end_to_start_pct"] == pytest.approx(100 * out["end_to_start_m"] / out["path_length_m"])
    loop = np.zeros((40, 3))  # a closed square walked back to the start, heading 10 deg off
    loop[:10, 0] = np.arange(10)
    loop[10:20] = [9, 0, 0] + np.c_[np.zeros(10), np.arange(10), np.zeros(10)]
    loop[20:30] = [9, 9, 0] - np.c_[np.arange(10), np.zeros(10), np.zeros(10)]
    loop[30:] = [0, 9, 0] - np.c_[np.zeros(10), np.arange(10), np.zeros(10)]
    loop[-1] = [0.0, 0.0, np.deg2rad(-10)]
    out = motion(TrajectoryInputs(loop, None, np.arange(40) * 0.1, None))
    assert out["end_to_start_m"] == pytest.approx(0.0) and out["end_to_start_deg"] == pytest.approx(10.0)


def test_stats_on_a_recording_without_labels_says_what_it_cannot_tell():
    from typer.testing import CliRunner

    from bench.cli import app
    from conftest import fixture_path

    bag = fixture_path("real_radar/ti_mmwave_rospkg_demo.bag")
    calib = fixture_path("real_radar/calib_ti_mmwave_rospkg_dataset.yaml")
    r = CliRunner().invoke(app, ["stats", str(bag), "--calibration", str(calib)])
    assert r.exit_code == 0, r.output
    row = next(line for line in r.output.splitlines() if line.startswith("all"))
    assert row.split()[2] == "412" and row.split()[4] != "0.0" and "%" not in row  # frames, detections, no shares
    assert "no truth labels" in r.output
