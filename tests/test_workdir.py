"""A run in a checkout leaves the committed reference alone, and says whether it reproduced it.

The committed results (``results/<run>/``) and maps (``maps/``) are the reference; runs write to
the working folder (``work/`` in a checkout, ``--workdir`` / ``RAGNNAROK_HOME`` elsewhere), seed
their reference maps from the committed ones where those are the same computation, and
``ragnnarok compare`` lists the non-timing values that differ from the reference.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import pandas as pd
import pytest
from typer.testing import CliRunner

from bench.cli import app
from bench.compare import compare_runs, read_non_timing
from bench.config import PROJECT_ROOT, load_matrix

ROOT = Path(__file__).resolve().parents[1]


def test_shipped_matrices_write_outside_the_committed_reference(monkeypatch):
    monkeypatch.delenv("RAGNNAROK_HOME", raising=False)
    cfg = load_matrix("quick")
    for field, committed in (("results_dir", "results"), ("maps_dir", "maps"), ("cache_dir", "cache"),
                             ("data_root", "data")):
        p = Path(getattr(cfg, field)).resolve()
        assert p != (PROJECT_ROOT / committed).resolve() and (PROJECT_ROOT / "work").resolve() in p.parents, (field, p)
    ignored = subprocess.run(["git", "check-ignore", "-q", "work/results/quick/report.md"], cwd=ROOT)
    assert ignored.returncode == 0, "work/ must be git-ignored"


def test_command_defaults_follow_the_workdir(tmp_path, monkeypatch):
    monkeypatch.setenv("RAGNNAROK_HOME", str(tmp_path))  # --workdir sets it for the process: restored after
    for var in ("NUMBA_CACHE_DIR", "MPLCONFIGDIR", "XDG_CACHE_HOME"):  # the CLI sets these where unset: kept out
        monkeypatch.setenv(var, os.environ.get(var) or str(tmp_path / var.lower()))  # of the later tests
    r = CliRunner().invoke(app, ["--workdir", str(tmp_path / "w"), "cache-verify"])
    assert r.exit_code == 0, r.output
    assert str(tmp_path / "w" / "cache") in r.output


@pytest.fixture()
def two_copies(tmp_path):
    """Two copies of the committed quick run (a real run's files)."""
    src = ROOT / "results" / "quick"
    out = []
    for name in ("a", "b"):
        d = tmp_path / name / "quick"
        d.mkdir(parents=True)
        for f in ("metrics.csv", "cells.csv"):
            shutil.copy(src / f, d / f)
        out.append(d)
    return out


def test_compare_equal_runs(two_copies):
    a, b = two_copies
    cmp = compare_runs(a, b)
    assert cmp.same and cmp.compared == len(read_non_timing(b)) > 1000
    r = CliRunner().invoke(app, ["compare", str(a), "--reference", str(b)])
    assert r.exit_code == 0 and "all" in r.output and "equal" in r.output, r.output


def test_compare_names_each_changed_value_and_ignores_timing(two_copies):
    a, b = two_copies
    m = pd.read_csv(a / "metrics.csv")
    value = m.index[m.metric == "ate_aligned_mean"][0]
    timing = m.index[m.metric.str.contains("latency|_ms_per_frame$|_s$")][0]
    m.loc[value, "value"] += 1e-9  # a last-digit change is a change
    m.loc[timing, "value"] *= 3  # compute time: never compared
    m.to_csv(a / "metrics.csv", index=False)
    c = pd.read_csv(a / "cells.csv")
    c.loc[0, "status"] = "failed"
    c.to_csv(a / "cells.csv", index=False)
    cmp = compare_runs(a, b)
    assert not cmp.same
    assert list(zip(cmp.differ.cell_id, cmp.differ.metric)) == [(m.cell_id[value], "ate_aligned_mean")]
    assert list(cmp.status.cell_id) == [c.cell_id[0]]
    assert compare_runs(a, b, atol=1e-6).differ.empty  # within a stated tolerance
    r = CliRunner().invoke(app, ["compare", str(a), "--reference", str(b)])
    assert r.exit_code == 1
    assert f"{m.cell_id[value]} ate_aligned_mean" in r.output and m.metric[timing] not in r.output


def test_compare_names_a_cell_that_only_one_run_has(two_copies):
    """A cell without numbers (not applicable, failed) that only one run has is a difference too."""
    a, b = two_copies
    c = pd.read_csv(a / "cells.csv")
    extra = c.iloc[[0]].assign(cell_id="quick/new/odometry/external[x]", status="not_applicable")
    pd.concat([c, extra]).to_csv(a / "cells.csv", index=False)
    cmp = compare_runs(a, b)
    assert not cmp.same and cmp.cells_only_run == ["quick/new/odometry/external[x]"] and not cmp.cells_only_reference
    assert "1 cells only in the run" in cmp.line() and any("external[x]: cell only in the run" in x for x in cmp.lines())


def test_compare_refuses_a_folder_without_a_run(tmp_path, two_copies):
    r = CliRunner().invoke(app, ["compare", str(tmp_path), "--reference", str(two_copies[1])])
    assert r.exit_code == 1 and "not a run folder" in r.output


def test_committed_maps_seed_the_workdir_without_a_rebuild(tmp_path, monkeypatch):
    """The committed built-in maps carry the current key (else every fresh clone's main job would
    rebuild them), and a run's maps folder gets byte-identical copies without building any."""
    import bench.maps as maps
    from bench.reference_map import map_key

    env = "env1_office"
    assert maps.reference_seed(env, map_key(env, 0, 0.05, "slam")) is not None, \
        "maps/env1_office.json's key is stale: rebuild the committed maps (ragnnarok build-maps --out maps)"

    def no_build(*a, **k):
        raise AssertionError("built a map that the committed one provides")

    monkeypatch.setattr(maps, "_build_one", no_build)
    got = maps.build_reference_maps(tmp_path / "maps", envs=(env,))
    for ext in (".yaml", ".pgm", ".json"):
        assert got[env].with_suffix(ext).read_bytes() == (ROOT / "maps" / f"{env}{ext}").read_bytes()
    assert json.loads(got[env].with_suffix(".json").read_text())["key"] == map_key(env, 0, 0.05, "slam")


def test_workdir_decides_a_user_matrixs_outputs_and_its_inputs_stay_beside_it(tmp_path, monkeypatch):
    """A matrix saved inside a checkout wrote into the checkout even with --workdir: with
    RAGNNAROK_HOME set, its relative output folders go under it; a dataset path still resolves
    beside the matrix file; without it, everything resolves beside the file as before."""
    from bench.config import load_matrix

    mine = tmp_path / "checkout" / "studies"
    mine.mkdir(parents=True)
    (mine / "m.yaml").write_text("name: m\ndatasets: [{name: d, kind: native, path: data/seqs}]\n"
                                 "frontends: [{name: naive}]\nresults_dir: out\n")
    monkeypatch.setenv("RAGNNAROK_HOME", str(tmp_path / "wd"))
    cfg = load_matrix(mine / "m.yaml")
    for k, sub in (("results_dir", "out"), ("cache_dir", "cache"), ("data_root", "data"), ("maps_dir", "maps")):
        assert Path(getattr(cfg, k)) == (tmp_path / "wd" / sub).resolve(), k
    assert Path(cfg.datasets[0].path) == (mine / "data" / "seqs").resolve()
    monkeypatch.delenv("RAGNNAROK_HOME")
    assert Path(load_matrix(mine / "m.yaml").results_dir) == (mine / "out").resolve()


def test_a_matrix_file_cannot_send_its_outputs_out_of_the_working_folder(tmp_path, monkeypatch):
    """Under --workdir a shipped study's folders (written from bench/studies/ as ../../work/...) are
    the same folders under the working folder, and a user matrix whose relative folder would leave
    the working folder is refused with the field named (it was joined as given: /w/../../work/...)."""
    from bench.config import ConfigError, load_matrix

    home = tmp_path / "w"
    monkeypatch.setenv("RAGNNAROK_HOME", str(home))
    study = load_matrix(ROOT / "bench" / "studies" / "paper_true_maps.yaml")
    assert Path(study.results_dir) == home / "results" and Path(study.cache_dir) == home / "cache"
    assert Path(study.maps_dir) == home / "maps_true_poses_paper"
    mine = tmp_path / "mine.yaml"
    text = (ROOT / "bench" / "studies" / "paper_true_maps.yaml").read_text()
    for k in ("data_root", "cache_dir", "maps_dir"):  # the defaults: folders inside the working folder
        text = "\n".join(line for line in text.splitlines() if not line.startswith(k + ":"))
    mine.write_text(text.replace("results_dir: ../../work/results", "results_dir: runs/mine"))
    assert Path(load_matrix(mine).results_dir) == home / "runs" / "mine" and Path(load_matrix(mine).data_root) == home / "data"
    mine.write_text(text.replace("results_dir: ../../work/results", "results_dir: ../../elsewhere"))
    with pytest.raises(ConfigError, match="results_dir: '../../elsewhere' leaves the working folder"):
        load_matrix(mine)
