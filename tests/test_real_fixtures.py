"""Readers on real data nobody here produced (../shared/fixtures)."""

import gzip

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from conftest import fixture_path
from ragnnarok.data import carmen, rosbag
from ragnnarok.data.errors import DataError


def _count(path, kind):
    with gzip.open(path, "rt") as f:
        return sum(1 for line in f if line.startswith(kind + " "))


@pytest.mark.parametrize("log, beams", [("intel", 180), ("aces", 180), ("csail", 361), ("fhw", 180)])
def test_carmen_logs(log, beams):
    path = fixture_path("real_lidar", f"{log}-corrected.log.gz")
    seq = carmen.read(path)
    n_scans = _count(path, "FLASER")
    assert seq.meta.extra["n_scans_in_log"] == n_scans
    assert seq.n_frames == n_scans - seq.meta.extra["n_scans_dropped"]
    assert seq.meta.extra["n_odom_messages"] == _count(path, "ODOM")
    assert seq.meta.sensor_config["lidar"]["beams"] == beams
    assert seq.lidar.counts().max() <= beams
    assert seq.pose_gt is not None and seq.odom_pose is not None
    assert (np.diff(seq.t) > 0).all()
    assert seq.meta.extra["time_source"] == ("file-order" if log == "csail" else "log")
    assert seq.path_length_m() > 100
    # each scan's odometry is the pose its own FLASER line carries (of the scans kept)
    flaser, stamps = _flaser_odometry(path, with_time=True)
    kept = np.ones(len(stamps), bool) if log == "csail" else np.concatenate(
        [[True], stamps[1:] > np.maximum.accumulate(stamps)[:-1]])
    assert kept.sum() == seq.n_frames
    assert np.abs(seq.odom_pose - flaser[kept]).max() < 1e-9
    assert seq.odom is not None and seq.odom.shape == (seq.n_frames, 2)


def _flaser_odometry(path, with_time: bool = False):
    """The odom_x, odom_y, odom_theta fields of every FLASER line (read here, not by the reader),
    and with ``with_time`` its timestamp too."""
    rows, stamps = [], []
    with gzip.open(path, "rt") as f:
        for line in f:
            tok = line.split()
            if tok and tok[0] == "FLASER":
                n = int(tok[1])
                x, y, th = (float(v) for v in tok[2 + n + 3:2 + n + 6])
                rows.append([x, y, np.arctan2(np.sin(th), np.cos(th))])
                stamps.append(float(tok[2 + n + 6]))
    return (np.array(rows), np.array(stamps)) if with_time else np.array(rows)


def test_carmen_odometry_is_the_scans_own_not_the_odom_message_at_its_time():
    """In the corrected logs the ODOM message stamped with a scan's own time is far off the scan's
    pose at some scans (Intel: up to 0.48 rad). The scan says which is right: it fits the map of the
    other scans (at their corrected poses) at its FLASER pose and not at the ODOM message's. So the
    reader takes the FLASER line's odometry fields; interpolating the ODOM stream put 27 deg
    heading errors into the odometry that SLAM and the EKF were given."""
    from localizers.icp.base import ICPConfig
    from localizers.icp.p2l import PointToLineICP
    from ragnnarok.geometry import transform_points

    path = fixture_path("real_lidar", "intel-corrected.log.gz")
    seq = carmen.read(path)
    stamp_pose = {}
    with gzip.open(path, "rt") as f:
        for line in f:
            if line.startswith("ODOM "):
                tok = line.split()
                stamp_pose.setdefault(float(tok[7]), [float(v) for v in tok[1:4]])
    at_scan = np.array([stamp_pose[t] for t in seq.t])  # every scan shares its stamp with an ODOM message
    off = np.abs(np.angle(np.exp(1j * (at_scan[:, 2] - seq.pose_gt[:, 2]))))
    assert off.max() > 0.4
    one_step = ICPConfig(engine="p2l", max_correspondence_m=0.3, trim_ratio=0.8, min_pairs=30, max_iterations=1)
    for k in np.argsort(-off)[:5]:
        near = [j for j in range(seq.n_frames) if j != k and np.hypot(*(seq.pose_gt[j, :2] - seq.pose_gt[k, :2])) < 8]
        m = PointToLineICP(one_step, np.concatenate([transform_points(seq.pose_gt[j], seq.lidar[j]) for j in near]))
        scan = np.asarray(seq.lidar[k], float)
        at_flaser, at_odom = m.align(scan, seq.odom_pose[k]), m.align(scan, at_scan[k])
        assert at_flaser.rmse < 0.015 and at_odom.rmse > 3 * at_flaser.rmse, k
        assert np.allclose(seq.odom_pose[k], seq.pose_gt[k])


