"""The benchmark runner: matrix validation, caching, resume after a kill, failures, Ray = local."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from bench.run.config import ConfigError, builtin_matrices, load_matrix, parse_matrix, resolve
from bench.run.executors import LocalExecutor
from bench.run.runner import Runner, load_cells
from bench.report.write import write_report
from ragnnarok.frontends.base import FrontEndConfig, FrontEndOutput
from ragnnarok.frontends.registry import register_frontend

ROOT = Path(__file__).resolve().parents[1]


def matrix(tiny_dataset: Path, tmp: Path, frontends=None, backends=None, **kw) -> dict:
    return {"name": "t", "cache_dir": str(tmp / "cache"), "results_dir": str(tmp / "results"),
            "maps_dir": str(ROOT / "maps"),
            "datasets": [{"name": "tiny", "kind": "native", "path": str(tiny_dataset)}],
            "frontends": frontends or [{"name": "naive"}, {"name": "ragnnarok_grid"}],
            "backends": backends if backends is not None else [{"kind": "ekf"}, {"kind": "dead_reckoning"}], **kw}


# ------------------------------------------------------------------------------ validation

@pytest.mark.parametrize("patch, expected", [
    ({"colour": 1}, "colour: unknown key"),
    ({"datasets": [{"name": "a", "kind": "tape"}]}, "datasets.0.kind"),
    ({"datasets": [{"name": "a", "kind": "preset", "preset": "huge"}]}, "allowed: ['quick', 'paper']"),
    ({"datasets": [{"name": "a", "kind": "carmen"}]}, "path: required"),
    ({"frontends": [{"name": "nope"}]}, "unknown front end 'nope'; allowed: ["),
    ({"frontends": [{"name": "ragnnarok", "params": {"treshold": 0.4}}]}, "treshold: unknown key"),
    ({"backends": [{"kind": "ekf", "params": {"icp": {"engine": "magic"}}}]},
     "backends.0.params.icp.engine: 'magic' is not allowed; allowed: ['p2p', 'p2l', 'kiss', 'open3d']"),
    ({"backends": [{"kind": "ekf", "params": {"gate": 0.9}}]}, "backends.0.params.gate: unknown key for EKFConfig"),
    ({"backends": [{"kind": "teleport"}]}, "backends.0.kind"),
    ({"frontends": [{"name": "naive"}, {"name": "naive"}]}, "repeated: ['naive']"),
])
def test_validation_errors_name_the_key_and_allowed_values(tiny_dataset, tmp_path, patch, expected):
    doc = {**matrix(tiny_dataset, tmp_path), **patch}
    with pytest.raises(ConfigError) as e:
        cfg = parse_matrix(doc, "m.yaml")
        resolve(cfg)
    assert expected in str(e.value), str(e.value)


def test_dataset_filters_must_name_matrix_entries(tiny_dataset, tmp_path):
    doc = matrix(tiny_dataset, tmp_path)
    doc["datasets"][0]["frontends"] = ["lidar"]
    with pytest.raises(ConfigError, match=r"datasets.0.frontends: 'lidar' is not in the matrix; allowed: \['naive'"):
        parse_matrix(doc, "m.yaml")


def test_sweeps_expand_into_labelled_variants(tiny_dataset, tmp_path):
    doc = matrix(tiny_dataset, tmp_path, frontends=[{"name": "ragnnarok_grid", "sweep": {"grid_threshold": [0.3, 0.6]}}],
                 backends=[{"kind": "ekf", "sweep": {"gate_probability": [0.9, 0.99]}}])
    fes, bes = resolve(parse_matrix(doc))
    assert [f.label for f in fes] == ["ragnnarok_grid[grid_threshold=0.3]", "ragnnarok_grid[grid_threshold=0.6]"]
    assert [f.params["grid_threshold"] for f in fes] == [0.3, 0.6]
    assert [b.label for b in bes] == ["ekf[p2p][gate_probability=0.9]", "ekf[p2p][gate_probability=0.99]"]
    assert bes[1].config.gate_probability == 0.99


@pytest.mark.parametrize("name", ["quick", "paper", "real"])
def test_shipped_matrices_load_and_expand(name):
    assert name in builtin_matrices()
    cfg = load_matrix(name)
    fes, bes = resolve(cfg)
    assert fes and cfg.datasets
    if name == "real":
        assert {d.kind for d in cfg.datasets} == {"carmen", "rosbag"}
        assert next(b for b in bes if b.name == "ekf").config.motion_model == "odometry_increment"


def test_yaml_errors_name_the_file(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("name: [unclosed\n")
    with pytest.raises(ConfigError, match="bad.yaml: not valid YAML"):
        load_matrix(p)
    with pytest.raises(ConfigError, match="not a shipped matrix; shipped:"):
        load_matrix("no_such_matrix")


# ------------------------------------------------------------------------------ running and caching

def _metrics(run_dir: Path) -> pd.DataFrame:
    df = load_cells(run_dir)
    keep = ["cell_id", "status", "avg_points", "chamfer_mean", "ate_tr_mean", "ate_hd_mean_deg", "rte_tr_mean"]
    return df[[c for c in keep if c in df.columns]].sort_values("cell_id").reset_index(drop=True)


def test_run_caches_and_reruns_only_what_a_parameter_change_touches(tiny_dataset, tmp_path):
    doc = matrix(tiny_dataset, tmp_path)
    s1 = Runner(parse_matrix(doc), LocalExecutor(2), progress=False, report=write_report).run()
    # 3 evaluated sequences x (2 front ends x (point cloud + EKF) + dead reckoning)
    assert (s1.cells, s1.computed, s1.cached, s1.failed) == (15, 15, 0, 0)
    run_dir = tmp_path / "results" / "t"
    cells = load_cells(run_dir)
    assert set(cells["group"]) == {"seen", "unseen"} and (cells["status"] == "ok").all()
    pd.testing.assert_frame_equal(cells.drop(columns=["error"]),
                                  pd.read_csv(run_dir / "cells.csv").drop(columns=["error"]), check_dtype=False)
    tidy = pd.read_parquet(run_dir / "metrics.parquet")
    assert {"cell_id", "metric", "value"} <= set(tidy.columns) and tidy["value"].notna().all()
    report = (run_dir / "report.md").read_text()
    for needle in ("Point-cloud quality (Table II)", "Trajectory errors (Table III)", "RaGNNarok (unseen)",
                   "without alignment", "One-way Chamfer", "Where our ordering differs", "Seeds"):
        assert needle in report, needle
    assert (run_dir / "tiny" / "table3.tex").exists() and (run_dir / "tiny" / "ate_histogram.png").stat().st_size > 5000
    cfg_dump = yaml.safe_load((run_dir / "config.yaml").read_text())
    assert cfg_dump["expanded"]["backends"][0]["config"]["gate_probability"] == 0.95
    env = json.loads((run_dir / "environment.json").read_text())
    assert env["packages"]["gtsam"] and "commit" in env["git"]
    before = _metrics(run_dir)

    s2 = Runner(parse_matrix(doc), LocalExecutor(2), progress=False, report=write_report).run()
    assert (s2.computed, s2.cached) == (0, 15)
    pd.testing.assert_frame_equal(before, _metrics(run_dir))

    # one front end's parameter changes: only its point-cloud and EKF cells rerun
    doc["frontends"][1] = {"name": "ragnnarok_grid", "params": {"grid_threshold": 0.7}}
    s3 = Runner(parse_matrix(doc), LocalExecutor(2), progress=False, report=write_report).run()
    assert (s3.computed, s3.cached) == (6, 9)
    after = _metrics(run_dir)
    naive = after.cell_id.str.contains("/naive/")
    pd.testing.assert_frame_equal(before[naive.values].reset_index(drop=True), after[naive].reset_index(drop=True))
    grid = after[after.cell_id.str.endswith("/ragnnarok_grid/pointcloud")]
    assert not np.allclose(grid["avg_points"].values,
                           before[before.cell_id.str.endswith("/ragnnarok_grid/pointcloud")]["avg_points"].values)


class FailsAtFrameConfig(FrontEndConfig):
    fail_at: int = 5


class _TestFrontEnd:
    """What this file's test front ends share: their config, nothing to reset between sequences."""

    def __init__(self, cfg) -> None:
        self.cfg = cfg

    def reset(self, meta) -> None:
        pass


