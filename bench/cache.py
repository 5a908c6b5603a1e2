"""Content-addressed cache of benchmark stages.

Every stage output is stored under a key that is the SHA-256 of everything it depends on
(input content digests, the stage's resolved config, and the digest of the code that
computes it: :func:`ragnnarok.codehash.code_digest`), so an unchanged stage is found, and a
changed parameter or changed code gives a new key for exactly the stages that depend on it. Objects are written atomically (temporary file + rename): a killed run
leaves either a complete object or none.

Layout: ``<root>/<stage>/<key[:2]>/<key>.<ext>``.

Entries verify themselves: a JSON entry carries the SHA-256 of its canonical payload
(``_sha256``), an ``.npz`` entry the SHA-256 of its arrays' names, dtypes, shapes and bytes
(the array ``__sha256__``). A read that fails to parse or to verify is a miss: the entry is
moved to ``<root>/quarantine/`` and one warning line names it and why, so the caller
recomputes it. A shared cache is safe for concurrent runs: writes are atomic renames, and
:meth:`Cache.lock` serialises the computation of one entry across processes.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import hashlib
import io
import json
import logging
import os
import zipfile
from dataclasses import asdict, is_dataclass
from enum import Enum
from pathlib import Path
from typing import Any, Iterator

import numpy as np

from ragnnarok.data.atomic import atomic_write_bytes, atomic_write_text

log = logging.getLogger(__name__)

_DIGEST_FIELD = "_sha256"
_DIGEST_ARRAY = "__sha256__"


class CacheEntryError(ValueError):
    """A cache entry that cannot be trusted (cut, garbled, edited, or written without a digest)."""

def _canonical(obj: Any) -> Any:
    if is_dataclass(obj) and not isinstance(obj, type):
        return _canonical(asdict(obj))
    if hasattr(obj, "model_dump"):  # pydantic model
        return _canonical(obj.model_dump())
    if isinstance(obj, dict):
        return {str(k): _canonical(v) for k, v in sorted(obj.items(), key=lambda kv: str(kv[0]))}
    if isinstance(obj, (list, tuple)):
        return [_canonical(v) for v in obj]
    if isinstance(obj, Enum):
        return obj.value
    if isinstance(obj, Path):
        return str(obj)
    if isinstance(obj, (np.floating, np.integer)):
        return obj.item()
    return obj


def key_of(*parts: Any) -> str:
    """SHA-256 hex of the canonical JSON of ``parts`` (dict order and tuple/list do not matter)."""
    blob = json.dumps(_canonical(list(parts)), sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(blob.encode()).hexdigest()


def input_file_parts(paths) -> list[str]:
    """``name:sha256`` of each file's bytes (``name:missing`` where absent): what a back end that
    reads files of its own reports of the bytes it used (``input_files`` in its diagnostics)."""
    out = []
    for p in map(Path, paths):
        out.append(f"{p.name}:{hashlib.sha256(p.read_bytes()).hexdigest()}" if p.is_file() else f"{p.name}:missing")
    return out


def file_digest(path: str | Path, memo_dir: str | Path | None = None) -> str:
    """SHA-256 of a file's bytes, or of a folder's files (relative names + bytes, sorted).

    With ``memo_dir`` the digest is remembered per (path, size, mtime) so a large unchanged
    dataset is hashed once.
    """
    p = Path(path).resolve()
    if not p.exists():
        raise FileNotFoundError(f"cannot fingerprint {p}: not found")
    files = sorted(f for f in p.rglob("*") if f.is_file()) if p.is_dir() else [p]
    stamp = [(str(f.relative_to(p)) if p.is_dir() else f.name, f.stat().st_size, f.stat().st_mtime_ns) for f in files]
    memo = None
    if memo_dir is not None:
        memo = Path(memo_dir) / "digests" / f"{key_of(str(p), stamp)}.txt"
        if memo.exists():
            return memo.read_text().strip()
    h = hashlib.sha256()
    for f, (rel, _, _) in zip(files, stamp):
        h.update(rel.encode() + b"\0")
        with open(f, "rb") as fh:
            for chunk in iter(lambda: fh.read(1 << 22), b""):
                h.update(chunk)
    digest = h.hexdigest()
    if memo is not None:
        atomic_write_text(memo, digest)
    return digest


def json_payload_digest(doc: dict[str, Any]) -> str:
    """SHA-256 of a JSON document's canonical form (sorted keys, no whitespace), its digest field left out."""
    body = {k: v for k, v in doc.items() if k != _DIGEST_FIELD}
    blob = json.dumps(body, sort_keys=True, separators=(",", ":"), default=str, allow_nan=True)
    return hashlib.sha256(blob.encode()).hexdigest()


