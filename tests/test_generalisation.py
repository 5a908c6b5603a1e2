"""Procedural floor plans, custom environments from a file to a report, map quality, and claims tested
with the environment as the unit."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from bench.config import ConfigError, parse_matrix
from bench.executors import LocalExecutor
from bench.runner import Runner
from ragnnarok.sim.environment import Environment, Material
from ragnnarok.sim.floorplan import FloorPlanConfig, generate_plan, generate_plans, plan_stats

ROOT = Path(__file__).resolve().parents[1]


# ---------------------------------------------------------------------------------------- the plans

def test_a_plan_is_a_pure_function_of_its_seed_and_round_trips_through_yaml(tmp_path):
    a, b = generate_plan(11), generate_plan(11)
    assert a.to_dict() == b.to_dict()
    assert generate_plan(12).to_dict() != a.to_dict()
    a.save(tmp_path / "p.yaml")
    back = Environment.load(tmp_path / "p.yaml")
    assert back.to_dict() == a.to_dict()


def test_generated_plans_are_connected_span_the_builtins_and_use_every_material():
    from ragnnarok.sim.motion import build_roadmap

    plans = generate_plans(12, seed=3)
    stats = pd.DataFrame([plan_stats(p) for p in plans])
    cfg = FloorPlanConfig()
    assert stats.width_m.between(*cfg.width_m).all() and stats.depth_m.between(*cfg.depth_m).all()
    assert stats.area_m2.min() < 176 and stats.area_m2.max() > 264  # below and above the built-ins' areas
    styles = {p.description.split("(")[1].split(",")[0] for p in plans}
    assert styles == {"offices", "rooms", "hall"}
    used = {m for p in plans for m, _ in p.walls} | {b.material for p in plans for b in p.boxes}
    assert used == set(Material)
    for p in plans:  # the robot can drive: a roadmap covering a good share of the floor
        rm = build_roadmap(p.realise())
        free = len(rm.nodes) * 0.4 ** 2
        assert free > 0.25 * plan_stats(p)["area_m2"], p.name


def test_the_shipped_plans_are_what_the_generator_makes():
    """bench/plans/ holds exactly `generate-plans --n 30 --seed 0`: a user can regenerate and compare."""
    shipped = sorted((ROOT / "bench" / "plans").glob("plan_*.yaml"))
    assert len(shipped) == 30
    made = {p.name: p.to_dict() for p in generate_plans(30, seed=0)}
    for f in shipped:
        assert Environment.load(f).to_dict() == made[f.stem], f.name


# ------------------------------------------------------------------------ custom environments end to end

def _tiny_plan(tmp: Path, seed: int = 5) -> Path:
    env = generate_plan(seed, name="my_plan", cfg=FloorPlanConfig(width_m=(10.0, 11.0), depth_m=(8.0, 9.0)))
    p = tmp / "my_plan.yaml"
    env.save(p)
    return p


def _ros_map_of(env: Environment, stem: Path, res: float = 0.05) -> Path:
    """A ROS map_server map (YAML + PGM) with ``env``'s walls drawn in, as a user's CAD-drawn map would be."""
    from PIL import Image

    layout = env.realise()
    x0, y0, x1, y1 = layout.bounds()
    x0, y0 = x0 - 0.5, y0 - 0.5
    w, h = int((x1 - x0 + 0.5) / res) + 1, int((y1 - y0 + 0.5) / res) + 1
    img = np.full((h, w), 254, np.uint8)
    n_walls = sum(len(p) - 1 for _, p in env.walls)
    for (ax, ay), (bx, by) in layout.seg[:n_walls]:
        t = np.linspace(0, 1, int(np.hypot(bx - ax, by - ay) / (0.5 * res)) + 2)
        img[h - 1 - np.round((ay + t * (by - ay) - y0) / res).astype(int),
            np.round((ax + t * (bx - ax) - x0) / res).astype(int)] = 0
    Image.fromarray(img).save(stem.with_suffix(".pgm"))
    stem.with_suffix(".yaml").write_text(yaml.safe_dump({
        "image": stem.with_suffix(".pgm").name, "resolution": res, "origin": [x0, y0, 0.0], "negate": 0,
        "occupied_thresh": 0.65, "free_thresh": 0.196}))
    return stem.with_suffix(".yaml")


def _custom_matrix(tmp: Path, plan: Path, **kw) -> dict:
    return {"name": "mine", "cache_dir": str(tmp / "cache"), "results_dir": str(tmp / "results"),
            "maps_dir": str(tmp / "maps"), "data_root": str(tmp / "data"),
            "datasets": [{"name": "mine", "kind": "simulate", "environments": [str(plan)], "trials": 1,
                          "frames": 200, **kw}],
            "frontends": [{"name": "naive"}, {"name": "lidar"}], "backends": [{"kind": "ekf"}]}


@pytest.mark.slow
def test_a_users_ros_map_goes_from_a_file_to_a_report(tmp_path):
    """The walkthrough of docs/custom-environments.md: a ROS map -> import-map -> a matrix -> --check ->
    the run (its reference map built on demand) -> the report; an edited plan is current no more."""
    ros = _ros_map_of(generate_plan(5, cfg=FloorPlanConfig(width_m=(10.0, 11.0), depth_m=(8.0, 9.0))),
                      tmp_path / "office_map")
    plan = tmp_path / "my_plan.yaml"
    p = subprocess.run([sys.executable, "-m", "bench.cli", "import-map", str(ros), str(plan)], cwd=ROOT,
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    doc = yaml.safe_load(plan.read_text())
    doc["name"] = "my_plan"
    plan.write_text(yaml.safe_dump(doc))
    m = tmp_path / "m.yaml"
    m.write_text(yaml.safe_dump(_custom_matrix(tmp_path, plan)))
    check = subprocess.run([sys.executable, "-m", "bench.cli", "bench", str(m), "--check"], cwd=ROOT,
                           capture_output=True, text=True)
    assert check.returncode == 0 and "reference maps: my_plan (to build)" in check.stdout, check.stdout
    run = subprocess.run([sys.executable, "-m", "bench.cli", "bench", str(m), "--workers", "1"], cwd=ROOT,
                         capture_output=True, text=True, timeout=900)
    assert run.returncode == 0, run.stderr
    cells = pd.read_csv(tmp_path / "results" / "mine" / "cells.csv")
    assert (cells.status == "ok").all() and len(cells) == 4
    ekf = cells[cells.backend == "ekf[p2p]"]
    assert ekf.ate_tr_mean.notna().all() and (ekf.ate_tr_mean < 1.0).all()
    info = json.loads((tmp_path / "maps" / "my_plan.json").read_text())
    assert info["quality"]["f1_vs_true_poses"] > 0.5 and "below_quality" in info
    report = (tmp_path / "results" / "mine" / "report.md").read_text()
    assert "| my_plan |" in report and "F1 vs true-pose map" in report
    check = subprocess.run([sys.executable, "-m", "bench.cli", "bench", str(m), "--check"], cwd=ROOT,
                           capture_output=True, text=True)
    assert "reference maps: my_plan (current)" in check.stdout
    # an edited plan is simulated and mapped again: its old map is no longer current
    env = Environment.load(plan)
    env.boxes = env.boxes[1:]
    env.save(plan)
    check = subprocess.run([sys.executable, "-m", "bench.cli", "bench", str(m), "--check"], cwd=ROOT,
                           capture_output=True, text=True)
    assert "reference maps: my_plan (to build)" in check.stdout


def test_check_refuses_map_based_cells_without_a_map_or_a_plan(tiny_dataset, tmp_path):
    """A native dataset in an environment with no map and no floor plan: --check says so and fails."""
    from bench.plan_check import check_matrix, check_plan

    import shutil

    src = next(Path(tiny_dataset).glob("env1_office_t00*"))
    seqs = tmp_path / "seqs"
    seqs.mkdir()
    shutil.copytree(src, seqs / src.name)
    meta = json.loads((seqs / src.name / "meta.json").read_text())
    meta["meta"]["environment"] = "somewhere_else"
    (seqs / src.name / "meta.json").write_text(json.dumps(meta))
    cfg = parse_matrix({"name": "n", "maps_dir": str(tmp_path / "maps"), "results_dir": str(tmp_path / "r"),
                        "datasets": [{"name": "n", "kind": "native", "path": str(seqs)}],
                        "frontends": [{"name": "naive"}], "backends": [{"kind": "ekf"}]})
    c = check_matrix(cfg)
    assert not c.ok and any("'somewhere_else'" in m and "no reference map" in m for m in c.missing)
    assert "missing (the run would fail)" in check_plan(cfg)


def test_a_simulate_dataset_needs_plans_that_exist(tmp_path):
    with pytest.raises(ConfigError, match="environments: required"):
        parse_matrix({"name": "x", "datasets": [{"name": "d", "kind": "simulate"}], "frontends": [{"name": "naive"}]})
    from bench.plan_check import check_matrix

    cfg = parse_matrix({"name": "x", "datasets": [{"name": "d", "kind": "simulate",
                                                  "environments": [str(tmp_path / "none_*.yaml")]}],
                        "frontends": [{"name": "naive"}]})
    assert any("no floor-plan file matches" in m for m in check_matrix(cfg).missing)


def test_simulate_cli_takes_a_plan_file(tmp_path):
    plan = _tiny_plan(tmp_path)
    p = subprocess.run([sys.executable, "-m", "bench.cli", "simulate", "--env", str(plan), "--trials", "1",
                        "--frames", "40", "--out", str(tmp_path / "data"), "--name", "mine", "--workers", "1"],
                       cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    idx = json.loads((tmp_path / "data" / "mine" / "dataset.json").read_text())
    assert [t["name"] for t in idx["trials"]] == ["my_plan_t00"]
    assert idx["environment_files"]["my_plan"]["path"] == str(plan)


# ------------------------------------------------------------------------------- environment-level tests

def test_claims_are_tested_over_environments_not_trials():
    """Ten environments: RaGNNarok better in 9 of them by a small margin, worse in one by a lot. Over
    environments that is significant by the sign test (9 vs 1: p = 0.021); and one environment with a
    huge number of trials cannot outvote the others."""
    from bench.generalisation import environment_claims

    rows, env_of = [], {}
    for e in range(10):
        n_trials = 50 if e == 0 else 2
        for t in range(n_trials):
            seq = f"env{e}_t{t:02d}"
            env_of[seq] = f"env{e}"
            naive = 0.5
            rag = 2.0 if e == 0 else 0.45  # env0: RaGNNarok far worse, over 50 trials
            rows += [{"frontend": "ragnnarok", "group": "unseen", "sequence": seq, "chamfer_mean": rag},
                     {"frontend": "naive", "group": "unseen", "sequence": seq, "chamfer_mean": naive}]
    per_seq = pd.DataFrame(rows)
    [c] = environment_claims(env_of, per_seq, None, None)
    assert c.test.n == 10 and (c.test.a_better, c.test.b_better) == (9, 1)
    assert c.test.significant and c.test.p == pytest.approx(0.0215, abs=1e-3) and c.holds == "holds"
    assert c.test.unit == "environments" and "over 10 environments" in c.test.verdict("RaGNNarok", "Naive")
    # a pooled trial-level mean says the opposite (env0's 50 trials dominate): the unit matters
    pooled = per_seq.groupby("frontend").chamfer_mean.mean()
    assert pooled["ragnnarok"] > pooled["naive"]


@pytest.mark.slow
def test_the_generalisation_quick_slice_runs_from_the_cli_and_reports_each_claim(tmp_path):
    dirs = [f"--{k}" for k in ("cache-dir", "results-dir", "maps-dir", "data-root")]
    args = [x for k in dirs for x in (k, str(tmp_path / k[2:]))]
    base = [sys.executable, "-m", "bench.cli", "bench", "generalisation", "--quick", *args]
    p = subprocess.run(base + ["--check"], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0 and "matrix generalisation_quick: 36 cells" in p.stdout, p.stdout + p.stderr
    assert "plan_000 (current (committed))" in p.stdout  # an empty maps folder is seeded from maps/, not rebuilt
    p = subprocess.run(base, cwd=ROOT, capture_output=True, text=True, timeout=1200)
    assert p.returncode == 0, p.stderr
    out = tmp_path / "results-dir" / "generalisation_quick"
    claims = pd.read_csv(out / "generalisation" / "generalisation.csv")
    # plan_000's committed map comes from a two-minute random mapping run that covered 60 % of the plan:
    # flagged (decision 0026), so the localization claims use the other two environments and give the
    # three beside them; Table II's clouds do not use the map
    loc = ~claims.claim.str.contains("Table II")
    assert set(claims.environments[~loc]) == {3} and set(claims.environments[loc]) == {2}
    assert set(claims.environments_with_flagged_maps[loc]) == {3}
    kinds = " ".join(claims.claim)
    assert "Table II" in kinds and "tracking" in kinds and "kidnapped" in kinds and "perturbed_start" in kinds
    assert "1 m or more" in kinds
    assert (claims.sign_test_p[~loc] >= 0.25 - 1e-9).all()  # three environments cannot give a significant sign test
    # two environments cannot be tested at all: said so, with the verdict over all three beside it
    assert claims.verdict[loc].str.startswith("not tested: 2 environment(s) without a flagged map").all()
    assert claims.sign_test_p[loc].isna().all() and (claims.verdict_with_flagged_maps[loc] != "").all()
    report = (out / "report.md").read_text()
    assert "Generalisation across environments" in report and "| plan_002 |" in report
    # the trial-level verdicts leave out plan_000's trial too, and say so
    assert ("Localization verdicts below leave out the 1 sequence(s) in reference maps flagged below the stated "
            "quality** (plan_000)") in report
    assert "| plan_000 | " in report and "covered 60% of the plan" in report
    assert (out / "generalisation" / "generalisation.png").exists()


def test_the_committed_generalisation_claims_follow_from_the_committed_tables(tmp_path):
    """The environment-level claims are a pure function of the run's own tables (Table II per trial,
    the tracking cells, the restart windows): derived again from the committed files they are the
    committed generalisation.csv, to the byte."""
    import shutil

    from bench.generalisation import rederive_generalisation

    src = ROOT / "results" / "generalisation"
    if not (src / "generalisation" / "generalisation.csv").exists():
        pytest.skip("no committed generalisation run")
    run = tmp_path / "generalisation"
    for name, to in (("generalisation", run), ("generalisation_true_maps", tmp_path / "generalisation_true_maps")):
        shutil.copytree(ROOT / "results" / name, to, ignore=shutil.ignore_patterns("trajectories", "cells"))
    rederive_generalisation(run, control="generalisation_true_maps")
    for f in ("generalisation.csv", "generalisation.md"):
        assert (run / "generalisation" / f).read_bytes() == (src / "generalisation" / f).read_bytes(), f


def test_the_control_runs_verdicts_stand_beside_each_claim(tmp_path):
    """The environment-level section shows, for every claim, the control run's own verdict (the same
    trials in true-pose maps) from that run's files; without the control run it says so."""
    import shutil

    import pandas as pd

    from bench.generalisation import rederive_generalisation

    run = tmp_path / "generalisation"
    shutil.copytree(ROOT / "results" / "generalisation", run, ignore=shutil.ignore_patterns("trajectories", "cells"))
    rederive_generalisation(run, control="generalisation_true_maps")
    assert "**Control** `generalisation_true_maps`: no run beside this one" in (run / "generalisation" / "generalisation.md").read_text()
    shutil.copytree(ROOT / "results" / "generalisation_true_maps", tmp_path / "generalisation_true_maps",
                    ignore=shutil.ignore_patterns("trajectories", "cells"))
    rederive_generalisation(run, control="generalisation_true_maps")
    md = (run / "generalisation" / "generalisation.md").read_text()
    table = md.split("**Control: the same claims in `generalisation_true_maps`**")[1]
    ctl = pd.read_csv(tmp_path / "generalisation_true_maps" / "generalisation" / "generalisation.csv")
    own = pd.read_csv(run / "generalisation" / "generalisation.csv")
    for r in own.itertuples():
        c = ctl[(ctl.group == r.group) & (ctl.claim == r.claim)].iloc[0]
        row = next(line for line in table.splitlines() if line.startswith(f"| {r.group} | {r.claim} |"))
        assert f"| {c.verdict}, {int(c.ragnnarok_better)} / {int(c.naive_better)}, p = {c.sign_test_p:.2g} |" in row


