"""An example plugin package: a front end, a back end, a metric and a dataset reader, found
through entry points.

    pip install -e examples/plugin_demo
    ragnnarok frontends        # lists snr_threshold
    ragnnarok backends         # lists offset_odometry
    ragnnarok metrics          # lists end_error
    ragnnarok info my.scans.npz   # opened by the npz_log reader
    ragnnarok bench examples/plugin_demo/matrix.yaml

Nothing in the ragnnarok repository changes for them to appear in the runner, the cache, Table II,
Table III, metrics.csv and the report's "Registered metrics" section, or for a matrix to take
``kind: npz_log``.
"""

import numpy as np

from localizers.backends import BackEndConfig, BackEndResult
from ragnnarok.data import DataError, Ragged, Sequence, SequenceMeta
from ragnnarok.data.readers import ReadOptions, reader
from ragnnarok.frontends import FrontEndConfig, FrontEndOutput
from ragnnarok.metrics import TrajectoryInputs, metric
from ragnnarok.odometry import anchor, integrate_sequence


class SnrThreshold:
    """A front end: keeps the radar detections at or above an SNR threshold (dB)."""

    name = "snr_threshold"

    class Config(FrontEndConfig):
        min_snr_db: float = 15.0

    def __init__(self, cfg: "SnrThreshold.Config") -> None:
        self.cfg = cfg

    def reset(self, meta) -> None:  # called before each sequence
        pass

    def process(self, frame) -> FrontEndOutput:  # frame: ragnnarok.data.Frame
        p = frame.radar_points_base()  # (N, 5) x, y, z, v, snr in the base frame
        keep = p[:, 4] >= self.cfg.min_snr_db
        return FrontEndOutput(p[keep, :2].astype(np.float32), detection_keep=keep)


class OdometryPlusOffset:
    """A back end: dead reckoning from the start pose, shifted by a constant offset along x (m).

    Its spec comes from the class attributes: it takes a front end's clouds (``needs_clouds``),
    yields a trajectory scored as Table III rows (``trajectory``) and reports one metric."""

    name = "offset_odometry"
    needs_clouds = True
    trajectory = True
    reports = ("offset_m",)

    class Config(BackEndConfig):
        offset_m: float = 0.25

    def __init__(self, cfg: "OdometryPlusOffset.Config") -> None:
        self.cfg = cfg

    def run(self, inputs) -> BackEndResult:  # inputs: localizers.backends.BackEndInputs
        seq = inputs.seq
        poses = anchor(integrate_sequence(seq), inputs.start_pose())  # T_world_base per frame
        poses[:, 0] += self.cfg.offset_m
        return BackEndResult(self.name, np.asarray(seq.t, float), poses, np.zeros(seq.n_frames, bool),
                             metrics={"offset_m": self.cfg.offset_m})


@metric("trajectory", needs_truth=True, description="distance between the last estimated and true positions (m)")
def end_error(inputs: TrajectoryInputs) -> dict[str, float]:
    """A metric: how far the trajectory ends from where the robot ended (m), in metrics.csv as
    ``end_error.m``."""
    d = np.asarray(inputs.poses, float)[-1, :2] - np.asarray(inputs.truth, float)[-1, :2]
    return {"m": float(np.hypot(d[0], d[1]))}


#: The arrays of an ``.scans.npz`` lidar log (``odom``, ``imu_*`` and ``pose_gt`` may be absent).
NPZ_ARRAYS = ("t", "lidar_points", "lidar_offsets")


@reader(detect=lambda p: p.is_file() and p.name.endswith(".scans.npz"),
        description="a lidar log as one .scans.npz: t, scans, optional wheel odometry, IMU and truth")
def read_npz_log(path, options: ReadOptions) -> Sequence:
    """A dataset reader: ``t`` (F,) s, ``lidar_points`` (M, 2) base frame with ``lidar_offsets``
    (F + 1,), optional ``odom`` (F, 2) wheel (v, omega), ``imu_samples`` (K, 7) with ``imu_offsets``
    (F + 1,), ``pose_gt`` (F, 3) T_world_base and an ``environment`` name."""
    z = np.load(path)
    missing = [k for k in NPZ_ARRAYS if k not in z.files]
    if missing:
        raise DataError(f"missing arrays {missing} (an .scans.npz log has {list(NPZ_ARRAYS)})", source=path)
    t = np.asarray(z["t"], float)
    name = path.name.removesuffix(".scans.npz")
    meta = SequenceMeta(name=name, environment=str(z["environment"]) if "environment" in z.files else "unknown",
                        source="npz_log")
    return Sequence(meta=meta, t=t, odom=np.asarray(z["odom"], float) if "odom" in z.files else None,
                    imu=Ragged(np.asarray(z["imu_samples"], float), np.asarray(z["imu_offsets"], np.int64))
                    if "imu_samples" in z.files else Ragged(np.zeros((0, 7)), np.zeros(len(t) + 1, np.int64)),
                    lidar=Ragged(np.asarray(z["lidar_points"], np.float32), np.asarray(z["lidar_offsets"], np.int64)),
                    radars={}, pose_gt=np.asarray(z["pose_gt"], float) if "pose_gt" in z.files else None)


def write_npz_log(seq: Sequence, path) -> None:
    """Write a sequence's lidar, wheel odometry, IMU and truth as an ``.scans.npz`` log."""
    arrays = {"t": seq.t, "lidar_points": seq.lidar.values, "lidar_offsets": seq.lidar.offsets,
              "imu_samples": seq.imu.values, "imu_offsets": seq.imu.offsets, "environment": np.array(seq.meta.environment)}
    if seq.odom is not None:
        arrays["odom"] = seq.odom
    if seq.pose_gt is not None:
        arrays["pose_gt"] = seq.pose_gt
    np.savez(path, **arrays)

