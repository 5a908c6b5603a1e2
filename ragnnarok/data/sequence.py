"""Typed, array-backed data model for time-synchronised robot sensor frames.

A :class:`Sequence` is one trial. Per-frame quantities with a variable count per
frame (radar detections, lidar points, IMU samples, people) are :class:`Ragged`
arrays: one ``values`` array with all rows of all frames and ``offsets`` of
length ``n_frames + 1`` so that frame ``i`` owns ``values[offsets[i]:offsets[i+1]]``.
This layout is what the native store memory-maps, so random access to a frame is
a slice, not a file read.

Frames and units (see :mod:`ragnnarok`): timestamps in seconds; radar detections
``[x, y, z, v_radial, snr]`` in the radar's own frame (m, m, m, m/s, dB) with
``v_radial`` positive when the target recedes (TI convention); lidar points
``[x, y]`` in the base frame (m); wheel odometry ``[v, omega]`` in the base frame
(m/s, rad/s); IMU samples ``[t, wx, wy, wz, ax, ay, az]`` (s, rad/s, m/s^2) in the
base frame; ground truth ``T_world_base = (x, y, yaw)``; people
``[id, x, y, vx, vy]`` in the world frame.
"""

from __future__ import annotations

import dataclasses

import enum
import logging
from dataclasses import asdict, dataclass, field
from typing import Any, Iterator

import numpy as np
from numpy.typing import NDArray

from ragnnarok.data.errors import DataError
from ragnnarok.geometry import transform_points

log = logging.getLogger(__name__)



class DetectionLabel(enum.IntEnum):
    """Truth label of one radar detection (simulated data only; real data is UNKNOWN)."""

    UNKNOWN = -1
    VALID_STATIC = 0
    VALID_DYNAMIC = 1
    MULTIPATH = 2
    CLUTTER = 3


@dataclass(frozen=True)
class Ragged:
    """Rows of variable count per frame: frame ``i`` owns ``values[offsets[i]:offsets[i+1]]``."""

    values: NDArray[Any]
    offsets: NDArray[np.int64]

    @classmethod
    def from_list(cls, rows: list[NDArray[Any]], width: int | None = None,
                  dtype: Any = np.float32) -> "Ragged":
        """Concatenate per-frame arrays (each ``(n_i, width)`` or ``(n_i,)``)."""
        counts = np.array([len(r) for r in rows], dtype=np.int64)
        offsets = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        if width is None:
            nonempty = [r for r in rows if len(r)]
            shape_tail: tuple[int, ...] = nonempty[0].shape[1:] if nonempty else ()
        else:
            shape_tail = (width,) if width > 0 else ()
        if counts.sum():
            values = np.concatenate([np.asarray(r, dtype=dtype).reshape((-1,) + shape_tail) for r in rows])
        else:
            values = np.zeros((0,) + shape_tail, dtype=dtype)
        return cls(values.astype(dtype, copy=False), offsets)

    @property
    def n_frames(self) -> int:
        return len(self.offsets) - 1

    def __len__(self) -> int:
        return self.n_frames

    def __getitem__(self, i: int) -> NDArray[Any]:
        if i < 0:
            i += self.n_frames
        if not 0 <= i < self.n_frames:
            raise IndexError(f"frame {i} out of range for {self.n_frames} frames")
        return self.values[self.offsets[i]:self.offsets[i + 1]]

    def slice(self, start: int, stop: int) -> "Ragged":
        """Frames ``start`` to ``stop - 1`` as a new Ragged (offsets rebased to 0)."""
        a, b = int(self.offsets[start]), int(self.offsets[stop])
        return Ragged(self.values[a:b], (self.offsets[start:stop + 1] - a).astype(np.int64))

    def counts(self) -> NDArray[np.int64]:
        return np.diff(self.offsets)

    def frame_of_row(self, row: int) -> int:
        """Frame index that owns value row ``row``."""
        return int(np.searchsorted(self.offsets, row, side="right") - 1)


#: Column layout of stored propagation paths (one row per path, radar frame).
PATH_COLUMNS = ("range_m", "v_radial_mps", "aod_rad", "aoa_rad", "amp_re", "amp_im", "source", "bounces")