def test_a_flagged_reference_map_is_left_out_of_the_localization_verdicts():
    """Eight environments: RaGNNarok tracks better in the six with good maps, and far worse in two
    whose maps are flagged (a mapping trial that missed the aisles sinks every front end there).
    The tracking verdict uses the six (and says it cannot be significant: 6 of 6 is p = 0.031, so
    it needs all six), the same claim with the flagged maps is given beside it, and Table II, which
    does not use the map, keeps all eight."""
    from bench.generalisation import claims_table, claims_with_maps, needed_for_significance

    env_of, traj, pc = {}, [], []
    for e in range(8):
        seq = f"plan_{e:03d}_t00"
        env_of[seq] = f"plan_{e:03d}"
        rag, naive = (0.9, 0.3) if e >= 6 else (0.2, 0.3)
        traj += [{"frontend": "ragnnarok", "backend": "ekf[p2p]", "group": "unseen", "sequence": seq, "ate_tr_mean": rag},
                 {"frontend": "naive", "backend": "ekf[p2p]", "group": "unseen", "sequence": seq, "ate_tr_mean": naive}]
        pc += [{"frontend": "ragnnarok", "group": "unseen", "sequence": seq, "chamfer_mean": 0.1},
               {"frontend": "naive", "group": "unseen", "sequence": seq, "chamfer_mean": 0.3}]
    maps = pd.DataFrame({"environment": [f"plan_{e:03d}" for e in range(8)],
                         "mapping_ate_m": [0.03] * 6 + [0.28, 0.25],
                         "flag": ["ok"] * 6 + ["occupancy F1 against the true-pose map 0.27 < 0.7"] * 2})
    adj = claims_with_maps(env_of, maps, pd.DataFrame(pc), pd.DataFrame(traj), None)
    assert set(adj.flagged) == {"plan_006", "plan_007"}
    t = claims_table(adj.claims, adj).set_index("metric")
    assert t.loc["ate_tr_mean", "environments"] == 6 and t.loc["ate_tr_mean", "verdict"] == "holds"
    assert t.loc["ate_tr_mean", "environments_with_flagged_maps"] == 8
    assert t.loc["ate_tr_mean", "verdict_with_flagged_maps"] == "points the paper's way, not significantly"
    assert t.loc["ate_tr_mean", "needed_for_p05"] == 6 == needed_for_significance(6)
    assert t.loc["chamfer_mean", "environments"] == 8
    assert needed_for_significance(5) is None and needed_for_significance(32) == 23


