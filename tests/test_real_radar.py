"""Real radar read right and measured against references that share nothing with the front ends:
the TI bag's placement and ego-velocity against its own IMU, radar-inertial odometry closing the
loop the recording walks, and Table II on the RadarHD authors' real image pairs."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import fixture_path


@pytest.fixture(scope="module")
def ti_bag():
    from ragnnarok.data import rosbag

    bag = fixture_path("real_radar", "ti_mmwave_rospkg_demo.bag")
    calib = fixture_path("real_radar", "calib_ti_mmwave_rospkg_dataset.yaml")
    return {axes: rosbag.read(bag, calibration=calib, point_axes=axes) for axes in ("auto", "as_is")}


@pytest.fixture(scope="module")
def ti_velocities(ti_bag):
    from ragnnarok.ego_velocity import frame_ego_velocity

    return {axes: np.array([frame_ego_velocity(seq.frame(k)).v_base for k in range(seq.n_frames)])
            for axes, seq in ti_bag.items()}


def test_the_ti_driver_axes_put_the_radar_where_its_topic_says(ti_bag):
    """The calibration is defined in REVE's axes for this driver (x = -y_msg, y = x_msg): read that
    way the radar looks right of the body (topic radar_right), pitched down; the raw axes put it at
    +44 deg, looking left, with the base-frame points mirrored."""
    right, raw = ti_bag["auto"].radars["radar"], ti_bag["as_is"].radars["radar"]
    assert ti_bag["auto"].meta.sensor_config["calibration"]["point_axes"] == "ti_mmwave_rospkg"
    assert np.degrees(right.T_base_radar[2]) == pytest.approx(-45.65, abs=0.1)
    assert np.degrees(raw.T_base_radar[2]) == pytest.approx(44.29, abs=0.1)
    # the levelled frame keeps each point's distance (a rotation) and its Doppler
    from ragnnarok.data.rosbag import pointcloud2_to_array  # noqa: F401  (the decoder both readings share)

    a, b = right.detections.values, raw.detections.values
    assert np.allclose(np.linalg.norm(a[:, :3], axis=1), np.linalg.norm(b[:, :3], axis=1), atol=1e-4)
    assert np.array_equal(a[:, 3], b[:, 3])


def test_the_doppler_fit_travels_where_the_imu_says_only_with_the_driver_axes(ti_bag, ti_velocities):
    """Placement checked against the recording itself: the 3D Doppler fit's horizontal direction of
    travel against the IMU-integrated one (moving frames). Mirrored axes are about 90 deg off."""
    from ragnnarok.inertial import imu_velocity_reference, velocity_errors

    ref = imu_velocity_reference(ti_bag["auto"], rest="zero_doppler")
    good = velocity_errors(ti_velocities["auto"], ref)
    bad = velocity_errors(ti_velocities["as_is"], ref)
    assert good["direction_error_deg_median"] <= 5.0, good
    assert bad["direction_error_deg_median"] > 45.0, bad


def test_the_3d_ego_velocity_meets_its_targets_on_the_ti_bag(ti_bag, ti_velocities):
    """Issue targets, moving frames, against the IMU reference: median horizontal speed error <=
    0.2 m/s, direction error <= 5 deg, no frame pointing backwards; the planar model of a wheeled
    robot (forward speed only) is worse on this handheld rig."""
    from ragnnarok.ego_velocity import frame_base_motion
    from ragnnarok.inertial import imu_velocity_reference, velocity_errors

    seq = ti_bag["auto"]
    for rest in ("zero_doppler", "imu"):  # the reference bounded by either kind of rest
        ref = imu_velocity_reference(seq, rest=rest)
        e = velocity_errors(ti_velocities["auto"], ref)
        assert e["fitted_share"] == 1.0 and e["speed_error_mps_median"] <= 0.2, (rest, e)
        assert e["backwards_frames"] <= 1, (rest, e)
    ref = imu_velocity_reference(seq, rest="zero_doppler")
    planar = np.array([frame_base_motion(seq.frame(k)).params for k in range(seq.n_frames)])
    v_planar = np.column_stack([planar[:, 0], np.zeros((len(planar), 2))])
    e3, e2 = velocity_errors(ti_velocities["auto"], ref), velocity_errors(v_planar, ref)
    assert e3["velocity_error_mps_median"] < 0.6 * e2["velocity_error_mps_median"], (e3, e2)
    assert e3["direction_error_deg_median"] < e2["direction_error_deg_median"] / 3, (e3, e2)


def test_zero_velocity_is_declared_at_rest_and_not_while_walking(ti_bag):
    from ragnnarok.ego_velocity import frame_ego_velocity
    from ragnnarok.inertial import imu_velocity_reference

    seq = ti_bag["auto"]
    ref = imu_velocity_reference(seq, rest="imu")
    zero = np.array([frame_ego_velocity(seq.frame(k)).zero_velocity for k in range(seq.n_frames)])
    fast = np.linalg.norm(ref.v_world[:, :2], axis=1) > 0.5
    assert zero[:100].all() and not zero[fast].any()


def test_the_imu_reference_recovers_a_known_motion_between_two_rests():
    """A synthetic IMU: at rest (with a gyro bias and a tilt), then walked (a 2 Hz vertical bob)
    while accelerating along body y and braking back to rest; the reference recovers the
    horizontal velocity profile, the bias and the segment."""
    from ragnnarok.data.sequence import Ragged, RadarStream, Sequence, SequenceMeta
    from ragnnarok.inertial import imu_velocity_reference

    rate, fr = 200.0, 10.0
    ti = np.arange(0, 12, 1 / rate) + 1 / rate
    a_true = np.zeros_like(ti)
    a_true[(ti > 3) & (ti <= 5)] = 0.5
    a_true[(ti > 7) & (ti <= 9)] = -0.5
    v_true = np.cumsum(a_true) / rate
    tilt = np.deg2rad(4.0)  # body rolled about x: gravity shows on body y and z
    Rwb = np.array([[1, 0, 0], [0, np.cos(tilt), -np.sin(tilt)], [0, np.sin(tilt), np.cos(tilt)]])
    walking = (ti > 3) & (ti <= 9)
    bob = np.where(walking, 1.0 * np.sin(2 * np.pi * 2.0 * (ti - 3)), 0.0)  # whole periods: v_z returns to 0
    a_world = np.column_stack([np.zeros_like(ti), a_true * np.cos(tilt), a_true * np.sin(tilt) + bob])
    f_body = (a_world + [0, 0, 9.81]) @ Rwb  # R^T (a - g)
    bias = np.array([0.001, -0.002, 0.005])
    rng = np.random.default_rng(0)
    imu = np.column_stack([ti, np.tile(bias, (len(ti), 1)) + rng.normal(0, 1e-4, (len(ti), 3)),
                           f_body + rng.normal(0, 1e-3, (len(ti), 3))])
    t = np.arange(1, len(ti) // (rate / fr) + 1) / fr
    edges = np.searchsorted(ti, t, side="right")
    rows = [imu[s:e] for s, e in zip(np.r_[0, edges[:-1]], edges)]
    radar = RadarStream("radar", np.zeros(3), Ragged.from_list([np.zeros((0, 5))] * len(t), 5, np.float32))
    seq = Sequence(SequenceMeta("synthetic"), t, None, Ragged.from_list(rows, 7, np.float64),
                   Ragged.from_list([np.zeros((0, 2))] * len(t), 2, np.float32), {"radar": radar})
    ref = imu_velocity_reference(seq, rest="imu")
    k0, k1 = ref.segment
    assert 2.8 <= t[k0] <= 3.1 and 8.9 <= t[k1] <= 9.2
    assert np.allclose(ref.bias, bias, atol=2e-4)
    speed = np.linalg.norm(ref.v_world[:, :2], axis=1)
    assert np.max(np.abs(speed - np.interp(t, ti, v_true))) < 0.03
    assert np.allclose(ref.v_body()[ref.moving][:, 0], 0.0, atol=0.02)  # the motion was along body y


def test_radar_inertial_odometry_closes_the_loop_the_rig_walks(ti_bag):
    """The recording starts and ends at the same spot (its two rest clouds register to each other):
    the 3D model closes it within 0.5 m and 5 deg; the planar model of a wheeled robot does not."""
    from localizers.core.radar_inertial import RIOSettings, radar_inertial_odometry
    from localizers.icp.base import ICPConfig, make_matcher

    seq = ti_bag["auto"]
    first = np.concatenate([seq.frame(k).radar_points_base()[:, :2] for k in range(0, 100)])
    last = np.concatenate([seq.frame(k).radar_points_base()[:, :2] for k in range(350, 412)])
    res = make_matcher(ICPConfig(max_iterations=30, max_correspondence_m=0.3), first).align(last, np.zeros(3))
    assert res.ok and np.hypot(*res.T_world_base[:2]) < 0.15 and abs(np.degrees(res.T_world_base[2])) < 1.5, res
    p3, m3 = radar_inertial_odometry(seq, np.zeros(3), RIOSettings(motion_model="body_3d"))
    p2, _ = radar_inertial_odometry(seq, np.zeros(3), RIOSettings(motion_model="planar"))

    def closure(p):
        return np.hypot(*(p[-1, :2] - p[0, :2])), np.degrees(abs(np.angle(np.exp(1j * (p[-1, 2] - p[0, 2])))))

    d3, h3 = closure(p3)
    d2, h2 = closure(p2)
    assert d3 < 0.5 and h3 < 5.0, (d3, h3)
    assert d2 > 1.0 and h2 > 20.0, (d2, h2)
    assert m3["gyro_bias_radps"] == pytest.approx(-0.0076, abs=0.002)  # the vertical gyro at rest
    path = np.linalg.norm(np.diff(p3[:, :2], axis=0), axis=1).sum()
    assert 18.0 < path < 30.0


def test_the_radarhd_archive_reader_reads_a_real_trajectory():
    from ragnnarok.data.loaders import load_any, source_kind
    from ragnnarok.data.radarhd_archive import GEOMETRY, read_archive

    p = fixture_path("real_radarhd", "train_112.tar.gz")
    tr = read_archive(p)
    assert tr.trajectory == "112" and tr.split == "train" and len(tr) == 613 and not tr.pred
    assert tr.radar.shape == (613, 256, 64) and tr.lidar.shape == (613, 256, 512)
    assert source_kind(p) == "radarhd_archive"
    seq = load_any(p)
    assert seq.n_frames == 613 and seq.pose_gt is None
    # a lidar pixel becomes (r cos a, r sin a): every point within the image's 10.8 m and +-90 deg
    pts = seq.lidar.values
    assert np.all(np.hypot(pts[:, 0], pts[:, 1]) <= GEOMETRY.max_range_m + 1e-4) and (pts[:, 0] >= -1e-4).all()
    assert seq.radars["front"].detections.counts().sum() == int((tr.radar > 0).sum())


def test_the_radarhd_archive_reader_names_a_broken_archive(tmp_path):
    from ragnnarok.data.errors import DataError
    from ragnnarok.data.radarhd_archive import read_archive

    src = fixture_path("real_radarhd", "train_112.tar.gz").read_bytes()
    bad = tmp_path / "train_999.tar.gz"
    bad.write_bytes(src[: len(src) // 3])
    with pytest.raises(DataError, match="train_999.tar.gz"):
        read_archive(bad)


def test_table2_on_real_radar_scores_the_authors_model_against_the_lidar():
    """The authors' RadarHD outputs belong to the frames whose lidar they were trained to predict:
    their label image is the archive's lidar image; scored against it, the authors' model beats the
    raw radar image on Chamfer distance, and the lidar row scores 0."""
    import io

    from PIL import Image

    from ragnnarok.data.radarhd_archive import read_archive
    from ragnnarok.eval.radarhd_real import score_trajectory, summarise

    p = fixture_path("real_radarhd", "test_124.tar.gz")
    tr = read_archive(p)
    assert min(tr.pred) == 40 and len(tr.pred) == len(tr) - 40 and tr.pred_epoch == 120
    import tarfile

    with tarfile.open(p) as tf:
        name = next(n for n in tf.getnames() if n.endswith(f"_124_{min(tr.pred) + 7}_label.png"))
        label = np.asarray(Image.open(io.BytesIO(tf.extractfile(name).read())).convert("L"))
    pos = {int(i): k for k, i in enumerate(tr.index)}
    assert np.array_equal(label > 0, tr.lidar[pos[min(tr.pred) + 7]] > 0)
    d = score_trajectory(tr, stride=25, ours=None, rows=("lidar", "naive", "radarhd_authors"))
    s = summarise(d).set_index("row")
    assert s.loc["lidar", "chamfer_mean"] == 0.0 and s.loc["lidar", "hausdorff_mean"] == 0.0
    assert s.loc["radarhd_authors", "chamfer_mean"] < s.loc["naive", "chamfer_mean"], s
    assert (s["frames"] == s.loc["lidar", "frames"]).all()  # every row on the same frames


def test_the_realism_comparison_measures_the_simulated_images():
    from bench.run.real_radarhd import simulated_images
    from ragnnarok.data.radarhd_archive import read_archive
    from ragnnarok.eval.radarhd_real import realism

    real = read_archive(fixture_path("real_radarhd", "train_113.tar.gz"), predictions=False).radar[::20]
    sim = simulated_images(12)
    t = realism({"sim": sim, "real": real}).table().set_index("source")
    assert sim.shape[1:] == real.shape[1:] == (256, 64)
    # the real images are magnitude-thresholded (most pixels 0); ours are not: the gap is a number
    assert t.loc["real", "occupied_share_mean"] < 0.3 < t.loc["sim", "occupied_share_mean"]
    assert 0.0 <= t.attrs["histogram_total_variation"] <= 1.0
