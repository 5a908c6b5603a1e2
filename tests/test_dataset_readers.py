"""Dataset readers are plugins: the demo's reader is one function and one entry point, and a matrix
over its files gives the same numbers as the same recording in the native store."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
from typer.testing import CliRunner

from bench.run.config import ConfigError, parse_matrix
from bench.run.executors import LocalExecutor
from bench.run.runner import Runner, load_cells
from bench.report.write import write_report

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def reader_registry():
    from conftest import restored_registries

    from ragnnarok.data import readers

    with restored_registries((readers._REGISTRY, readers.DISCOVERY)):
        yield readers


def _matrix(tmp: Path, name: str, dataset: dict) -> dict:
    return {"name": name, "cache_dir": str(tmp / "cache"), "results_dir": str(tmp / "results"),
            "maps_dir": str(ROOT / "maps"), "datasets": [{"name": "d", "group": "unseen", **dataset}],
            "frontends": [{"name": "lidar"}], "backends": [{"kind": "dead_reckoning"}, {"kind": "ekf"}]}


def test_a_plugin_reader_gives_the_numbers_of_the_native_recording(tiny_dataset, tmp_path, monkeypatch,
                                                                 reader_registry):
    from test_seams import _install

    from ragnnarok.data import store
    from ragnnarok.data.loaders import load_any, source_kind

    _install(tmp_path, monkeypatch, groups=("ragnnarok.datasets",))
    assert "npz_log" in reader_registry.DISCOVERY.load_entry_points()
    import ragnnarok_plugin_demo as demo

    native = tiny_dataset / "env1_office_t00.rseq"
    log = tmp_path / "env1_office_t00.scans.npz"
    demo.write_npz_log(store.load(native), log)
    assert source_kind(log) == "npz_log" and load_any(log).n_frames == store.load(native).n_frames

    Runner(parse_matrix(_matrix(tmp_path, "plugin", {"kind": "npz_log", "path": str(log)})), LocalExecutor(1),
           progress=False, report=write_report).run()
    Runner(parse_matrix(_matrix(tmp_path, "native", {"kind": "native", "path": str(native)})), LocalExecutor(1),
           progress=False, report=write_report).run()
    a = load_cells(tmp_path / "results" / "plugin").set_index("cell_id")
    b = load_cells(tmp_path / "results" / "native").set_index("cell_id")
    assert (a.status == "ok").all() and len(a) == 3  # lidar point clouds, lidar EKF, dead reckoning
    t3a = pd.read_csv(tmp_path / "results" / "plugin" / "d" / "table3.csv").set_index(["frontend", "backend"])
    t3b = pd.read_csv(tmp_path / "results" / "native" / "d" / "table3.csv").set_index(["frontend", "backend"])
    pd.testing.assert_series_equal(t3a.ate_tr_mean, t3b.ate_tr_mean)

    from bench.cli import app

    res = CliRunner().invoke(app, ["info", str(log)])  # the command line opens it by detection
    assert res.exit_code == 0 and "env1_office" in res.output, res.output


def test_a_bad_file_for_a_plugin_reader_is_one_line(tmp_path, monkeypatch, reader_registry):
    import numpy as np

    from test_seams import _install

    _install(tmp_path, monkeypatch, groups=("ragnnarok.datasets",))
    reader_registry.DISCOVERY.load_entry_points()
    bad = tmp_path / "broken.scans.npz"
    np.savez(bad, t=np.arange(3.0))
    from bench.cli import app

    res = CliRunner().invoke(app, ["info", str(bad)])
    assert res.exit_code == 1 and "broken.scans.npz" in res.output and "missing arrays" in res.output
    s = Runner(parse_matrix(_matrix(tmp_path, "bad", {"kind": "npz_log", "path": str(bad)})), LocalExecutor(1),
               progress=False, report=write_report).run()
    assert s.failed >= 1
    cells = load_cells(tmp_path / "results" / "bad")
    assert cells.error.str.contains("missing arrays").all()


def test_matrix_kinds_come_from_the_registry(reader_registry):
    with pytest.raises(ConfigError, match=r"unknown dataset kind 'npz_log'; allowed: \['preset', 'simulate', 'native'"):
        parse_matrix({"name": "x", "datasets": [{"name": "a", "kind": "npz_log", "path": "x"}],
                      "frontends": [{"name": "naive"}]})
    with pytest.raises(ConfigError, match="calibration: not an option of the 'carmen' reader"):
        parse_matrix({"name": "x", "datasets": [{"name": "a", "kind": "carmen", "path": "x", "calibration": "c"}],
                      "frontends": [{"name": "naive"}]})
    with pytest.raises(TypeError, match="'simulate' is a simulated dataset kind"):
        reader_registry.register_reader("simulate")(lambda p, o: None)