@register_frontend("test_fails_at_frame", FailsAtFrameConfig)
class FailsAtFrame(_TestFrontEnd):
    """A front end that raises on one frame: its cells fail, nothing else does."""

    name = "test_fails_at_frame"

    def process(self, frame) -> FrontEndOutput:
        if frame.index == self.cfg.fail_at:
            raise RuntimeError(f"deliberate failure at frame {frame.index}")
        return FrontEndOutput(np.zeros((0, 2), np.float32))


def test_failing_cells_are_recorded_and_do_not_stop_the_others(tiny_dataset, tmp_path):
    doc = matrix(tiny_dataset, tmp_path, frontends=[{"name": "naive"}, {"name": "test_fails_at_frame"}],
                 backends=[{"kind": "ekf"}])
    s = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()  # in-process: the test's registry
    assert s.failed == 6 and s.computed == 6
    cells = load_cells(tmp_path / "results" / "t")
    bad = cells[cells.frontend == "test_fails_at_frame"]
    assert (bad.status == "failed").all() and bad.error.str.contains("deliberate failure at frame 5").all()
    assert (cells[cells.frontend == "naive"].status == "ok").all()
    assert "deliberate failure at frame 5" in (tmp_path / "results" / "t" / "report.md").read_text()
    s2 = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()
    assert (s2.cached, s2.failed) == (6, 6)  # failures are not cached: they are retried


class EveryNthConfig(FrontEndConfig):
    every: int = 4


@register_frontend("test_every_nth", EveryNthConfig)
class EveryNth(_TestFrontEnd):
    """A front end that outputs the naive cloud on every n-th frame only (as RadarHD's infer_every)."""

    name = "test_every_nth"

    def process(self, frame) -> FrontEndOutput:
        if frame.index % self.cfg.every:
            return FrontEndOutput(np.zeros((0, 2), np.float32), evaluated=False)
        return FrontEndOutput(frame.radar_points_base()[:, :2].astype(np.float32))


def test_the_report_states_the_frames_a_strided_front_end_is_scored_on(tiny_dataset, tmp_path):
    doc = matrix(tiny_dataset, tmp_path, frontends=[{"name": "naive"}, {"name": "test_every_nth", "params": {"every": 4}}],
                 backends=[])
    s = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()  # in-process: the test's registry
    assert s.failed == 0
    cells = load_cells(tmp_path / "results" / "t")
    n_seq = cells.sequence.nunique()
    frames = 40 * n_seq  # the tiny preset: 40 frames per trial; frames 0, 4, ..., 36 scored
    scored = cells[cells.frontend == "test_every_nth"].frames.sum()
    assert scored == 10 * n_seq
    report = (tmp_path / "results" / "t" / "report.md").read_text()
    assert f"`test_every_nth` (`every: 4`) is scored on {10 * n_seq:,} of {frames:,} frames (25.0 %)" in report
    assert "`naive`" not in report.split("Front ends run on a stride:")[1].split("###")[0]