def test_check_and_simulate_warn_of_a_room_the_robot_cannot_reach(tmp_path):
    """A hand-written plan with a room whose doorway (0.5 m) is narrower than the robot: `bench
    --check` and `simulate --env` name the region (centre and size); with a 1.2 m doorway nothing is
    said; a plan the robot fits nowhere is said to be so."""
    from typer.testing import CliRunner

    from bench.cli import app

    def plan(door_m: float) -> Path:
        top = 4.0 + door_m / 2
        doc = {"name": f"two_rooms_{int(door_m * 10)}",
               "walls": [{"points": [[0, 0], [12, 0], [12, 8], [0, 8]], "closed": True},
                         {"points": [[6, 0], [6, 4.0 - door_m / 2]]}, {"points": [[6, top], [6, 8]]}]}
        f = tmp_path / f"{doc['name']}.yaml"
        f.write_text(yaml.safe_dump(doc))
        return f

    narrow, wide = plan(0.5), plan(1.2)
    for f, warned in ((narrow, True), (wide, False)):
        m = tmp_path / f"m_{f.stem}.yaml"
        m.write_text(yaml.safe_dump({"name": "m", "datasets": [{"name": "d", "kind": "simulate", "environments": [str(f)],
                                                                 "frames": 40}],
                                     "frontends": [{"name": "naive"}], "cache_dir": str(tmp_path / "c"),
                                     "results_dir": str(tmp_path / "r"), "data_root": str(tmp_path / "d")}))
        res = CliRunner().invoke(app, ["bench", str(m), "--check"])
        assert res.exit_code == 0, res.output
        lines = [ln for ln in res.output.splitlines() if ln.startswith("warning:")]
        assert bool(lines) == warned, res.output
        if warned:
            assert str(f) in lines[0] and "region around (" in lines[0] and "not reachable by the robot" in lines[0]
    res = CliRunner().invoke(app, ["simulate", "--env", str(narrow), "--frames", "40", "--out", str(tmp_path / "sim")])
    assert "not reachable by the robot" in res.output
    from ragnnarok.sim.environment import Environment
    from ragnnarok.sim.reachability import reachability_warnings

    tiny = Environment.from_dict({"name": "closet", "walls": [{"points": [[0, 0], [0.5, 0], [0.5, 0.5], [0, 0.5]],
                                                               "closed": True}]})
    assert reachability_warnings(tiny, "closet.yaml") == ["closet.yaml: no free space 0.64 m wide anywhere: the robot "
                                                          "cannot be placed"]
    # simulating it is that one line naming the plan, not numpy's "argmax of an empty sequence"
    from ragnnarok.data.errors import DataError
    from ragnnarok.sim.dataset import simulate_environments

    closet = tmp_path / "closet.yaml"
    closet.write_text(yaml.safe_dump(tiny.to_dict()))
    with pytest.raises(DataError, match=r"closet.yaml: no free space 0.64 m wide anywhere"):
        simulate_environments("c", {"closet": str(closet)}, 1, 40, tmp_path / "c", workers=1, progress=False)


