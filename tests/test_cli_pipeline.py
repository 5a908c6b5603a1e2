"""CLI end to end on a tiny dataset: simulate -> train -> eval-pointclouds -> eval-gnn."""

import json
import os
from pathlib import Path

import pandas as pd
from typer.testing import CliRunner

from bench.cli import app

ROOT = Path(__file__).resolve().parents[1]


def test_train_writes_checkpoint_log_and_config(tiny_dataset, tmp_path):
    out = tmp_path / "ck"
    res = CliRunner().invoke(app, ["train", "--dataset", str(tiny_dataset), "--out", str(out), "--epochs", "2"])
    assert res.exit_code == 0, res.output
    assert "train: 1 trials (env2_basement)" in res.output and "val: 1 trials (env2_basement)" in res.output
    log = pd.read_csv(out / "training_log.csv")
    assert list(log["epoch"]) == [1, 2] and {"val_precision", "val_recall", "val_f1"} <= set(log.columns)
    from ragnnarok.models.gnn import load_checkpoint

    load_checkpoint(out / "model.pth")
    cfg = (out / "train_config.yaml").read_text()
    assert "ragnnarok train --dataset" in cfg and "label_agreement_with_truth" in cfg
    res = CliRunner().invoke(app, ["train", "--dataset", str(tiny_dataset), "--out", str(out), "--model", "resnet"])
    assert res.exit_code != 0 and "allowed" in res.output


def test_eval_pointclouds_table(tiny_dataset, tmp_path):
    out = tmp_path / "t2"
    res = CliRunner().invoke(app, ["eval-pointclouds", "--dataset", str(tiny_dataset), "--out", str(out),
                                   "--frontends", "naive,ragnnarok_grid,lidar", "--workers", "1",
                                   "--cache-dir", str(tmp_path / "cache"), "--maps-dir", str(ROOT / "maps")])
    assert res.exit_code == 0, res.output
    t = pd.read_csv(out / "table2.csv")
    assert set(t["group"]) == {"seen", "unseen"}
    assert {"naive", "ragnnarok_grid", "lidar"} <= set(t["frontend"])
    lid = t[t.frontend == "lidar"]
    assert (lid["chamfer_mean"] == 0).all()
    js = json.loads((out / "table2.json").read_text())
    assert "one-way" in js["conventions"].lower()
    assert "RaGNNarok (seen)" in (out / "table2.md").read_text()


def test_eval_trajectories_table(tiny_dataset, tmp_path):
    out = tmp_path / "t3"
    res = CliRunner().invoke(app, ["eval-trajectories", "--dataset", str(tiny_dataset), "--out", str(out),
                                   "--frontends", "naive,lidar", "--maps-dir", str(ROOT / "maps"), "--workers", "2",
                                   "--cache-dir", str(tmp_path / "cache")])
    assert res.exit_code == 0, res.output
    t = pd.read_csv(out / "table3.csv")
    assert {"naive", "lidar", "odometry"} <= set(t["frontend"]) and set(t["group"]) == {"seen", "unseen"}
    lid = t[(t.frontend == "lidar")]
    assert (lid["ate_tr_mean"] < 0.2).all()
    assert (out / "ate_histogram.png").stat().st_size > 5000 and (out / "trajectories.png").exists()
    assert len(list((out / "trajectories" / "ground_truth").glob("*.tum"))) == 3
    md = (out / "table3.md").read_text()
    assert "without alignment" in md
    for _, r in t.iterrows():  # every computed row is in the Markdown table with its numbers
        assert f"| {r['frontend']} | {r['backend']} | {r['group']} (" in md
        assert f"{r['ate_tr_mean']:.3f} / {r['ate_tr_p90']:.3f} / {r['ate_tr_rmse']:.3f}" in md
    odo = t[t.frontend == "odometry"].set_index("group")["ate_tr_mean"]
    maps = [json.loads((ROOT / "maps" / f"{e}.json").read_text())["slam_ate_mean_m"]
            for e in ("env1_office", "env2_basement", "env3_hall")]
    for g, v in t[t.frontend == "lidar"].set_index("group")["ate_tr_mean"].items():
        # the lidar-localized EKF beats dead reckoning, or (on these 2 s trials, where the wheels drift
        # about a centimetre) stays within the reference map's own accuracy
        assert v < max(odo[g], max(maps))


def test_simulate_command_writes_a_resumable_dataset(tmp_path, monkeypatch):
    import ragnnarok.sim.builtin as b
    from conftest import tiny_preset

    tiny = tiny_preset(20)
    monkeypatch.setattr(b, "make_preset", lambda name, seed=0: tiny)
    args = ["simulate", "--preset", "quick", "--out", str(tmp_path), "--workers", "1"]
    res = CliRunner().invoke(app, args)
    assert res.exit_code == 0, res.output
    assert "simulated 4 trials, 0 already complete" in res.output
    index = json.loads((tmp_path / "quick" / "dataset.json").read_text())
    assert [t["split"] for t in index["trials"]] == ["test", "train", "val", "test"]
    res = CliRunner().invoke(app, args)
    assert "simulated 0 trials, 4 already complete" in res.output