def test_killed_run_resumes_and_matches_an_uninterrupted_one(tiny_dataset, tmp_path):
    cells_dir = tmp_path / "cache" / "cells"
    doc, proc = _start_bench(tiny_dataset, tmp_path, 1, start_new_session=True)
    t0 = time.time()
    while time.time() - t0 < 120 and not (cells_dir.exists() and list(cells_dir.rglob("*.json"))):
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    done_before = len(list(cells_dir.rglob("*.json")))
    assert 1 <= done_before < 27, "the run was not interrupted midway"
    assert not (tmp_path / "results" / "t" / "report.md").exists()
    s = Runner(parse_matrix(doc), LocalExecutor(2), progress=False, report=write_report).run()
    assert s.failed == 0 and s.cells == 27 and s.cached >= done_before and s.computed == 27 - s.cached
    resumed = _metrics(tmp_path / "results" / "t")
    doc2 = {**doc, "cache_dir": str(tmp_path / "cache2"), "results_dir": str(tmp_path / "results2")}
    Runner(parse_matrix(doc2), LocalExecutor(2), progress=False, report=write_report).run()
    pd.testing.assert_frame_equal(resumed, _metrics(tmp_path / "results2" / "t"))


def _blas_threads(_task=None) -> int:
    from threadpoolctl import threadpool_info

    return max(i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas")


def test_local_workers_run_native_libraries_on_one_thread():
    """One worker per core, each with one BLAS thread: a pool per worker oversubscribes the cores."""
    if _blas_threads() < 2:
        pytest.skip("this process's BLAS already runs one thread: nothing to limit")
    got = sorted(r for _, r, err in LocalExecutor(2).map_unordered(_blas_threads, [0, 1]))
    assert got == [1, 1]
    assert _blas_threads() >= 2  # the parent keeps its own pool


@pytest.mark.slow
def test_ray_executor_gives_the_local_numbers(tiny_dataset, tmp_path):
    ray = pytest.importorskip("ray")
    from bench.run.executors import RayExecutor

    doc = matrix(tiny_dataset, tmp_path)
    Runner(parse_matrix(doc), LocalExecutor(2), progress=False, report=write_report).run()
    doc_ray = {**doc, "cache_dir": str(tmp_path / "cache_ray"), "results_dir": str(tmp_path / "results_ray")}
    try:
        s = Runner(parse_matrix(doc_ray), RayExecutor(num_cpus=2), progress=False, report=write_report).run()
    finally:
        ray.shutdown()
    assert s.executor == "ray" and (s.computed, s.failed) == (15, 0)
    pd.testing.assert_frame_equal(_metrics(tmp_path / "results" / "t"), _metrics(tmp_path / "results_ray" / "t"))


def test_authors_layout_and_carmen_datasets_run_through_the_runner(tiny_dataset, tmp_path):
    from conftest import fixture_path

    from ragnnarok.data import cpsl, store

    trials = tmp_path / "cpsl"
    for name in ("env1_office_t00", "env3_hall_t00"):
        cpsl.write(store.load(tiny_dataset / f"{name}.rseq"), trials / name)
    log = fixture_path("real_lidar", "intel-corrected.log.gz")
    doc = {"name": "mixed", "cache_dir": str(tmp_path / "cache"), "results_dir": str(tmp_path / "results"),
           "maps_dir": str(ROOT / "maps"),
           "datasets": [{"name": "authors", "kind": "cpsl", "path": str(trials), "group": "unseen",
                         "frontends": ["naive"], "backends": ["ekf[p2p]"]},
                        {"name": "intel", "kind": "carmen", "path": str(log), "map": "ground_truth",
                         "odometry_drift": {"seed": 0}, "frontends": ["lidar"], "backends": ["slam[isam2]", "drift"]}],
           "frontends": [{"name": "naive"}, {"name": "lidar"}],
           "backends": [{"kind": "ekf"}, {"kind": "slam"}, {"kind": "dead_reckoning", "label": "drift",
                                                             "params": {"source": "odom_pose"}}]}
    s = Runner(parse_matrix(doc), LocalExecutor(2), progress=False, report=write_report).run()
    assert s.failed == 0 and s.cells == 2 * 2 + 3  # authors: 2 x (point cloud + EKF); intel: point cloud, SLAM, drift
    cells = load_cells(tmp_path / "results" / "mixed").set_index("cell_id")
    assert cells.loc["authors/env1_office_t00/naive/ekf[p2p]", "ate_tr_mean"] < 0.5
    slam = cells.loc["intel/intel-corrected/lidar/slam[isam2]", "ate_tr_mean"]
    drift = cells.loc["intel/intel-corrected/odometry/drift", "ate_tr_mean"]
    assert slam < drift / 3, (slam, drift)  # the pose graph removes most of the seeded drift
    assert np.isfinite(cells.loc["intel/intel-corrected/lidar/slam[isam2]", "map_f1"])
    # the converted sources are cached: a second run converts and computes nothing
    s2 = Runner(parse_matrix(doc), LocalExecutor(2), progress=False, report=write_report).run()
    assert (s2.computed, s2.cached) == (0, 7)


def _children(pid: int) -> list[int]:
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append(int(stat.parent.name))
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _start_bench(tiny_dataset, tmp_path: Path, workers: int, **popen) -> tuple[dict, subprocess.Popen]:
    """A real ``ragnnarok bench`` subprocess on a four-front-end matrix (27 cells) of the tiny dataset."""
    doc = matrix(tiny_dataset, tmp_path, frontends=[{"name": "naive"}, {"name": "ragnnarok_velocity"},
                                                    {"name": "ragnnarok_grid"}, {"name": "lidar"}])
    m = tmp_path / "m.yaml"
    m.write_text(yaml.safe_dump(doc))
    popen = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL, **popen}
    proc = subprocess.Popen([sys.executable, "-m", "bench.cli", "bench", str(m), "--workers", str(workers)],
                            cwd=ROOT, **popen)
    return doc, proc


