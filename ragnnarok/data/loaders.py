"""The built-in dataset readers (native store, authors' layout, ROS bags, CARMEN logs, RadarHD
archives, ground-truth trajectory files: TUM, EuRoC, KITTI) and
:func:`load_any`, which opens a recording through its reader (:mod:`ragnnarok.data.readers`)."""

from __future__ import annotations

from pathlib import Path

from ragnnarok.data import carmen, cpsl, radarhd_archive, rosbag, store, trajectory_files
from ragnnarok.data.errors import DataError
from ragnnarok.data.readers import ReadOptions, available_readers, detect_reader, get_reader, register_reader
from ragnnarok.data.sequence import Sequence


def _is_cpsl_trial(p: Path) -> bool:
    return p.is_dir() and (p / "radar_combined").is_dir()


def _cpsl_trials(p: Path) -> list[Path]:
    """A trial in the authors' layout, or a folder of such trials (sorted)."""
    if _is_cpsl_trial(p):
        return [p]
    trials = sorted(q for q in p.iterdir() if _is_cpsl_trial(q)) if p.is_dir() else []
    if not trials:
        raise DataError("neither a trial in the authors' layout nor a folder of such trials", source=p)
    return trials


@register_reader("native", detect=lambda p: p.is_dir() and store.is_sequence_dir(p), options=(),
                 no_repair="a native .rseq folder is validated when it is written and has nothing to repair; "
                           "repair the source it was converted from (convert SRC DST --repair)",
                 description="the suite's own store: a .rseq folder")
def read_native(path: Path, options: ReadOptions) -> Sequence:
    return store.load(path)


@register_reader("cpsl", detect=_is_cpsl_trial, sources=_cpsl_trials,
                 description="the authors' per-frame layout: a trial folder, or a folder of trial folders")
def read_cpsl(path: Path, options: ReadOptions) -> Sequence:
    return cpsl.read(path, repair=bool(options.repair))


@register_reader("rosbag", detect=lambda p: (p.is_dir() and (p / "metadata.yaml").exists()) or p.suffix == ".bag",
                 options=("calibration", "topics"),
                 no_repair="the ROS bag reader keeps every message in time order and drops none; there is nothing "
                           "it could repair (a corrupt bag is an error naming the topic and message)",
                 description="a ROS 1 (.bag) or ROS 2 (folder) bag: TI radar, IMU, odometry, lidar, ground truth")
def read_rosbag(path: Path, options: ReadOptions) -> Sequence:
    if options.topics is not None:
        return rosbag.read_mapped(path, options.topics)
    return rosbag.read(path, calibration=options.calibration)


@register_reader("carmen", detect=lambda p: p.is_file() and p.name.endswith((".log", ".log.gz", ".clf", ".clf.gz")),
                 description="a CARMEN laser log (.log, .log.gz): scans, corrected poses, raw odometry")
def read_carmen(path: Path, options: ReadOptions) -> Sequence:
    return carmen.read(path, repair=True if options.repair is None else options.repair)


@register_reader("radarhd_archive", detect=lambda p: p.is_file() and p.name.endswith((".tar.gz", ".tgz", ".tar"))
                 and p.name.startswith(("test_", "train_")), options=(),
                 no_repair="a RadarHD archive's images are read as they are; an unreadable one is an error naming it",
                 description="the RadarHD authors' radar/lidar image pairs (test_<traj>.tar.gz, train_<traj>.tar.gz)")
def read_radarhd_archive(path: Path, options: ReadOptions) -> Sequence:
    return radarhd_archive.to_sequence(radarhd_archive.read_archive(path, predictions=False))


def load_any(path: str | Path, calibration: str | Path | None = None, repair: bool | None = None,
             topics=None, kind: str | None = None) -> Sequence:
    """A recording through the reader ``kind`` (a registered dataset reader), or the one that
    detects it: a native ``.rseq`` folder, an authors' trial folder, a CARMEN log, a ROS bag, or a
    plugin's format.

    ``repair``: drop bad frames (NaN/inf, non-increasing time; each drop logged) instead of
    failing. None: the reader's default (CARMEN logs repair, since the public logs repeat
    timestamps; the authors' layout does not). Readers that cannot repair refuse ``True`` with
    the reason (their spec's ``no_repair``)."""
    p = Path(path)
    if not p.exists():
        raise DataError("path not found", source=p)
    spec = get_reader(kind) if kind is not None else _detected(p)
    if repair and spec.no_repair:
        raise ValueError(f"{p}: repair is not available for this source: {spec.no_repair}")
    return spec.read(p, ReadOptions(calibration, repair, topics))


def _detected(p: Path):
    spec = detect_reader(p)
    if spec is None:
        kinds = ", ".join(f"{n} ({s.description})" for n, s in available_readers().items())
        raise DataError(f"no dataset reader recognises this path; readers: {kinds}", source=p)
    return spec