def arrays_digest(arrays: dict[str, np.ndarray]) -> str:
    """SHA-256 of named arrays: names, dtypes, shapes and bytes, in name order."""
    h = hashlib.sha256()
    for name in sorted(arrays):
        if name == _DIGEST_ARRAY:
            continue
        a = np.ascontiguousarray(arrays[name])
        h.update(f"{name}\0{a.dtype.str}\0{a.shape}\0".encode())
        h.update(a.tobytes())
    return h.hexdigest()


def _writable(folder: Path) -> bool:
    """Whether entries can be written under ``folder`` (made where absent)."""
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError:
        return False
    return os.access(folder, os.W_OK)  # EROFS on a read-only mount, even for root


def overlay_for(root: Path) -> Path:
    """Where a run writes when the cache ``root`` is read-only: a folder in the system's temporary
    folder named by the cache's path, so every process of a run (and a later run) finds it."""
    import tempfile

    return Path(tempfile.gettempdir()) / "ragnnarok-cache-overlay" / hashlib.sha256(
        str(root.resolve()).encode()).hexdigest()[:16]


class Cache:
    """Stage objects on disk: JSON documents and named numpy arrays (``.npz``), each verified on read.

    A read-only cache (a shared lab cache mounted read-only) is read as it is and written to an
    overlay (:func:`overlay_for`): ``root`` is then the overlay, ``base`` the read-only cache, and
    every read looks in the overlay first. A bad entry in ``base`` cannot be moved aside: it is
    ignored and recomputed into the overlay."""

    def __init__(self, root: str | Path) -> None:
        self.root = Path(root)
        self.base: Path | None = None
        if not _writable(self.root):
            self.base, self.root = self.root, overlay_for(self.root)
            if not _writable(self.root):
                raise PermissionError(13, "cache folder and its overlay are not writable", str(self.base))
            log.warning("cache %s is read-only: reading it, writing new entries to %s", self.base, self.root)

    @property
    def source(self) -> Path:
        """The cache folder as given (the read-only one where there is an overlay)."""
        return self.base or self.root

    def path(self, stage: str, key: str, ext: str) -> Path:
        """Where the entry is read from (the overlay's copy first) and, without an overlay, written."""
        p = self.root / stage / key[:2] / f"{key}.{ext}"
        if self.base is not None and not p.exists():
            q = self.base / stage / key[:2] / f"{key}.{ext}"
            if q.exists():
                return q
        return p

    def _write_path(self, stage: str, key: str, ext: str) -> Path:
        return self.root / stage / key[:2] / f"{key}.{ext}"

    # -------------------------------------------------------------------- writing
    def put_json(self, stage: str, key: str, doc: dict[str, Any]) -> Path:
        p = self._write_path(stage, key, "json")
        body = _canonical(doc)
        # the digest is of the document as it reads back (floats and strings round-tripped by json)
        body = json.loads(json.dumps(body, default=str, allow_nan=True))
        body[_DIGEST_FIELD] = json_payload_digest(body)
        atomic_write_text(p, json.dumps(body, indent=1, default=str, allow_nan=True))
        return p

    def put_arrays(self, stage: str, key: str, **arrays: np.ndarray) -> Path:
        p = self._write_path(stage, key, "npz")
        buf = io.BytesIO()
        arrays = {k: np.asarray(v) for k, v in arrays.items()}
        np.savez(buf, **arrays, **{_DIGEST_ARRAY: np.frombuffer(arrays_digest(arrays).encode(), np.uint8)})
        atomic_write_bytes(p, buf.getvalue())
        return p

    # -------------------------------------------------------------------- reading
    def get_json(self, stage: str, key: str) -> dict[str, Any] | None:
        """The stored document (its digest field removed), or None when absent or untrustworthy."""
        return self._get(self.path(stage, key, "json"), read_json_entry)

    def get_arrays(self, stage: str, key: str) -> dict[str, np.ndarray] | None:
        """The stored arrays, or None when absent or untrustworthy."""
        return self._get(self.path(stage, key, "npz"), read_arrays_entry)

    def _get(self, p: Path, read):
        if not p.exists():
            return None
        try:
            return read(p)
        except CacheEntryError as e:
            self.quarantine(p, str(e))
            return None

    def quarantine(self, p: Path, why: str) -> Path | None:
        """Move a bad entry aside to ``<root>/quarantine/`` (kept for inspection) and say so once."""
        src = self.base if self.base is not None and p.is_relative_to(self.base) else self.root
        rel = p.relative_to(src) if p.is_relative_to(src) else Path(p.name)
        dest = self.root / "quarantine" / rel.parent / f"{rel.name}.{os.getpid()}"
        try:
            dest.parent.mkdir(parents=True, exist_ok=True)
            os.replace(p, dest)
        except FileNotFoundError:  # another run moved it first
            return None
        except OSError as e:  # a read-only cache: the bad entry stays, never trusted, and is recomputed
            log.warning("cache entry %s failed its check (%s); it cannot be moved aside (%s), so it is ignored "
                        "and recomputed", p, why, e.strerror or e)
            return None
        log.warning("cache entry %s failed its check (%s); moved to %s and recomputed", p, why,
                    dest.relative_to(self.root))
        return dest

    @contextlib.contextmanager
    def lock(self, stage: str, key: str) -> Iterator[None]:
        """Hold an exclusive lock on one entry across processes (``fcntl.flock``), so two runs that
        share this cache compute it once: the second finds the entry when it gets the lock."""
        p = self.root / "locks" / stage / f"{key}.lock"
        p.parent.mkdir(parents=True, exist_ok=True)
        fd = os.open(p, os.O_RDWR | os.O_CREAT, 0o666)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX)
            yield
        finally:
            fcntl.flock(fd, fcntl.LOCK_UN)
            os.close(fd)

    @contextlib.contextmanager
    def lease(self) -> Iterator["Lease"]:
        """A live run's claim on entries, held (``flock``) for the run's whole life: ``cache-gc`` never
        removes an entry a live lease names, and removes nothing while a live run is still planning
        (its keys not yet written). A killed run's lease is released by the kernel."""
        import secrets

        folder = self.root / "leases"
        folder.mkdir(parents=True, exist_ok=True)
        stem = folder / f"{os.getpid()}-{secrets.token_hex(4)}"
        fd = os.open(f"{stem}.lock", os.O_RDWR | os.O_CREAT, 0o666)
        fcntl.flock(fd, fcntl.LOCK_EX)
        try:
            yield Lease(Path(f"{stem}.keys.json"))
        finally:
            for suffix in (".keys.json", ".lock"):
                Path(f"{stem}{suffix}").unlink(missing_ok=True)
            fcntl.flock(fd, fcntl.LOCK_UN)
            os.close(fd)

    def live_leases(self) -> tuple[set[str], int]:
        """The keys every live run's lease names, and how many live runs are still planning (no keys
        yet); a dead run's lease files are removed."""
        keys: set[str] = set()
        planning = 0
        folder = self.root / "leases"
        for lock in sorted(folder.glob("*.lock")) if folder.exists() else []:
            try:
                fd = os.open(lock, os.O_RDWR)
            except FileNotFoundError:
                continue  # its run just finished
            try:
                try:
                    fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                except BlockingIOError:  # held: a live run
                    kf = lock.with_name(lock.name[: -len(".lock")] + ".keys.json")
                    try:
                        keys.update(json.loads(kf.read_text()))
                    except (FileNotFoundError, ValueError):
                        planning += 1
                    continue
                lock.with_name(lock.name[: -len(".lock")] + ".keys.json").unlink(missing_ok=True)
                lock.unlink(missing_ok=True)  # dead: nobody holds it
                fcntl.flock(fd, fcntl.LOCK_UN)
            finally:
                os.close(fd)
        return keys, planning

    def entries(self) -> Iterator[Path]:
        """Every stored entry file (``.json`` and ``.npz`` under a stage), outside quarantine and locks,
        of the cache as given (``base`` where there is an overlay)."""
        root = self.source
        for stage in sorted(root.iterdir()) if root.exists() else []:
            if not stage.is_dir() or stage.name in ("quarantine", "locks", "digests", "datasets"):
                continue
            for f in sorted(stage.rglob("*")):
                if f.is_file() and f.suffix in (".json", ".npz") and not f.name.startswith("."):
                    yield f