def _await_workers(pid: int, n: int = 2, timeout_s: float = 120) -> list[int]:
    """The live children of ``pid`` once there are ``n`` of them (fewer after ``timeout_s``)."""
    t0 = time.time()
    workers: list[int] = []
    while time.time() - t0 < timeout_s and len(workers) < n:
        workers = [p for p in _children(pid) if _alive(p)]
        time.sleep(0.05)
    return workers


def _survivors(workers: list[int], within_s: float = 5) -> list[int]:
    """Those of ``workers`` still alive after waiting up to ``within_s`` for them to go."""
    deadline = time.time() + within_s
    while time.time() < deadline and any(_alive(p) for p in workers):
        time.sleep(0.05)
    return [p for p in workers if _alive(p)]


@pytest.mark.skipif(not Path("/proc").exists(), reason="needs /proc (Linux) to list child processes")
@pytest.mark.parametrize("sig", [signal.SIGKILL, signal.SIGTERM])
def test_a_killed_bench_leaves_no_worker_behind(tiny_dataset, tmp_path, sig):
    _, proc = _start_bench(tiny_dataset, tmp_path, 2)
    workers = _await_workers(proc.pid)
    assert len(workers) >= 2, "the bench never started its workers"
    time.sleep(1.0)  # workers busy with tasks
    os.kill(proc.pid, sig)
    proc.wait(timeout=30)
    assert not _survivors(workers), "workers outlived the killed bench"
    assert not (tmp_path / "results" / "t" / "report.md").exists()
    if sig == signal.SIGTERM:  # unwound: the staging folder is removed (SIGKILL cannot clean; the next run does)
        assert not (tmp_path / "results" / ".t.partial").exists()


