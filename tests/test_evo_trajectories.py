"""Users' own trajectories scored as evo scores them: evo's own test data, scored by the suite and by
evo's Python API (its file readers, association, ``ape`` and ``rpe``) in the same test."""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from conftest import fixture_path

# (ground truth, its reader, estimate, its format): evo's test/data, see ../shared/fixtures/PROVENANCE.md
CASES = {
    "fr1_xyz": ("freiburg1_xyz-groundtruth.txt", "tum", "freiburg1_xyz-rgbdslam.txt", "tum"),
    "fr2_desk": ("fr2_desk_groundtruth.txt", "tum", "fr2_desk_ORB.txt", "tum"),
    "kitti_00": ("KITTI_00_gt.txt", "kitti", "KITTI_00_ORB.txt", "kitti"),
    "euroc_v102": ("V102_groundtruth.csv", "euroc", "V102.txt", "tum"),
}
FLAGS = {"none": {}, "start": {"align_origin": True}, "se3": {"align": True},
         "sim3": {"align": True, "correct_scale": True}}


def _evo_reference(case: str, align: str, plane: str = "3d") -> dict[str, float]:
    """evo_ape / evo_rpe's numbers: evo's readers, evo's association (not for KITTI: rows are poses),
    evo's ape and rpe with the flags of ``align``."""
    from evo.core import metrics, sync
    from evo.core.trajectory import Plane
    from evo.main_ape import ape
    from evo.main_rpe import rpe
    from evo.tools import file_interface as fi

    gt, gt_kind, est, est_kind = CASES[case]
    folder = fixture_path("evo_test_data")
    if gt_kind == "kitti":
        r, e = fi.read_kitti_poses_file(str(folder / gt)), fi.read_kitti_poses_file(str(folder / est))
    else:
        ref = fi.read_tum_trajectory_file(str(folder / gt)) if gt_kind == "tum" else \
            fi.read_euroc_csv_trajectory(str(folder / gt))
        r, e = sync.associate_trajectories(ref, fi.read_tum_trajectory_file(str(folder / est)), max_diff=0.01)
    kw = {**FLAGS[align], "project_to_plane": Plane.XY if plane == "xy" else None}
    a = ape(copy.deepcopy(r), copy.deepcopy(e), metrics.PoseRelation.translation_part, **kw)
    p = rpe(copy.deepcopy(r), copy.deepcopy(e), metrics.PoseRelation.translation_part, delta=1,
            delta_unit=metrics.Unit.frames, **kw)
    return {"evo_ape_rmse_m": a.stats["rmse"], "evo_ape_mean_m": a.stats["mean"], "evo_ape_max_m": a.stats["max"],
            "evo_rpe_rmse_m": p.stats["rmse"], "evo_pairs": float(r.num_poses)}


@pytest.mark.parametrize("case", sorted(CASES))
def test_the_external_back_end_scores_evos_test_data_as_evo_does(case):
    """Each case under each alignment (and projected to the plane for one): the external back end,
    reading the ground truth through the built-in trajectory reader, gives evo's APE and RPE to
    1e-6 m and evo's number of associated pairs."""
    from localizers.backends.base import BackEndInputs
    from localizers.backends.external import ExternalConfig, ExternalTrajectory
    from ragnnarok.data.loaders import load_any

    gt, gt_kind, est, est_kind = CASES[case]
    folder = fixture_path("evo_test_data")
    seq = load_any(folder / gt, kind=gt_kind)
    for align, plane in [(a, "3d") for a in FLAGS] + [("se3", "xy")]:
        cfg = ExternalConfig(folder=str(folder), pattern=est, format=est_kind, align=align, plane=plane)
        got = ExternalTrajectory(cfg).run(BackEndInputs(seq)).metrics
        want = _evo_reference(case, align, plane)
        for k, v in want.items():
            assert got[k] == pytest.approx(v, abs=1e-6, rel=0), (case, align, plane, k)


def test_a_three_line_matrix_scores_fr2_desks_orb_estimate_as_evo_ape_align(tmp_path):
    """The issue's acceptance case: a ground-truth dataset, an external estimate, ``align: se3``; no
    plugin, no front end, no map. fr2_desk's ground truth repeats one stamp: evo keeps both rows
    (the 3D score uses every row), the sequence's frames keep the last. The report's evo table
    and the row label name the estimate; the cell record names its file."""
    from bench.run.config import parse_matrix
    from bench.run.executors import LocalExecutor
    from bench.run.runner import Runner
    from bench.report.write import write_report

    folder = fixture_path("evo_test_data")
    doc = {"name": "evo", "cache_dir": str(tmp_path / "cache"), "results_dir": str(tmp_path / "results"),
           "datasets": [{"name": "fr2_desk", "kind": "tum", "path": str(folder / "fr2_desk_groundtruth.txt")}],
           "backends": [{"kind": "external", "params": {"folder": str(folder), "pattern": "fr2_desk_ORB.txt",
                                                        "align": "se3", "name": "orb_slam"}}]}
    s = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()
    assert s.failed == 0
    run = tmp_path / "results" / "evo"
    cell = pd.read_csv(run / "cells.csv").iloc[0]
    want = _evo_reference("fr2_desk", "se3")
    assert cell.evo_ape_rmse_m == pytest.approx(want["evo_ape_rmse_m"], abs=1e-6, rel=0)
    assert cell.evo_rpe_rmse_m == pytest.approx(want["evo_rpe_rmse_m"], abs=1e-6, rel=0)
    assert cell.frontend == "orb_slam" and cell.backend == "external[orb_slam]"
    assert cell.frames == 20956  # 20,957 rows, one repeated stamp
    record = next((run / "cells").glob("*.json")).read_text()
    assert "fr2_desk_ORB.txt" in record
    report = (run / "report.md").read_text()
    assert "As evo scores it" in report and f"{want['evo_ape_rmse_m']:.6f}" in report
    assert "nearest stamp within 0.01 s, align se3, 3d" in report


