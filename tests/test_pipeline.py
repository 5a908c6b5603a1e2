"""Pipeline stages: sign convention, static split, grid probabilities and alignment, history."""

import numpy as np
import pytest

from ragnnarok.data.sequence import DetectionLabel, Frame, RadarFrame
from ragnnarok.geometry import invert, transform_points
from ragnnarok.pipeline.grid import OccupancyHistory
from ragnnarok.pipeline.history import DetectionHistory
from ragnnarok.odometry import DeadReckoning
from ragnnarok.pipeline.preprocess import predicted_static_velocity, preprocess, sensor_velocity_radar


def frame(points_by_radar, odom=(0.3, 0.0), t=0.0, index=0, imu=None):
    radars = {name: RadarFrame(name, np.asarray(T, float), np.asarray(p, np.float32).reshape(-1, 5), None, None, None)
              for name, (T, p) in points_by_radar.items()}
    return Frame(index, t, None, None if odom is None else np.asarray(odom, float), None,
                 np.zeros((0, 7)) if imu is None else imu, np.zeros((0, 2), np.float32), radars, None)


def test_sign_convention_static_point_ahead_approaches():
    # driving forward at 0.3 m/s, a static point straight ahead of the front radar approaches: v < 0
    vs = sensor_velocity_radar(np.array([0.147, 0.0, 0.0]), 0.3, 0.0)
    assert np.allclose(vs, [0.3, 0.0])
    assert np.isclose(predicted_static_velocity(np.array([[3.0, 0.0]]), vs)[0], -0.3)
    # the rear radar faces backwards: the same motion makes points behind recede (v > 0)
    vr = sensor_velocity_radar(np.array([-0.147, 0.0, np.pi]), 0.3, 0.0)
    assert np.isclose(predicted_static_velocity(np.array([[3.0, 0.0]]), vr)[0], 0.3)
    # rotation term: spinning in place at 1 rad/s moves the front radar sideways at 0.147 m/s
    vw = sensor_velocity_radar(np.array([0.147, 0.0, 0.0]), 0.0, 1.0)
    assert np.allclose(vw, [0.0, 0.147])


def test_velocity_split_abs_vs_squared():
    T = (0.147, 0.0, 0.0)
    pts = [[3, 0, 0, -0.30, 20], [3, 0, 0, -0.20, 20], [3, 0, 0, 0.5, 20], [0.5, 0, 0, -0.3, 20]]
    pre = preprocess(frame({"front": (T, pts)}), 0.3, 0.0, 1.5, 0.05, "abs")
    assert pre.static.tolist() == [True, False, False, True]
    assert pre.keep_range.tolist() == [True, True, True, False]
    pre = preprocess(frame({"front": (T, pts)}), 0.3, 0.0, 1.0, 0.05, "squared")  # cut at 0.224 m/s
    assert pre.static.tolist() == [True, True, False, True]
    # merged into the base frame through the extrinsic
    assert np.allclose(pre.points_base[0, :2], [3.147, 0.0])


def test_simulated_static_detections_pass_and_people_fail(small_sequence):
    st_valid, st_dyn = [], []
    for fr in small_sequence:
        pre = preprocess(fr, float(fr.odom[0]), float(np.mean(fr.imu[:, 3])), 1.0, 0.05, "abs")
        st_valid.append(pre.static[pre.labels == DetectionLabel.VALID_STATIC])
        st_dyn.append(pre.static[pre.labels == DetectionLabel.VALID_DYNAMIC])
    sv = np.concatenate(st_valid)
    assert sv.mean() > 0.8  # Doppler bins are 0.079 m/s, so some static points sit beyond 0.05
    sd = np.concatenate(st_dyn)
    if len(sd) > 20:
        assert sd.mean() < 0.5


def test_nan_velocity_is_dropped_not_crashing():
    pre = preprocess(frame({"front": ((0.147, 0, 0), [[3, 0, 0, np.nan, 10], [2, 1, 0, -0.3, 10]])}), 0.3, 0, 1.5,
                     0.05)
    assert pre.keep_range.tolist() == [False, True] and np.isfinite(pre.points_base).all()