@pytest.mark.skipif(not Path("/proc").exists(), reason="needs /proc (Linux) to list child processes")
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_a_signal_to_the_whole_process_group_stops_busy_workers_at_once(tmp_path, sig):
    """pkill / systemd / Ctrl-C signal every process of the group, workers included, while they
    are in the middle of long tasks with more queued: the pool must stop within seconds, not
    after the queued tasks (workers that inherited the parent's SIGTERM handler reported the
    signal as a task error and went on with the next task)."""
    script = ("import time\nimport numpy as np\nfrom bench.run.executors import LocalExecutor\n"
              "def work(n):\n    t = time.time()\n    a = np.random.rand(200, 200)\n"
              "    while time.time() - t < n:  # busy in numpy, like a cell\n        a = a @ a\n        a /= np.abs(a).max()\n"
              "for _ in LocalExecutor(2).map_unordered(work, [30.0] * 6):\n    pass\n")
    # as a foreground command: a job started in the background by a non-interactive shell (`cmd &`,
    # as CI and nohup runs are) inherits SIGINT ignored, and Python then installs no Ctrl-C handler;
    # such a process rightly ignores a group SIGINT (this test once "hung" only in such runs)
    proc = subprocess.Popen([sys.executable, "-c", script], cwd=ROOT, start_new_session=True,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    workers = _await_workers(proc.pid, timeout_s=60)
    assert len(workers) >= 2, "the pool never started its workers"
    time.sleep(0.5)
    t_sig = time.time()
    os.killpg(proc.pid, sig)
    proc.wait(timeout=20)
    assert time.time() - t_sig < 10, "the pool waited for queued 30 s tasks"
    assert not _survivors(workers)


def test_sigterm_on_an_in_process_bench_removes_its_staging_folder(tiny_dataset, tmp_path):
    """--workers 1 runs the cells in the bench's own process: SIGTERM still unwinds cleanly. The staging
    folder is the process's own (``.t.<pid>-<random>.partial``)."""
    _, proc = _start_bench(tiny_dataset, tmp_path, 1, stderr=subprocess.PIPE, text=True)
    t0 = time.time()

    def staged() -> list[Path]:
        return [p for p in (tmp_path / "results").glob(f".t.{proc.pid}-*.partial") if (p / "config.yaml").exists()]

    while time.time() - t0 < 120 and not staged():
        time.sleep(0.05)
    assert staged(), "the bench never started"
    stage = staged()[0]
    time.sleep(0.5)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and "interrupted" in err
    assert not stage.exists() and not (tmp_path / "results" / "t").exists()


def test_a_bad_dataset_or_checkpoint_fails_its_cells_and_the_rest_runs(tiny_dataset, tmp_path):
    bad_ck = tmp_path / "broken.pth"
    bad_ck.write_bytes(b"not a checkpoint")
    (tmp_path / "empty").mkdir()
    doc = matrix(tiny_dataset, tmp_path, backends=[{"kind": "ekf"}],
                 frontends=[{"name": "naive"}, {"name": "ragnnarok", "label": "bad_ck", "params": {"checkpoint": str(bad_ck)}},
                            {"name": "ragnnarok", "label": "gone", "params": {"checkpoint": str(tmp_path / "nope.pth")},
                             "optional": True}])
    doc["datasets"].append({"name": "unreadable", "kind": "native", "path": str(tmp_path / "empty")})
    s = Runner(parse_matrix(doc), LocalExecutor(2), progress=False, report=write_report).run()
    cells = load_cells(tmp_path / "results" / "t")
    ok = cells[cells.status == "ok"]
    assert set(ok.frontend) == {"naive"} and len(ok) == 3 * 2  # the good dataset's naive cells all ran
    bad = cells[cells.frontend == "bad_ck"]
    assert len(bad) == 3 * 2 and (bad.status == "failed").all() and bad.error.str.contains("broken.pth").all()
    ds = cells[cells.dataset == "unreadable"]
    assert len(ds) == 1 and ds.status.iloc[0] == "failed" and "no native sequences" in ds.error.iloc[0]
    assert any("gone" in x and "nope.pth" in x for x in s.skipped)  # optional and absent: skipped, said loudly
    assert s.failed == len(bad) + 1
    report = (tmp_path / "results" / "t" / "report.md").read_text()
    assert "broken.pth" in report and "unreadable" in report and "nope.pth" in report


def test_a_recording_without_odometry_lidar_or_truth_gets_label_free_or_not_applicable_cells(tmp_path):
    from conftest import fixture_path

    bag = fixture_path("real_radar", "ti_mmwave_rospkg_demo.bag")
    calib = fixture_path("real_radar", "calib_ti_mmwave_rospkg_dataset.yaml")
    doc = {"name": "bag", "cache_dir": str(tmp_path / "cache"), "results_dir": str(tmp_path / "results"),
           "maps_dir": str(ROOT / "maps"),
           "datasets": [{"name": "ti", "kind": "rosbag", "path": str(bag), "calibration": str(calib), "map": "ground_truth"}],
           "frontends": [{"name": "naive"}, {"name": "ragnnarok"}],
           "backends": [{"kind": "ekf"}, {"kind": "dead_reckoning"}, {"kind": "slam"}]}
    s = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()
    assert s.failed == 0 and s.computed == 1
    cells = load_cells(tmp_path / "results" / "bag").set_index("cell_id")
    ok = cells[cells.status == "ok"]
    assert list(ok.index) == ["ti/ti_mmwave_rospkg_demo/naive/pointcloud"]  # label-free metrics only
    m = pd.read_csv(tmp_path / "results" / "bag" / "metrics.csv")
    assert {"cloud.points_mean", "doppler.consistent_share_in_moving"} <= set(m.metric) and "chamfer_mean" not in set(m.metric)
    assert "no ground truth" in cells.loc["ti/ti_mmwave_rospkg_demo/naive/ekf[p2p]", "error"]
    assert "wheel odometry" in cells.loc["ti/ti_mmwave_rospkg_demo/odometry/dead_reckoning", "error"]
    assert "wheel odometry" in cells.loc["ti/ti_mmwave_rospkg_demo/ragnnarok/pointcloud", "error"]
    assert "Not applicable" in (tmp_path / "results" / "bag" / "report.md").read_text()


def test_a_front_end_missing_its_input_makes_its_cells_not_applicable(tiny_dataset, tmp_path):
    import dataclasses

    from ragnnarok.data import store

    folder = tmp_path / "no_odometry"
    seq = store.load(tiny_dataset / "env1_office_t00.rseq", mmap=False)
    store.save(dataclasses.replace(seq, odom=None, odom_pose=None), folder / "env1_office_t00.rseq")
    doc = matrix(folder, tmp_path, frontends=[{"name": "naive"}, {"name": "ragnnarok"}], backends=[{"kind": "ekf"}])
    s = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()
    cells = load_cells(tmp_path / "results" / "t").set_index("cell_id")
    assert s.failed == 0
    assert cells.loc["tiny/env1_office_t00/naive/pointcloud", "status"] == "ok"
    for c in ("tiny/env1_office_t00/ragnnarok/pointcloud", "tiny/env1_office_t00/ragnnarok/ekf[p2p]"):
        assert cells.loc[c, "status"] == "not_applicable" and "needs wheel odometry" in cells.loc[c, "error"]
    ekf = cells.loc["tiny/env1_office_t00/naive/ekf[p2p]"]
    assert ekf.status == "not_applicable" and "EKF prediction needs wheel odometry" in ekf.error


def _mutations():
    from hypothesis import strategies as st

    scalars = st.one_of(st.none(), st.booleans(), st.integers(-3, 3), st.floats(-2, 2), st.just(float("nan")),
                        st.text(max_size=6), st.lists(st.integers(0, 2), max_size=3), st.just({}))
    return st.lists(st.tuples(st.sampled_from(["delete", "set", "add", "retype"]), st.integers(0, 10_000), scalars),
                    min_size=1, max_size=4)


def _paths(node, prefix=()):
    """Every key path of a nested mapping/list (the places a mutation can hit)."""
    out = [prefix]
    if isinstance(node, dict):
        for k, v in node.items():
            out += _paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _paths(v, prefix + (i,))
    return out


def _mutate(doc, muts):
    import copy

    doc = copy.deepcopy(doc)
    for kind, pick, value in muts:
        paths = [p for p in _paths(doc) if p]
        if not paths:
            break
        path = paths[pick % len(paths)]
        parent = doc
        for k in path[:-1]:
            parent = parent[k]
        key = path[-1]
        if kind == "delete":
            del parent[key]
        elif kind == "set":
            parent[key] = value
        elif kind == "add" and isinstance(parent, dict):
            parent[f"extra_{pick % 7}"] = value
        elif kind == "retype":
            parent[key] = [parent[key]] if not isinstance(parent[key], list) else {"x": parent[key]}
    return doc


@pytest.mark.parametrize("name", ["quick", "paper", "real"])
def test_fuzzed_shipped_matrices_give_a_plan_or_a_clear_error(name):
    from hypothesis import HealthCheck, given, settings

    doc = yaml.safe_load(builtin_matrices()[name].read_text())

    @settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))
    @given(_mutations())
    def check(muts):
        bad = _mutate(doc, muts)
        try:
            cfg = parse_matrix(bad, f"{name}.yaml")
        except ConfigError as e:
            msg = str(e)
            assert msg.startswith(f"{name}.yaml: ") and "Traceback" not in msg
            assert all(line.strip() for line in msg.splitlines())  # one line per problem, no blank noise
            return
        fes, bes = resolve(cfg)  # a plan: every variant resolves to a registered component
        assert fes and all(b.spec is not None for b in bes)

    check()