def test_carmen_without_usable_time_does_not_pair_scans_with_unsynchronised_odom_messages():
    """csail prints every timestamp as 1.13486e+09. The last ODOM message before a scan in file
    order is not the odometry of the scan's moment: 0.2 rad off while the robot turns. A SLAM
    run fed that had a 3 m error within 20 scans; the scan's own odometry fields do not."""
    path = fixture_path("real_lidar", "csail-corrected.log.gz")
    seq = carmen.read(path)
    odom_messages, last_before = [], []
    with gzip.open(path, "rt") as f:
        for line in f:
            if line.startswith("ODOM "):
                odom_messages.append([float(v) for v in line.split()[1:4]])
            elif line.startswith("FLASER "):
                last_before.append(odom_messages[-1] if odom_messages else [0.0, 0.0, 0.0])
    last_before = np.array(last_before)
    dth = np.abs(np.angle(np.exp(1j * (last_before[:, 2] - seq.odom_pose[:, 2]))))
    assert dth.max() > 0.1  # the unsynchronised pairing would be this far off
    steps = np.abs(np.angle(np.exp(1j * np.diff(seq.odom_pose[:, 2] - seq.pose_gt[:, 2]))))
    assert steps.max() < 1e-6  # the scan's own odometry moves with the corrected poses step by step


def test_carmen_intel_first_scan_values():
    path = fixture_path("real_lidar", "intel-corrected.log.gz")
    with gzip.open(path, "rt") as f:
        first = next(line for line in f if line.startswith("FLASER")).split()
    n = int(first[1])
    ranges = np.array(first[2:2 + n], float)
    seq = carmen.read(path)
    fr = seq.frame(0)
    assert np.allclose(fr.pose_gt, [float(first[2 + n]), float(first[3 + n]), float(first[4 + n])], atol=1e-6)
    # beam 90 of 180 looks straight ahead (+x), beam 0 to the right (-y)
    ahead = fr.lidar_base[np.argmin(np.abs(np.arctan2(fr.lidar_base[:, 1], fr.lidar_base[:, 0])))]
    assert np.isclose(np.hypot(*ahead), ranges[90], atol=1e-4)
    assert len(fr.lidar_base) == int(((ranges > 0) & (ranges < 50)).sum())
    assert np.isclose(seq.path_length_m(), 499.4, atol=2.0)


def test_carmen_freiburg_large_log():
    seq = carmen.read(fixture_path("real_lidar", "freiburg-079-corrected.log.gz"))
    assert seq.n_frames > 4500 and seq.meta.sensor_config["lidar"]["beams"] == 360


@settings(max_examples=30, deadline=None)
@given(st.lists(st.sampled_from(["FLASER 3 1.0 2.0", "ODOM 1 2 x", "FLASER 2 1 1 0 0 0 0 0 0 5 h 5",
                                 "PARAM robot_front_laser_max 20", "ODOM 0 0 0 0 0 0 1 h 1", "garbage \x00",
                                 "FLASER nan"]), max_size=8))
def test_carmen_bad_lines_raise_named_errors(tmp_path_factory, lines):
    p = tmp_path_factory.mktemp("c") / "bad.log"
    p.write_text("\n".join(lines))
    try:
        seq = carmen.read(p)
    except DataError as e:
        assert "bad.log" in str(e)
    else:
        assert seq.n_frames >= 1


def test_ti_radar_bag():
    bag = fixture_path("real_radar", "ti_mmwave_rospkg_demo.bag")
    calib = fixture_path("real_radar", "calib_ti_mmwave_rospkg_dataset.yaml")
    seq = rosbag.read(bag, calibration=calib)
    c = seq.radars["radar"].detections.counts()
    assert seq.n_frames == 412 and c.min() == 19 and c.max() == 87 and abs(c.mean() - 43) < 0.5
    assert seq.meta.extra["imu_samples"] == 8270
    assert seq.imu.values.shape[0] <= 8270 and seq.imu.values.shape[0] > 8000
    assert 39 < seq.t[-1] - seq.t[0] < 41  # a 40 s recording
    v = seq.radars["radar"].detections.values
    assert np.abs(v[:, 3]).max() > 0.1  # real Doppler velocities are decoded
    assert np.allclose(seq.radars["radar"].T_base_radar[:2], [0.03, 0.03])
    # IMU samples of a frame lie in (t_prev, t]
    for i in (5, 200):
        ts = seq.frame(i).imu[:, 0]
        assert (ts > seq.t[i - 1]).all() and (ts <= seq.t[i]).all()


def test_bag_errors(tmp_path):
    bag = fixture_path("real_radar", "ti_mmwave_rospkg_demo.bag")
    with pytest.raises(DataError, match="not in bag"):
        rosbag.read(bag, radar_topic="/nope")
    bad = tmp_path / "broken.bag"
    bad.write_bytes(bag.read_bytes()[:5000])
    with pytest.raises(DataError, match="broken.bag"):
        rosbag.read(bad)


