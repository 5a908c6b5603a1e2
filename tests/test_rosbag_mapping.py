"""A user's own ROS bag through the topic mapping: two radars with extrinsics, wheel odometry, a
lidar, an IMU and a ground-truth pose topic, written as a real ROS 2 bag with rosbags, read back
and run through the benchmark runner."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from bench.run.config import parse_matrix
from bench.run.executors import LocalExecutor
from bench.run.runner import Runner, load_cells
from bench.report.write import write_report

ROOT = Path(__file__).resolve().parents[1]


def _quat(yaw: float, Q):
    return Q(x=0.0, y=0.0, z=float(np.sin(yaw / 2)), w=float(np.cos(yaw / 2)))


def write_bag(seq, path: Path, n_beams: int = 360) -> None:
    """``seq`` as a ROS 2 bag: /radar_front, /radar_rear (PointCloud2 in each radar's frame), /odom
    (nav_msgs/Odometry from the wheel odometry), /scan (LaserScan), /imu, /ground_truth (PoseStamped)."""
    from rosbags.rosbag2 import Writer
    from rosbags.typesys import Stores, get_typestore

    ts = get_typestore(Stores.ROS2_HUMBLE)
    T = ts.types
    Header, Time = T["std_msgs/msg/Header"], T["builtin_interfaces/msg/Time"]
    PF, PC2 = T["sensor_msgs/msg/PointField"], T["sensor_msgs/msg/PointCloud2"]
    Odom, Pose, PoseCov, Twist, TwistCov = (T["nav_msgs/msg/Odometry"], T["geometry_msgs/msg/Pose"],
                                            T["geometry_msgs/msg/PoseWithCovariance"], T["geometry_msgs/msg/Twist"],
                                            T["geometry_msgs/msg/TwistWithCovariance"])
    Point, Q, V3 = T["geometry_msgs/msg/Point"], T["geometry_msgs/msg/Quaternion"], T["geometry_msgs/msg/Vector3"]
    PoseStamped, Scan, Imu = T["geometry_msgs/msg/PoseStamped"], T["sensor_msgs/msg/LaserScan"], T["sensor_msgs/msg/Imu"]

    def header(t: float, frame: str):
        s = int(np.floor(t))
        return Header(stamp=Time(sec=s, nanosec=int(round((t - s) * 1e9))), frame_id=frame)

    def cloud(t: float, det: np.ndarray, frame: str):
        det = np.asarray(det, np.float32)
        data = np.column_stack([det[:, 0], det[:, 1], det[:, 2], det[:, 3], det[:, 4]]).astype("<f4").tobytes()
        fields = [PF(name=n, offset=4 * i, datatype=7, count=1) for i, n in enumerate(("x", "y", "z", "velocity", "intensity"))]
        return PC2(header=header(t, frame), height=1, width=len(det), fields=fields, is_bigendian=False, point_step=20,
                   row_step=20 * len(det), data=np.frombuffer(data, np.uint8), is_dense=True)

    t0 = 100.0  # header stamps must be non-zero
    with Writer(path, version=9) as w:
        c = {name: w.add_connection(name, kind, typestore=ts) for name, kind in (
            ("/radar_front", PC2.__msgtype__), ("/radar_rear", PC2.__msgtype__), ("/odom", Odom.__msgtype__),
            ("/scan", Scan.__msgtype__), ("/imu", Imu.__msgtype__), ("/ground_truth", PoseStamped.__msgtype__))}

        def put(topic, t, msg):
            w.write(c[topic], int((t0 + t) * 1e9), ts.serialize_cdr(msg, msg.__msgtype__))

        ang = np.arange(n_beams) * 2 * np.pi / n_beams - np.pi
        for i in range(seq.n_frames):
            t = float(seq.t[i])
            for name, topic in (("front", "/radar_front"), ("rear", "/radar_rear")):
                r = seq.radars[name]
                put(topic, float(r.t_capture[i]), cloud(t0 + float(r.t_capture[i]), r.detections[i], name))
            x, y, yaw = seq.odom_pose[i]
            put("/odom", t, Odom(header=header(t0 + t, "odom"), child_frame_id="base_link",
                                 pose=PoseCov(pose=Pose(position=Point(x=float(x), y=float(y), z=0.0), orientation=_quat(yaw, Q)),
                                              covariance=np.zeros(36)),
                                 twist=TwistCov(twist=Twist(linear=V3(x=float(seq.odom[i, 0]), y=0.0, z=0.0),
                                                            angular=V3(x=0.0, y=0.0, z=float(seq.odom[i, 1]))),
                                                covariance=np.zeros(36))))
            p = np.asarray(seq.lidar[i], float)
            rng = np.full(n_beams, np.inf)
            b = np.round((np.arctan2(p[:, 1], p[:, 0]) + np.pi) / (2 * np.pi / n_beams)).astype(int) % n_beams
            rng[b] = np.hypot(p[:, 0], p[:, 1])
            put("/scan", t, Scan(header=header(t0 + t, "laser"), angle_min=float(-np.pi), angle_max=float(np.pi),
                                 angle_increment=float(2 * np.pi / n_beams), time_increment=0.0, scan_time=0.05,
                                 range_min=0.1, range_max=12.0, ranges=rng.astype(np.float32), intensities=np.zeros(0, np.float32)))
            gx, gy, gyaw = seq.pose_gt[i]
            put("/ground_truth", t, PoseStamped(header=header(t0 + t, "map"), pose=Pose(
                position=Point(x=float(gx), y=float(gy), z=0.0), orientation=_quat(gyaw, Q))))
            for s in seq.imu[i]:
                put("/imu", float(s[0]), Imu(header=header(t0 + float(s[0]), "imu"), orientation=_quat(0.0, Q),
                                             orientation_covariance=np.zeros(9),
                                             angular_velocity=V3(x=float(s[1]), y=float(s[2]), z=float(s[3])),
                                             angular_velocity_covariance=np.zeros(9),
                                             linear_acceleration=V3(x=float(s[4]), y=float(s[5]), z=float(s[6])),
                                             linear_acceleration_covariance=np.zeros(9)))


TOPICS = {"radars": [{"topic": "/radar_front", "name": "front", "T_base_radar": [0.147, 0.0, 0.0]},
                     {"topic": "/radar_rear", "name": "rear", "T_base_radar": [-0.147, 0.0, 3.141592653589793]}],
          "imu": "/imu", "odometry": "/odom", "lidar": "/scan", "ground_truth": "/ground_truth"}


@pytest.fixture(scope="module")
def bag_and_source(tmp_path_factory):
    from ragnnarok.data import store

    from ragnnarok.sim.builtin import load_environment
    from ragnnarok.sim.simulator import TrialSpec, simulate_trial

    seq = simulate_trial(load_environment("env1_office"), TrialSpec("env1_office", 0, 120, 77, 1))
    path = tmp_path_factory.mktemp("bag") / "mine"
    write_bag(seq, path)
    store.save(seq, path.parent / "source.rseq")
    return path, seq


def test_mapped_bag_reads_back_every_stream(bag_and_source):
    from ragnnarok.data.rosbag import BagTopics, read_mapped

    path, seq = bag_and_source
    got = read_mapped(path, BagTopics.model_validate(TOPICS))
    # the front radar's scans define the frames; the first was measured before the first ground-truth
    # message, so it is dropped and counted
    assert got.meta.extra["frames_outside_ground_truth"] == 1 and got.n_frames == seq.n_frames - 1
    src = seq.frames(1, seq.n_frames)
    assert np.allclose(got.t, 100.0 + src.radars["front"].t_capture, atol=1e-6)
    assert np.allclose(got.radars["front"].detections.values, src.radars["front"].detections.values, atol=1e-5)
    for name in ("front", "rear"):
        assert np.allclose(got.radars[name].T_base_radar, src.radars[name].T_base_radar)
    # the rear radar contributes its latest scan measured at or before each frame, with its own time
    rear_t = 100.0 + seq.radars["rear"].t_capture
    for i in range(got.n_frames):
        j = int(np.searchsorted(rear_t, got.t[i] + 1e-9, side="right") - 1)
        assert np.isclose(got.radars["rear"].t_capture[i], rear_t[j]) and got.radars["rear"].t_capture[i] <= got.t[i] + 1e-9
        assert np.allclose(got.radars["rear"].detections[i], seq.radars["rear"].detections[j], atol=1e-5)
    assert np.allclose(got.pose_gt, src.pose_gt, atol=0.03)  # interpolated to the radar's times (27 ms earlier)
    assert got.odom is not None and got.odom_pose is not None and len(got.imu.values) > 0
    assert np.allclose(got.odom[:, 0], src.odom[:, 0], atol=0.05)
    d = np.hypot(*(np.concatenate([got.lidar[i] for i in range(got.n_frames)]).T))
    assert got.lidar.values.shape[0] > 0.9 * seq.lidar.values.shape[0] and d.max() <= 12.0


def test_mapped_bag_runs_through_the_matrix_like_simulated_data(bag_and_source, tmp_path):
    path, seq = bag_and_source
    doc = {"name": "mine", "cache_dir": str(tmp_path / "cache"), "results_dir": str(tmp_path / "results"),
           "maps_dir": str(ROOT / "maps"),
           "datasets": [{"name": "bag", "kind": "rosbag", "path": str(path), "map": "ground_truth", "topics": TOPICS}],
           "frontends": [{"name": "naive"}, {"name": "ragnnarok"}, {"name": "lidar"}],
           "backends": [{"kind": "ekf"}, {"kind": "dead_reckoning", "params": {"source": "odom_pose"}}]}
    s = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()
    cells = load_cells(tmp_path / "results" / "mine")
    assert s.failed == 0 and (cells.status == "ok").all(), cells[["cell_id", "status", "error"]]
    ekf = cells[cells.backend == "ekf[p2p]"].set_index("frontend")["ate_tr_mean"]
    assert ekf["lidar"] < 0.3 and np.isfinite(ekf["ragnnarok"])
    bad = {**doc["datasets"][0], "topics": {**TOPICS, "lidar": "/no_such_scan"}}
    s2 = Runner(parse_matrix({**doc, "datasets": [bad], "cache_dir": str(tmp_path / "c2")}), LocalExecutor(1),
                progress=False, report=write_report).run()
    err = load_cells(tmp_path / "results" / "mine").error.iloc[0]
    assert s2.failed == 1 and "/no_such_scan" in err and "not in bag" in err