def test_log_progress_lines_read_well_in_a_log():
    """Outside a terminal: a start line, throttled plain lines with an ETA, an end line; no carriage returns."""
    import io

    from bench.run.progress import LogProgress

    out = io.StringIO()
    p = LogProgress(4, "cells", every_s=3600.0, stream=out)
    p.update()
    p.update()  # throttled: nothing printed between the start and the end
    p.every_s = 0.0
    p.update()
    p.update()
    p.close()
    p.close()  # closing twice prints once
    lines = out.getvalue().splitlines()
    assert "\r" not in out.getvalue()
    assert lines[0].startswith("cells: 0/4 (0%)") and "left" not in lines[0]
    assert lines[1].startswith("cells: 3/4 (75%)") and "min left" in lines[1]
    assert lines[2].startswith("cells: 4/4 (100%)") and "left" not in lines[2]
    assert len(lines) == 4 and lines[3].startswith("cells: 4/4 (100%)")  # close() once, after the last update


def test_compute_time_counts_each_frontend_artifact_once(tmp_path):
    """Two cells sharing one front-end run count its time once (the longest record: the one that
    computed it, not a later cache load); back ends are split by protocol; the CSV matches."""
    from bench.records import POINTCLOUD, CellRecord
    from bench.report.write import compute_time

    def rec(i, fe_key, fe_s, backend, protocol, wall):
        return CellRecord(cell_id=f"c{i}", key=f"k{i}", dataset="d", sequence=f"s{i % 2}", environment="e", group="g",
                          frontend="naive", frontend_key=fe_key, frontend_wall_s=fe_s, backend=backend,
                          backend_kind="ekf" if backend != POINTCLOUD else POINTCLOUD, protocol=protocol,
                          status="ok", wall_s=wall)

    recs = [rec(0, "A", 60.0, POINTCLOUD, "tracking", 6.0), rec(1, "A", 0.5, "ekf[p2p]", "tracking", 30.0),
            rec(2, "B", 120.0, "ekf[p2p]", "kidnapped", 300.0), rec(3, "B", 0.4, "ekf[p2p]", "kidnapped", 84.0)]
    recs.append(recs[0].model_copy(update={"cell_id": "bad", "status": "failed", "wall_s": 999.0}))
    lines = compute_time(recs, tmp_path)
    df = pd.read_csv(tmp_path / "compute_time.csv").set_index("component")
    assert df.loc["naive", "core_s"] == 180.0 and df.loc["naive", "runs"] == 2  # 60 + 120, the cache loads ignored
    assert df.loc["ekf[p2p] / kidnapped", "core_s"] == 384.0 and df.loc["ekf[p2p]", "core_s"] == 30.0
    assert df.core_s.sum() == 600.0 and "10.0 core-minutes" in lines[0]  # the failed cell's 999 s not counted


def test_a_run_that_fails_midway_leaves_the_previous_results_whole(tiny_dataset, tmp_path):
    """results/<run>/ always describes one run: a second run that dies while writing its report
    does not replace (or mix into) the first run's config, cells and report."""
    first = matrix(tiny_dataset, tmp_path, frontends=[{"name": "naive"}], backends=[{"kind": "dead_reckoning"}])
    Runner(parse_matrix(first), LocalExecutor(1), progress=False, report=write_report).run()
    run_dir = tmp_path / "results" / "t"
    before = {p.name: p.read_bytes() for p in run_dir.iterdir() if p.is_file()}
    assert "config.yaml" in before and "report.md" in before

    def boom(*a, **k):
        raise RuntimeError("disk full")

    second = matrix(tiny_dataset, tmp_path, frontends=[{"name": "naive"}, {"name": "lidar"}],
                    backends=[{"kind": "dead_reckoning"}])
    with pytest.raises(RuntimeError, match="disk full"):
        Runner(parse_matrix(second), LocalExecutor(1), progress=False, report=boom).run()
    after = {p.name: p.read_bytes() for p in run_dir.iterdir() if p.is_file()}
    assert after == before  # byte for byte the first run's files, and no file of the second run
    assert b"lidar" not in after["config.yaml"] and b"lidar" not in after["cells.csv"]


def test_paper_core_is_the_paper_matrix_without_the_two_baselines():
    """bench/paper_core.yaml is a copy of bench/paper.yaml less RadCloud and RadarHD; every other
    setting must stay equal, or its results stop standing in for the paper matrix's."""
    paper, core = load_matrix("paper"), load_matrix("paper_core")
    dump = lambda cfg, drop=(): cfg.model_dump(mode="json", exclude={"name", "description", *drop})  # noqa: E731
    assert dump(core) == {**dump(paper), "frontends": [f for f in dump(paper)["frontends"]
                                                       if f["name"] not in ("radcloud", "radarhd")]}
    assert {f.name for f in paper.frontends} - {f.name for f in core.frontends} == {"radcloud", "radarhd"}


