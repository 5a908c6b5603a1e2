"""What a report reads beyond the tidy tables, kept in the run's folder: ``<run>/inputs/``.

The report stage draws its figures and per-frame tables from per-cell arrays (the cache's
``cells`` and ``frontend`` entries), the sequences' ground truth and lidar scans, the reference
maps and the model files' training records. During a run it reads them through a
:class:`RecordingInputs`, which serves each from its source and writes a copy into
``<run>/inputs/`` as it is served; ``ragnnarok report RUN_DIR`` reads them back through
:class:`FolderInputs`, so a report is rebuilt from its folder alone (no cache, dataset or maps
folder). Both speak the same four calls:

- ``get_arrays(stage, key)``: a cell's (or front end's) arrays, as :meth:`bench.cache.Cache.get_arrays`;
- ``sequence(ref)``: a :class:`SequenceView` (``t`` s, ``pose_gt`` ``T_world_base`` rows
  ``(x, y, yaw)``, ``n_frames``, ``lidar[i]`` points in the base frame, m);
- ``clouds(key)``: a :class:`CloudView` of a front end's output (``evaluated`` per frame, ``frame(i)``);
- ``maps_dir``: a folder with the reference maps (``<env>.yaml`` and its image, ``<env>.json``);
- ``training_record(path, name)``: the text of the file ``name`` beside a model file, or None.

Every copy is one of the cache's self-verifying entries (:class:`bench.cache.Cache` rooted at
``inputs/``: arrays as ``.npz``, the maps' files as bytes, the training records as JSON), so an
edited or truncated input fails with its file named and is never moved or served. Like ``cells/``,
``inputs/`` is outside the run's manifest: a committed copy of a large run may leave it out
(``.gitignore``), and then it is rebuilt by a rerun of its matrix.
"""

from __future__ import annotations

import hashlib
import shutil
import tempfile
import weakref
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from bench.cache import Cache

#: The folder of a run that holds what its report read.
FOLDER = "inputs"
#: The files of a reference map (``<env>.yaml``, its image, ``<env>.json``) a report reads.
MAP_FILES = (".yaml", ".pgm", ".png", ".json")


class MissingInput(FileNotFoundError):
    """An input the report needs is not in the run's ``inputs/`` (a run written before it, or an edit)."""


@dataclass
class SequenceView:
    """What a report reads of a sequence: timestamps ``t (N,)`` (s), ground truth ``pose_gt (N, 3)``
    ``T_world_base`` ``(x, y, yaw)`` (m, rad) and the lidar scans it asks for (``lidar[i]``: points
    in the base frame, m)."""

    name: str
    t: NDArray[np.float64]
    pose_gt: NDArray[np.float64]
    n_frames: int
    lidar: Any


@dataclass
class CloudView:
    """A front end's output on a sequence as a report reads it: ``evaluated (N,)`` (frames the front
    end ran on; None where it runs on every frame) and ``frame(i)`` (frame ``i``'s points, base frame, m)."""

    evaluated: NDArray | None
    _frame: Any = field(repr=False)

    def frame(self, i: int) -> NDArray[np.float32]:
        return self._frame(i)


