"""Open any supported sequence source by looking at what the path is."""

from __future__ import annotations

from pathlib import Path

from ragnnarok.data import carmen, cpsl, rosbag, store
from ragnnarok.data.errors import DataError
from ragnnarok.data.sequence import Sequence


def load_any(path: str | Path, calibration: str | Path | None = None, repair: bool = False) -> Sequence:
    """Native ``.rseq`` folder, authors' trial folder, CARMEN log (``.log``/``.gz``) or ROS bag."""
    p = Path(path)
    if not p.exists():
        raise DataError("path not found", source=p)
    if p.is_dir():
        if store.is_sequence_dir(p):
            return store.load(p)
        if (p / "radar_combined").is_dir():
            return cpsl.read(p, repair=repair)
        if (p / "metadata.yaml").exists():
            return rosbag.read(p, calibration=calibration)
        raise DataError("folder is neither a native sequence, a trial in the authors' layout nor a ROS 2 bag",
                        source=p)
    if p.suffix == ".bag":
        return rosbag.read(p, calibration=calibration)
    if p.name.endswith((".log", ".log.gz", ".clf", ".clf.gz")):
        return carmen.read(p, repair=True)
    raise DataError("unknown file type (expected .bag, .log or .log.gz)", source=p)