@dataclass(frozen=True)
class RadarStream:
    """All frames of one radar.

    ``detections``: Ragged ``(N, 5)`` ``[x, y, z, v_radial, snr_db]`` in this radar's frame.
    ``T_base_radar``: the radar's mounting pose in the base frame ``(x, y, yaw)``; ``z_m`` its height.
    ``labels``/``bounces``: per-detection truth (:class:`DetectionLabel`, multipath bounce count), simulation only.
    ``paths``: per-frame propagation paths with columns :data:`PATH_COLUMNS`, simulation only.
    ``t_capture``: per frame, when this radar's scan was measured (s, the sequence's clock; its
    hardware trigger time). A scan reaches the frame some tens of ms after it was measured, so
    ``t_capture <= t``; None where the source gives no separate radar time (then the scan is
    taken as measured at the frame time).
    """

    name: str
    T_base_radar: NDArray[np.float64]
    detections: Ragged
    labels: NDArray[np.int8] | None = None
    bounces: NDArray[np.int8] | None = None
    paths: Ragged | None = None
    z_m: float = 0.0
    t_capture: NDArray[np.float64] | None = None


@dataclass
class SequenceMeta:
    """Provenance of one trial."""

    name: str
    environment: str = "unknown"
    trial: int = 0
    seed: int | None = None
    source: str = "unknown"
    generator_version: str = ""  # the simulator's code identity (simulated data only)
    sensor_config: dict[str, Any] = field(default_factory=dict)
    extra: dict[str, Any] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> "SequenceMeta":
        known = {k: d[k] for k in cls.__dataclass_fields__ if k in d}
        return cls(**known)


@dataclass(frozen=True)
class RadarFrame:
    """One radar's detections of one frame (``points_radar``: ``(N, 5)`` in the radar frame)."""

    name: str
    T_base_radar: NDArray[np.float64]
    points_radar: NDArray[np.float32]
    labels: NDArray[np.int8] | None
    bounces: NDArray[np.int8] | None
    paths: NDArray[np.float32] | None
    t_capture: float | None = None  # when the scan was measured (None: at the frame time)

    def points_base(self) -> NDArray[np.float64]:
        """Detections ``(N, 5)`` with x, y rotated and translated into the base frame.

        The radial velocity and SNR are scalars and stay as measured.
        """
        return transform_points(self.T_base_radar, np.asarray(self.points_radar, dtype=float))


@dataclass(frozen=True)
class Frame:
    """One 20 Hz step of a sequence (a read-only view into the sequence arrays)."""

    index: int
    t: float
    pose_gt: NDArray[np.float64] | None  # T_world_base (x, y, yaw)
    odom: NDArray[np.float64] | None  # (v m/s, omega rad/s), base frame, measured
    odom_pose: NDArray[np.float64] | None  # T_odom_base from the robot's own odometry
    imu: NDArray[np.float64]  # (K, 7) samples in (t_prev, t]
    lidar_base: NDArray[np.float32]  # (M, 2)
    radars: dict[str, RadarFrame]
    people: NDArray[np.float32] | None  # (P, 5) world frame

    def radar_points_base(self) -> NDArray[np.float64]:
        """All radars' detections merged into the base frame, ``(N, 5)``."""
        parts = [r.points_base() for r in self.radars.values()]
        return np.concatenate(parts) if parts else np.zeros((0, 5))

    def radar_labels(self) -> NDArray[np.int8]:
        """Truth labels aligned with :meth:`radar_points_base` (UNKNOWN where absent)."""
        parts = [r.labels if r.labels is not None else np.full(len(r.points_radar), -1, np.int8)
                 for r in self.radars.values()]
        return np.concatenate(parts) if parts else np.zeros(0, np.int8)


