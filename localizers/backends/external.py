"""Bring your own trajectories: a back end that reads another system's output from files.

``external`` reads one trajectory file per sequence, in the TUM (``t x y z qx qy qz qw``), KITTI
(12 numbers per line: a 3 x 4 pose matrix, with a times file or one row per frame) or EuRoC
(``timestamp_ns, p_x, p_y, p_z, q_w, q_x, q_y, q_z, ...`` CSV) format, as evo reads them
(:mod:`ragnnarok.data.trajectory_files`). Its result carries two views of the same file:

- **as evo scores it** (``evo_ape_*``, ``evo_rpe_*``: :mod:`localizers.core.evo_scores`): against
  the sequence's ground truth in 3D where the dataset is a trajectory file (``kind: tum``, ``euroc``,
  ``kitti``), else its planar ground truth; evo's nearest-stamp association within ``max_diff_s``,
  ``align`` and ``plane`` as evo's flags. These equal ``evo_ape`` / ``evo_rpe``'s numbers.
- **at the sequence's frames**, for the suite's own tables (ATE, RTE, the protocols): each frame takes
  the estimate of the nearest stamp within ``max_diff_s`` (``association: nearest``, evo's rule) or
  the estimate interpolated at its stamp (``interpolate``); a frame with none is *lost* (it keeps
  the last pose). ``align: start`` moves the estimate rigidly so that its pose at the first matched
  frame is the sequence's start pose, as every built-in back end starts; ``se2``/``se3``/``sim3``
  apply evo's Umeyama alignment of the associated poses to the whole estimate; ``none`` takes the
  file's frame as the world frame.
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
from ragnnarok.data import trajectory_files as tf
from ragnnarok.data.errors import DataError, MissingInput


PLACEHOLDERS = ("sequence", "dataset")


class ExternalConfig(BackEndConfig):
    """``folder``: where the files are; ``pattern``: a file's name from the sequence's
    (``{sequence}``) and its matrix dataset's (``{dataset}``: one sequence scored under several
    datasets, such as seeds of a drift, reads one file each); ``name``: the system's name in the
    tables (``external[<name>]``); ``association``, ``max_diff_s``, ``align``, ``plane``: see the
    module docstring (evo's defaults: nearest stamp within 0.01 s, 3D). A file must resolve (symlinks, ``..``) inside ``folder``
    unless ``allow_outside``: a pattern or link cannot bring another file into the results."""

    folder: PathStr = "trajectories"
    pattern: str = "{sequence}.txt"
    format: Literal["tum", "kitti", "euroc"] = "tum"
    name: str = Field("external", pattern=r"^[A-Za-z0-9._-]+$")
    association: Literal["nearest", "interpolate"] = "nearest"
    max_diff_s: float = Field(0.01, gt=0, le=10.0)
    align: Literal["none", "start", "se2", "se3", "sim3"] = "start"
    plane: Literal["3d", "xy"] = "3d"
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


def _read_3d(path: Path, fmt: str, t_frames: NDArray[np.floating] | None, data: bytes | None) -> tf.Trajectory3D:
    times = tf.times_file_for(path) if fmt == "kitti" else None
    if fmt == "kitti" and times is None and t_frames is not None:  # no times file: one row per frame
        times = np.asarray(t_frames, float)
    return tf.read(path, fmt, times=times, data=data)


def match_to_frames(t_est: NDArray[np.floating], est: NDArray[np.floating], t: NDArray[np.floating],
                    tolerance_s: float, association: str = "interpolate"
                    ) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Estimates at the frame times ``t`` (``t_est`` sorted): ``nearest``: the estimate of the
    nearest stamp within ``tolerance_s`` (evo's search: of equal stamps the last row, of two equally
    near stamps the earlier); ``interpolate``: x, y
    linearly and yaw on the unwrapped angle, where the nearest estimate is within ``tolerance_s``.
    ``lost`` elsewhere (the last pose held, the first matched one before it)."""
    t_est, est, t = np.asarray(t_est, float), np.asarray(est, float), np.asarray(t, float)
    n = len(t_est)
    j = np.searchsorted(t_est, t, side="right")
    lo, hi = np.clip(j - 1, 0, n - 1), np.clip(j, 0, n - 1)
    d_lo, d_hi = np.abs(t - t_est[lo]), np.abs(t_est[hi] - t)
    pick = np.where(d_hi < d_lo, hi, lo)
    ok = np.minimum(d_lo, d_hi) <= tolerance_s
    if association == "nearest":
        out = est[pick].copy()
    else:
        yaw = np.unwrap(est[:, 2])
        out = np.column_stack([np.interp(t, t_est, est[:, 0]), np.interp(t, t_est, est[:, 1]), np.interp(t, t_est, yaw)])
    if ok.any():  # a frame without an estimate keeps the last matched pose (the first one before it)
        last = np.maximum.accumulate(np.where(ok, np.arange(len(t)), -1))
        last = np.where(last < 0, int(np.argmax(ok)), last)
        out = out[last]
    out[:, 2] = (out[:, 2] + np.pi) % (2 * np.pi) - np.pi
    return out, ~ok


def _reference_3d(seq) -> tf.Trajectory3D | None:
    """The sequence's ground truth as evo sees it: every row of its trajectory file (a trajectory
    dataset), else its planar ground truth at z = 0; None without ground truth."""
    rows = seq.meta.extra.get("trajectory_3d")
    if rows:
        return tf.Trajectory3D.from_rows(rows)
    if seq.pose_gt is None:
        return None
    return tf.Trajectory3D.from_planar(seq.t, seq.pose_gt)


class ExternalTrajectory:
    """Another system's trajectory from a file, scored like a built-in back end's and as evo scores it."""

    name = "external"

    def __init__(self, cfg: ExternalConfig) -> None:
        self.cfg = cfg

    def run(self, inputs: BackEndInputs) -> BackEndResult:
        from localizers.core.evo_scores import apply_alignment, evo_scores

        seq, cfg = inputs.seq, self.cfg
        p = cfg.path_for(inputs.dataset, seq.meta.name)
        if not p.exists():
            raise MissingInput(f"no {cfg.format} trajectory for {seq.meta.name} ({p} not found)")
        import hashlib

        t = np.asarray(seq.t, float)
        data = p.read_bytes()  # read once: the digest that keys the cell is the digest of these bytes
        used = [f"{p.name}:{hashlib.sha256(data).hexdigest()}"]
        est3 = _read_3d(p, cfg.format, t, data)
        ref3 = _reference_3d(seq)
        umeyama = cfg.align in ("se2", "se3", "sim3")
        metrics: dict[str, float] = {}
        if ref3 is None and umeyama:
            raise MissingInput(f"align: {cfg.align} needs ground truth, and {seq.meta.name} has none")
        if ref3 is not None:
            scores, fit = evo_scores(ref3, est3, cfg.align, cfg.plane, cfg.max_diff_s)
            metrics.update(scores)
            if umeyama and metrics["evo_pairs"] < 3:
                raise DataError(f"only {int(metrics['evo_pairs'])} estimate stamps within {cfg.max_diff_s} s of the "
                                "ground truth's: too few to align", source=p)
            if umeyama:
                est3 = apply_alignment(est3, cfg.align, fit)
        order = np.argsort(est3.t, kind="stable")
        t_est, est = est3.t[order], est3.planar()[order]
        poses, lost = match_to_frames(t_est, est, t, cfg.max_diff_s, cfg.association)
        if lost.all():
            raise DataError(f"no estimate within {cfg.max_diff_s} s of any frame time "
                            f"({t_est[0]:.3f}-{t_est[-1]:.3f} s against {t[0]:.3f}-{t[-1]:.3f} s)", source=p)
        if cfg.align == "start":
            k = int(np.argmax(~lost))
            poses = _rebase(poses, poses[k], inputs.start_pose() if k == 0 else _start_at(inputs, k))
        metrics["matched_share"] = float((~lost).mean())
        # equal stamps in the estimate: kept, as evo keeps them (its nearest-stamp search takes the last
        # of them); counted, so a jump hidden in a repeated stamp is named, not only scored
        metrics["duplicate_stamps"] = float((np.diff(t_est) == 0).sum())
        return BackEndResult(f"external[{cfg.name}]", t, poses, lost, metrics=metrics,
                             diagnostics={"input_files": used, "file": str(p),
                                          "scored_as": f"evo: association nearest within {cfg.max_diff_s} s, "
                                                       f"align {cfg.align}, {cfg.plane}"})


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