def test_map_source_ground_truth_builds_true_pose_reference_maps(tmp_path):
    """``map_source: ground_truth`` builds each simulated environment's reference map from its
    mapping trial's scans at the true poses (its side file says so), keyed apart from the SLAM map, so
    a true-pose control never reuses the committed SLAM map or the other way round."""
    from bench.executors import LocalExecutor
    from bench.runner import Runner

    doc = {"name": "tm", "map_source": "ground_truth", "cache_dir": str(tmp_path / "c"),
           "results_dir": str(tmp_path / "r"), "data_root": str(tmp_path / "d"), "maps_dir": str(tmp_path / "m"),
           "datasets": [{"name": "d", "kind": "simulate", "environments": ["env3_hall"], "frames": 40}],
           "frontends": [{"name": "naive"}], "backends": [{"kind": "ekf"}]}
    s = Runner(parse_matrix(doc), LocalExecutor(1), progress=False).run()
    assert s.failed == 0
    info = json.loads((tmp_path / "m" / "env3_hall.json").read_text())
    assert info["source"] == "ground_truth"
    committed = json.loads((ROOT / "maps" / "env3_hall.json").read_text())
    assert committed["source"] == "slam" and info["key"] != committed["key"]  # never the SLAM map, nor seeded from it
    cells = pd.read_csv(tmp_path / "r" / "tm" / "cells.csv")
    assert (cells.status == "ok").all()


