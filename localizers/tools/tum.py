"""TUM trajectory files (evo-compatible): ``t x y z qx qy qz qw`` with z = 0 and a yaw quaternion."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.data.errors import DataError
from ragnnarok.geometry import quaternion_to_yaw


def write_tum(path: str | Path, t: NDArray[np.floating], poses: NDArray[np.floating]) -> Path:
    """Write ``(N, 3)`` planar poses as a TUM file (atomically)."""
    poses = np.asarray(poses, float)
    h = 0.5 * poses[:, 2]
    rows = np.column_stack([t, poses[:, 0], poses[:, 1], np.zeros(len(poses)), np.zeros(len(poses)),
                            np.zeros(len(poses)), np.sin(h), np.cos(h)])
    text = "\n".join(" ".join(f"{v:.9f}" for v in r) for r in rows) + "\n"
    atomic_write_text(path, text)
    return Path(path)


def read_tum(path: str | Path) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(t, poses (N, 3))`` from a TUM file (planar part; yaw from the quaternion)."""
    try:
        a = np.loadtxt(path, comments="#", ndmin=2)
    except (OSError, ValueError) as exc:
        raise DataError(f"unreadable TUM file ({exc})", source=path) from exc
    if a.shape[1] != 8:
        raise DataError(f"TUM rows need 8 columns, found {a.shape[1]}", source=path)
    return a[:, 0], np.column_stack([a[:, 1], a[:, 2], quaternion_to_yaw(a[:, 7], a[:, 4], a[:, 5], a[:, 6])])