def source_kind(p: str | Path) -> str:
    """The name of the reader that detects ``p`` (DataError when none does)."""
    return _detected(Path(p)).name


def describe(path: str | Path, calibration: str | Path | None = None) -> dict:
    """What ``info`` prints: metadata, frame count, per-stream sizes, and every note the reader
    recorded (frames dropped and why, where timestamps came from)."""
    seq = load_any(path, calibration=calibration)
    meta = seq.meta.to_dict()
    if seq.meta.source != "simulator":
        meta.pop("generator_version", None)  # a simulator field: real recordings have no generator
    imu_in_frames = int(seq.imu.values.shape[0])
    out = {"meta": meta, "frames": seq.n_frames,
           "radars": {n: int(r.detections.values.shape[0]) for n, r in seq.radars.items()},
           "lidar_points": int(seq.lidar.values.shape[0]), "imu_samples_in_frames": imu_in_frames,
           "ground_truth": seq.pose_gt is not None, "wheel_odometry": seq.odom is not None,
           "odometry_poses": seq.odom_pose is not None}
    notes = []
    extra = seq.meta.extra
    if extra.get("n_scans_dropped"):
        notes.append(f"{extra['n_scans_dropped']} of {extra.get('n_scans_in_log')} scans dropped: their timestamps "
                     "do not increase (repeated or out-of-order stamps in the log)")
    if "imu_samples" in extra and extra["imu_samples"] != imu_in_frames:
        notes.append(f"{extra['imu_samples']} IMU messages in the recording, {imu_in_frames} of them inside frame "
                     f"intervals (the rest come before the first or after the last frame)")
    if notes:
        out["notes"] = notes
    return out


def _trajectory_sequence(path: Path, fmt: str) -> Sequence:
    """A ground-truth-only sequence from a trajectory file: the frames are the file's stamps (of
    equal stamps the last row, as evo's association takes it; the count dropped is in ``meta.extra``), ``pose_gt`` their planar
    part, no sensors. Every row as read (evo's view, duplicates kept) is in
    ``meta.extra["trajectory_3d"]`` (:meth:`~ragnnarok.data.trajectory_files.Trajectory3D.rows`), so
    external estimates can be scored in 3D exactly as evo scores them."""
    import numpy as np

    from ragnnarok.data.sequence import Ragged, SequenceMeta

    tf = trajectory_files

    rows = tf.read(path, fmt)
    fr, dropped = tf.frames(rows, path)
    stem = path.name[: -len(".csv")] if path.name.endswith(".csv") else path.stem
    from ragnnarok.config import check_name

    try:
        name = check_name(stem.replace(" ", "_"), "sequence name")
    except ValueError as exc:
        raise DataError(str(exc), source=path) from exc
    meta = SequenceMeta(name=name, environment=name, source=f"{fmt}:{path.name}",
                        extra={"trajectory_format": fmt, "duplicate_stamps_dropped": dropped,
                               "trajectory_3d": rows.rows()})
    n = len(fr)
    empty = Ragged.from_list([np.zeros((0, 2))] * n, 2, np.float32)
    return Sequence(meta=meta, t=fr.t, odom=None, imu=Ragged.from_list([np.zeros((0, 7))] * n, 7, np.float64),
                    lidar=empty, radars={}, pose_gt=fr.planar())


_NO_REPAIR_TRAJECTORY = ("a trajectory file is read row for row as evo reads it; a bad row is an error naming it "
                         "(equal stamps are handled by the rule in docs/extending.md, not repaired)")


@register_reader("tum", options=(), no_repair=_NO_REPAIR_TRAJECTORY,
                 description="a ground-truth trajectory in TUM format (t x y z qx qy qz qw), as evo reads it")
def read_tum(path: Path, options: ReadOptions) -> Sequence:
    return _trajectory_sequence(path, "tum")


@register_reader("euroc", options=(), no_repair=_NO_REPAIR_TRAJECTORY,
                 description="a ground-truth trajectory as EuRoC's CSV (timestamp_ns, p, q_wxyz, ...), as evo reads it")
def read_euroc(path: Path, options: ReadOptions) -> Sequence:
    return _trajectory_sequence(path, "euroc")


@register_reader("kitti", options=(), no_repair=_NO_REPAIR_TRAJECTORY,
                 companions=lambda p: [q for q in [trajectory_files.times_file_for(p)] if q is not None],
                 description="KITTI ground-truth poses (3 x 4 rows) with their times file (<stem>_times.txt or times.txt)")
def read_kitti(path: Path, options: ReadOptions) -> Sequence:
    return _trajectory_sequence(path, "kitti")
