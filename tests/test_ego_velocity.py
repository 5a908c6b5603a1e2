"""Radar ego-velocity from Doppler, and RaGNNarok on radar (+ IMU) recordings without wheel odometry."""

from __future__ import annotations

import numpy as np
import pytest

from ragnnarok.ego_velocity import base_motion, frame_base_motion, sensor_velocity


def _true_motion(seq):
    gt, t = seq.pose_gt, seq.t
    dp = np.gradient(gt[:, :2], t, axis=0)
    v = dp[:, 0] * np.cos(gt[:, 2]) + dp[:, 1] * np.sin(gt[:, 2])
    return v, np.gradient(np.unwrap(gt[:, 2]), t)


def test_sensor_velocity_recovers_a_known_motion_through_ghosts():
    rng = np.random.default_rng(1)
    for dims in (2, 3):
        v_true = np.array([1.2, -0.4, 0.1][:dims])
        p = rng.uniform(-8, 8, (80, dims))
        u = p / np.linalg.norm(p, axis=1, keepdims=True)
        vr = -u @ v_true + rng.normal(0, 0.02, 80)
        vr[:25] = rng.uniform(-3, 3, 25)  # ghosts and movers: nearly a third
        fit = sensor_velocity(p, vr, dims=dims)
        assert np.allclose(fit.params, v_true, atol=0.03)
        assert fit.inliers[25:].mean() > 0.95 and fit.inliers[:25].mean() < 0.3
        assert np.all(np.sqrt(np.diag(fit.cov)) < 0.02)


def test_base_motion_solves_speed_and_yaw_rate_from_two_offset_radars():
    rng = np.random.default_rng(2)
    mounts = [np.array([0.5, 0.0, 0.0]), np.array([-0.5, 0.2, np.pi])]
    v, w = 0.8, 0.6
    radars = []
    for T in mounts:
        p = np.column_stack([rng.uniform(1, 9, 60), rng.uniform(-5, 5, 60), np.zeros(60)])
        c, s = np.cos(T[2]), np.sin(T[2])
        vb = np.array([v - w * T[1], w * T[0]])
        vs = np.array([c * vb[0] + s * vb[1], -s * vb[0] + c * vb[1]])
        vr = -(p[:, 0] * vs[0] + p[:, 1] * vs[1]) / np.linalg.norm(p[:, :2], axis=1)
        radars.append((np.column_stack([p, vr, np.full(60, 10.0)]), T))
    fit = base_motion(radars)
    assert fit.params == pytest.approx([v, w], abs=1e-6)
    only_v = base_motion(radars, omega=w)
    assert only_v.params == pytest.approx([v], abs=1e-6)


def test_doppler_ego_velocity_matches_the_simulators_truth(small_sequence):
    """On simulated radar (ghosts, people, latency), the Doppler speed is as good as the wheels'."""
    seq = small_sequence
    v, w = _true_motion(seq)
    err_v, err_w, err_wheel = [], [], []
    for i in range(3, seq.n_frames - 3):
        f = seq.frame(i)
        fit = frame_base_motion(f, use_gyro=False)
        if fit.ok:
            err_v.append(abs(fit.params[0] - v[i]))
            err_w.append(abs(fit.params[1] - w[i]))
        err_wheel.append(abs(f.odom[0] - v[i]))
    assert len(err_v) > 0.9 * (seq.n_frames - 6)
    assert np.median(err_v) < 0.03 and np.median(err_v) < 2 * np.median(err_wheel)
    assert np.median(err_w) < 0.1


def test_ragnnarok_with_a_doppler_motion_source_matches_the_wheel_pipeline(small_sequence):
    from ragnnarok.frontends.discovery import create_frontend
    from ragnnarok.frontends.run import run_frontend

    n = {}
    for ms in ("wheel", "radar_doppler", "radar_doppler_imu"):
        run = run_frontend(create_frontend("ragnnarok", {"motion_source": ms}), small_sequence)
        n[ms] = np.array([len(run.clouds[i]) for i in range(small_sequence.n_frames)], float)
    for ms in ("radar_doppler", "radar_doppler_imu"):
        assert abs(n[ms].mean() - n["wheel"].mean()) < 0.15 * n["wheel"].mean()