def test_the_power_cell_counts_only_the_untied_environments_where_some_tie():
    """A slice with 24 of 35 environments tied and 11 / 0 untied is significant (p = 0.001), while
    "needs 24 of 35" alone reads as if it could not be: the sign test counts only the untied, and
    10 of 11 is the fewest that reach 0.05 (10 of 11: p = 0.012; 9 of 11: p = 0.065)."""
    from scipy.stats import binomtest

    from bench.generalisation import needs_text

    assert binomtest(10, 11, 0.5).pvalue < 0.05 < binomtest(9, 11, 0.5).pvalue
    assert needs_text(35, 11) == "24 of 35; 10 of the 11 untied"
    assert needs_text(35, 35) == "24 of 35"
    assert needs_text(35, 4) == "24 of 35; not possible with the 4 untied"
    assert needs_text(3, 3) == "not possible with 3"


def test_rederiving_the_committed_generalisation_run_rewrites_its_files_as_they_are(tmp_path):
    """`ragnnarok rederive` of the committed run gives back its own re-acquisition section and claims,
    to the byte. It used to put the restarts in the flagged reference map (warehouse_003) back into the
    trial-level verdicts (70 -> 72 trials), contradicting the run's report."""
    import shutil

    from typer.testing import CliRunner

    from bench.cli import app

    src = ROOT / "results" / "generalisation"
    flags = pd.read_csv(src / "generalisation" / "reference_maps.csv").flag
    if not (flags != "ok").any():
        pytest.skip("the committed run has no flagged reference map")
    run = tmp_path / "generalisation"
    shutil.copytree(src, run)
    shutil.copytree(ROOT / "results" / "generalisation_true_maps", tmp_path / "generalisation_true_maps",
                    ignore=shutil.ignore_patterns("trajectories", "cells"))
    res = CliRunner().invoke(app, ["rederive", str(run), "--control", "generalisation_true_maps"])
    assert res.exit_code == 0, res.output
    for f in ("report.md", "generalisation/relocalization.md", "generalisation/relocalization.csv",
              "generalisation/generalisation.md"):
        assert (run / f).read_bytes() == (src / f).read_bytes(), f