class _LastFirstExecutor:
    """Runs tasks in this process and reports them last first: an executor may finish tasks in
    any order (a pool does), and the tables must not depend on it."""

    name = "last-first"

    def map_unordered(self, fn, tasks):
        results = [(i, fn(t), None) for i, t in enumerate(tasks)]
        yield from reversed(results)


def test_tables_follow_the_matrix_order_whatever_order_cells_finish_in(tiny_dataset, tmp_path):
    doc = matrix(tiny_dataset, tmp_path, frontends=[{"name": "naive"}, {"name": "ragnnarok_grid"}, {"name": "lidar"}])
    fresh = Runner(parse_matrix(doc), _LastFirstExecutor(), progress=False, report=write_report).run()
    assert fresh.computed == fresh.cells > 0
    out = tmp_path / "results" / "t" / "tiny"
    table3 = (out / "table3.md").read_text()
    rows = [ln.split("|")[1].strip() for ln in table3.splitlines() if ln.startswith("| ") and "---" not in ln]
    order = [r for r in dict.fromkeys(rows) if r in {"naive", "ragnnarok_grid", "lidar"}]
    assert order == ["naive", "ragnnarok_grid", "lidar"], order  # the matrix's order, not the reverse
    cached = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()
    assert cached.cached == cached.cells
    assert (out / "table3.md").read_text() == table3  # a cached rerun writes the same table


def test_map_rows_have_one_column_order_whatever_the_metrics_order():
    """maps.csv from a run that computed its cells and from one that read them from the cache must be
    the same file: a record's metrics come in creation order or in the cache's JSON order."""
    from types import SimpleNamespace

    from bench.report.write import map_rows

    metrics = {"ate_tr_mean": 0.4, "map_precision": 0.5, "map_recall": 0.6, "map_f1": 0.55, "map_chamfer_m": 0.2,
               "map_est_cells": 10.0, "map_ref_cells": 12.0, "map_extra": 1.0, "slam_wall_s": 3.0}

    def rec(order):
        return SimpleNamespace(frontend="lidar", backend="slam[isam2]", sequence="s", group="real",
                               metrics={k: metrics[k] for k in order})

    fresh = map_rows([rec(list(metrics))]).to_csv(index=False)
    cached = map_rows([rec(sorted(metrics))]).to_csv(index=False)
    assert fresh == cached
    assert fresh.splitlines()[0] == ("frontend,backend,sequence,group,ate_tr_mean,precision,recall,f1,chamfer_m,"
                                     "est_cells,ref_cells,extra")


def test_a_figure_saved_twice_is_the_same_bytes(tmp_path):
    """A rerun of a report must not rewrite figures whose content did not change (matplotlib puts
    the date and random element ids in an SVG by default)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bench.palette import save_figure

    fig, ax = plt.subplots()
    ax.plot([0, 1, 2], [1, 0, 2], label="a")
    ax.legend()
    save_figure(fig, tmp_path / "one")
    first = {s: (tmp_path / f"one.{s}").read_bytes() for s in ("png", "svg")}
    save_figure(fig, tmp_path / "one")
    plt.close(fig)
    assert {s: (tmp_path / f"one.{s}").read_bytes() for s in ("png", "svg")} == first
    assert b"<dc:date>" not in first["svg"]


def test_the_report_checks_radar_inertial_odometry_against_the_truth(tiny_dataset, tmp_path):
    """A matrix with radar-inertial odometry on simulated data: the report's section gives the Doppler
    ego-speed error against the true speed and the ATE beside wheel dead reckoning's."""
    doc = matrix(tiny_dataset, tmp_path, frontends=[{"name": "naive"}], figures=False,
                 backends=[{"kind": "dead_reckoning"}, {"kind": "rio", "params": {"source": "radar_imu"}}])
    s = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()
    assert s.failed == 0
    report = (Path(s.run_dir) / "report.md").read_text()
    assert "### Radar-inertial odometry against the truth" in report
    t = pd.read_csv(Path(s.run_dir) / "tiny" / "radar_inertial.csv")
    rio = t[t.backend == "rio[radar_imu]"]
    assert len(rio) and (rio.doppler_speed_error_mps_mean < 0.05).all() and (rio.doppler_fitted_share > 0.9).all()
    assert (t[t.backend == "dead_reckoning"].ate_tr_mean > 0).all()


def test_a_runs_written_files_carry_no_machine_folders(tiny_dataset, tmp_path):
    """config.yaml, run.json and the tables name paths relative to the matrix's folder, so a committed
    run does not carry the folders of the machine that made it."""
    doc = matrix(tiny_dataset, tmp_path, frontends=[{"name": "naive"}], backends=[{"kind": "dead_reckoning"}])
    doc.update(cache_dir="cache", results_dir="results")
    (tmp_path / "m.yaml").write_text(yaml.safe_dump(doc))
    Runner(load_matrix(tmp_path / "m.yaml"), LocalExecutor(1), progress=False, report=write_report).run()
    run = tmp_path / "results" / "t"
    files = [run / "config.yaml", run / "run.json", run / "report.md", *run.glob("*/table3.md")]
    assert len(files) == 4
    for f in files:
        assert str(tmp_path) not in f.read_text(), f.name
    cfg = yaml.safe_load((run / "config.yaml").read_text())
    assert cfg["results_dir"] == "results" and cfg["base_dir"] == "."
    assert cfg["datasets"][0]["path"] == os.path.relpath(tiny_dataset, tmp_path)
    assert json.loads((run / "run.json").read_text())["summary"]["run_dir"] == os.path.join("results", "t")


