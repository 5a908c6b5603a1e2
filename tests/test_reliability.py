"""A shared cache and results folder that nothing can corrupt, and names that cannot escape.

Each test makes the real failure: real processes started together, real truncated and garbled
files on disk, a real killed worker, a real unreachable address, a real full tmpfs (as root)."""

from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from bench.cache import Cache, verify_entry
from bench.compare import read_non_timing
from bench.config import ConfigError, load_matrix, parse_matrix
from bench.executors import ExecutorUnavailable, LocalExecutor, RayExecutor
from bench.runner import DiskFull, ResultsFolderBusy, Runner, results_lock

ROOT = Path(__file__).resolve().parents[1]


def small(tiny_dataset: Path, tmp: Path, **kw) -> dict:
    """Six cells: naive and lidar x (point cloud, EKF) + dead reckoning on the first trial."""
    return {"name": "t", "cache_dir": str(tmp / "cache"), "results_dir": str(tmp / "results"),
            "maps_dir": str(ROOT / "maps"),
            "datasets": [{"name": "tiny", "kind": "native", "path": str(tiny_dataset), "sequences": ["*_t00"]}],
            "frontends": [{"name": "naive"}, {"name": "lidar"}],
            "backends": [{"kind": "ekf"}, {"kind": "dead_reckoning"}], **kw}


def non_timing(run_dir: Path) -> pd.Series:
    return read_non_timing(run_dir)


def run(doc: dict, name: str | None = None):
    return Runner(parse_matrix(doc), LocalExecutor(1), run_name=name, progress=False).run()


@pytest.fixture(scope="module")
def clean(tiny_dataset, tmp_path_factory):
    """A clean run of the small matrix: its folder, its cache, and its non-timing values."""
    tmp = tmp_path_factory.mktemp("clean")
    doc = small(tiny_dataset, tmp)
    s = run(doc)
    assert s.failed == 0 and s.computed >= 5
    return doc, tmp, non_timing(tmp / "results" / "t")


def _copy_cache(clean, tmp: Path) -> dict:
    import shutil

    doc, src, _ = clean
    shutil.copytree(src / "cache", tmp / "cache")
    return {**doc, "cache_dir": str(tmp / "cache"), "results_dir": str(tmp / "results")}


def _entries(cache_dir: Path, stage: str, ext: str) -> list[Path]:
    return sorted((cache_dir / stage).rglob(f"*.{ext}"))


# ---------------------------------------------------------------------- damaged or wrong cache entries