def test_ragnnarok_runs_on_the_real_ti_bag_without_odometry():
    """The real TI IWR6843AOP bag has radar and IMU, no wheel odometry: the wheel pipeline refuses,
    the Doppler + IMU one runs, and the Doppler fit of a static scene explains its points."""
    from conftest import fixture_path

    from bench.run.config import load_matrix
    from ragnnarok.data.errors import MissingInput
    from ragnnarok.data.loaders import load_any
    from ragnnarok.frontends.discovery import create_frontend
    from ragnnarok.frontends.run import run_frontend

    fixture_path("real_radar", "ti_mmwave_rospkg_demo.bag")
    ds = next(d for d in load_matrix("real").datasets if d.name == "ti_radar_bag")
    seq = load_any(ds.path, calibration=ds.calibration, topics=ds.topics)
    assert seq.odom is None and len(seq.imu.values)
    with pytest.raises(MissingInput, match="wheel odometry"):
        run_frontend(create_frontend("ragnnarok", {}), seq)
    run = run_frontend(create_frontend("ragnnarok", {"motion_source": "radar_doppler_imu"}), seq)
    pts = np.array([len(run.clouds[i]) for i in range(seq.n_frames)])
    assert pts.mean() > 20
    # the rig moves sideways as much as forwards: the 3D motion keeps far more of the walking frames'
    # detections than the planar model of a wheeled robot (which calls most of them dynamic)
    run3 = run_frontend(create_frontend("ragnnarok_velocity", {"motion_source": "radar_doppler_3d"}), seq)
    run2 = run_frontend(create_frontend("ragnnarok_velocity", {"motion_source": "radar_doppler_imu"}), seq)
    per_frame = seq.radars["radar"].detections.counts()
    moving = np.repeat(np.array([np.median(np.abs(seq.radars["radar"].detections[i][:, 3])) > 0.05
                                 for i in range(seq.n_frames)]), per_frame)
    kept3, kept2 = np.asarray(run3.keep)[moving].mean(), np.asarray(run2.keep)[moving].mean()
    assert kept3 > 2 * kept2 and kept3 > 0.4, (kept3, kept2)
    fits = [frame_base_motion(seq.frame(i), True) for i in range(seq.n_frames)]
    speeds = np.array([f.params[0] for f in fits if f.ok])
    assert len(speeds) > 0.95 * seq.n_frames
    assert np.percentile(np.abs(speeds), 25) < 0.05 and np.percentile(np.abs(speeds), 90) > 0.8  # stands, then walks
    assert np.median([f.residual_rms for f in fits if f.ok]) < 0.1


def test_radar_inertial_odometry_tracks_as_well_as_the_wheels():
    """rio[radar_imu] (Doppler speed + gyro, no wheels) against wheel dead reckoning on a simulated
    trial: its ATE is no worse; the Doppler-only yaw rate (radars 0.15 m off centre) drifts more."""
    import ragnnarok.sim.builtin as b
    from localizers.backends.base import BackEndInputs
    from localizers.backends.dead_reckoning import DeadReckoning
    from localizers.backends.rio import RadarInertialOdometry, RIOConfig
    from localizers.core.metrics import per_frame_errors, summarise
    from ragnnarok.sim.simulator import TrialSpec, simulate_trial

    seq = simulate_trial(b.load_environment("env1_office"), TrialSpec("env1_office", 3, 600, 11, 2, "test"))
    ate = {}
    for name, be in (("wheel", DeadReckoning()), ("rio", RadarInertialOdometry()),
                     ("doppler_only", RadarInertialOdometry(RIOConfig(source="radar")))):
        ate[name] = summarise(per_frame_errors(be.run(BackEndInputs(seq)).poses, seq.pose_gt)).ate_tr_mean
    assert ate["rio"] <= 1.1 * ate["wheel"], ate
    assert ate["doppler_only"] > ate["rio"]
    m = RadarInertialOdometry().run(BackEndInputs(seq)).metrics  # the Doppler ego-speed against the truth
    assert m["doppler_fitted_share"] > 0.9 and m["doppler_speed_error_mps_mean"] < 0.05, m