def test_a_front_end_has_one_colour_in_every_report():
    """The built-in front ends keep their colour whatever else a matrix lists (lidar was cyan in one
    report and brown in another); variants and plugins get other colours, distinct from theirs."""
    from bench.palette import colors

    a = colors(["naive", "ragnnarok", "lidar"])
    b = colors(["lidar", "oracle", "radcloud", "radarhd", "naive", "ragnnarok[authors_final]",
                "ragnnarok[authors_paper_era]", "my_plugin"])
    assert a["lidar"] == b["lidar"] and a["naive"] == b["naive"]
    assert len(set(b.values())) == len(b)  # every label of one figure distinct
    assert b["ragnnarok[authors_final]"] not in a.values() and b["my_plugin"] not in a.values()


def _files(run_dir: Path) -> dict[str, bytes]:
    return {str(p.relative_to(run_dir)): p.read_bytes() for p in sorted(run_dir.rglob("*")) if p.is_file()}


def test_a_report_is_rebuilt_from_its_run_folder_byte_for_byte(tiny_dataset, tmp_path):
    """`ragnnarok report RUN_DIR` writes the report, its tables and figures again from the folder
    (cell records in plan order, config, sequences, latency rows) and what its report read (inputs/),
    with no cache: the same bytes as the run wrote; a folder without what the report reads, or with an edited record, is refused in
    one line naming it."""
    from typer.testing import CliRunner

    from bench.cli import app
    from bench.workflows.matrix import rebuild_report, run_matrix

    doc = matrix(tiny_dataset, tmp_path, backends=[{"kind": "ekf"}, {"kind": "ekf", "protocol": {"kind": "kidnapped"}},
                                                   {"kind": "dead_reckoning"}])
    summary, _ = run_matrix(parse_matrix(doc), LocalExecutor(1), progress=False)
    run_dir = Path(summary.run_dir)
    import shutil

    shutil.rmtree(doc["cache_dir"])  # the report reads its run's folder, not the cache
    before = _files(run_dir)
    for p in run_dir.rglob("*"):  # the report's own files go; the run's stay
        if p.is_file() and p.relative_to(run_dir).parts[0] not in ("cells", "plan.json", "sequences.json",
                                                                    "artifacts.json", "config.yaml", "run.json",
                                                                    "environment.json", "manifest.json",
                                                                    "cells.csv", "cells.parquet", "metrics.csv",
                                                                    "metrics.parquet", "inputs"):
            p.unlink()
    assert not (run_dir / "report.md").exists()
    res = CliRunner().invoke(app, ["report", str(run_dir)])
    assert res.exit_code == 0, res.output
    after = _files(run_dir)
    assert sorted(after) == sorted(before)
    assert [f for f in before if before[f] != after[f]] == []
    assert "report.md" in after and any(f.endswith(".png") for f in after)  # figures too

    cell = next((run_dir / "cells").glob("*.json"))
    cell.write_text(cell.read_text().replace('"status": "ok"', '"status": "failed"', 1))
    with pytest.raises(ValueError, match=r"cells/ do not give its cells\.csv .*; a report is rebuilt only from files as the run wrote them"):
        rebuild_report(run_dir)
    (run_dir / "plan.json").unlink()
    with pytest.raises(FileNotFoundError, match=r"no plan\.json"):
        rebuild_report(run_dir)


def test_a_control_run_finished_later_reaches_the_report_on_a_cached_rerun(tiny_dataset, tmp_path):
    """The Summary's control table reads the control run's files: a rerun of an unchanged matrix
    (every cell cached) after its control run appeared rewrites the report instead of reusing the
    one that said the control was missing."""
    from bench.workflows.matrix import run_matrix

    doc = matrix(tiny_dataset, tmp_path, frontends=[{"name": "naive"}, {"name": "ragnnarok"}],
                 backends=[{"kind": "ekf"}], control="ctl")
    s, _ = run_matrix(parse_matrix(doc), LocalExecutor(1), progress=False)
    report = Path(s.report)
    assert "Control run `ctl`: not found beside this run" in report.read_text()
    run_matrix(parse_matrix({**doc, "name": "ctl", "control": None}), LocalExecutor(1), progress=False)
    s2, _ = run_matrix(parse_matrix(doc), LocalExecutor(1), progress=False)
    assert s2.computed == 0
    text = report.read_text()
    assert "The same claims in the control run `ctl`" in text and "not found beside this run" not in text


def test_a_report_is_reused_only_while_what_it_shows_is_unchanged(tiny_dataset, tmp_path):
    """An unchanged rerun reuses the report; a rerun in which a cell was computed again under its
    key (new times for the compute-time table, other counts) writes it anew, and so does the next
    fully cached rerun (its counts differ again)."""
    from bench.cache import Cache
    from bench.run.runner import RunSummary

    doc = matrix(tiny_dataset, tmp_path, frontends=[{"name": "naive"}], backends=[{"kind": "dead_reckoning"}])
    run = lambda: Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()  # noqa: E731
    s = run()
    report = Path(s.report)
    first = report.stat().st_mtime_ns
    run()  # all cached: other counts than the first run's
    assert "(0 computed in this run" in report.read_text()
    cached = report.stat().st_mtime_ns
    run()  # the same again: reused (copied with its time)
    assert report.stat().st_mtime_ns == cached != first
    key = next(r.key for r in Runner(parse_matrix(doc), progress=False).plan(RunSummary("x"))[1]
               if r.backend_kind == "dead_reckoning")
    Cache(doc["cache_dir"]).path("cells", key, "json").unlink()
    s = run()
    assert s.computed == 1 and "(1 computed in this run" in report.read_text()
