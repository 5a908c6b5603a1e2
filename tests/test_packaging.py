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

    from bench.runner import environment_info

    assert environment_info()["requirements_lock_sha256"] == hashlib.sha256(
        (ROOT / "requirements.lock").read_bytes()).hexdigest()
