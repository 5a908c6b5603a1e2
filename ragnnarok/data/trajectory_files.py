"""Trajectory files as evo reads them: TUM, EuRoC CSV and KITTI poses (with a times file).

:func:`read` returns a :class:`Trajectory3D`: stamps (s), positions ``p_world_body`` (m) and
orientations ``q_world_body`` as ``(w, x, y, z)`` quaternions (evo's order), row for row as in the
file, duplicate stamps kept (evo keeps them; :func:`frames` says what a sequence of frames does
with them). The formats:

- ``tum``: ``t x y z qx qy qz qw`` per line, ``#`` comments;
- ``euroc``: ``timestamp_ns, p_x, p_y, p_z, q_w, q_x, q_y, q_z, ...`` CSV (the ground-truth file of
  the EuRoC MAV dataset, further columns ignored);
- ``kitti``: 12 numbers per line, the row-major 3 x 4 pose ``[R | p]``; no stamps: they come from a
  times file (one stamp per line, ``<stem>_times.txt`` or ``times.txt`` beside the poses) or, where
  none is given, from the frames the rows are matched to.

Each reader refuses what evo would refuse or silently misread (wrong column counts, NaN or
infinite values, zero quaternions) in one line naming the file and the row.
"""

from __future__ import annotations

import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from ragnnarok.data.errors import DataError
from ragnnarok.geometry import quaternion_to_yaw

FORMATS = ("tum", "euroc", "kitti")


@dataclass(frozen=True)
class Trajectory3D:
    """``t`` (N,) s; ``xyz`` (N, 3) m; ``quat_wxyz`` (N, 4), unit: ``T_world_body`` per row.
    ``se3`` (N, 4, 4): the file's own matrices where it holds matrices (KITTI), as read: evo uses
    them unchanged (not re-orthonormalised), and so does :mod:`localizers.core.evo_scores`."""

    t: NDArray[np.float64]
    xyz: NDArray[np.float64]
    quat_wxyz: NDArray[np.float64]
    se3: NDArray[np.float64] | None = None

    def rows(self) -> list[list[float]]:
        """``[t, x, y, z, qw, qx, qy, qz]`` per row, followed by the 12 numbers of the 3 x 4 matrix
        where there is one (:meth:`from_rows` reads them back)."""
        a = np.column_stack([self.t, self.xyz, self.quat_wxyz])
        if self.se3 is not None:
            a = np.column_stack([a, self.se3[:, :3, :].reshape(len(a), 12)])
        return a.tolist()

    @classmethod
    def from_rows(cls, rows: list[list[float]]) -> "Trajectory3D":
        a = np.asarray(rows, float)
        se3 = None
        if a.shape[1] == 20:
            se3 = np.tile(np.eye(4), (len(a), 1, 1))
            se3[:, :3, :] = a[:, 8:20].reshape(-1, 3, 4)
        return cls(a[:, 0], a[:, 1:4], a[:, 4:8], se3)

    def __len__(self) -> int:
        return len(self.t)

    def yaw(self) -> NDArray[np.float64]:
        """Heading about the world z axis (rad) of each row."""
        return quaternion_to_yaw(*self.quat_wxyz.T)

    def planar(self) -> NDArray[np.float64]:
        """``(N, 3)`` x, y, yaw: the part a planar ``T_world_base`` keeps."""
        return np.column_stack([self.xyz[:, :2], self.yaw()])

    @classmethod
    def from_planar(cls, t: NDArray[np.floating], poses: NDArray[np.floating]) -> "Trajectory3D":
        """A planar trajectory (x, y, yaw) at z = 0, turned about z only."""
        p = np.asarray(poses, float)
        h = 0.5 * p[:, 2]
        return cls(np.asarray(t, float), np.column_stack([p[:, :2], np.zeros(len(p))]),
                   np.column_stack([np.cos(h), np.zeros(len(p)), np.zeros(len(p)), np.sin(h)]))


def times_file_for(path: str | Path) -> Path | None:
    """The KITTI times file beside ``path``: ``<stem>_times.txt``, else ``times.txt``, else None."""
    p = Path(path)
    for cand in (p.with_name(f"{p.stem}_times.txt"), p.with_name("times.txt")):
        if cand.is_file():
            return cand
    return None