def test_grid_probability_and_alignment():
    g = OccupancyHistory(0.2, 5.0, 20)
    assert g.n_cells == 51 and np.isclose(g.centres[0], -5.0) and np.isclose(g.centres[-1], 5.0)
    # a static world point seen every frame while the robot drives 0.02 m per frame
    p_world = np.array([[3.0, 1.0]])
    for k in range(30):
        T = np.array([0.02 * k, 0.0, 0.0])
        nodes = g.update(T, transform_points(invert(T), p_world))
        p_base = transform_points(invert(T), p_world)[0]
    assert len(nodes.nodes) <= 2  # aligned history stays in one or two neighbouring cells
    best = nodes.nodes[np.argmax(nodes.nodes[:, 3])]
    assert abs(best[0] - p_base[0]) <= 0.1 + 1e-6 and abs(best[1] - p_base[1]) <= 0.1 + 1e-6
    assert np.isclose(nodes.nodes[:, 3].sum(), 1.0)  # one cell per frame, 20 frames, divided by 20
    # the probability is always divided by 20, also while the window fills
    g2 = OccupancyHistory(0.2, 5.0, 20)
    n = g2.update(np.zeros(3), np.array([[1.0, 1.0], [1.02, 0.99], [6.0, 0.0]]))
    assert len(n.nodes) == 1 and np.isclose(n.nodes[0, 3], 1 / 20)  # two points one cell; outside dropped


def test_grid_labels_from_valid_detections():
    g = OccupancyHistory(0.2, 5.0, 20)
    g.update(np.zeros(3), np.array([[1.0, 1.0], [2.0, 2.0]]), np.array([True, False]))
    n = g.update(np.zeros(3), np.array([[2.0, 2.0]]), np.array([False]))
    lab = dict(zip(map(tuple, np.round(n.nodes[:, :2], 3)), n.labels))
    assert lab[(1.0, 1.0)] == 1 and lab[(2.0, 2.0)] == 0


def test_detection_history_keeps_ten_frames_aligned():
    h = DetectionHistory(10)
    for k in range(15):
        T = np.array([0.1 * k, 0.0, 0.05 * k])
        out = h.update(T, transform_points(invert(T), np.array([[2.0, 0.5]])))
    assert len(out) == 10
    assert np.allclose(transform_points(T, out), [[2.0, 0.5]] * 10, atol=1e-9)


def test_dead_reckoning_uses_gyro_and_rejects_missing_odometry():
    dr = DeadReckoning("gyro")
    imu = np.array([[0.05, 0, 0, 0.5, 0, 0, 9.8]])
    dr.update(frame({}, (0.2, 0.0), 0.0, 0))
    T = dr.update(frame({}, (0.2, 0.0), 0.05, 1, imu))
    assert np.isclose(T[2], 0.025)  # yaw from the gyro (0.5 rad/s), not the wheels (0)
    with pytest.raises(ValueError, match="frame 2.*wheel odometry"):
        dr.update(frame({}, None, 0.1, 2))


def test_dead_reckoning_follows_the_exact_arc_and_takes_the_callers_yaw_rate():
    """Constant speed and yaw rate: the pose is the closed-form circle at every step (the state
    carried between frames), and a yaw rate handed in gives the same poses as one computed here."""
    v, w, dt = 0.5, 0.3, 0.05
    imu = np.array([[0.0, 0, 0, w, 0, 0, 9.8]])
    own, given = DeadReckoning("gyro"), DeadReckoning("gyro")
    for k in range(400):  # 6 s: past a half turn, so the yaw wraps
        fr = frame({}, (v, 0.0), k * dt, k, imu)
        T = own.update(fr)
        assert np.array_equal(T, given.update(fr, yaw_rate=w))
        t = k * dt
        expected = [v / w * np.sin(w * t), v / w * (1 - np.cos(w * t)), np.arctan2(np.sin(w * t), np.cos(w * t))]
        assert np.allclose(T, expected, atol=1e-9), k