def test_check_groups_many_reference_maps_by_state(tmp_path, monkeypatch):
    """`bench generalisation --check` in an empty working folder: 37 maps to build, said once with
    each name once (it was 37 times "(to build)")."""
    from typer.testing import CliRunner

    from bench.cli import app

    for var in ("RAGNNAROK_HOME", "NUMBA_CACHE_DIR", "MPLCONFIGDIR", "XDG_CACHE_HOME"):  # --workdir sets them
        if var in os.environ:
            monkeypatch.setenv(var, os.environ[var])  # restored after the test
        else:
            monkeypatch.delenv(var, raising=False)

    res = CliRunner().invoke(app, ["--workdir", str(tmp_path), "bench", "generalisation", "--check"])
    assert res.exit_code == 0, res.output
    line = next(x for x in res.output.splitlines() if x.startswith("reference maps: "))
    assert line.startswith("reference maps: 37 to build: env1_office, env2_basement, env3_hall, plan_000,"), line
    assert "(to build)" not in line and line.count("warehouse_003") == 1


def test_the_reference_map_line_names_how_the_maps_were_built():
    """A control run's maps are the mapping trial's scans at the true poses, and its report says so
    (it said "lidar SLAM" for every map source)."""
    from bench.report import reference_map_lines

    slam = reference_map_lines(["env1_office"], str(ROOT / "maps"))[0]
    true = reference_map_lines(["env1_office"], str(ROOT / "maps"), source="ground_truth")[0]
    assert slam.startswith("Reference maps (lidar SLAM") and "true poses, a control" in true and "lidar SLAM" not in true