@settings(max_examples=15, deadline=None)
@given(cut=st.integers(0, 4_000_000), flip=st.integers(0, 255))
def test_bag_reader_corrupted_bytes(tmp_path_factory, cut, flip):
    bag = fixture_path("real_radar", "ti_mmwave_rospkg_demo.bag")
    raw = bytearray(bag.read_bytes()[:cut])
    if len(raw) > 100:
        raw[len(raw) // 2] ^= flip
    p = tmp_path_factory.mktemp("b") / "corrupt.bag"
    p.write_bytes(bytes(raw))
    try:
        seq = rosbag.read(p)
    except DataError as e:
        assert "corrupt.bag" in str(e)
    else:
        assert seq.n_frames >= 1


def test_ros2_bag_reads_like_the_ros1_original(tmp_path):
    """Convert the real ROS 1 bag to ROS 2 (rosbags.convert) and read both."""
    from rosbags.convert import convert
    from rosbags.typesys import Stores, get_typestore

    from ragnnarok.data.loaders import load_any

    bag = fixture_path("real_radar", "ti_mmwave_rospkg_demo.bag")
    dst = tmp_path / "ros2"
    convert([bag], dst, "sqlite3", 8, None, "file", get_typestore(Stores.ROS1_NOETIC), None, [], [], [], [])
    r2 = load_any(dst)
    r1 = rosbag.read(bag)
    assert r2.n_frames == r1.n_frames == 412
    assert np.array_equal(r2.radars["radar"].detections.values, r1.radars["radar"].detections.values)
    assert np.allclose(r2.t, r1.t) and r2.imu.values.shape == r1.imu.values.shape
    assert r1.meta.extra["imu_samples"] == 8270  # found without a calibration file


def test_info_explains_counts_and_drops_and_repair_is_refused_where_it_cannot_work(tmp_path, small_sequence):
    """`info` on the real TI bag and the Intel log: no simulator field on real data, the two IMU
    counts explained, the dropped scans counted with the reason; `repair` on a native folder or a
    ROS bag is refused with the reason instead of being ignored."""
    from ragnnarok.data import store
    from ragnnarok.data.loaders import describe, load_any

    bag = fixture_path("real_radar", "ti_mmwave_rospkg_demo.bag")
    d = describe(bag)
    assert "generator_version" not in d["meta"]
    assert d["imu_samples_in_frames"] == load_any(bag).imu.values.shape[0] < d["meta"]["extra"]["imu_samples"]
    assert any(f"{d['meta']['extra']['imu_samples']} IMU messages in the recording, {d['imu_samples_in_frames']}"
               in n for n in d["notes"])
    log = fixture_path("real_lidar", "intel-corrected.log.gz")
    d = describe(log)
    dropped = d["meta"]["extra"]["n_scans_dropped"]
    assert dropped > 0 and d["frames"] == d["meta"]["extra"]["n_scans_in_log"] - dropped
    assert any(n.startswith(f"{dropped} of ") and "timestamps do not increase" in n for n in d["notes"])
    native = tmp_path / "s.rseq"
    store.save(small_sequence, native)
    for src in (native, bag):
        with pytest.raises(ValueError, match="repair is not available for this source: "):
            load_any(src, repair=True)


@pytest.mark.parametrize("log, n_frames", [("intel", 300), ("csail", 405)])
def test_carmen_beam_angles_are_the_corrected_poses_convention(log, n_frames):
    """The reader's beam angles are not turned against those the corrected poses were made with. A
    turned scan would make every match of consecutive scans at the corrected poses move sideways by
    the turn per metre of step. At the reader's angles the median move is a small fraction of a
    degree, and turning every scan by 1 deg first shows as that degree
    (localizers/core/scan_agreement.py; all five logs: scripts/reference_scan_agreement.py). A start
    one beam off fails this, and so do Intel's 180 beams spread with step pi/(n-1) (0.57 deg); a
    step that only stretches the fan by 1/360 (pi/n for CSAIL's 361 beams) does not."""
    from localizers.backends.slam import SLAMConfig
    from localizers.core.scan_agreement import sideways_move_rad, turn_scans
    from localizers.icp import make_matcher

    seq = carmen.read(fixture_path("real_lidar", f"{log}-corrected.log.gz")).frames(0, n_frames)
    icp = SLAMConfig().scan.icp
    scans = [seq.lidar[i] for i in range(seq.n_frames)]

    def sideways_deg(turn_deg: float) -> float:
        return float(np.rad2deg(sideways_move_rad(seq.pose_gt, turn_scans(scans, np.deg2rad(turn_deg)),
                                                  lambda pts: make_matcher(icp, pts))))

    at_reader, turned = sideways_deg(0.0), sideways_deg(1.0)
    assert abs(at_reader) < 0.3, at_reader
    assert 0.7 < turned - at_reader < 1.3, (at_reader, turned)