def test_radar_inertial_odometry_runs_on_the_real_ti_bag():
    from conftest import fixture_path

    from bench.run.config import load_matrix
    from localizers.backends.base import BackEndInputs
    from localizers.backends.rio import RadarInertialOdometry
    from ragnnarok.data.loaders import load_any

    fixture_path("real_radar", "ti_mmwave_rospkg_demo.bag")
    ds = next(d for d in load_matrix("real").datasets if d.name == "ti_radar_bag")
    seq = load_any(ds.path, calibration=ds.calibration, topics=ds.topics)
    res = RadarInertialOdometry().run(BackEndInputs(seq))
    path = float(np.linalg.norm(np.diff(res.poses[:, :2], axis=0), axis=1).sum())
    assert np.isfinite(res.poses).all() and 10.0 < path < 60.0  # about 20 s of walking at 1.1-1.4 m/s
    assert res.metrics["doppler_rejected_share"] < 0.2
    # no jump: walking covers 0.15 m a frame; before the speed restarts, a run of gated measurements
    # ended in one accepted update that moved the pose 1.14 m (and 0.99 m) within a frame
    steps = np.linalg.norm(np.diff(res.poses[:, :2], axis=0), axis=1)
    assert steps.max() < 0.5 and res.metrics["motion_restarts"] > 0, (steps.max(), res.metrics)


def test_slam_takes_radar_inertial_odometry_where_there_are_no_wheels():
    """Pose-graph SLAM with ``odometry.source: rio`` on a simulated trial stripped of its wheel
    odometry: the plain SLAM refuses it; with RIO as its odometry, scan matching on the lidar ends
    closer to the truth than RIO alone."""
    import dataclasses

    import ragnnarok.sim.builtin as b
    from localizers.backends.base import BackEndInputs
    from localizers.backends.rio import RadarInertialOdometry
    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
    from localizers.core.metrics import per_frame_errors, summarise
    from ragnnarok.data.errors import MissingInput
    from ragnnarok.sim.simulator import TrialSpec, simulate_trial

    full = simulate_trial(b.load_environment("env1_office"), TrialSpec("env1_office", 3, 600, 11, 2, "test"))
    seq = dataclasses.replace(full, odom=None, odom_pose=None)
    with pytest.raises(MissingInput, match="odometry"):
        PoseGraphSLAM().run(BackEndInputs(seq, seq.lidar))
    rio = RadarInertialOdometry().run(BackEndInputs(seq)).poses
    res = PoseGraphSLAM(SLAMConfig(odometry={"source": "rio"})).run(BackEndInputs(seq, seq.lidar))

    def ate(p):
        return summarise(per_frame_errors(p, seq.pose_gt)).ate_tr_mean

    assert res.metrics["scan_factors"] > 0.9 * (res.metrics["keyframes"] - 1)
    assert ate(res.poses) < ate(rio), (ate(res.poses), ate(rio))


def test_slam_on_radar_inertial_odometry_closes_the_real_ti_bags_loop():
    """The TI bag starts and ends at the same spot. ``slam[rio]`` (body_3d RIO as the odometry, the
    Naive radar clouds for scan matching) ends within the issue's 0.5 m and 5 deg of its start. With
    the wheel-odometry bias state forced on (its per-metre heading drift lets noisy radar scan factors
    turn the graph), it ended 25 deg off: the default for ``source: rio`` is off (decision 0023)."""
    from conftest import fixture_path

    from bench.run.config import load_matrix
    from localizers.backends.base import BackEndInputs
    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
    from ragnnarok.data.loaders import load_any
    from ragnnarok.frontends.discovery import create_frontend
    from ragnnarok.frontends.run import run_frontend

    fixture_path("real_radar", "ti_mmwave_rospkg_demo.bag")
    ds = next(d for d in load_matrix("real").datasets if d.name == "ti_radar_bag")
    seq = load_any(ds.path, calibration=ds.calibration, topics=ds.topics)
    clouds = run_frontend(create_frontend("naive", {}), seq).clouds
    odometry = {"source": "rio", "rio": {"source": "radar_imu", "motion_model": "body_3d"}}

    def loop_error(cfg):
        p = PoseGraphSLAM(cfg).run(BackEndInputs(seq, clouds)).poses
        return float(np.hypot(*(p[-1, :2] - p[0, :2]))), float(np.degrees(abs(np.angle(np.exp(1j * (p[-1, 2] - p[0, 2]))))))

    cfg = SLAMConfig(odometry=odometry)
    assert not cfg.odometry.bias
    d, h = loop_error(cfg)
    assert d <= 0.5 and h <= 5.0, (d, h)
    d_bias, h_bias = loop_error(SLAMConfig(odometry={**odometry, "bias": True}))
    assert h_bias > 3 * h, (h_bias, h)