def _digest(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def _record_key(path: str | Path, name: str) -> str:
    """A model file's training record, named by the file's last three path parts (the same in any
    checkout: ``ragnnarok/models/checkpoints/<model>/model.pt`` -> ``checkpoints/<model>/model.pt``)."""
    return "/".join(Path(path).parts[-3:]) + "::" + name


def read_beside(path: str | Path, name: str) -> str | None:
    """The text of the file ``name`` in the folder of ``path`` (a model file's training record), or None."""
    f = Path(path).parent / name
    return f.read_text() if f.exists() else None


class _Recorded:
    """A list of frames whose frames read are kept (``read``: index -> frame)."""

    def __init__(self, frames: Any) -> None:
        self._frames, self.read = frames, {}

    def __getitem__(self, i: int) -> NDArray:
        i = int(i)
        if i not in self.read:
            self.read[i] = np.asarray(self._frames[i])
        return self.read[i]

    def __len__(self) -> int:
        return len(self._frames)


class _Frames:
    """Frames stored by :func:`_packed` under ``name``, by their index in the sequence; one never
    stored raises :class:`MissingInput` naming ``what``."""

    def __init__(self, a: dict[str, NDArray], name: str, n_frames: int, what: str) -> None:
        self._at = {int(i): k for k, i in enumerate(a[f"{name}_index"])}
        self._values, self._offsets = a[f"{name}_values"], a[f"{name}_offsets"]
        self._n, self._what = n_frames, what

    def __getitem__(self, i: int) -> NDArray:
        if int(i) not in self._at:
            raise MissingInput(f"{self._what}: frame {i} is not in {FOLDER}/")
        k = self._at[int(i)]
        return self._values[self._offsets[k]:self._offsets[k + 1]]

    def __len__(self) -> int:
        return self._n


class _Store(Cache):
    """A cache rooted at ``inputs/`` whose entries are compressed, with fixed zip times so that the
    same arrays give the same bytes (the same self-verifying format: :func:`bench.cache.read_arrays_entry`
    reads either)."""

    def put_arrays(self, stage: str, key: str, **arrays: NDArray) -> Path:
        import io
        import zipfile

        from bench.cache import _DIGEST_ARRAY, arrays_digest
        from ragnnarok.data.atomic import atomic_write_bytes

        p = self._write_path(stage, key, "npz")
        arrays = {k: np.asarray(v) for k, v in arrays.items()}
        arrays[_DIGEST_ARRAY] = np.frombuffer(arrays_digest(arrays).encode(), np.uint8)
        buf = io.BytesIO()
        with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:  # fixed times: the same arrays, the same bytes
            for name, a in arrays.items():
                info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
                info.compress_type = zipfile.ZIP_DEFLATED
                with z.open(info, "w") as f:
                    np.lib.format.write_array(f, a, allow_pickle=False)
        atomic_write_bytes(p, buf.getvalue())
        return p

    def _get(self, p: Path, read):
        """An entry as stored, or None where absent; a bad one raises naming its file (a run's
        inputs are never quarantined: the folder stays as the run wrote it)."""
        from bench.cache import CacheEntryError

        if not p.exists():
            return None
        try:
            return read(p)
        except CacheEntryError as e:
            raise ValueError(f"{p}: {e}; a report is rebuilt only from files as the run wrote them") from None


class RecordingInputs:
    """Serves the report from the cache, the datasets, the maps folder and the model files, and
    keeps a copy of everything served in ``run_dir/inputs/`` (:meth:`close` writes the sequences,
    clouds and training records)."""

    def __init__(self, run_dir: str | Path, cache: Cache, maps_dir: str | Path, environments: list[str]) -> None:
        self.dir = Path(run_dir) / FOLDER
        self.cache, self.local = cache, _Store(self.dir)
        self._sequences: dict[str, tuple[Any, _Recorded]] = {}
        self._clouds: dict[str, tuple[dict[str, NDArray], set[int]]] = {}
        self._records: dict[str, str | None] = {}
        self.maps_dir = Path(maps_dir)
        for env in sorted(set(environments)):
            files = {f.name: np.frombuffer(f.read_bytes(), np.uint8) for f in sorted(self.maps_dir.glob(f"{env}.*"))
                     if f.is_file() and f.suffix in MAP_FILES}
            if files:
                self.local.put_arrays("maps", _digest(env), **{f"file{i}": b for i, b in enumerate(files.values())},
                                      names=np.array(list(files)))

    def get_arrays(self, stage: str, key: str) -> dict[str, NDArray] | None:
        a = self.cache.get_arrays(stage, key)
        if a is None:  # the report goes on without them; a rebuild must too
            self.local.put_json("absent", f"{stage}-{key}", {"stage": stage, "key": key})
        elif not self.local.path(stage, key, "npz").exists():
            self.local.put_arrays(stage, key, **a)
        return a

    def sequence(self, ref: Any) -> SequenceView:
        from ragnnarok.data import store

        if ref.name not in self._sequences:
            s = store.load(ref.path)
            self._sequences[ref.name] = (s, _Recorded(s.lidar))
        s, lidar = self._sequences[ref.name]
        return SequenceView(ref.name, np.asarray(s.t), np.asarray(s.pose_gt), int(s.n_frames), lidar)

    def clouds(self, key: str) -> CloudView:
        if key not in self._clouds:
            a = self.cache.get_arrays("frontend", key)
            if a is None:
                raise MissingInput(f"front-end output {key}: not in the cache")
            self._clouds[key] = (a, set())
        a, asked = self._clouds[key]

        def frame(i: int) -> NDArray:
            asked.add(int(i))
            return a["values"][a["offsets"][i]:a["offsets"][i + 1]]

        return CloudView(a.get("evaluated"), frame)

    def training_record(self, path: str | Path, name: str) -> str | None:
        text = read_beside(path, name)
        self._records[_record_key(path, name)] = text
        return text

    def close(self) -> None:
        """Write the sequences, clouds and training records served so far."""
        for name, (s, lidar) in self._sequences.items():
            self.local.put_arrays("sequences", _digest(name), name=np.array(name), t=np.asarray(s.t),
                                  pose_gt=np.asarray(s.pose_gt), n_frames=np.int64(s.n_frames),
                                  **_packed("lidar", lidar.read))
        for key, (a, asked) in self._clouds.items():
            ev = a.get("evaluated")
            packed = _packed("frame", {i: a["values"][a["offsets"][i]:a["offsets"][i + 1]] for i in asked})
            self.local.put_arrays("clouds", key, frame_index=packed.pop("frame_index"),
                                  has_evaluated=np.bool_(ev is not None),
                                  evaluated=np.asarray(ev if ev is not None else np.zeros(0, bool)), **packed)
        if self._records:
            self.local.put_json("records", "training", {"records": self._records})


def _packed(name: str, frames: dict[int, NDArray]) -> dict[str, NDArray]:
    """Frames by index as ``<name>_index`` (sorted), ``<name>_values`` (their rows stacked) and
    ``<name>_offsets`` (read back by :class:`_Frames`)."""
    idx = np.array(sorted(frames), np.int64)
    offsets = np.zeros(len(idx) + 1, np.int64)
    offsets[1:] = np.cumsum([len(frames[i]) for i in idx])
    values = np.concatenate([frames[i] for i in idx]) if len(idx) else np.zeros((0, 2), np.float32)
    return {f"{name}_index": idx, f"{name}_values": values, f"{name}_offsets": offsets}


class FolderInputs:
    """Serves the report from a finished run's ``inputs/`` alone; a missing input raises
    :class:`MissingInput` naming the run, the input and the file it looked for."""

    def __init__(self, run_dir: str | Path) -> None:
        self.run_dir = Path(run_dir)
        self.dir = self.run_dir / FOLDER
        if not self.dir.is_dir():
            raise MissingInput(f"{self.run_dir}: no {FOLDER}/ (a run written before runs kept what their report "
                               "reads: rerun its matrix; the cache makes that cheap)")
        self.local = _Store(self.dir)
        self.maps_dir = Path(tempfile.mkdtemp(prefix="ragnnarok-report-maps-"))  # the maps' files, written back
        self._cleanup = weakref.finalize(self, shutil.rmtree, self.maps_dir, True)  # also where a report fails
        for f in sorted((self.dir / "maps").rglob("*.npz")):
            a = self.local.get_arrays("maps", f.stem)
            for i, name in enumerate(a["names"]):
                (self.maps_dir / str(name)).write_bytes(a[f"file{i}"].tobytes())
        doc = self.local.get_json("records", "training")
        self._records = doc["records"] if doc else {}

    def _need(self, stage: str, key: str, what: str) -> dict[str, NDArray]:
        a = self.local.get_arrays(stage, key)
        if a is None:
            raise MissingInput(f"{self.run_dir}: {what} is not in {FOLDER}/ "
                               f"({self.local.path(stage, key, 'npz').relative_to(self.run_dir)})")
        return a

    def get_arrays(self, stage: str, key: str) -> dict[str, NDArray] | None:
        """The arrays the run's report read, or None where the cache had none for it then."""
        a = self.local.get_arrays(stage, key)
        if a is None and self.local.get_json("absent", f"{stage}-{key}") is None:
            self._need(stage, key, f"{stage} arrays {key}")
        return a

    def sequence(self, ref: Any) -> SequenceView:
        a = self._need("sequences", _digest(ref.name), f"sequence {ref.name}")
        n = int(a["n_frames"])
        return SequenceView(ref.name, a["t"], a["pose_gt"], n, _Frames(a, "lidar", n, f"{ref.name}: lidar"))

    def clouds(self, key: str) -> CloudView:
        a = self._need("clouds", key, f"front-end output {key}")
        frames = _Frames(a, "frame", len(a["frame_index"]), f"front-end output {key}")
        return CloudView(a["evaluated"] if bool(a["has_evaluated"]) else None, frames.__getitem__)

    def training_record(self, path: str | Path, name: str) -> str | None:
        k = _record_key(path, name)
        if k not in self._records:
            raise MissingInput(f"{self.run_dir}: the training record {name} beside {path} is not in {FOLDER}/")
        return self._records[k]

    def close(self) -> None:
        self._cleanup()
