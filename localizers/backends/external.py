"""Bring your own trajectories: a back end that reads another system's output from files.

``external`` reads one trajectory file per sequence, in the TUM (``t x y z qx qy qz qw``), KITTI
(12 numbers per line: a 3 x 4 pose matrix, one line per frame, or with a ``times`` file) or EuRoC
(``timestamp_ns, p_x, p_y, p_z, q_w, q_x, q_y, q_z, ...`` CSV) format, as evo reads them. Its
planar part is matched to the sequence's frames: each frame takes the estimate interpolated at its
timestamp where an estimate lies within ``time_tolerance_s``; a frame without one is *lost* (it
keeps the last pose). ``align: start`` moves the estimate rigidly so that its pose at the first
matched frame is the sequence's start pose, as every built-in back end starts; ``none`` takes the
file's frame as the world frame. The result is then scored like any back end's: ATE, RTE, evo's RPE,
the relative-relations error and the report's tables.
"""

from __future__ import annotations

import string
from pathlib import Path
from typing import Literal

import numpy as np
from numpy.typing import NDArray
from pydantic import Field, field_validator

from localizers.backends.base import BackEndConfig, BackEndInputs, BackEndResult
from ragnnarok.config import PathStr
from ragnnarok.data.errors import DataError, MissingInput
from ragnnarok.geometry import quaternion_to_yaw


PLACEHOLDERS = ("sequence", "dataset")


class ExternalConfig(BackEndConfig):
    """``folder``: where the files are; ``pattern``: a file's name from the sequence's
    (``{sequence}``) and its matrix dataset's (``{dataset}``: one sequence scored under several
    datasets, such as seeds of a drift, reads one file each); ``name``: the system's name in the
    tables (``external[<name>]``). A file must resolve (symlinks, ``..``) inside ``folder``
    unless ``allow_outside``: a pattern or link cannot bring another file into the results."""

    folder: PathStr = "trajectories"
    pattern: str = "{sequence}.txt"
    format: Literal["tum", "kitti", "euroc"] = "tum"
    name: str = Field("external", pattern=r"^[A-Za-z0-9._-]+$")
    time_tolerance_s: float = Field(0.05, gt=0, le=10.0)
    align: Literal["start", "none"] = "start"
    allow_outside: bool = False

    @field_validator("pattern")
    @classmethod
    def _known_placeholders(cls, v: str) -> str:
        fields = [(f, spec, conv) for _, f, spec, conv in string.Formatter().parse(v) if f is not None]
        shaped = [f"{{{f}{'!' + conv if conv else ''}{':' + spec if spec else ''}}}" for f, spec, conv in fields
                  if spec or conv]
        if shaped:  # `{sequence:>5000}` would make a 5,000-character file name during planning
            raise ValueError(f"placeholder(s) {', '.join(shaped)} in {v!r} carry a format spec or conversion; "
                             f"a pattern uses plain {', '.join('{' + p + '}' for p in PLACEHOLDERS)}")
        names = {f for f, _, _ in fields}
        unknown = sorted(names - set(PLACEHOLDERS))
        if unknown:
            raise ValueError(f"unknown placeholder(s) {{{', '.join(unknown)}}} in {v!r}; "
                             f"a pattern may use {', '.join('{' + p + '}' for p in PLACEHOLDERS)}")
        return v

    def path_for(self, dataset: str, sequence: str) -> Path:
        """The trajectory file of ``sequence`` of the matrix dataset ``dataset``; a
        :class:`DataError` where it resolves outside ``folder`` (and ``allow_outside`` is off)."""
        p = Path(self.folder) / self.pattern.format(sequence=sequence, dataset=dataset)
        if not self.allow_outside:
            root, real = Path(self.folder).resolve(), p.resolve()
            if not real.is_relative_to(root):
                raise DataError(f"resolves to {real}, outside the external back end's folder {root} "
                                "(set allow_outside: true to read it)", source=p)
        return p


def input_files(cfg: ExternalConfig, dataset: str, sequence: str) -> list[Path]:
    """The one file a cell reads (its content keys the cell: a rewritten file is scored again)."""
    return [cfg.path_for(dataset, sequence)]


