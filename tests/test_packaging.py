"""The pinned environment: requirements.lock pins every dependency pyproject.toml declares (with its
test and docs extras) at a version pyproject allows, and the installed environment is the locked one."""

from __future__ import annotations

import re
import tomllib
from importlib import metadata
from pathlib import Path

from packaging.requirements import Requirement

ROOT = Path(__file__).resolve().parents[1]


def _norm(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def _lock() -> dict[str, str]:
    out = {}
    for line in (ROOT / "requirements.lock").read_text().splitlines():
        m = re.match(r"^([A-Za-z0-9_.\-]+)==(\S+)", line)
        if m:
            out[_norm(m[1])] = m[2]
    return out


def _declared() -> list[Requirement]:
    proj = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    reqs = list(proj["dependencies"])
    for extra in ("test", "docs"):
        reqs += proj["optional-dependencies"][extra]
    return [Requirement(r) for r in reqs]


def test_the_lock_pins_every_declared_dependency_within_its_range():
    lock = _lock()
    stale = []
    for r in _declared():
        v = lock.get(_norm(r.name))
        if v is None:
            stale.append(f"{r.name}: not in requirements.lock")
        elif not r.specifier.contains(v, prereleases=True):
            stale.append(f"{r.name}: locked {v}, pyproject wants {r.specifier}")
    assert not stale, "requirements.lock is stale (run scripts/lock.sh): " + "; ".join(stale)
    assert lock["torch"].endswith("+cpu"), "torch must be locked to its CPU wheel"


def test_the_installed_environment_is_the_locked_one():
    lock = _lock()
    differ = []
    for name, v in lock.items():
        try:
            have = metadata.version(name)
        except metadata.PackageNotFoundError:
            differ.append(f"{name} missing")
            continue
        if have != v:
            differ.append(f"{name} {have} (locked {v})")
    assert not differ, "the environment is not the locked one (run scripts/setup.sh): " + ", ".join(differ)


def test_every_result_records_the_lock_it_was_made_with():
    import hashlib

    from bench.run.provenance import environment_info

    assert environment_info()["requirements_lock_sha256"] == hashlib.sha256(
        (ROOT / "requirements.lock").read_bytes()).hexdigest()


def test_the_installed_wheel_runs_from_an_empty_folder_and_writes_nothing_into_site_packages(tmp_path):
    """`pip wheel .`, installed (without its dependencies: they come from this environment) into a
    fresh virtualenv, run from an empty folder: a shipped matrix plans to write under that folder and
    finds the fixtures where RAGNNAROK_FIXTURES says; a small matrix runs; site-packages is unchanged."""
    import os
    import subprocess

    venv, sp = _installed(tmp_path)
    vpy = venv / "bin" / "python"
    before = sorted(p.relative_to(sp) for p in Path(sp).rglob("*") if "__pycache__" not in p.parts)
    work = tmp_path / "empty"
    work.mkdir()
    env = {**os.environ, "RAGNNAROK_FIXTURES": str(ROOT.parent / "shared" / "fixtures")}
    env.pop("RAGNNAROK_HOME", None)
    cli = [str(venv / "bin" / "ragnnarok")]
    p = subprocess.run(cli + ["bench", "generalisation", "--quick", "--check"], cwd=work, env=env,
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert f"results: {work}/results/generalisation_quick; cache: {work}/cache" in p.stdout
    where = subprocess.run([str(vpy), "-c", "import bench, sys; print(bench.__file__)"], cwd=work,
                           capture_output=True, text=True).stdout
    assert where.startswith(str(sp)), where  # the installed package, not the checkout
    m = work / "m.yaml"
    m.write_text(yaml_text := (
        "name: tiny\ndatasets:\n  - {name: plans, kind: simulate, environments: [env1_office], trials: 1, frames: 40}\n"
        "frontends: [{name: naive}]\nbackends: [{kind: dead_reckoning}]\n"))
    assert yaml_text
    p = subprocess.run(cli + ["bench", str(m), "--workers", "1"], cwd=work, env=env, capture_output=True, text=True,
                       timeout=600)
    assert p.returncode == 0, p.stderr
    assert (work / "results" / "tiny" / "report.md").exists() and (work / "data" / "plans").is_dir()
    # the wheel carries the committed quick reference: a run of another machine (named quick) is
    # compared at both levels from the installed package, with no checkout and no --reference
    import shutil

    other = ROOT.parent / "shared" / "reference_runs" / "quick_avx512"
    if other.exists():
        shutil.copytree(other, work / "elsewhere" / "quick")
        p = subprocess.run(cli + ["compare", str(work / "elsewhere" / "quick"), "--across-machines"], cwd=work,
                           env=env, capture_output=True, text=True, timeout=600)
        assert p.returncode == 0 and "identical; numbers: all" in p.stdout and "(reproduced)" in p.stdout, p.stdout + p.stderr
        assert "bench/reference/quick" in p.stdout
    after = sorted(p.relative_to(sp) for p in Path(sp).rglob("*") if "__pycache__" not in p.parts)
    assert after == before, "the run wrote into site-packages"


def _installed(tmp_path: Path) -> tuple[Path, Path]:
    """The wheel of this checkout installed into a fresh virtualenv (its dependencies from this
    environment): ``(venv, its site-packages)``."""
    import site
    import subprocess
    import sys

    wheels = tmp_path / "wheels"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", str(ROOT),
                    "-w", str(wheels)], check=True, capture_output=True)
    [whl] = wheels.glob("ragnnarok_bench-*.whl")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    sp = Path(subprocess.run([str(venv / "bin" / "python"), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                             capture_output=True, text=True, check=True).stdout.strip())
    (sp / "deps.pth").write_text(site.getsitepackages()[0] + "\n")
    subprocess.run([str(venv / "bin" / "pip"), "install", "-q", "--no-deps", str(whl)], check=True, capture_output=True)
    return venv, sp


def _listing(folder: Path) -> list[str]:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if "__pycache__" not in p.parts)