class CacheBusy(Exception):
    """cache-gc cannot tell yet which entries a live run will use."""


class Lease:
    """What :meth:`Cache.lease` yields: :meth:`claim` the keys a run uses once it has planned them."""

    def __init__(self, keys_file: Path) -> None:
        self.keys_file = keys_file

    def claim(self, keys: set[str]) -> None:
        atomic_write_text(self.keys_file, json.dumps(sorted(k for k in keys if k and k != "-")))


def read_json_entry(p: Path) -> dict[str, Any]:
    """Parse and verify a JSON entry; raises :class:`CacheEntryError` saying why it is bad."""
    try:
        doc = json.loads(p.read_text())
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise CacheEntryError(f"not valid JSON: {e}" if p.stat().st_size else "empty") from None
    if not isinstance(doc, dict):
        raise CacheEntryError(f"expected a JSON object, found {type(doc).__name__}")
    want = doc.pop(_DIGEST_FIELD, None)
    if want is None:
        raise CacheEntryError("no payload digest")
    if json_payload_digest(doc) != want:
        raise CacheEntryError("payload digest mismatch (edited or damaged)")
    return doc


def read_arrays_entry(p: Path) -> dict[str, np.ndarray]:
    """Load and verify an ``.npz`` entry; raises :class:`CacheEntryError` saying why it is bad."""
    try:
        with np.load(p, allow_pickle=False) as z:
            arrays = {k: z[k] for k in z.files}
    except (zipfile.BadZipFile, EOFError, ValueError, OSError, KeyError) as e:
        if isinstance(e, OSError) and e.errno in (errno.ENOSPC, errno.EIO):
            raise
        raise CacheEntryError(f"unreadable arrays ({type(e).__name__}: {e})".strip()) from None
    want = arrays.pop(_DIGEST_ARRAY, None)
    if want is None:
        raise CacheEntryError("no payload digest")
    if arrays_digest(arrays) != bytes(want.astype(np.uint8)).decode(errors="replace"):
        raise CacheEntryError("payload digest mismatch (edited or damaged)")
    return arrays


