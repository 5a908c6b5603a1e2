"""TUM trajectory files (evo-compatible): ``t x y z qx qy qz qw`` with z = 0 and a yaw quaternion."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ragnnarok.data.atomic import atomic_write_text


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
    """``(t, poses (N, 3))`` from a TUM file (planar part; yaw from the quaternion), read by
    :func:`ragnnarok.data.trajectory_files.read`."""
    from ragnnarok.data.trajectory_files import read

    traj = read(path, "tum")
    return traj.t, traj.planar()
