"""A report is rebuilt from its run's folder alone: what the report read beyond the tidy tables
(per-frame arrays, ground truth, lidar scans, reference maps, training records) is kept in
``inputs/`` as it is read, and ``ragnnarok report`` reads only that."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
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

    own = Cache.get_arrays

    def no_cache(self, stage, key):  # the run folder's own store (a Cache rooted at inputs/) only
        if self.root.name != "inputs" or run.parent not in self.root.parents:
            no()
        return own(self, stage, key)

    monkeypatch.setattr(store, "load", no)
    monkeypatch.setattr(Cache, "get_arrays", no_cache)
    return run


def _same_cpu_kind_as(run: Path) -> bool:
    """Whether this machine's CPU kind and numpy dispatch are those the run was made with (the
    report's own arithmetic, means over frames for one, rounds by them: decision 0022)."""
    import json

    from ragnnarok.hardware import cpu_kind, numpy_dispatch

    m = json.loads((run / "environment.json").read_text()).get("machine", {})
    return (m.get("cpu_kind"), m.get("numpy_dispatch")) == (cpu_kind(), numpy_dispatch())


def test_the_committed_quick_report_is_rebuilt_byte_for_byte_from_its_folder(quick_copy):
    """Byte for byte on the CPU kind the run was made on; on another, the same files and the same
    verdicts (the tables' last digits may round otherwise there)."""
    from bench.analysis.compare import compare_verdicts
    from bench.workflows.matrix import rebuild_report

    before = _files(quick_copy)
    assert any(k.startswith("inputs/") for k in before) and any(k.startswith("cells/") for k in before)
    rebuild_report(quick_copy, base=ROOT, progress=False)
    after = _files(quick_copy)
    assert sorted(after) == sorted(before)
    if _same_cpu_kind_as(QUICK):
        assert [k for k in before if before[k] != after[k]] == []
    else:
        v = compare_verdicts(quick_copy, QUICK)
        assert v.same and v.compared > 50, (v.only_run, v.only_reference)


def test_a_missing_input_is_named_and_an_edited_one_refused(quick_copy):
    """An input removed (or never written): the input and the file it looked for named. An input
    edited or cut: its entry's digest fails, the file named, and the file is left where it is."""
    from bench.workflows.matrix import rebuild_report

    seq = next((quick_copy / "inputs" / "sequences").rglob("*.npz"))
    rel = seq.relative_to(quick_copy).as_posix()
    seq.unlink()
    with pytest.raises(MissingInput, match=rf"sequence env\d_\w+_t\d\d is not in inputs/ \({rel}\)"):
        rebuild_report(quick_copy, base=ROOT, progress=False)
    shutil.copy2(QUICK / rel, seq)
    cell = next((quick_copy / "inputs" / "cells").rglob("*.npz"))
    cut = cell.read_bytes()[:-10]
    cell.write_bytes(cut)
    with pytest.raises(ValueError, match=rf"{cell.name}: .*; a report is rebuilt only from files as the run wrote them"):
        rebuild_report(quick_copy, base=ROOT, progress=False)
    assert cell.read_bytes() == cut and not (quick_copy / "inputs" / "quarantine").exists()


def test_arrays_the_cache_did_not_have_are_absent_in_a_rebuild_too(tmp_path):
    """The report reads on where the cache had no arrays for a key; the rebuild gives it the same
    None (recorded), and a key never read raises naming it."""
    from bench.cache import Cache
    from bench.run.report_inputs import FolderInputs, RecordingInputs

    cache = Cache(tmp_path / "cache")
    cache.put_arrays("cells", "k1", x=np.arange(3))
    rec = RecordingInputs(tmp_path / "run", cache, tmp_path / "maps", [])
    assert rec.get_arrays("cells", "k1")["x"].tolist() == [0, 1, 2] and rec.get_arrays("cells", "k2") is None
    rec.close()
    back = FolderInputs(tmp_path / "run")
    assert back.get_arrays("cells", "k1")["x"].tolist() == [0, 1, 2] and back.get_arrays("cells", "k2") is None
    with pytest.raises(MissingInput, match=r"cells arrays k3 is not in inputs/ \(inputs/cells/k3/k3\.npz\)"):
        back.get_arrays("cells", "k3")
    maps = back.maps_dir
    back.close()
    assert not maps.exists()