def read_trajectory(path: str | Path, fmt: str, n_frames: int | None = None,
                    t_frames: NDArray[np.floating] | None = None, data: bytes | None = None
                    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``(t, poses (N, 3))``: the planar part (x, y, yaw) of a trajectory file (or of its bytes
    ``data``, already read). KITTI has no times: its rows are the frames in order (``n_frames`` of
    them, timed by ``t_frames``)."""
    import io

    path = Path(path)
    try:
        src = io.BytesIO(data) if data is not None else path
        if fmt == "euroc":
            a = np.loadtxt(src, delimiter=",", comments="#", ndmin=2)
        else:
            a = np.loadtxt(src, comments="#", ndmin=2)
    except (OSError, ValueError) as exc:
        raise DataError(f"unreadable {fmt} trajectory ({exc})", source=path) from exc
    if fmt == "tum":
        if a.shape[1] != 8:
            raise DataError(f"TUM rows need 8 columns, found {a.shape[1]}", source=path)
        t, xy, yaw = a[:, 0], a[:, 1:3], quaternion_to_yaw(a[:, 7], a[:, 4], a[:, 5], a[:, 6])
    elif fmt == "euroc":
        if a.shape[1] < 8:
            raise DataError(f"EuRoC rows need at least 8 columns, found {a.shape[1]}", source=path)
        t, xy, yaw = a[:, 0] * 1e-9, a[:, 1:3], quaternion_to_yaw(a[:, 4], a[:, 5], a[:, 6], a[:, 7])
    else:
        if a.shape[1] != 12:
            raise DataError(f"KITTI rows need 12 numbers (a 3 x 4 pose), found {a.shape[1]}", source=path)
        if t_frames is None or len(a) != len(t_frames):
            raise DataError(f"KITTI poses carry no timestamps: {len(a)} rows for {n_frames} frames", source=path)
        t, xy, yaw = np.asarray(t_frames, float), a[:, [3, 7]], np.arctan2(a[:, 4], a[:, 0])
    order = np.argsort(t, kind="stable")
    return t[order], np.column_stack([xy, yaw])[order]


def match_to_frames(t_est: NDArray[np.floating], est: NDArray[np.floating], t: NDArray[np.floating],
                    tolerance_s: float) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Estimates at the frame times ``t``: interpolated (x, y linearly, yaw on the unwrapped angle)
    where the nearest estimate is within ``tolerance_s``; ``lost`` elsewhere (the last pose held)."""
    t_est, est, t = np.asarray(t_est, float), np.asarray(est, float), np.asarray(t, float)
    yaw = np.unwrap(est[:, 2])
    out = np.column_stack([np.interp(t, t_est, est[:, 0]), np.interp(t, t_est, est[:, 1]), np.interp(t, t_est, yaw)])
    j = np.clip(np.searchsorted(t_est, t), 1, len(t_est) - 1) if len(t_est) > 1 else np.zeros(len(t), int)
    near = np.minimum(np.abs(t - t_est[j - 1]), np.abs(t - t_est[np.minimum(j, len(t_est) - 1)]))
    ok = (near <= tolerance_s) & (t >= t_est[0] - tolerance_s) & (t <= t_est[-1] + tolerance_s)
    last = None
    for k in range(len(t)):  # a frame without an estimate keeps the last pose
        if ok[k]:
            last = out[k].copy()
        elif last is not None:
            out[k] = last
    first = int(np.argmax(ok)) if ok.any() else 0
    out[:first] = out[first]
    out[:, 2] = (out[:, 2] + np.pi) % (2 * np.pi) - np.pi
    return out, ~ok


class ExternalTrajectory:
    """Another system's trajectory from a file, scored like a built-in back end's."""

    name = "external"

    def __init__(self, cfg: ExternalConfig) -> None:
        self.cfg = cfg

    def run(self, inputs: BackEndInputs) -> BackEndResult:
        seq = inputs.seq
        p = self.cfg.path_for(inputs.dataset, seq.meta.name)
        if not p.exists():
            raise MissingInput(f"no {self.cfg.format} trajectory for {seq.meta.name} ({p} not found)")
        import hashlib

        t = np.asarray(seq.t, float)
        data = p.read_bytes()  # read once: the digest that keys the cell is the digest of these bytes
        used = [f"{p.name}:{hashlib.sha256(data).hexdigest()}"]
        t_est, est = read_trajectory(p, self.cfg.format, seq.n_frames, t, data=data)
        poses, lost = match_to_frames(t_est, est, t, self.cfg.time_tolerance_s)
        if lost.all():
            raise DataError(f"no estimate within {self.cfg.time_tolerance_s} s of any frame time "
                            f"({t_est[0]:.3f}-{t_est[-1]:.3f} s against {t[0]:.3f}-{t[-1]:.3f} s)", source=p)
        if self.cfg.align == "start":
            k = int(np.argmax(~lost))
            poses = _rebase(poses, poses[k], inputs.start_pose() if k == 0 else _start_at(inputs, k))
        return BackEndResult(f"external[{self.cfg.name}]", t, poses, lost,
                             metrics={"matched_share": float((~lost).mean())}, diagnostics={"input_files": used})


def _start_at(inputs: BackEndInputs, k: int) -> NDArray[np.float64]:
    if inputs.seq.pose_gt is None:
        return inputs.start_pose()
    return np.asarray(inputs.seq.pose_gt[k], float)


def _rebase(poses: NDArray[np.float64], frm: NDArray[np.float64], to: NDArray[np.float64]) -> NDArray[np.float64]:
    """``poses`` moved rigidly so that pose ``frm`` lands on ``to`` (SE(2))."""
    d = to[2] - frm[2]
    c, s = np.cos(d), np.sin(d)
    xy = poses[:, :2] - frm[:2]
    out = np.column_stack([to[0] + c * xy[:, 0] - s * xy[:, 1], to[1] + s * xy[:, 0] + c * xy[:, 1], poses[:, 2] + d])
    out[:, 2] = (out[:, 2] + np.pi) % (2 * np.pi) - np.pi
    return out
