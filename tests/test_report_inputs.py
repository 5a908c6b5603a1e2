"""A report is rebuilt from its run's folder alone: what the report read beyond the tidy tables
(per-frame arrays, ground truth, lidar scans, reference maps, training records) is kept in
``inputs/`` as it is read, and ``ragnnarok report`` reads only that."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from bench.run.report_inputs import MissingInput

ROOT = Path(__file__).resolve().parents[1]
QUICK = ROOT / "results" / "quick"


def _files(d: Path) -> dict[str, bytes]:
    return {str(p.relative_to(d)): p.read_bytes() for p in sorted(d.rglob("*"))
            if p.is_file() and "trajectories" not in p.parts}


@pytest.fixture
def quick_copy(tmp_path, monkeypatch):
    """The committed quick run, copied, with every source outside its folder made to fail."""
    from bench.cache import Cache
    from ragnnarok.data import store

    run = tmp_path / "results" / "quick"
    shutil.copytree(QUICK, run, ignore=shutil.ignore_patterns("trajectories"))

    def no(*a, **k):
        raise AssertionError("the report read outside its run's folder")

    monkeypatch.setattr(store, "load", no)
    monkeypatch.setattr(Cache, "get_arrays", no)
    return run


def test_the_committed_quick_report_is_rebuilt_byte_for_byte_from_its_folder(quick_copy):
    from bench.workflows.matrix import rebuild_report

    before = _files(quick_copy)
    assert any(k.startswith("inputs/") for k in before) and any(k.startswith("cells/") for k in before)
    rebuild_report(quick_copy, base=ROOT, progress=False)
    after = _files(quick_copy)
    assert sorted(after) == sorted(before)
    assert [k for k in before if before[k] != after[k]] == []


def test_a_missing_input_fails_with_its_file_named_and_an_edited_one_is_refused(quick_copy):
    from bench.workflows.matrix import rebuild_report

    seq = next((quick_copy / "inputs" / "sequences").rglob("*.npz"))
    seq.unlink()
    with pytest.raises(MissingInput, match=r"sequence env\d_\w+_t\d\d is not in inputs/ \(inputs/sequences/"):
        rebuild_report(quick_copy, base=ROOT, progress=False)
    cell = next((quick_copy / "inputs" / "cells").rglob("*.npz"))
    cell.write_bytes(cell.read_bytes()[:-10])
    with pytest.raises(ValueError, match=r"inputs/cells/.*edited after the run"):
        rebuild_report(quick_copy, base=ROOT, progress=False)