def test_shipped_matrix_from_another_folder_finds_its_files(tmp_path, monkeypatch):
    from conftest import fixture_path

    fixture_path("authors_checkpoints")
    monkeypatch.chdir(tmp_path)  # paths in a shipped matrix resolve against the project root, not here
    res = CliRunner().invoke(app, ["bench", "quick", "--check"])
    assert res.exit_code == 0, res.output
    assert "ragnnarok[authors_final]" in res.output and "ragnnarok[authors_paper_era]" in res.output
    assert "authors_checkpoints" not in res.output.split("front ends")[0]  # nothing skipped for them
    assert f"results: {ROOT / 'work' / 'results' / 'quick'}" in res.output  # not the committed reference
    assert not list(tmp_path.iterdir())  # --check wrote nothing here


def test_bench_command_checks_and_rejects_bad_matrices(tmp_path):
    res = CliRunner().invoke(app, ["bench", "quick", "--check", "--show-config"])
    assert res.exit_code == 0 and "expanded:" in res.output and "gate_probability: 0.95" in res.output
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\ndatasets: [{name: a, kind: preset, preset: quick}]\nfrontends: [{name: naiv}]\n")
    res = CliRunner().invoke(app, ["bench", str(bad)])
    assert res.exit_code == 2 and "frontends.0.name: unknown front end 'naiv'; allowed:" in res.output
    (tmp_path / "junk.pth").write_bytes(b"not a checkpoint")  # corrupt, optional: a skip, not an abort
    bad.write_text("name: x\ndatasets: [{name: a, kind: preset, preset: quick}]\nfrontends: [{name: naive}, "
                   "{name: ragnnarok, label: mine, optional: true, params: {checkpoint: junk.pth}}]\n")
    res = CliRunner().invoke(app, ["bench", str(bad), "--check"])
    skips = [ln for ln in res.output.splitlines() if ln.startswith("skipped: front end mine: ValueError: ")]
    assert res.exit_code == 0 and len(skips) == 1 and "cannot load as a weights-only checkpoint" in skips[0]
    assert "front ends (1): naive" in res.output and "Unsupported operand" not in res.output  # one line per skip


def test_eval_maps_compares_radar_maps_with_the_reference(tiny_dataset, tmp_path):
    out = tmp_path / "maps"
    res = CliRunner().invoke(app, ["eval-maps", "--dataset", str(tiny_dataset), "--out", str(out),
                                   "--frontends", "lidar,naive", "--maps-dir", str(ROOT / "maps"),
                                   "--cache-dir", str(tmp_path / "cache")])
    assert res.exit_code == 0, res.output
    df = pd.read_csv(out / "map_comparison.csv")
    assert set(df["poses"]) == {"ekf_in_map", "slam"} and set(df["frontend"]) == {"lidar", "naive"}
    lidar = df[df.frontend == "lidar"]["precision"].min()
    naive = df[df.frontend == "naive"]["precision"].max()
    assert lidar > naive  # the lidar's map matches the lidar reference better than raw radar's
    assert (out / "maps.png").stat().st_size > 5000
    # the cells went through the runner: a second call computes nothing and gives the same table
    again = CliRunner().invoke(app, ["eval-maps", "--dataset", str(tiny_dataset), "--out", str(out),
                                     "--frontends", "lidar,naive", "--maps-dir", str(ROOT / "maps"),
                                     "--cache-dir", str(tmp_path / "cache")])
    assert again.exit_code == 0, again.output
    (run,) = [p for p in out.iterdir() if p.is_dir() and (p / "run.json").exists()]
    summary = json.loads((run / "run.json").read_text())["summary"]
    assert summary["computed"] == 0 and summary["cached"] == summary["cells"] == 2 * 2 + 2  # + point-cloud cells
    assert pd.read_csv(out / "map_comparison.csv").equals(df)


def test_usage_errors_are_one_line_with_exit_2(tmp_path):
    """Through the real console entry point (not CliRunner): a bad option value, an unknown enum
    value and a missing argument each give one stderr line naming the problem and the allowed values."""
    import subprocess
    import sys

    cases = [(["simulate", "--preset", "quick", "--workers", "-1"], "'--workers': Input should be greater than or equal to 1"),
             (["import-map", "a.yaml", "b.yaml", "--material", "cheese"], "'cheese' is not one of 'concrete'"),
             (["bench"], "Missing argument 'matrix'"),
             (["simulate", "--preset", "huge"], "allowed: ['quick', 'paper']")]
    for argv, want in cases:
        p = subprocess.run([sys.executable, "-m", "bench.cli", *argv], capture_output=True, text=True, cwd=tmp_path,
                           env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=120)
        lines = p.stderr.strip().splitlines()
        assert p.returncode == 2 and len(lines) == 1, (argv, p.stderr)
        assert lines[0].startswith("error: ") and want in lines[0] and "--help')" in lines[0], lines[0]


def test_output_into_a_closed_pipe_stops_quietly(tmp_path):
    """`ragnnarok bench paper --check | head -1`: the reader has gone, so the command stops with the
    click's exit code for a closed pipe (1) and nothing on stderr: no 'internal error', no traceback."""
    import subprocess
    import sys

    r, w = os.pipe()
    os.close(r)  # the reader is gone before the first write: every write raises EPIPE
    try:
        p = subprocess.run([sys.executable, "-m", "bench.cli", "bench", "quick", "--check"], stdout=w,
                           stderr=subprocess.PIPE, text=True, cwd=tmp_path,
                           env={**os.environ, "PYTHONPATH": str(ROOT)}, timeout=120)
    finally:
        os.close(w)
    assert p.returncode == 1 and p.stderr == "", (p.returncode, p.stderr)