def verify_entry(p: Path) -> str | None:
    """Why the entry file ``p`` is bad, or None when it verifies."""
    try:
        (read_json_entry if p.suffix == ".json" else read_arrays_entry)(p)
    except CacheEntryError as e:
        return str(e)
    return None


def reachable_keys(results_dirs: list[Path]) -> set[str]:
    """The cell and front-end keys that the runs under ``results_dirs`` (``<dir>/<run>/cells/*.json``) use."""
    keys: set[str] = set()
    for d in results_dirs:
        for rec in Path(d).glob("*/cells/*.json"):
            try:
                doc = json.loads(rec.read_text())
            except (OSError, ValueError):
                continue
            keys.update(k for k in (doc.get("key"), doc.get("frontend_key")) if k and k != "-")
    return keys


def collect_garbage(cache: Cache, results_dirs: list[Path], dry_run: bool = False) -> tuple[int, int, int]:
    """Remove the ``cells`` and ``frontend`` entries no run under ``results_dirs`` and no live run
    (its :meth:`Cache.lease`) uses; datasets, digests, locks and in-flight temporary files stay.
    Returns ``(entries kept, entries removed, bytes removed)``; :class:`CacheBusy` while a live run
    is still planning."""
    live, planning = cache.live_leases()
    if planning:
        raise CacheBusy(f"{planning} run(s) using {cache.root} are still planning (their entries are not yet "
                           "named); nothing removed: rerun cache-gc when they have started computing")
    keep = reachable_keys(results_dirs) | live
    kept = removed = size = 0
    for stage in ("cells", "frontend"):
        for f in sorted((cache.root / stage).rglob("*")) if (cache.root / stage).exists() else []:
            if f.name.startswith("."):  # an in-flight temporary file of a live write
                continue
            try:
                if not f.is_file():
                    continue
                if f.name.split(".")[0] in keep:
                    kept += 1
                    continue
                n = f.stat().st_size
                if not dry_run:
                    f.unlink()
            except FileNotFoundError:  # moved or replaced meanwhile
                continue
            removed += 1
            size += n
    return kept, removed, size