@dataclass
class Sequence:
    """One trial: frames at (nominally) 20 Hz, stored as arrays over all frames."""

    meta: SequenceMeta
    t: NDArray[np.float64]
    odom: NDArray[np.float64] | None  # (F, 2) wheel (v, omega); None where the source has none
    imu: Ragged
    lidar: Ragged
    radars: dict[str, RadarStream]
    pose_gt: NDArray[np.float64] | None = None  # (F, 3) T_world_base
    people: Ragged | None = None
    odom_pose: NDArray[np.float64] | None = None  # (F, 3) T_odom_base, the robot's own odometry

    def __post_init__(self) -> None:
        validate(self, source=self.meta.name)

    @property
    def n_frames(self) -> int:
        return len(self.t)

    def __len__(self) -> int:
        return self.n_frames

    def frame(self, i: int) -> Frame:
        if i < 0:
            i += self.n_frames
        if not 0 <= i < self.n_frames:
            raise IndexError(f"{self.meta.name}: frame {i} out of range for {self.n_frames} frames")
        radars = {}
        for name, r in self.radars.items():
            s, e = r.detections.offsets[i], r.detections.offsets[i + 1]
            radars[name] = RadarFrame(
                name=name,
                T_base_radar=r.T_base_radar,
                points_radar=r.detections.values[s:e],
                labels=None if r.labels is None else r.labels[s:e],
                bounces=None if r.bounces is None else r.bounces[s:e],
                paths=None if r.paths is None else r.paths[i],
                t_capture=None if r.t_capture is None else float(r.t_capture[i]),
            )
        return Frame(
            index=i,
            t=float(self.t[i]),
            pose_gt=None if self.pose_gt is None else np.asarray(self.pose_gt[i], dtype=float),
            odom=None if self.odom is None else np.asarray(self.odom[i], dtype=float),
            odom_pose=None if self.odom_pose is None else np.asarray(self.odom_pose[i], dtype=float),
            imu=np.asarray(self.imu[i], dtype=float),
            lidar_base=self.lidar[i],
            radars=radars,
            people=None if self.people is None else self.people[i],
        )

    def __iter__(self) -> Iterator[Frame]:
        for i in range(self.n_frames):
            yield self.frame(i)

    def __getitem__(self, i: int) -> Frame:
        return self.frame(i)

    def frames(self, start: int, stop: int) -> "Sequence":
        """Frames ``start`` to ``stop - 1`` as a new sequence (same metadata; every stream sliced)."""
        stop = min(stop, self.n_frames)
        if not 0 <= start < stop:
            raise IndexError(f"{self.meta.name}: frames [{start}, {stop}) out of range for {self.n_frames} frames")

        def rows(a: NDArray[Any] | None) -> NDArray[Any] | None:
            return None if a is None else np.asarray(a[start:stop])

        radars = {}
        for name, r in self.radars.items():
            a, b = int(r.detections.offsets[start]), int(r.detections.offsets[stop])
            radars[name] = dataclasses.replace(
                r, detections=r.detections.slice(start, stop),
                labels=None if r.labels is None else np.asarray(r.labels[a:b]),
                bounces=None if r.bounces is None else np.asarray(r.bounces[a:b]),
                paths=None if r.paths is None else r.paths.slice(start, stop),
                t_capture=None if r.t_capture is None else np.asarray(r.t_capture[start:stop]))
        return Sequence(self.meta, np.asarray(self.t[start:stop]), rows(self.odom), self.imu.slice(start, stop),
                        self.lidar.slice(start, stop), radars, rows(self.pose_gt),
                        None if self.people is None else self.people.slice(start, stop), rows(self.odom_pose))

    def path_length_m(self) -> float:
        """Ground-truth distance travelled (m); 0 without ground truth."""
        if self.pose_gt is None or self.n_frames < 2:
            return 0.0
        return float(np.linalg.norm(np.diff(self.pose_gt[:, :2], axis=0), axis=1).sum())


def sequence_digest(seq: Sequence) -> str:
    """SHA-256 of every array of a sequence (name, dtype, shape and bytes, in a fixed order): two
    sequences with the same digest hold the same values to the last bit. Metadata is left out."""
    import hashlib

    h = hashlib.sha256()

    def add(name: str, a: NDArray[Any] | None) -> None:
        if a is not None:
            a = np.ascontiguousarray(a)
            h.update(f"{name}\0{a.dtype.str}\0{a.shape}\0".encode())
            h.update(a.tobytes())

    for name in ("t", "odom", "pose_gt", "odom_pose"):
        add(name, getattr(seq, name))
    for name in ("imu", "lidar", "people"):
        r = getattr(seq, name)
        if r is not None:
            add(f"{name}.values", r.values)
            add(f"{name}.offsets", r.offsets)
    for k in sorted(seq.radars):
        s = seq.radars[k]
        add(f"{k}.T_base_radar", s.T_base_radar)
        add(f"{k}.detections.values", s.detections.values)
        add(f"{k}.detections.offsets", s.detections.offsets)
        for name in ("labels", "bounces", "t_capture"):
            add(f"{k}.{name}", getattr(s, name))
        if s.paths is not None:
            add(f"{k}.paths.values", s.paths.values)
            add(f"{k}.paths.offsets", s.paths.offsets)
    return h.hexdigest()


# --------------------------------------------------------------------------- validation