def test_the_wheel_runs_bench_quick_in_an_empty_folder_and_writes_nowhere_else(tmp_path):
    """Issue 42's acceptance case: from the wheel, in an empty folder, with a fresh $HOME and the
    fixtures found by the documented lookup (the working folder's ``fixtures/``), ``ragnnarok bench
    quick`` computes all 173 cells (the authors' checkpoints included) and writes nothing into $HOME or
    site-packages: numba's and matplotlib's caches go under the working folder's ``cache/``."""
    import os
    import subprocess

    fixtures = ROOT.parent / "shared" / "fixtures"
    if not (fixtures / "authors_checkpoints").exists():
        import pytest

        pytest.skip("the real fixtures are not beside the checkout")
    venv, sp = _installed(tmp_path)
    home, work = tmp_path / "home", tmp_path / "empty"
    home.mkdir()
    work.mkdir()
    (work / "fixtures").symlink_to(fixtures)  # the lookup's third place for an installed package
    env = {k: v for k, v in os.environ.items() if k not in ("RAGNNAROK_HOME", "RAGNNAROK_FIXTURES", "NUMBA_CACHE_DIR",
                                                            "MPLCONFIGDIR", "XDG_CACHE_HOME")}
    env["HOME"] = str(home)
    before_sp, before_home = _listing(sp), _listing(home)
    p = subprocess.run([str(venv / "bin" / "ragnnarok"), "bench", "quick", "--workers", "2"], cwd=work, env=env,
                       capture_output=True, text=True, timeout=3000)
    assert p.returncode == 0, p.stderr[-3000:]
    assert "173 cells: 173 computed, 0 cached, 0 failed" in p.stdout, p.stdout
    assert "skipped" not in p.stderr, p.stderr[-2000:]
    assert _listing(home) == before_home, "the run wrote into $HOME"
    assert _listing(sp) == before_sp, "the run wrote into site-packages"
    assert any((work / "cache" / "numba").iterdir())