def test_frontends_may_be_empty_only_where_no_back_end_takes_clouds(tmp_path):
    from bench.run.config import ConfigError, parse_matrix

    doc = {"name": "x", "cache_dir": str(tmp_path / "c"), "results_dir": str(tmp_path / "r"),
           "datasets": [{"name": "d", "kind": "tum", "path": str(tmp_path / "gt.txt")}],
           "backends": [{"kind": "ekf"}]}
    with pytest.raises(ConfigError, match=r"at least one front end is needed .*ekf"):
        parse_matrix(doc)
    with pytest.raises(ConfigError, match="no back end either"):
        parse_matrix({**doc, "backends": []})


def test_trajectory_files_refuse_bad_rows_naming_file_and_row(tmp_path):
    """NaN, zero quaternions and stamps that go back: one line with the file and the row (they were
    accepted, or scored a 5 m jump silently)."""
    from ragnnarok.data import trajectory_files as tf
    from ragnnarok.data.errors import DataError

    good = "1.0 0 0 0 0 0 0 1\n2.0 1 0 0 0 0 0 1\n3.0 2 0 0 0 0 0 1\n"
    for text, why in (("1.0 0 0 0 0 0 0 1\n2.0 nan 0 0 0 0 0 1\n", "row 2 holds NaN"),
                      ("1.0 0 0 0 0 0 0 1\n2.0 1 0 0 0 0 0 0\n", "row 2 has a zero quaternion"),
                      ("1.0 0 0 0 0 0 0 1\n2.0 1 0 0\n", "unreadable")):
        f = tmp_path / "t.txt"
        f.write_text(text)
        with pytest.raises(DataError, match=why) as err:
            tf.read(f, "tum")
        assert str(f) in str(err.value)
    f = tmp_path / "back.txt"
    f.write_text(good + "2.5 3 0 0 0 0 0 1\n")
    with pytest.raises(DataError, match="stamps go back at row 4"):
        tf.frames(tf.read(f, "tum"), f)
    f.write_text(good + "3.0 9 0 0 0 0 0 1\n")  # a repeated stamp: the frames keep the last row, as evo matches it
    fr, dropped = tf.frames(tf.read(f, "tum"), f)
    assert dropped == 1 and len(fr) == 3 and fr.xyz[-1, 0] == 9.0
    (tmp_path / "k.txt").write_text("1 0 0 0 0 1 0 0 0 0 1 0\n")
    with pytest.raises(DataError, match="times file"):
        tf.read(tmp_path / "k.txt", "kitti")
    assert np.allclose(tf.read(tmp_path / "k.txt", "kitti", times=np.array([0.5])).quat_wxyz, [[1, 0, 0, 0]])


def test_kitti_ground_truth_keys_its_times_file(tmp_path):
    """A KITTI ground truth's stamps come from its times file, so the converted dataset's key holds
    that file's bytes: a rewritten times file is read again."""
    import shutil

    from bench.cache import Cache
    from bench.run.config import parse_matrix
    from bench.run.datasets import prepare_dataset

    folder = fixture_path("evo_test_data")
    for name in ("KITTI_00_gt.txt", "KITTI_00_gt_times.txt"):
        shutil.copy(folder / name, tmp_path / name)
    doc = {"name": "k", "cache_dir": str(tmp_path / "cache"), "results_dir": str(tmp_path / "r"),
           "datasets": [{"name": "kitti", "kind": "kitti", "path": str(tmp_path / "KITTI_00_gt.txt")}],
           "backends": [{"kind": "external", "params": {"folder": str(folder), "pattern": "KITTI_00_ORB.txt",
                                                        "format": "kitti"}}]}
    cfg = parse_matrix(doc)
    cache = Cache(Path(cfg.cache_dir))
    (a,) = prepare_dataset(cfg.datasets[0], cfg, cache, progress=False)
    times = np.loadtxt(tmp_path / "KITTI_00_gt_times.txt")
    np.savetxt(tmp_path / "KITTI_00_gt_times.txt", times * 2)
    (b,) = prepare_dataset(cfg.datasets[0], cfg, cache, progress=False)
    assert a.digest != b.digest


def test_a_repeated_stamp_in_an_estimate_is_counted_not_scored_silently(tmp_path):
    """An estimate that repeats a stamp with a 5 m jump: evo keeps both rows and its nearest-stamp
    association takes the later one (the 5 m error is scored); the suite does the same, at its
    frames too, and reports the repeat."""
    from localizers.backends.base import BackEndInputs
    from localizers.backends.external import ExternalConfig, ExternalTrajectory
    from ragnnarok.data.loaders import load_any

    gt = tmp_path / "gt.txt"
    rows = [f"{0.1 * i:.2f} {0.1 * i:.3f} 0 0 0 0 0 1" for i in range(50)]
    gt.write_text("\n".join(rows) + "\n")
    est = tmp_path / "est.txt"
    est.write_text("\n".join(rows[:25] + [rows[24].replace(" 2.400 ", " 7.400 ")] + rows[25:]) + "\n")
    seq = load_any(gt, kind="tum")
    res = ExternalTrajectory(ExternalConfig(folder=str(tmp_path), pattern="est.txt", align="none")).run(BackEndInputs(seq))
    assert res.metrics["duplicate_stamps"] == 1 and res.metrics["evo_ape_max_m"] == pytest.approx(5.0, abs=1e-9)
    assert res.poses[24, 0] == pytest.approx(7.4) and res.poses[25, 0] == pytest.approx(2.5)