def _check_finite(name: str, values: NDArray[Any], source: str, ragged: Ragged | None = None) -> None:
    arr = np.asarray(values)
    if arr.size == 0 or not np.issubdtype(arr.dtype, np.floating):
        return
    bad = ~np.isfinite(arr)
    if bad.any():
        row = int(np.argwhere(bad)[0][0])
        frame = ragged.frame_of_row(row) if ragged is not None else row
        raise DataError(f"non-finite value (NaN or inf) in row {row}", source=source, field=name, frame=frame)


def _check_ragged(name: str, r: Ragged, n_frames: int, width: int | None, source: str) -> None:
    off = np.asarray(r.offsets)
    if off.ndim != 1 or len(off) != n_frames + 1:
        raise DataError(f"offsets have length {len(off)}, expected n_frames + 1 = {n_frames + 1} "
                        "(mismatched frame counts)", source=source, field=name)
    if off[0] != 0 or off[-1] != len(r.values):
        raise DataError(f"offsets must start at 0 and end at {len(r.values)} (found {off[0]}..{off[-1]})",
                        source=source, field=name)
    d = np.diff(off)
    if (d < 0).any():
        raise DataError("offsets decrease", source=source, field=name, frame=int(np.argmax(d < 0)))
    if width is not None and (np.asarray(r.values).ndim != 2 or r.values.shape[1] != width):
        raise DataError(f"values have shape {r.values.shape}, expected (N, {width})", source=source, field=name)
    _check_finite(name, r.values, source, r)


def validate(seq: Sequence, source: str) -> None:
    """Check shapes, frame counts, finiteness and monotonic time; raise :class:`DataError`."""
    t = np.asarray(seq.t)
    n = len(t)
    if t.ndim != 1:
        raise DataError(f"timestamps must be 1-D, got shape {t.shape}", source=source, field="t")
    _check_finite("t", t, source)
    if n > 1:
        dt = np.diff(t)
        if (dt <= 0).any():
            i = int(np.argmax(dt <= 0)) + 1
            raise DataError(f"timestamps not strictly increasing ({t[i - 1]:.6f} then {t[i]:.6f})",
                            source=source, field="t", frame=i)
    for fname, arr, width in (("odom", seq.odom, 2), ("pose_gt", seq.pose_gt, 3), ("odom_pose", seq.odom_pose, 3)):
        if arr is None:
            continue
        if np.asarray(arr).shape != (n, width):
            raise DataError(f"shape {np.asarray(arr).shape}, expected ({n}, {width}) (mismatched frame counts)",
                            source=source, field=fname)
        _check_finite(fname, arr, source)
    _check_ragged("imu", seq.imu, n, 7, source)
    if len(seq.imu.values) > 1:
        dti = np.diff(np.asarray(seq.imu.values[:, 0], dtype=float))
        if (dti < 0).any():
            row = int(np.argmax(dti < 0)) + 1
            raise DataError("IMU timestamps decrease", source=source, field="imu",
                            frame=seq.imu.frame_of_row(row))
    _check_ragged("lidar", seq.lidar, n, 2, source)
    if seq.people is not None:
        _check_ragged("people", seq.people, n, 5, source)
    for name, r in seq.radars.items():
        fname = f"radar/{name}"
        _check_ragged(fname, r.detections, n, 5, source)
        if np.asarray(r.T_base_radar).shape != (3,):
            raise DataError("T_base_radar must be (x, y, yaw)", source=source, field=fname)
        for extra_name, arr in (("labels", r.labels), ("bounces", r.bounces)):
            if arr is not None and len(arr) != len(r.detections.values):
                raise DataError(f"{len(arr)} rows, expected {len(r.detections.values)}",
                                source=source, field=f"{fname}/{extra_name}")
        if r.paths is not None:
            _check_ragged(f"{fname}/paths", r.paths, n, len(PATH_COLUMNS), source)
        if r.t_capture is not None:
            tc = np.asarray(r.t_capture)
            if tc.shape != (n,):
                raise DataError(f"shape {tc.shape}, expected ({n},) (mismatched frame counts)", source=source,
                                field=f"{fname}/t_capture")
            _check_finite(f"{fname}/t_capture", tc, source)
            late = tc > t + 1e-6
            if late.any():
                i = int(np.argmax(late))
                raise DataError(f"measured at {tc[i]:.6f} s, after its frame's time {t[i]:.6f} s", source=source,
                                field=f"{fname}/t_capture", frame=i)
