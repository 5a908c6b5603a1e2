"""The published SLAM errors the real report puts beside ours (bench/analysis/published.py)."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd
import pytest

from bench.analysis.published import PUBLISHED_SLAM, load_published, relations_lines, relations_table

LIDAR_LOGS = Path(__file__).resolve().parents[1].parent / "shared" / "fixtures" / "real_lidar"


def test_every_published_log_is_a_fixture_log_of_the_real_matrix():
    """A key that names no log (a typo such as 'freiburg079-corrected') would silently leave that
    log's published values out of the report: each key must be the name the report gives a log of
    bench/real.yaml (its file name without suffixes), and the file must be there."""
    import yaml

    pub = load_published()
    real = yaml.safe_load((Path(__file__).resolve().parents[1] / "bench" / "real.yaml").read_text())
    logs = {Path(d["path"]).name.split(".")[0] for d in real["datasets"] if d["kind"] == "carmen"}
    assert set(pub.logs) <= logs and len(pub.logs) == 4  # FHW is not in the published table
    if not LIDAR_LOGS.is_dir():
        pytest.skip(f"{LIDAR_LOGS} is absent")
    for name in pub.logs:
        assert (LIDAR_LOGS / f"{name}.log.gz").exists(), name


def _summary(rows):
    cols = ["log", "drift", "backend", "rre_tr", "rre_tr_std", "rre_rot", "rre_rot_std"]
    return pd.DataFrame(rows, columns=cols)


def test_relations_table_divides_ours_by_graph_mapping_and_applies_the_2x_target():
    pub = load_published()
    gm_intel = pub.logs["intel-corrected"].graph_mapping.tr_m.mean
    gm_aces = pub.logs["aces-corrected"].graph_mapping.tr_m.mean
    t = relations_table(_summary([
        ["intel-corrected", "2% / 0.01 rad/m", "slam[isam2]", 1.5 * gm_intel, 0.05, 1.0, 2.0],
        ["aces-corrected", "2% / 0.01 rad/m", "slam[batch]", 2.5 * gm_aces, 0.05, 1.0, 2.0],
        ["fhw-corrected", "2% / 0.01 rad/m", "slam[isam2]", 0.05, 0.04, 0.7, 1.1],
        ["intel-corrected", "2% / 0.01 rad/m", "ekf[p2p]", 0.1, 0.1, 3.0, 3.0],  # not SLAM: not compared
    ]), pub)
    assert list(t.log) == ["intel-corrected", "aces-corrected", "fhw-corrected"]
    intel, aces, fhw = (t.iloc[i] for i in range(3))
    assert intel.ratio_tr_to_gm == pytest.approx(1.5) and intel.within_target
    assert aces.ratio_tr_to_gm == pytest.approx(2.5) and not aces.within_target
    assert intel.published_as == "Intel" and intel.carto_tr_m == pub.logs["intel-corrected"].cartographer.tr_m.mean
    assert math.isnan(fhw.ratio_tr_to_gm) and fhw.within_target is None and fhw.published_as == ""
    lines = relations_lines(t)
    assert len(lines) == 2 + 3
    assert "| 1.50x | yes |" in lines[2] and "| 2.50x | no |" in lines[3]
    assert lines[4].startswith("| fhw-corrected (not published) |") and lines[4].endswith("| - | - |")


def test_a_bad_published_file_is_one_error_naming_the_file_and_key(tmp_path):
    text = PUBLISHED_SLAM.read_text().replace("{mean: 0.031, std: 0.026}", "{mean: 0.031, std: -0.026}", 1)
    assert text != PUBLISHED_SLAM.read_text()
    bad = tmp_path / "slam_relations.yaml"
    bad.write_text(text)
    with pytest.raises(ValueError) as e:
        load_published(bad)
    assert str(bad) in str(e.value) and "intel-corrected" in str(e.value) and "std" in str(e.value)