def _truncate(p: Path) -> None:
    b = p.read_bytes()
    p.write_bytes(b[: len(b) // 2])


def _empty(p: Path) -> None:
    p.write_bytes(b"")


def _garble(p: Path) -> None:
    b = bytearray(p.read_bytes())
    rng = random.Random(len(b))
    for i in rng.sample(range(len(b)), min(16, len(b))):
        b[i] = rng.randrange(256)
    p.write_bytes(bytes(b))


def _flip_digit(p: Path) -> None:
    """One digit of a metric changed: still valid JSON, still a valid cell record; only the digest knows."""
    s = p.read_text()
    i = s.index('"metrics"')
    j = next(k for k in range(i, len(s)) if s[k].isdigit() and s[k] != "0")
    p.write_text(s[:j] + str((int(s[j]) % 9) + 1 if s[j] != "9" else 1) + s[j + 1:])


def _empty_object(p: Path) -> None:
    p.write_text("{}")


@pytest.mark.parametrize("damage", [_empty, _truncate, _garble, _flip_digit, _empty_object])
def test_a_damaged_or_edited_cell_record_is_recomputed_with_the_clean_numbers(clean, tmp_path, damage, caplog):
    doc = _copy_cache(clean, tmp_path)
    victim = next(p for p in _entries(tmp_path / "cache", "cells", "json") if "metrics" in p.read_text()
                  and '"ate_tr_mean"' in p.read_text())
    damage(victim)
    assert verify_entry(victim) is not None
    with caplog.at_level("WARNING"):
        s = run(doc)
    assert s.failed == 0 and s.computed >= 1
    assert any("failed its check" in r.getMessage() and victim.name in r.getMessage() for r in caplog.records)
    pd.testing.assert_series_equal(non_timing(tmp_path / "results" / "t"), clean[2])
    assert list((tmp_path / "cache" / "quarantine").rglob(victim.name + ".*"))
    assert verify_entry(victim) is None  # written again, whole


@pytest.mark.parametrize("stage", ["cells", "frontend"])
@pytest.mark.parametrize("damage", [_truncate, _garble, "delete"])
def test_damaged_arrays_of_a_cell_or_a_front_end_are_recomputed(clean, tmp_path, stage, damage):
    doc = _copy_cache(clean, tmp_path)
    victims = _entries(tmp_path / "cache", stage, "npz")
    assert victims
    for v in victims[:2]:
        v.unlink() if damage == "delete" else damage(v)
    s = run(doc)  # a point-cloud cell needs its front end's output (the report draws it): recomputed
    assert s.failed == 0
    assert all(v.exists() and verify_entry(v) is None for v in victims[:2])  # written again, whole
    assert s.computed >= 1 or stage == "frontend"  # the front end's cells themselves were whole
    pd.testing.assert_series_equal(non_timing(tmp_path / "results" / "t"), clean[2])


def test_fuzzed_cache_gives_the_clean_numbers_on_every_rerun(clean, tmp_path):
    """Random entries of every stage cut, garbled, digit-flipped or deleted, three times over: every
    rerun gives exactly the clean run's non-timing values."""
    doc = _copy_cache(clean, tmp_path)
    rng = random.Random(7)
    cache = tmp_path / "cache"
    for _ in range(3):
        pool = [p for st in ("cells", "frontend") for ext in ("json", "npz") for p in _entries(cache, st, ext)]
        for p in rng.sample(pool, max(1, len(pool) // 3)):
            kind = rng.choice(["truncate", "garble", "flip", "delete"])
            if kind == "flip" and p.suffix == ".json" and '"metrics"' in p.read_text():
                _flip_digit(p)
            elif kind == "delete":
                p.unlink()
            elif kind == "truncate":
                _truncate(p)
            else:
                _garble(p)
        s = run(doc)
        assert s.failed == 0
        pd.testing.assert_series_equal(non_timing(tmp_path / "results" / "t"), clean[2])
    bad = [p for p in Cache(cache).entries() if verify_entry(p) is not None]
    assert not bad


def test_a_damaged_converted_dataset_is_converted_again(tmp_path):
    from conftest import fixture_path

    log = fixture_path("real_lidar", "intel-corrected.log.gz")
    doc = {"name": "c", "cache_dir": str(tmp_path / "cache"), "results_dir": str(tmp_path / "results"),
           "datasets": [{"name": "intel", "kind": "carmen", "path": str(log), "map": "ground_truth",
                         "max_frames": 60}],
           "frontends": [{"name": "lidar"}], "backends": [{"kind": "dead_reckoning"}]}
    run(doc)
    first = non_timing(tmp_path / "results" / "c")
    conv = next((tmp_path / "cache" / "datasets").glob("intel-*"))
    victim = next(p for p in sorted(conv.rglob("*")) if p.is_file() and p.name != "complete.json"
                  and p.stat().st_size > 100)
    _garble(victim)
    for p in (tmp_path / "cache" / "datasets").glob("head-*"):  # the first-N-frames copy is rebuilt from it
        import shutil

        shutil.rmtree(p)
    run(doc)
    assert list((tmp_path / "cache" / "quarantine").rglob("intel-*"))
    pd.testing.assert_series_equal(non_timing(tmp_path / "results" / "c"), first)


# ---------------------------------------------------------------------------------- concurrent runs

def _bench(m: Path, *extra: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "bench.cli", "bench", str(m), "--workers", "1", *extra],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def test_two_runs_started_together_on_one_results_folder_and_cache(tiny_dataset, tmp_path):
    """Two real processes on the same results folder and cache: both succeed, the second waits for the
    first, each cell is computed once, and the folder holds one whole run with the same numbers."""
    doc = small(tiny_dataset, tmp_path)
    m = tmp_path / "m.yaml"
    m.write_text(yaml.safe_dump(doc))
    a, b = _bench(m), _bench(m)
    out_a, err_a = a.communicate(timeout=600)
    out_b, err_b = b.communicate(timeout=600)
    assert a.returncode == 0 and b.returncode == 0, err_a + err_b
    assert "waiting for the run writing" in err_a + err_b
    run_dir = tmp_path / "results" / "t"
    assert {"config.yaml", "report.md", "cells.csv", "metrics.csv", "run.json"} <= {p.name for p in run_dir.iterdir()}
    assert not list((tmp_path / "results").glob(".*.partial"))
    lines = [ln for ln in (out_a + out_b).splitlines() if " cells: " in ln]
    computed = sum(int(ln.split(" cells: ")[1].split()[0]) for ln in lines)
    cells = int(lines[0].split(" cells: ")[0].split()[-1])
    assert computed == cells, f"each cell computed once across the two runs: {lines}"
    ref = tmp_path / "ref"
    run({**doc, "cache_dir": str(ref / "cache"), "results_dir": str(ref / "results")})
    pd.testing.assert_series_equal(non_timing(run_dir), non_timing(ref / "results" / "t"))


def test_a_run_told_not_to_wait_refuses_a_busy_results_folder(tmp_path):
    run_dir = tmp_path / "results" / "t"
    holder = subprocess.Popen([sys.executable, "-c", (
        "import sys, time; from pathlib import Path; from bench.runner import results_lock\n"
        f"with results_lock(Path({str(run_dir)!r})):\n    print('held', flush=True); time.sleep(60)")],
        cwd=ROOT, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        with pytest.raises(ResultsFolderBusy, match=f"pid {holder.pid}"):
            with results_lock(run_dir, wait=False):
                pass
    finally:
        holder.kill()
        holder.wait()
    with results_lock(run_dir, wait=False):  # a killed holder leaves no lock behind
        pass


def test_two_runs_sharing_a_cache_compute_a_cell_once(tiny_dataset, tmp_path):
    """Different results folders, one cache, started together: one computes, the other waits on the
    cell's lock and takes the stored result."""
    doc = small(tiny_dataset, tmp_path)
    paths = []
    for name in ("one", "two"):
        m = tmp_path / f"{name}.yaml"
        m.write_text(yaml.safe_dump({**doc, "name": name}))
        paths.append(m)
    procs = [_bench(p) for p in paths]
    outs = [p.communicate(timeout=600) for p in procs]
    assert all(p.returncode == 0 for p in procs), outs
    lines = [next(ln for ln in o.splitlines() if " cells: " in ln) for o, _ in outs]
    computed = [int(ln.split(" cells: ")[1].split()[0]) for ln in lines]
    cells = int(lines[0].split(" cells: ")[0].split()[-1])
    assert sum(computed) == cells, lines
    pd.testing.assert_series_equal(non_timing(tmp_path / "results" / "one"),
                                   non_timing(tmp_path / "results" / "two"))


# ------------------------------------------------------------------------------------ names are names

@pytest.mark.parametrize("name", ["../victim", "/abs/path", ".", "", "..", ".hidden", "a/b"])
def test_a_run_or_dataset_name_that_is_not_a_plain_folder_name_is_refused(tiny_dataset, tmp_path, name):
    with pytest.raises(ConfigError, match=r"name: .*String should match pattern"):
        parse_matrix(small(tiny_dataset, tmp_path, name=name), "m.yaml")
    doc = small(tiny_dataset, tmp_path)
    doc["datasets"][0]["name"] = name
    with pytest.raises(ConfigError, match=r"datasets\.0\.name"):
        parse_matrix(doc, "m.yaml")
    with pytest.raises(ValueError, match="run name"):
        Runner(parse_matrix(small(tiny_dataset, tmp_path)), run_name=name, progress=False)


def test_a_dot_name_no_longer_replaces_its_folder(tiny_dataset, tmp_path):
    keep = tmp_path / "results" / "other_run" / "important.txt"
    keep.parent.mkdir(parents=True)
    keep.write_text("keep me")
    with pytest.raises(ConfigError):
        parse_matrix(small(tiny_dataset, tmp_path, name="."))
    assert keep.read_text() == "keep me"


# ------------------------------------------------------------------------------------- strict configs

def test_duplicate_keys_in_a_matrix_are_an_error_with_both_lines(tmp_path):
    p = tmp_path / "dup.yaml"
    p.write_text("name: d\nfrontends:\n  - name: naive\ndatasets: []\nfrontends:\n  - name: lidar\n")
    with pytest.raises(ConfigError, match=r"dup.yaml: duplicate key 'frontends' at line 5 \(first at line 2\)"):
        load_matrix(p)


def test_python_tags_are_refused(tmp_path):
    p = tmp_path / "tag.yaml"
    p.write_text("name: !!python/object/apply:os.system ['true']\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_matrix(p)


@pytest.mark.parametrize("patch, where", [
    ({"latency": {"enabled": True, "frames": 99999999999999999999}}, "latency.frames"),
    ({"seed": 2**40}, "seed"),
    ({"map_tolerance_m": 1e9}, "map_tolerance_m"),
])
def test_unbounded_values_are_refused_with_the_bound(tiny_dataset, tmp_path, patch, where):
    with pytest.raises(ConfigError, match=rf"{where}: Input should be less than or equal to"):
        parse_matrix(small(tiny_dataset, tmp_path, **patch), "m.yaml")
    doc = small(tiny_dataset, tmp_path)
    doc["datasets"][0]["max_frames"] = 10**12
    with pytest.raises(ConfigError, match=r"datasets\.0\.max_frames: Input should be less than or equal to 10000000"):
        parse_matrix(doc, "m.yaml")


# ------------------------------------------------------------------------------------------ executors

def _square_or_die(x: int) -> int:
    if x == 3:
        os.kill(os.getpid(), signal.SIGKILL)
    time.sleep(0.3)
    return x * x


def test_a_dead_worker_fails_only_its_own_task():
    out = dict((i, (r, e)) for i, r, e in LocalExecutor(2).map_unordered(_square_or_die, list(range(8))))
    assert {i: r for i, (r, _) in out.items() if i != 3} == {i: i * i for i in range(8) if i != 3}
    assert out[3][0] is None and "SIGKILL" in out[3][1]
    assert all(e is None for i, (_, e) in out.items() if i != 3)


def test_an_unreachable_ray_cluster_is_one_line_within_the_timeout():
    t0 = time.time()
    with pytest.raises(ExecutorUnavailable, match=r"could not reach a Ray cluster at 127\.0\.0\.1:1 within 5 s \(connection refused\)"):
        RayExecutor("127.0.0.1:1", connect_timeout_s=5)
    assert time.time() - t0 < 30


def test_the_cli_says_so_for_an_unreachable_ray_cluster(tiny_dataset, tmp_path):
    m = tmp_path / "m.yaml"
    m.write_text(yaml.safe_dump(small(tiny_dataset, tmp_path)))
    p = subprocess.run([sys.executable, "-m", "bench.cli", "bench", str(m), "--executor", "ray",
                        "--address", "127.0.0.1:1"], cwd=ROOT, capture_output=True, text=True, timeout=120,
                       env={**os.environ, "RAGNNAROK_RAY_CONNECT_TIMEOUT_S": "5"})
    assert p.returncode == 1
    assert p.stderr.strip().splitlines()[-1] == ("error: could not reach a Ray cluster at 127.0.0.1:1 within 5 s "
                                                 "(connection refused)")


# ------------------------------------------------------------------------------------------ disk full

def _mount_tmpfs(mnt: Path, size: str, what: str) -> None:
    """A real tmpfs of ``size`` at ``mnt`` (the test skips where this process cannot mount one)."""
    mnt.mkdir()
    if os.geteuid() != 0 or subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(mnt)],
                                           capture_output=True).returncode != 0:
        pytest.skip(f"needs root and tmpfs to make {what} (CI runs as root)")


def test_a_full_disk_names_the_folder_and_its_free_space_once(tiny_dataset, tmp_path):
    mnt = tmp_path / "small"
    _mount_tmpfs(mnt, "2m", "a real full disk")
    try:
        (mnt / "filler").write_bytes(b"\0" * (2 * 1024 * 1024 - 64 * 1024))  # leave 64 kB
        doc = small(tiny_dataset, tmp_path, results_dir=str(mnt / "results"))
        m = tmp_path / "m.yaml"
        m.write_text(yaml.safe_dump(doc))
        p = subprocess.run([sys.executable, "-m", "bench.cli", "bench", str(m), "--workers", "1"], cwd=ROOT,
                           capture_output=True, text=True, timeout=600)
        assert p.returncode == 1
        errors = [ln for ln in p.stderr.splitlines() if ln.startswith("error:")]
        assert len(errors) == 1, p.stderr
        assert "no space left on device writing to" in errors[0] and str(mnt) in errors[0] and " free)" in errors[0]
        assert len(errors[0]) < 300
        assert not (mnt / "results" / "t").exists()  # no partial results
        assert not list((mnt / "results").glob(".*.partial"))
    finally:
        subprocess.run(["umount", str(mnt)], check=False)


def test_disk_full_error_is_a_disk_full():
    from bench.runner import disk_full

    e = disk_full([Path("/")], "/tmp/x/y.json")
    assert isinstance(e, DiskFull) and e.errno == 28 and "/tmp/x" in e.strerror and "free" in e.strerror


def test_cache_gc_removes_only_what_no_run_uses(clean, tmp_path):
    """Entries of the run in the results folder stay (a rerun computes nothing); an entry no run
    refers to goes, with its size said."""
    import shutil

    doc = _copy_cache(clean, tmp_path)
    shutil.copytree(clean[1] / "results", tmp_path / "results")
    orphan = tmp_path / "cache" / "cells" / "ff" / ("f" * 64 + ".json")
    orphan.parent.mkdir(parents=True, exist_ok=True)
    orphan.write_text("{}")
    p = subprocess.run([sys.executable, "-m", "bench.cli", "cache-gc", "--cache-dir", str(tmp_path / "cache"),
                        "--results-dir", str(tmp_path / "results")], cwd=ROOT, capture_output=True, text=True)
    assert p.returncode == 0 and "removed 1 (0.0 MB)" in p.stdout, p.stdout + p.stderr
    assert not orphan.exists()
    s = run(doc)
    assert s.computed == 0 and s.failed == 0  # everything the run uses is still there


def test_counts_in_front_end_and_back_end_params_are_bounded(tiny_dataset, tmp_path):
    doc = small(tiny_dataset, tmp_path, backends=[{"kind": "ekf", "params": {"icp": {"max_iterations": 10**13}}}])
    with pytest.raises(ConfigError, match=r"backends\.0\.params\.icp\.max_iterations: 10000000000000 is beyond any "
                                          r"real run \(counts are at most 10,000,000\)"):
        parse_matrix(doc, "m.yaml")


def _sleep_forever(ready) -> None:
    signal.signal(signal.SIGTERM, signal.SIG_DFL)  # not a handler the test process may have set
    ready.set()
    time.sleep(60)


def _exit_15() -> None:
    raise SystemExit(15)  # a worker whose inherited Python SIGTERM handler ran


def test_a_death_is_named_by_its_own_signal_not_the_pools_sigterm():
    """The pool SIGTERMs its other workers after one dies; the report names the death itself,
    before an exit code and before SIGTERM."""
    import multiprocessing as mp

    from bench.executors import _death_of

    events = [mp.Event(), mp.Event()]
    stopped, killed = (mp.Process(target=_sleep_forever, args=(e,)) for e in events)
    handled = mp.Process(target=_exit_15)
    for p, e in zip((stopped, killed), events):
        p.start()
        assert e.wait(10)
    handled.start()
    os.kill(killed.pid, signal.SIGKILL)
    stopped.terminate()
    assert _death_of([stopped, handled, killed]) == "killed by SIGKILL"
    assert _death_of([stopped, handled]) == "exit code 15"
    assert _death_of([stopped]) == "killed by SIGTERM"


def test_cell_files_of_distinct_cells_stay_distinct(tiny_dataset, tmp_path):
    """Front ends ``a``, ``a_b`` and back ends ``b_c``, ``c``: the ids ``.../a/b_c`` and ``.../a_b/c``
    once became one file name (``/`` and ``_`` both mapped to ``_``); every cell keeps its file."""
    from bench.runner import _safe

    ids = [f"tiny/t/{fe}/{be}" for fe in ("a", "a_b") for be in ("b_c", "c", "pointcloud")]
    assert len({_safe(i) for i in ids}) == len(ids)
    assert all("/" not in _safe(i) for i in ids)
    doc = small(tiny_dataset, tmp_path, frontends=[{"name": "naive", "label": "a"}, {"name": "naive", "label": "a_b"}],
                backends=[{"kind": "ekf", "label": "b_c"}, {"kind": "ekf", "label": "c"}])
    s = run(doc)
    cells = pd.read_csv(tmp_path / "results" / "t" / "cells.csv")
    files = list((tmp_path / "results" / "t" / "cells").glob("*.json"))
    assert s.failed == 0 and len(files) == len(cells) == cells.cell_id.nunique() >= 6
    assert {json.loads(f.read_text())["cell_id"] for f in files} == set(cells.cell_id)


def test_a_run_leaves_the_staging_folder_of_a_run_whose_name_it_prefixes(tiny_dataset, tmp_path):
    """Run ``t`` clears the staging folders its own killed runs left, never a live run ``t.x``'s."""
    doc = small(tiny_dataset, tmp_path)
    results = tmp_path / "results"
    results.mkdir(parents=True)
    other = results / ".t.x.12345-0123abcd.partial"  # a live run named t.x
    other.mkdir()
    (other / "cells.csv").write_text("cell_id\n")
    dead = results / ".t.4242-deadbeef.partial"  # a killed run named t
    dead.mkdir()
    assert run(doc).failed == 0
    assert other.is_dir() and (other / "cells.csv").exists()
    assert not dead.exists()


def test_setup_stops_on_a_failed_install_and_writes_no_stamp(tmp_path):
    """A lock that cannot install fails the set-up (exit 1, the reason on stderr) and leaves no stamp,
    so the next run tries again (it used to exit 0 and stamp the broken install as done)."""
    import shutil

    (tmp_path / "scripts").mkdir()
    shutil.copy(ROOT / "scripts" / "setup.sh", tmp_path / "scripts" / "setup.sh")
    (tmp_path / "requirements.lock").write_text("ragnnarok-no-such-package-anywhere==0.0.0\n")
    p = subprocess.run(["bash", "scripts/setup.sh"], cwd=tmp_path, capture_output=True, text=True, timeout=300,
                       env={**os.environ, "PIP_RETRIES": "0", "PIP_TIMEOUT": "20"})
    assert p.returncode != 0, p.stdout
    assert "could not install requirements.lock" in p.stderr
    assert not (tmp_path / ".venv" / ".requirements.lock.sha256").exists()


def test_an_external_file_rewritten_after_planning_is_never_stored_under_the_old_key(tiny_dataset, tmp_path):
    """Issue 41's first case, made for real: the file is rewritten after the plan keyed the cell by
    its bytes and before the worker reads it (by the executor, between planning and the first task).
    The cell fails naming the change and stores nothing; with the first file restored, the rerun
    computes the first file's values instead of serving the second's from the cache."""
    from localizers.backends.dead_reckoning import dead_reckoning
    from ragnnarok.data import store

    seq_dir = sorted(Path(tiny_dataset).glob("*_t00*"))[0]
    seq = store.load(seq_dir)
    truth = dead_reckoning(seq)
    files = tmp_path / "theirs"
    files.mkdir()
    f = files / f"{seq.meta.name}.txt"  # the default pattern

    def rows(shift_x: float) -> str:
        h = 0.5 * truth[:, 2]
        a = np.column_stack([seq.t, truth[:, 0] + shift_x, truth[:, 1], np.zeros(len(h)), np.zeros(len(h)),
                             np.zeros(len(h)), np.sin(h), np.cos(h)])
        return "\n".join(" ".join(f"{x:.9f}" for x in r) for r in a) + "\n"

    A, B = rows(0.0), rows(3.0)
    f.write_text(A)
    doc = {"name": "ext", "cache_dir": str(tmp_path / "cache"), "results_dir": str(tmp_path / "results"),
           "datasets": [{"name": "d", "kind": "native", "path": str(tiny_dataset), "sequences": [seq.meta.name]}],
           "frontends": [{"name": "naive"}],
           "backends": [{"kind": "external", "params": {"folder": str(files), "name": "mine", "align": "none"}}]}

    class RewriteFirst(LocalExecutor):
        """A real local executor that rewrites the file once the plan is made, before any task runs."""

        def map_unordered(self, fn, tasks):
            f.write_text(B)
            return super().map_unordered(fn, tasks)

    s = Runner(parse_matrix(doc), RewriteFirst(1), progress=False).run()
    cells = pd.read_csv(tmp_path / "results" / "ext" / "cells.csv").set_index("backend")
    assert s.failed == 1 and "changed between planning and reading" in cells.loc["external[mine]", "error"]
    f.write_text(A)  # the first file back: its key is the first run's; nothing may be served under it
    run(doc)
    again = pd.read_csv(tmp_path / "results" / "ext" / "cells.csv").set_index("backend").loc["external[mine]"]
    f.write_text(B)
    run(doc)
    b = pd.read_csv(tmp_path / "results" / "ext" / "cells.csv").set_index("backend").loc["external[mine]"]
    assert again.status == "ok" and not bool(again.cached)
    assert again.ate_tr_mean < 0.5 < b.ate_tr_mean  # A's own values (dead reckoning itself), not B's 3 m


def test_the_radar_simulator_runs_in_a_plain_room(tmp_path):
    """A plain 10 x 8 m concrete room: frames where no detection falls in the field of view once
    crashed the radar model (an empty selection against a one-element offset array)."""
    from ragnnarok.sim.builtin import load_environment
    from ragnnarok.sim.simulator import TrialSpec, simulate_trial

    env = {"name": "plain_room", "description": "a plain concrete room",
           "walls": [{"material": "concrete", "points": [[0, 0], [10, 0], [10, 8], [0, 8], [0, 0]]}]}
    f = tmp_path / "plain_room.yaml"
    f.write_text(yaml.safe_dump(env))
    seq = simulate_trial(load_environment(f), TrialSpec("plain_room", 0, 200, 1000, 0, "test"))
    counts = seq.radars["front"].detections.counts()
    assert seq.n_frames == 200 and (counts == 0).any() and counts.sum() > 0  # empty frames, and returns elsewhere


def test_an_external_pattern_with_a_format_spec_is_refused_at_parse_time(tmp_path):
    """``{sequence:>5000}`` passed the placeholder check, then made a 5,000-character file name during
    planning and the whole run failed; it is refused with the key and the plain placeholders."""
    doc = {"name": "x", "cache_dir": str(tmp_path / "c"), "results_dir": str(tmp_path / "r"),
           "datasets": [{"name": "d", "kind": "native", "path": str(tmp_path)}], "frontends": [{"name": "naive"}],
           "backends": [{"kind": "external", "params": {"folder": str(tmp_path), "pattern": "{sequence:>5000}.txt"}}]}
    with pytest.raises(ConfigError, match=r"\{sequence:>5000\}.*format spec.*\{sequence\}, \{dataset\}"):
        parse_matrix(doc)
    doc["backends"][0]["params"]["pattern"] = "{dataset!r}/{sequence}.txt"
    with pytest.raises(ConfigError, match=r"\{dataset!r\}"):
        parse_matrix(doc)


def test_a_run_that_finishes_nothing_never_replaces_a_folder_that_holds_results(tiny_dataset, tmp_path):
    """Issue 41's third case: every input gone (here the optional dataset's path points nowhere, as
    `--fixtures` pointing nowhere does for the real matrix) used to replace the results with an empty
    run and exit 0; now the run stops with one line and the folder keeps its previous run."""
    from bench.runner import NothingComputed

    doc = small(tiny_dataset, tmp_path)
    assert run(doc).failed == 0
    before = (tmp_path / "results" / "t" / "cells.csv").read_bytes()
    gone = {**doc, "datasets": [{**doc["datasets"][0], "path": str(tmp_path / "nowhere"), "optional": True}]}
    with pytest.raises(NothingComputed, match=r"ran none of its .*skipped.*previous run \(\d+ finished cells\) is kept"):
        run(gone)
    assert (tmp_path / "results" / "t" / "cells.csv").read_bytes() == before
    assert not list((tmp_path / "results").glob(".t.*.partial"))


@pytest.mark.parametrize("name", ["../../../escaped_env", "../victim", "/abs/env", ".hidden", "a/b", ""])
def test_an_environment_name_that_would_escape_its_folder_is_refused(tmp_path, name):
    """An environment's ``name:`` becomes the data folder's and the reference map's file name; one that
    leaves its folder is refused when the plan is read, naming the file (it once made ``simulate``
    write outside its data folder and ``build-maps`` overwrite an unrelated ``victim.yaml``)."""
    from ragnnarok.data.errors import DataError
    from ragnnarok.sim.builtin import load_environment

    f = tmp_path / "plan.yaml"
    f.write_text(yaml.safe_dump({"name": name, "walls": [{"material": "concrete",
                                                          "points": [[0, 0], [6, 0], [6, 5], [0, 5], [0, 0]]}]}))
    with pytest.raises(DataError, match=r"plan\.yaml.*is not a plain folder name"):
        load_environment(f)
    assert not (tmp_path.parent / "victim.yaml").exists()


@pytest.mark.parametrize("value", [float("nan"), float("inf"), float("-inf")])
def test_a_non_finite_parameter_is_refused_at_check_naming_its_key(tiny_dataset, tmp_path, value):
    """NaN in a back end's parameters used to pass ``--check`` and fail later inside LAPACK; every
    number of every config is now finite or refused with its key path."""
    with pytest.raises(ConfigError, match=r"backends\.0.*gate_probability.*finite"):
        parse_matrix(small(tiny_dataset, tmp_path, backends=[{"kind": "ekf", "params": {"gate_probability": value}}]))


@pytest.mark.parametrize("edit, where", [
    ({"boxes": [{"center": [2, 2], "size": [-1, 1]}]}, "boxes[0].size must be positive"),
    ({"boxes": [{"center": [2, float("nan")], "size": [1, 1]}]}, "boxes[0].center must be two finite"),
    ({"points": [{"position": [1e12, 1]}]}, "points[0].position must be two finite"),
    ({"walls": [{"points": [[0, 0], [10, 0]]}, {"points": [[0, 0]]}]}, "walls[1].points must be a list of at least two"),
    ({"boxes": [{"size": [1, 1]}]}, "boxes[0] needs the key 'center'"),
])
def test_a_plan_with_a_bad_box_or_coordinate_is_refused_in_one_line(tmp_path, edit, where):
    """Negative box sizes, NaN and huge coordinates were accepted (or ended in a numpy message with
    no file): each is one line naming the plan file and the key."""
    from ragnnarok.data.errors import DataError
    from ragnnarok.sim.environment import Environment

    plan = {"name": "room", "walls": [{"points": [[0, 0], [10, 0], [10, 8], [0, 8]], "closed": True}], **edit}
    path = tmp_path / "room.yaml"
    path.write_text(yaml.safe_dump(plan))
    with pytest.raises(DataError) as err:
        Environment.load(path)
    assert str(err.value).startswith(str(path)) and where in str(err.value) and "\n" not in str(err.value)


def _map(folder: Path, image: str, pixels: np.ndarray | None = None, **info) -> Path:
    from PIL import Image

    folder.mkdir(parents=True, exist_ok=True)
    if pixels is not None:
        Image.fromarray(pixels).save(folder / image)
    path = folder / "map.yaml"
    path.write_text(yaml.safe_dump({"image": image, "resolution": 0.05, "origin": [0.0, 0.0, 0.0], **info}))
    return path


def test_import_map_refuses_an_unbounded_map_fast_and_in_one_line(tmp_path):
    """A random 1000 x 1000 PGM was 501,060 walls, 133 s and 2.26 GB; now it is one line within
    seconds, before any per-segment work; a room's map imports to the same walls as the loop did."""
    from ragnnarok.data.errors import DataError
    from ragnnarok.sim.environment import MAX_WALL_SEGMENTS, from_map_server

    rng = np.random.default_rng(0)
    noise = np.where(rng.random((1000, 1000)) < 0.5, 0, 254).astype(np.uint8)
    t0 = time.perf_counter()
    with pytest.raises(DataError, match=f"over the {MAX_WALL_SEGMENTS:,}"):
        from_map_server(_map(tmp_path / "noise", "m.pgm", noise))
    assert time.perf_counter() - t0 < 10
    room = np.full((80, 100), 254, np.uint8)
    room[[0, -1], :] = 0
    room[:, [0, -1]] = 0
    room[30:50, 40:45] = 0  # a pillar
    env = from_map_server(_map(tmp_path / "room", "m.pgm", room))
    segs = np.array([p for _, p in env.walls])
    assert len(segs) == 12  # outer and inner edges of the frame, the pillar's 4 sides: each merged into one
    length = np.linalg.norm(segs[:, 1] - segs[:, 0], axis=1).sum()
    assert length == pytest.approx(0.05 * (2 * (100 + 80) + 2 * (98 + 78) + 2 * (20 + 5)))


def test_import_map_keeps_its_image_inside_the_map_folder(tmp_path):
    """`image:` through `..`, an absolute path or a symlink out of the folder is refused unless
    ``allow_outside``; so are bad resolutions, an empty YAML and an image past the pixel bound."""
    from ragnnarok.data.errors import DataError
    from ragnnarok.sim.environment import from_map_server

    room = np.full((20, 20), 254, np.uint8)
    room[5:8, 5:8] = 0
    outside = _map(tmp_path / "elsewhere", "room.pgm", room)
    for image in ("../elsewhere/room.pgm", str(tmp_path / "elsewhere" / "room.pgm"), "link.pgm"):
        folder = tmp_path / f"maps_{abs(hash(image))}"
        folder.mkdir()
        (folder / "link.pgm").symlink_to(outside.parent / "room.pgm")
        with pytest.raises(DataError, match="outside the map's folder"):
            from_map_server(_map(folder, image))
        assert from_map_server(_map(folder, image), allow_outside=True).walls
    for bad in (float("nan"), 0.0, -1.0, "fine"):
        with pytest.raises(DataError, match="resolution"):
            from_map_server(_map(tmp_path / "elsewhere", "room.pgm", resolution=bad))
    (tmp_path / "empty.yaml").write_text("")
    with pytest.raises(DataError, match="empty map YAML"):
        from_map_server(tmp_path / "empty.yaml")


def test_user_caused_file_errors_are_not_internal_errors(tmp_path):
    """`generate-plans --out` a file, into a folder with plans, and a read-only folder: one line
    naming the file, never "internal error"; with --force the folder's previous plans are replaced
    and none is left stale beside the new index.csv."""
    from typer.testing import CliRunner

    from bench.cli import app

    a_file = tmp_path / "plans.txt"
    a_file.write_text("")
    def flat(res) -> str:  # typer's error box wraps lines
        import re

        return re.sub(r"[\s│╭╮╰╯─]+", " ", res.output)

    res = CliRunner().invoke(app, ["generate-plans", "--n", "1", "--out", str(a_file), "--no-figures"])
    assert res.exit_code != 0 and "is a file" in flat(res) and "internal error" not in res.output
    out = tmp_path / "plans"
    assert CliRunner().invoke(app, ["generate-plans", "--n", "3", "--out", str(out), "--no-figures"]).exit_code == 0
    res = CliRunner().invoke(app, ["generate-plans", "--n", "2", "--out", str(out), "--no-figures"])
    assert res.exit_code != 0 and "already holds 4 plan file(s)" in flat(res)
    res = CliRunner().invoke(app, ["generate-plans", "--n", "2", "--seed", "5", "--out", str(out), "--no-figures", "--force"])
    assert res.exit_code == 0, res.output
    assert sorted(p.name for p in out.iterdir()) == ["index.csv", "plan_000.yaml", "plan_001.yaml"]
    assert list(pd.read_csv(out / "index.csv")["name"]) == ["plan_000", "plan_001"]
    from bench.cli import _one_line

    msg, code = _one_line(OSError(30, "Read-only file system", str(tmp_path / "work" / "results")))
    assert msg == f"Read-only file system: {tmp_path / 'work' / 'results'}" and code == 1


def test_an_external_file_cannot_bring_a_file_from_outside_its_folder(tiny_dataset, tmp_path):
    """A symlink to a file outside ``folder`` (it put ``/etc/passwd``'s first line into the cell
    record and the report) and a pattern through ``..``: the cell fails naming the path, nothing of
    the outside file reaches any results file, the other cells run; ``allow_outside`` opts in."""
    from localizers.backends.dead_reckoning import dead_reckoning
    from ragnnarok.data import store

    seq = store.load(sorted(Path(tiny_dataset).glob("*_t00*"))[0])
    p = dead_reckoning(seq)
    h = 0.5 * p[:, 2]
    secret = tmp_path / "secret"
    secret.mkdir()
    (secret / "est.txt").write_text("\n".join(" ".join(f"{x:.9f}" for x in r) for r in np.column_stack(
        [seq.t, p[:, :2], np.zeros(len(h)), np.zeros(len(h)), np.zeros(len(h)), np.sin(h), np.cos(h)])) + "\n")
    files = tmp_path / "theirs"
    files.mkdir()
    (files / f"{seq.meta.name}.txt").symlink_to(secret / "est.txt")
    backends = [{"kind": "external", "params": {"folder": str(files), "name": "linked"}},
                {"kind": "external", "label": "dotdot", "params": {"folder": str(files), "name": "dotdot",
                                                                    "pattern": "../secret/est.txt"}},
                {"kind": "dead_reckoning"}]
    doc = {"name": "ext", "cache_dir": str(tmp_path / "cache"), "results_dir": str(tmp_path / "results"),
           "datasets": [{"name": "d", "kind": "native", "path": str(tiny_dataset), "sequences": [seq.meta.name]}],
           "frontends": [{"name": "naive"}], "backends": backends}
    s = run(doc)
    cells = pd.read_csv(tmp_path / "results" / "ext" / "cells.csv").set_index("backend")
    assert s.failed == 2 and cells.loc["dead_reckoning", "status"] == "ok"
    for label in ("external[linked]", "dotdot"):
        assert "outside the external back end's folder" in cells.loc[label, "error"]
    text = "".join(f.read_text(errors="replace") for f in (tmp_path / "results" / "ext").rglob("*")
                   if f.is_file() and f.suffix in (".csv", ".json", ".md"))
    assert f"{seq.t[0]:.9f}" not in text
    for b in backends[:2]:
        b["params"]["allow_outside"] = True
    s = run(doc)
    assert s.failed == 0


def test_log_progress_beats_while_no_item_finishes():
    """Outside a terminal, progress printed only when an item finished: silent for minutes at
    "reference maps 0/3". A heartbeat line comes every ``every_s`` seconds regardless, and stops at close."""
    import io

    from bench.progress import LogProgress

    buf = io.StringIO()
    p = LogProgress(3, "reference maps", every_s=0.2, stream=buf)
    time.sleep(0.9)
    p.close()
    lines = buf.getvalue().splitlines()
    assert len(lines) >= 4 and all(ln.startswith("reference maps: 0/3 (0%)") for ln in lines)
    time.sleep(0.5)
    assert buf.getvalue().splitlines() == lines  # nothing after close


def test_a_run_in_a_log_says_which_dataset_it_is_preparing(clean, tmp_path, capsys):
    """Outside a terminal the dataset stage printed nothing (simulating 72 trials was 9 silent
    minutes in the generalisation log); now each dataset has a start and an end line."""
    doc = _copy_cache(clean, tmp_path)
    s = Runner(parse_matrix(doc), LocalExecutor(1), progress=True).run()
    assert s.failed == 0 and s.computed == 0
    err = capsys.readouterr().err.splitlines()
    name = doc["datasets"][0]["name"]
    assert f"dataset {name}: 0/1 (0%), 0.0 min elapsed" in err
    assert any(x.startswith(f"dataset {name}: 1/1 (100%)") for x in err), err


def test_a_read_only_cache_with_a_bad_entry_neither_stops_a_run_nor_cache_verify(clean, tiny_dataset, tmp_path):
    """On a real read-only mount, quarantine's move failed with EROFS and stopped the whole run;
    ``cache-verify --quarantine`` crashed before its summary. Now the bad entry is never trusted,
    the run goes on, and cache-verify lists it, says it could not be moved, and prints its summary."""
    import shutil

    from typer.testing import CliRunner

    from bench.cli import app

    mnt = tmp_path / "ro"
    _mount_tmpfs(mnt, "200m", "a real read-only mount")
    try:
        doc, src, want = clean
        shutil.copytree(src / "cache", mnt / "cache")
        victim = sorted((mnt / "cache" / "cells").rglob("*.json"))[0]
        victim.write_text(victim.read_text()[: len(victim.read_text()) // 2])  # cut
        subprocess.run(["mount", "-o", "remount,ro", str(mnt)], check=True)
        res = CliRunner().invoke(app, ["cache-verify", "--cache-dir", str(mnt / "cache"), "--quarantine"])
        assert res.exit_code == 1 and "entries, 1 bad" in res.output and "could not be moved aside" in res.output
        s = run({**doc, "cache_dir": str(mnt / "cache"), "results_dir": str(tmp_path / "results")})
        cells = pd.read_csv(tmp_path / "results" / "t" / "cells.csv")
        assert s.failed == 0, cells[cells.status != "ok"].error.tolist()
        assert non_timing(tmp_path / "results" / "t").equals(want)
    finally:
        subprocess.run(["umount", str(mnt)], check=False)
        from bench.cache import overlay_for

        shutil.rmtree(overlay_for(mnt / "cache"), ignore_errors=True)


def test_cache_gc_during_a_live_run_keeps_that_runs_entries_and_temp_files(clean, tiny_dataset, tmp_path):
    """cache-gc (a real ``ragnnarok cache-gc`` process) between a run's planning and its first task,
    with no finished run protecting anything: it used to delete the entries the run had planned to
    reuse and the run died in its report. The run's lease keeps them, an in-flight temporary file
    stays, the run's values equal the clean run's; a run still planning makes gc remove nothing."""
    from bench.cache import Cache, CacheBusy, collect_garbage

    doc = _copy_cache(clean, tmp_path)
    cache = Path(doc["cache_dir"])
    victim_dir = next((cache / "cells").iterdir())
    (victim_dir / ".tmp-inflight.json").write_text("{")
    n_before = sum(1 for _ in Cache(cache).entries())
    nobody = tmp_path / "no_results"
    nobody.mkdir()
    outputs = []

    class GcFirst(LocalExecutor):
        def map_unordered(self, fn, tasks):
            outputs.append(subprocess.run([sys.executable, "-m", "bench.cli", "cache-gc", "--cache-dir", str(cache),
                                           "--results-dir", str(nobody)], cwd=ROOT, capture_output=True, text=True))
            return super().map_unordered(fn, tasks)

    doc["backends"] = doc["backends"] + [{"kind": "dead_reckoning", "label": "dr2", "params": {}}]  # one new cell
    s = Runner(parse_matrix(doc), GcFirst(1), progress=False).run()
    assert outputs[0].returncode == 0, outputs[0].stderr
    assert "removed 0" in outputs[0].stdout, outputs[0].stdout
    assert s.failed == 0 and s.cached >= 5
    got = non_timing(Path(doc["results_dir"]) / "t")
    want = clean[2]
    assert got.loc[want.index].equals(want)
    assert (victim_dir / ".tmp-inflight.json").exists()
    assert sum(1 for _ in Cache(cache).entries()) >= n_before
    with Cache(cache).lease():  # a live run that has not claimed its keys yet
        with pytest.raises(CacheBusy, match="still planning"):
            collect_garbage(Cache(cache), [nobody])
    assert not list((cache / "leases").glob("*"))  # released and removed
    kept, removed, _ = collect_garbage(Cache(cache), [nobody])  # no live run: everything unprotected goes
    assert removed > 0 and kept == 0


def test_compare_and_rederive_find_an_edit_to_any_table_of_a_run(clean, tiny_dataset, tmp_path):
    """compare read metrics.csv only: an ATE edited in cells.csv, cells.parquet or metrics.parquet,
    or a restart window set to success, passed as "matches". Each is now found through the run's
    manifest, named, and rederive refuses to draw verdicts from an edited file."""
    import shutil

    from typer.testing import CliRunner

    from bench.cli import app
    from bench.compare import compare_runs

    doc, src, _ = clean
    ref = src / "results" / "t"
    assert (ref / "manifest.json").exists()
    assert compare_runs(ref, ref).same
    for name in ("cells.csv", "cells.parquet", "metrics.parquet", "report.md"):
        run = tmp_path / name / "t"
        shutil.copytree(ref, run)
        f = run / name
        if name.endswith(".parquet"):
            df = pd.read_parquet(f)
            col = "value" if "value" in df else "ate_tr_mean"
            df.loc[df[col].notna().idxmax(), col] = 0.0
            df.to_parquet(f)
        elif name == "cells.csv":
            df = pd.read_csv(f)
            df.loc[df.ate_tr_mean.notna().idxmax(), "ate_tr_mean"] = 0.0
            df.to_csv(f, index=False)
        else:
            f.write_text(f.read_text().replace("ATE", "ATF", 1))
        c = compare_runs(run, ref)
        assert not c.same and f"run {name}: edited after the run" in c.edited, (name, c.line())
        assert "changed after their run" in c.line()
        res = CliRunner().invoke(app, ["rederive", str(run)])
        assert res.exit_code == 1 and f"{name}: edited after the run" in res.output, res.output


def test_fuzz_damage_concurrent_gc_and_a_file_rewritten_mid_run(tiny_dataset, tmp_path):
    """The fuzz test's three rounds, each with everything at once: a third of the cache damaged at
    random, a real ``cache-gc`` process (no finished run protecting anything) and an ``external``
    trajectory rewritten by another process between planning and the first task. In each round the
    external cell either fails naming the change (where it had to be computed) or comes from the
    cache with the planned file's values, and every other value equals the clean run's; once the
    file is restored, a rerun equals the clean run exactly."""
    from localizers.backends.dead_reckoning import dead_reckoning
    from ragnnarok.data import store

    seq = store.load(sorted(Path(tiny_dataset).glob("*_t00*"))[0])
    p = dead_reckoning(seq)
    h = 0.5 * p[:, 2]
    files = tmp_path / "theirs"
    files.mkdir()
    est = files / f"{seq.meta.name}.txt"

    def rows(dx: float) -> str:
        a = np.column_stack([seq.t, p[:, 0] + dx, p[:, 1], np.zeros(len(h)), np.zeros(len(h)), np.zeros(len(h)),
                             np.sin(h), np.cos(h)])
        return "\n".join(" ".join(f"{x:.9f}" for x in r) for r in a) + "\n"

    A = rows(0.0)
    est.write_text(A)
    doc = small(tiny_dataset, tmp_path, backends=[{"kind": "ekf"}, {"kind": "dead_reckoning"},
                                                  {"kind": "external", "params": {"folder": str(files), "name": "x"}}])
    assert run(doc).failed == 0
    want = non_timing(tmp_path / "results" / "t")
    ext_cell = next(c for c in want.index.get_level_values(0) if c.endswith("external[x]"))
    cache, nobody = tmp_path / "cache", tmp_path / "nobody"
    nobody.mkdir()
    # the external cell's own entry: what the cache holds beyond the same matrix without it (the
    # seeded damage below is drawn from entries named by code-dependent keys, so it may miss it)
    without = small(tiny_dataset, tmp_path / "without", backends=[{"kind": "ekf"}, {"kind": "dead_reckoning"}])
    assert run(without).failed == 0
    others = {q.relative_to(tmp_path / "without" / "cache") for q in _entries(tmp_path / "without" / "cache", "cells", "json")}
    (external_entry,) = [q for q in _entries(cache, "cells", "json") if q.relative_to(cache) not in others]

    class Everything(LocalExecutor):
        def map_unordered(self, fn, tasks):
            subprocess.run([sys.executable, "-m", "bench.cli", "cache-gc", "--cache-dir", str(cache),
                            "--results-dir", str(nobody)], cwd=ROOT, check=True, capture_output=True)
            subprocess.run([sys.executable, "-c", f"open({str(est)!r}, 'w').write({rows(2.0)!r})"], check=True)
            return super().map_unordered(fn, tasks)

    rng = random.Random(11)
    computed_rounds = 0
    for k in range(3):
        pool = [q for st in ("cells", "frontend") for ext in ("json", "npz") for q in _entries(cache, st, ext)]
        for q in rng.sample(pool, max(1, len(pool) // 3)):
            rng.choice([_truncate, _garble, lambda x: x.unlink()])(q)
        if k == 0 and external_entry.exists():  # the first round computes the external cell, whatever the draw
            _garble(external_entry)
        s = Runner(parse_matrix(doc), Everything(1), progress=False).run()
        cells = pd.read_csv(tmp_path / "results" / "t" / "cells.csv")
        mine = cells[(cells.backend == "external[x]") & (cells.sequence == seq.meta.name)].iloc[0]
        got = non_timing(tmp_path / "results" / "t")
        if mine.status == "failed":  # computed this round: the rewrite is caught, nothing stored
            assert s.failed == 1 and "changed between planning and reading" in mine.error
            pd.testing.assert_series_equal(got.loc[want.drop(ext_cell, level=0).index], want.drop(ext_cell, level=0))
            computed_rounds += 1
        else:  # its entry survived the damage: served under A's key, A's values
            assert s.failed == 0 and bool(mine.cached)
            pd.testing.assert_series_equal(got, want)
        est.write_text(A)
    assert computed_rounds >= 1  # the rewrite was met at least once (seeded)
    assert run(doc).failed == 0
    pd.testing.assert_series_equal(non_timing(tmp_path / "results" / "t"), want)


def test_compare_names_a_repeated_row_of_a_metrics_table(clean, tmp_path):
    """A duplicated row in metrics.csv gave a raw pandas message; it is one line with the file, the
    cell, the metric and the line."""
    import shutil

    from bench.compare import compare_runs

    run_dir = tmp_path / "t"
    shutil.copytree(clean[1] / "results" / "t", run_dir)
    f = run_dir / "metrics.csv"
    lines = f.read_text().splitlines()
    f.write_text("\n".join(lines + [lines[1]]) + "\n")
    with pytest.raises(ValueError, match=r"metrics.csv: 1 repeated row\(s\), first .* \(line \d+\)"):
        compare_runs(run_dir, clean[1] / "results" / "t")


def test_a_committed_copy_of_a_run_without_its_ignored_folders_still_matches(clean, tmp_path):
    """A clean clone holds a committed run without its git-ignored per-cell records (``cells/``) and
    trajectory exports: the manifest leaves those out, so the copy still matches the run."""
    import shutil

    from bench.compare import compare_runs
    from bench.manifest import check_manifest

    ref = clean[1] / "results" / "t"
    copy = tmp_path / "t"
    shutil.copytree(ref, copy, ignore=shutil.ignore_patterns("cells", "trajectories"))
    assert check_manifest(copy) == (True, []) and compare_runs(copy, ref).same
