"""Point-cloud metrics on hand-computed cases, and the Table II writer."""

import numpy as np
import pandas as pd

from ragnnarok.data.sequence import DetectionLabel, Ragged, Sequence, SequenceMeta
from ragnnarok.eval.pointcloud import DetectionCounts, frame_metrics, one_way_distances, summarise
from ragnnarok.eval.table2 import PAPER_TABLE2, ordering_checks, write_reports
from ragnnarok.frontends.run import FrontEndRun


def test_one_way_distances_known_values():
    lidar = np.array([[0.0, 0.0], [1.0, 0.0]])
    pts = np.array([[0.0, 0.3], [1.0, -0.4], [3.0, 0.0]])
    d = one_way_distances(pts, lidar)
    assert np.allclose(d, [0.3, 0.4, 2.0])
    assert one_way_distances(np.zeros((0, 2)), lidar).shape == (0,)


def test_frame_metrics_and_summary():
    seq = Sequence(SequenceMeta("m"), np.array([0.0, 0.05, 0.1]), np.zeros((3, 2)),
                   Ragged.from_list([np.zeros((0, 7))] * 3, 7, np.float64),
                   Ragged.from_list([np.array([[0.0, 0.0], [1.0, 0.0]])] * 3, 2), {})
    clouds = Ragged.from_list([np.array([[0.0, 0.3], [1.0, -0.4], [3.0, 0.0]]), np.zeros((0, 2)),
                               np.array([[1.0, 0.1]])], 2)
    run = FrontEndRun("x", "m", clouds, None, np.zeros(3))
    fm = frame_metrics(run, seq)
    assert np.isclose(fm.chamfer[0], (0.3 + 0.4 + 2.0) / 3) and np.isclose(fm.hausdorff[0], 2.0)
    assert np.isnan(fm.chamfer[1]) and np.isclose(fm.chamfer[2], 0.1)
    s = summarise([fm])
    assert s["empty_frames"] == 1 and np.isclose(s["avg_points"], 4 / 3)
    assert np.isclose(s["chamfer_mean"], (0.9 + 0.1) / 2)
    assert np.isclose(s["hausdorff_p90"], np.percentile([2.0, 0.1], 90))


def test_detection_counts():
    c = DetectionCounts()
    labels = np.array([DetectionLabel.VALID_STATIC, DetectionLabel.VALID_STATIC, DetectionLabel.MULTIPATH,
                       DetectionLabel.MULTIPATH, DetectionLabel.CLUTTER, DetectionLabel.VALID_DYNAMIC], np.int8)
    c.add(np.array([True, False, True, False, False, False]), labels)
    s = c.summary()
    assert (c.tp, c.fp, c.fn, c.tn) == (1, 1, 1, 3)
    assert np.isclose(s["det_precision"], 0.5) and np.isclose(s["ghosts_removed"], 0.5)
    assert np.isclose(s["dynamic_removed"], 1.0)


def test_reports_and_ordering_checks_with_paired_tests(tmp_path):
    rng = np.random.default_rng(0)
    per_seq = []
    for k in range(6):  # six unseen sequences: RaGNNarok's Chamfer lower in each, Hausdorff a coin flip
        for fe, ch, ha in (("naive", 0.5, 2.0), ("ragnnarok", 0.3, 2.0)):
            per_seq.append({"frontend": fe, "group": "unseen", "sequence": f"s{k}", "chamfer_mean": ch + 0.01 * k,
                            "hausdorff_mean": ha + rng.normal(0, 0.3)})
    per_seq = pd.DataFrame(per_seq)
    table = (per_seq.groupby(["frontend", "group"], as_index=False)[["chamfer_mean", "hausdorff_mean"]].mean()
             .assign(environments="env1", frames=60, empty_frames=0, avg_points=50.0, chamfer_p90=0.7, hausdorff_p90=3.0))
    checks = ordering_checks(table, per_seq)
    ch = next(c for c in checks if "chamfer_mean" in c)
    assert "is below Naive's" in ch and "significant: paired sign test over 6 trials p = 0.0312 (ragnnarok better in 6, naive in 0 trials), mean difference ragnnarok - naive -0.2" in ch
    ha = next(c for c in checks if "hausdorff_mean" in c)
    a, b = (table.set_index("frontend").loc[fe, "hausdorff_mean"] for fe in ("ragnnarok", "naive"))
    assert ("NOT below" in ha) == (a >= b) and "not significant" in ha
    out = write_reports(table, per_seq, tmp_path / "t2", {"dataset": "d", "command": "c"})
    md = (out / "table2.md").read_text()
    assert ch in md and ha in md
    assert (out / "table2.tex").read_text().count("\\\\") == len(table) + len(PAPER_TABLE2) + 1
    assert pd.read_csv(out / "table2.csv").shape[0] == len(table)


def test_a_group_of_many_environments_is_counted_in_its_row_and_listed_once(tmp_path):
    """Table II's group cell lists up to three environments; with 36 it says so, and the list
    appears once below the table (the generalisation report's rows were 370+ characters each)."""
    many = ",".join(f"plan_{i:03d}" for i in range(36))
    table = pd.DataFrame([{"frontend": fe, "group": g, "environments": envs, "frames": 60, "empty_frames": 0,
                           "avg_points": 50.0, "chamfer_mean": 0.3, "chamfer_p90": 0.7, "hausdorff_mean": 2.0,
                           "hausdorff_p90": 3.0}
                          for fe in ("naive", "ragnnarok") for g, envs in (("seen", "env2_basement"), ("unseen", many))])
    per_seq = pd.DataFrame([{"frontend": fe, "group": "unseen", "sequence": "s0", "chamfer_mean": 0.3,
                             "hausdorff_mean": 2.0} for fe in ("naive", "ragnnarok")])
    md = (write_reports(table, per_seq, tmp_path, {"dataset": "d", "command": "c"}) / "table2.md").read_text()
    rows = [x for x in md.splitlines() if x.startswith("| naive |") or x.startswith("| ragnnarok |")]
    assert [x.split(" | ")[1] for x in rows] == ["seen (env2_basement)", "unseen (36 environments)"] * 2
    assert max(map(len, rows)) < 160
    assert md.count("plan_035") == 1 and "Environments of **unseen**: plan_000, plan_001" in md
