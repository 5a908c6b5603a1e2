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


def test_reports_and_ordering_checks(tmp_path):
    rows = []
    for fe, ch in (("naive", 0.5), ("ragnnarok", 0.3)):
        for g in ("seen", "unseen"):
            rows.append({"frontend": fe, "group": g, "environments": "env2", "frames": 10, "empty_frames": 0,
                         "avg_points": 50.0, "chamfer_mean": ch + (0.02 if g == "unseen" else 0), "chamfer_p90": 0.7,
                         "hausdorff_mean": 2.0 if fe == "naive" else 2.5, "hausdorff_p90": 3.0})
    table = pd.DataFrame(rows)
    checks = ordering_checks(table)
    assert any("chamfer_mean 0.300 is below" in c for c in checks)
    assert any("hausdorff_mean 2.500 is NOT below" in c for c in checks)
    out = write_reports(table, table, tmp_path / "t2", {"dataset": "d", "command": "c"})
    md = (out / "table2.md").read_text()
    assert "one-way" in md.lower() and "RaGNNarok (unseen) | 108" in md and "NOT below" in md
    assert (out / "table2.tex").read_text().count("\\\\") == len(table) + len(PAPER_TABLE2) + 1
    assert pd.read_csv(out / "table2.csv").shape[0] == 4