def _table(src: Path, data: bytes | None, delimiter: str | None) -> NDArray[np.float64]:
    try:
        a = np.loadtxt(io.BytesIO(data) if data is not None else src, delimiter=delimiter, comments="#", ndmin=2)
    except (OSError, ValueError) as exc:
        raise DataError(f"unreadable trajectory ({exc})", source=src) from exc
    if not len(a):
        raise DataError("no poses in the file", source=src)
    bad = ~np.isfinite(a).all(axis=1)
    if bad.any():
        raise DataError(f"row {int(np.argmax(bad)) + 1} holds NaN or infinite values", source=src)
    return a


def _rotation_to_quat_wxyz(R: NDArray[np.float64]) -> NDArray[np.float64]:
    """(N, 3, 3) rotation matrices to (N, 4) unit quaternions (w, x, y, z), w >= 0."""
    from scipy.spatial.transform import Rotation

    q = Rotation.from_matrix(R).as_quat()  # x, y, z, w
    q = np.column_stack([q[:, 3], q[:, :3]])
    return q * np.where(q[:, :1] < 0, -1.0, 1.0)


def read(path: str | Path, fmt: str, times: str | Path | NDArray[np.floating] | None = None,
         data: bytes | None = None) -> Trajectory3D:
    """The trajectory in ``path`` (or its bytes ``data``, already read) in format ``fmt``.
    KITTI: ``times`` (a times file or an array of stamps); without it, the times file beside the
    poses; without one either, a :class:`DataError`."""
    src = Path(path)
    if fmt not in FORMATS:
        raise DataError(f"unknown trajectory format {fmt!r}; formats: {', '.join(FORMATS)}", source=src)
    if fmt == "tum":
        a = _table(src, data, None)
        if a.shape[1] != 8:
            raise DataError(f"TUM rows need 8 columns (t x y z qx qy qz qw), found {a.shape[1]}", source=src)
        t, xyz, q = a[:, 0], a[:, 1:4], a[:, [7, 4, 5, 6]]
    elif fmt == "euroc":
        a = _table(src, data, ",")
        if a.shape[1] < 8:
            raise DataError(f"EuRoC rows need at least 8 columns, found {a.shape[1]}", source=src)
        t, xyz, q = a[:, 0] * 1e-9, a[:, 1:4], a[:, 4:8]
    else:
        a = _table(src, data, None)
        if a.shape[1] != 12:
            raise DataError(f"KITTI rows need 12 numbers (a 3 x 4 pose), found {a.shape[1]}", source=src)
        if times is None:
            times = times_file_for(src)
            if times is None:
                raise DataError("KITTI poses carry no stamps: give a times file (<stem>_times.txt or times.txt "
                                "beside it)", source=src)
        if isinstance(times, (str, Path)):
            tp = Path(times)
            t = _table(tp, None, None)
            if t.shape[1] != 1:
                raise DataError(f"a times file holds one stamp per line, found {t.shape[1]} columns", source=tp)
            t = t[:, 0]
        else:
            t = np.asarray(times, float)
        if len(t) != len(a):
            raise DataError(f"{len(a)} KITTI poses against {len(t)} stamps", source=src)
        m = a.reshape(-1, 3, 4)
        xyz, q = m[:, :, 3], _rotation_to_quat_wxyz(m[:, :, :3])
        se3 = np.tile(np.eye(4), (len(m), 1, 1))
        se3[:, :3, :] = m
    norm = np.linalg.norm(q, axis=1)
    bad = norm < 1e-6
    if bad.any():
        raise DataError(f"row {int(np.argmax(bad)) + 1} has a zero quaternion", source=src)
    return Trajectory3D(np.asarray(t, float), np.asarray(xyz, float), q / norm[:, None],
                        se3 if fmt == "kitti" else None)


def frames(traj: Trajectory3D, source: str | Path) -> tuple[Trajectory3D, int]:
    """The rows as frames of a sequence: of each run of equal stamps the last row only, the row
    evo's nearest-stamp search takes (a sequence's frames have strictly increasing stamps). Returns the frames
    and how many rows were dropped; rows out of order are a :class:`DataError` naming the row."""
    t = traj.t
    back = np.flatnonzero(np.diff(t) < 0)
    if len(back):
        i = int(back[0]) + 1
        raise DataError(f"stamps go back at row {i + 1} ({t[i - 1]:.6f} then {t[i]:.6f})", source=source)
    keep = np.r_[np.diff(t) > 0, True]
    return (Trajectory3D(t[keep], traj.xyz[keep], traj.quat_wxyz[keep], None if traj.se3 is None else traj.se3[keep]),
            int((~keep).sum()))
