"""Dataset-reader registration: a matrix's ``kind:`` names a reader; ``load_any`` detects one.

A reader turns a recording (a file or a folder) into a :class:`~ragnnarok.data.Sequence`. Inside
the repository (``ragnnarok/data/loaders.py``)::

    @register_reader("carmen", detect=lambda p: p.name.endswith((".log", ".log.gz")))
    def read_carmen(path: Path, options: ReadOptions) -> Sequence: ...

From another package, declare in its ``pyproject.toml``::

    [project.entry-points."ragnnarok.datasets"]
    my_format = "my_pkg.reader:read_my_format"

where ``read_my_format(path, options)`` is decorated with :func:`reader` (its file detection,
whether it can repair) or is a :class:`ReaderSpec`. A matrix then takes ``kind: my_format`` with a
``path``; the runner converts the recording once into native sequences in the cache (keyed by the
source's bytes and the reader's code), and ``ragnnarok info``/``convert``/``plot`` open it by
detection. Every spec is checked when it is registered or discovered.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any, Callable

from ragnnarok.plugins import Discovery, require


@dataclass(frozen=True)
class ReadOptions:
    """``calibration``: an extrinsics file (ROS bags); ``repair``: drop bad frames instead of failing
    (None: the reader's default); ``topics``: a topic mapping (ROS bags)."""

    calibration: str | Path | None = None
    repair: bool | None = None
    topics: Any = None


@dataclass(frozen=True)
class ReaderSpec:
    """A registered reader: ``read(path, options) -> Sequence``. ``detect(path)``: whether a path is
    this reader's (for opening without a kind); ``sources(path)``: the recordings a path holds (a
    folder of trials; default: the path itself); ``no_repair``: why ``repair`` is refused (None: the
    reader can drop bad frames); ``options``: which :class:`ReadOptions` it uses; ``companions(path)``:
    other files the reader also reads for ``path`` (a KITTI times file), whose bytes key the
    converted dataset too."""

    name: str
    read: Callable[[Path, ReadOptions], Any]
    detect: Callable[[Path], bool] | None = None
    sources: Callable[[Path], list[Path]] | None = None
    no_repair: str | None = None
    options: tuple[str, ...] = ("repair",)
    description: str = ""
    source: str = "builtin"
    companions: Callable[[Path], list[Path]] | None = None

    def check(self) -> "ReaderSpec":
        where = f"dataset reader {self.name!r} ({self.source})"
        require(bool(re.match(r"^[a-z][a-z0-9_]*$", self.name)), f"{where}: a name is lower-case letters, digits and '_'")
        require(self.name not in ("preset", "simulate"), f"{where}: {self.name!r} is a simulated dataset kind")
        require(callable(self.read), f"{where}: read is not callable")
        require(self.companions is None or callable(self.companions), f"{where}: companions is not callable")
        require(self.detect is None or callable(self.detect), f"{where}: detect is not callable")
        require(set(self.options) <= {"calibration", "repair", "topics"},
                f"{where}: options must be among calibration, repair, topics, got {self.options}")
        return self

    def recordings(self, path: Path) -> list[Path]:
        return list(self.sources(path)) if self.sources is not None else [path]


_REGISTRY: dict[str, ReaderSpec] = {}


def register_reader(name: str, detect: Callable[[Path], bool] | None = None,
                    sources: Callable[[Path], list[Path]] | None = None, no_repair: str | None = None,
                    options: tuple[str, ...] = ("repair",), description: str = "",
                    companions: Callable[[Path], list[Path]] | None = None):
    """Decorator: register ``read(path, options)`` as the reader ``name`` (see the module docstring)."""

    def deco(fn):
        spec = ReaderSpec(name, fn, detect, sources, no_repair, options,
                          description or (fn.__doc__ or "").strip().split("\n")[0], companions=companions).check()
        known = _REGISTRY.get(name)
        if known is not None and known.read is not fn:
            raise ValueError(f"dataset reader {name!r} is registered twice ({known.read.__module__}, {fn.__module__})")
        _REGISTRY[name] = spec
        return fn

    return deco


def reader(detect: Callable[[Path], bool] | None = None, no_repair: str | None = None,
           options: tuple[str, ...] = ("repair",), description: str = ""):
    """Decorator for a plugin's ``read(path, options)``: its detection and needs; the entry point's
    name is the reader's name (the matrix's ``kind``)."""

    def deco(fn):
        fn.reader_info = {"detect": detect, "no_repair": no_repair, "options": tuple(options),
                          "description": description}
        return fn

    return deco


def _load_builtins() -> None:
    import ragnnarok.data.loaders  # noqa: F401  (registers native, cpsl, rosbag, carmen)


def _from_object(ep: metadata.EntryPoint, obj: Any, source: str) -> ReaderSpec:
    require(callable(obj) and hasattr(obj, "reader_info"),
            f"dataset entry point {ep.name!r} ({ep.value}) must name a ReaderSpec or a function decorated with "
            "ragnnarok.data.readers.reader(...)")
    i = obj.reader_info
    return ReaderSpec(ep.name, obj, i["detect"], None, i["no_repair"], i["options"],
                      i["description"] or (obj.__doc__ or "").strip().split("\n")[0], source)


DISCOVERY = Discovery("dataset reader", "ragnnarok.datasets", _REGISTRY, _load_builtins, _from_object, ReaderSpec)


def available_readers() -> dict[str, ReaderSpec]:
    """Every registered reader (built-in and from installed packages), in registration order."""
    DISCOVERY.ensure_loaded()
    return dict(_REGISTRY)


def get_reader(name: str) -> ReaderSpec:
    return DISCOVERY.get(str(name))


def detect_reader(path: Path) -> ReaderSpec | None:
    """The first registered reader whose ``detect`` accepts ``path`` (built-ins first), or None."""
    for spec in available_readers().values():
        if spec.detect is not None and spec.detect(path):
            return spec
    return None


__all__ = ["ReadOptions", "ReaderSpec", "register_reader", "reader", "available_readers", "get_reader",
           "detect_reader"]
