"""A run folder's manifest: the SHA-256 of every file the run wrote, so an edit made afterwards to
any table (``cells.csv``, ``cells.parquet``, ``metrics.parquet``, ``windows.csv.gz``, a report) is
found by ``compare`` and refused by ``rederive``, not only an edit to ``metrics.csv``.

The runner writes ``manifest.json`` last, into the staging folder; a command that rewrites files of
a finished run (``rederive``) checks its inputs against it first and records what it rewrote.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

from ragnnarok.data.atomic import atomic_write_text

MANIFEST = "manifest.json"


def _sha(p: Path) -> str:
    h = hashlib.sha256()
    with open(p, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 22), b""):
            h.update(chunk)
    return h.hexdigest()


#: What a committed copy of a run may not carry (git-ignored but for the quick run), so the manifest
#: leaves it out: the top-level per-cell records and report inputs (whose entries verify
#: themselves), and the trajectory exports of any dataset (rebuilt by every run).
NOT_COMMITTED = ("cells", "inputs")
EXPORTS = "trajectories"


def _tracked(rel: str) -> bool:
    parts = rel.split("/")
    return parts[-1] != MANIFEST and not (parts[0] in NOT_COMMITTED or EXPORTS in parts[:-1])


def _files(run_dir: Path) -> list[Path]:
    return sorted(p for p in run_dir.rglob("*") if p.is_file() and _tracked(p.relative_to(run_dir).as_posix()))


def write_manifest(run_dir: str | Path) -> Path:
    """``run_dir/manifest.json``: every file's digest, by path relative to the folder."""
    run_dir = Path(run_dir)
    doc = {"files": {p.relative_to(run_dir).as_posix(): _sha(p) for p in _files(run_dir)}}
    out = run_dir / MANIFEST
    atomic_write_text(out, json.dumps(doc, indent=0, sort_keys=True))
    return out


def check_manifest(run_dir: str | Path) -> tuple[bool, list[str]]:
    """``(has a manifest, problems)``: each file edited or removed since the run wrote its manifest
    (``cells.csv: edited after the run``). Files added later are not problems: commands such as
    ``eval-ego-velocity`` write their own tables into a run's folder. A folder without a manifest
    (written before manifests existed) has no problems to report, and says so with ``False``."""
    run_dir = Path(run_dir)
    p = run_dir / MANIFEST
    if not p.exists():
        return False, []
    try:
        want = {k: v for k, v in json.loads(p.read_text())["files"].items() if _tracked(k)}
    except (ValueError, KeyError, TypeError, AttributeError):
        return True, [f"{MANIFEST}: damaged"]
    have = {q.relative_to(run_dir).as_posix(): q for q in _files(run_dir)}
    problems = [f"{name}: edited after the run" for name, digest in sorted(want.items())
                if name in have and _sha(have[name]) != digest]
    problems += [f"{name}: removed after the run" for name in sorted(set(want) - set(have))]
    return True, problems


def update_manifest(run_dir: str | Path, files: list[Path]) -> None:
    """Record the new digests of ``files`` (rewritten by a command on a finished run)."""
    run_dir = Path(run_dir)
    p = run_dir / MANIFEST
    if not p.exists():
        return
    doc = json.loads(p.read_text())
    for f in files:
        f = Path(f)
        if f.exists():
            doc["files"][f.resolve().relative_to(run_dir.resolve()).as_posix()] = _sha(f)
    atomic_write_text(p, json.dumps(doc, indent=0, sort_keys=True))


def run_config(run_dir: str | Path) -> dict:
    """The matrix config a finished run dumped beside its results (``config.yaml``; empty where absent)."""
    import yaml

    f = Path(run_dir) / "config.yaml"
    doc = yaml.safe_load(f.read_text()) if f.exists() else None
    return doc if isinstance(doc, dict) else {}


def refuse_edits(run_dir: str | Path, problems: list[str], purpose: str) -> None:
    """``ValueError`` naming the first of ``problems`` (:func:`check_manifest`'s) and how many more,
    where a command that reads a run's files must read them as the run wrote them; none: returns."""
    if problems:
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        raise ValueError(f"{run_dir}: {problems[0]}{more}; {purpose}")
