"""Back ends: ICP engines, EKF gating and robustness, mapping and map_server files, SLAM on a real log."""

import numpy as np
import pytest
import yaml
from PIL import Image

from conftest import fixture_path
from localizers.backends import BackEndInputs
from localizers.backends.dead_reckoning import dead_reckoning
from localizers.backends.ekf import EKFConfig, EKFLocalizer
from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
from localizers.core.metrics import per_frame_errors, summarise
from localizers.icp import ICPConfig, make_matcher
from localizers.mapping.occupancy import MapperConfig, build_map, compare_maps
from localizers.tools.map_server import load_map, save_map
from ragnnarok.data.sequence import Ragged, Sequence, SequenceMeta
from ragnnarok.odometry import anchor, drifted_odometry
from ragnnarok.sim.raycast import cast_rays

ROOM = np.array([[[0, 0], [12, 0]], [[12, 0], [12, 8]], [[12, 8], [0, 8]], [[0, 8], [0, 0]],
                 [[4, 3], [6, 3]], [[6, 3], [6, 4]], [[9, 5], [9, 7]]], float)


def room_points(step=0.02):
    pts = []
    for (a, b) in ROOM:
        n = int(np.linalg.norm(b - a) / step) + 1
        s = np.linspace(0, 1, n)[:, None]
        pts.append(a + s * (b - a))
    return np.concatenate(pts)


def synthetic_sequence(n, rng, seg=ROOM, gap_at=None, n_beams=180):
    """A robot circling (radius 2.5 m at 0.3 m/s) in a room; lidar by ray casting; wheel odometry
    with a 2 % scale error and a 0.2 deg/s gyro bias; ``gap_at`` inserts a 10 s time gap."""
    t = np.arange(n) * 0.05
    if gap_at is not None:
        t[gap_at:] += 10.0
    v, radius = 0.3, 2.5
    th = v / radius * t
    gt = np.column_stack([6.0 + radius * np.sin(th), 4.0 - radius * np.cos(th), th])
    gt[:, 2] = np.arctan2(np.sin(th), np.cos(th))
    scans = []
    ang = np.linspace(-np.pi, np.pi, n_beams, endpoint=False)
    for T in gt:
        r, _ = cast_rays(T[:2], ang + T[2], seg, 10.0)
        ok = np.isfinite(r)
        scans.append(np.column_stack([r[ok] * np.cos(ang[ok]), r[ok] * np.sin(ang[ok])]) +
                     rng.normal(0, 0.01, (ok.sum(), 2)))
    vm = np.full(n, v * 1.02)
    wm = np.full(n, v / radius + np.deg2rad(0.2))
    imu = [np.array([[ti, 0, 0, wi, 0, 0, 9.8]]) for ti, wi in zip(t, wm)]
    return Sequence(SequenceMeta("synthetic"), t, np.column_stack([vm, wm]), Ragged.from_list(imu, 7, np.float64),
                    Ragged.from_list(scans, 2), {}, pose_gt=gt)


def ekf_run(cfg, map_points, seq, clouds):
    return EKFLocalizer(cfg).run(BackEndInputs(seq, clouds, map_points))


@pytest.mark.parametrize("engine,nn", [("p2p", "kdtree"), ("p2p", "grid"), ("p2l", "kdtree"), ("kiss", "kdtree"),
                                       ("open3d", "kdtree")])
def test_icp_engines_recover_offset(engine, nn):
    rng = np.random.default_rng(0)
    mp = room_points()
    T = np.array([5.0, 5.5, 0.4])
    r, _ = cast_rays(T[:2], np.linspace(-np.pi, np.pi, 200, endpoint=False) + T[2], ROOM, 10.0)
    ang = np.linspace(-np.pi, np.pi, 200, endpoint=False)
    scan = np.column_stack([r * np.cos(ang), r * np.sin(ang)]) + rng.normal(0, 0.01, (200, 2))
    m = make_matcher(ICPConfig(engine=engine, nn=nn, max_iterations=30), mp)
    res = m.align(scan, T + [0.15, -0.12, 0.04])
    assert res.ok and np.hypot(*(res.T_world_base - T)[:2]) < 0.03 and abs(res.T_world_base[2] - T[2]) < 0.01


def test_icp_too_few_points_and_nan():
    m = make_matcher(ICPConfig(), room_points())
    res = m.align(np.array([[1.0, 0.0], [np.nan, 2.0]]), np.zeros(3))
    assert not res.ok and np.allclose(res.T_world_base, 0)
    with pytest.raises(ValueError, match="non-empty map"):
        make_matcher(ICPConfig(), np.zeros((0, 2)))
    with pytest.raises(ValueError, match="'p2p', 'p2l', 'kiss' or 'open3d'"):
        ICPConfig(engine="ndt")  # type: ignore[arg-type]


def test_ekf_tracks_gates_outliers_and_stays_spd():
    rng = np.random.default_rng(1)
    seq = synthetic_sequence(10_000, rng, n_beams=90)
    clouds = [seq.lidar[i] for i in range(seq.n_frames)]
    # corrupt every 50th scan: shifted by 0.3 m, ICP follows it to a wrong, well-matched pose
    bad = np.arange(100, seq.n_frames, 50)
    for i in bad:
        clouds[i] = clouds[i] + np.array([0.3, 0.0])
    # a tight R (the authors' 0.5 m sigma gates only errors above ~1.4 m)
    res = ekf_run(EKFConfig(r_sigma=(0.05, 0.05, 0.02)), room_points(0.05), seq, Ragged.from_list(clouds, 2))
    s = summarise(per_frame_errors(res.poses, seq.pose_gt))
    dr = summarise(per_frame_errors(dead_reckoning(seq), seq.pose_gt))
    assert s.ate_tr_mean < 0.1 < dr.ate_tr_mean
    assert res.diagnostics["final_P_min_eig"] > 0  # symmetric positive definite after 10,000 frames
    assert not res.lost.any()
    gated_frames = np.isin(np.arange(seq.n_frames), bad)
    assert res.metrics["gated_share"] >= 0.5 * gated_frames.mean()  # most corrupted updates rejected


def test_ekf_time_gap_and_perturbed_start_and_lost():
    rng = np.random.default_rng(2)
    seq = synthetic_sequence(600, rng, gap_at=300)
    cfg, mp = EKFConfig(init_perturbation=(0.3, -0.2, 0.1)), room_points(0.05)
    res = ekf_run(cfg, mp, seq, seq.lidar)
    e = per_frame_errors(res.poses, seq.pose_gt)
    assert e.ate_tr[-100:].mean() < 0.1  # converged from the perturbed start and through the gap
    # with no usable scans the filter reports itself lost instead of averaging silently
    empty = Ragged.from_list([np.zeros((0, 2))] * seq.n_frames, 2)
    res = ekf_run(cfg, mp, seq, empty)
    assert res.lost.any() and res.metrics["icp_fail_share"] == 1.0
    with pytest.raises(ValueError, match="clouds for"):
        ekf_run(cfg, mp, seq, Ragged.from_list([np.zeros((0, 2))] * 3, 2))


def test_degenerate_corridor_does_not_corrupt_the_filter():
    corridor = np.array([[[-50, 0], [50, 0]], [[-50, 2], [50, 2]]], float)
    n = 400
    t = np.arange(n) * 0.05
    gt = np.column_stack([np.linspace(0, 0.3 * 0.05 * n, n), np.full(n, 1.0), np.zeros(n)])
    ang = np.linspace(-np.pi, np.pi, 120, endpoint=False)
    scans = []
    for T in gt:
        r, _ = cast_rays(T[:2], ang, corridor, 10.0)
        ok = np.isfinite(r)
        scans.append(np.column_stack([r[ok] * np.cos(ang[ok]), r[ok] * np.sin(ang[ok])]))
    seq = Sequence(SequenceMeta("corridor"), t, np.tile([0.3 * 1.05, 0.0], (n, 1)),
                   Ragged.from_list([np.array([[ti, 0, 0, 0, 0, 0, 9.8]]) for ti in t], 7, np.float64),
                   Ragged.from_list(scans, 2), {}, pose_gt=gt)
    mp = np.concatenate([np.column_stack([np.linspace(-50, 50, 5000), np.zeros(5000)]),
                         np.column_stack([np.linspace(-50, 50, 5000), np.full(5000, 2.0)])])
    res = ekf_run(EKFConfig(), mp, seq, seq.lidar)
    e = per_frame_errors(res.poses, seq.pose_gt)
    # across the corridor ICP constrains y and yaw; along it the 5 % odometry error remains, unamplified
    assert np.abs(res.poses[:, 1] - 1.0).max() < 0.05
    assert e.ate_tr[-1] < 0.05 * gt[-1, 0] + 0.1
    assert res.diagnostics["final_P_min_eig"] > 0


def test_map_server_files_read_by_plain_yaml_and_image(tmp_path):
    rng = np.random.default_rng(4)
    seq = synthetic_sequence(200, rng)
    m = build_map(seq.pose_gt, [seq.lidar[i] for i in range(seq.n_frames)], MapperConfig(resolution=0.05))
    p = save_map(m, tmp_path / "room.yaml")
    info = yaml.safe_load(p.read_text())  # what a ROS user's map_server reads
    img = np.asarray(Image.open(tmp_path / info["image"]))
    assert img.dtype == np.uint8 and img.shape == m.shape and set(np.unique(img)) <= {0, 205, 254}
    assert info["resolution"] == 0.05 and len(info["origin"]) == 3 and info["negate"] == 0
    # a wall cell: world (12, 4) is the east wall; row 0 of the image is the highest y
    col = int((12.0 - info["origin"][0]) / 0.05)
    row = img.shape[0] - 1 - int((4.0 - info["origin"][1]) / 0.05)
    assert (img[row - 2:row + 3, col - 2:col + 3] == 0).any()
    back = load_map(p)
    assert compare_maps(back, m)["f1"] > 0.99
    wrong = build_map(seq.pose_gt + [0.3, 0.0, 0.0], [seq.lidar[i] for i in range(seq.n_frames)], template=m)
    assert compare_maps(wrong, m)["f1"] < compare_maps(back, m)["f1"]


@pytest.mark.parametrize("mode", ["isam2", "batch"])
def test_slam_on_a_csail_segment_removes_drift(mode):
    """The first 150 scans of csail (about 1 m and 20 deg apart, no usable timestamps) from the
    real matrix's drifted odometry: SLAM ends far below the drift, incrementally (iSAM2) and in one
    Levenberg-Marquardt solve (batch: closures searched on the chained estimate). The drifted
    odometry is 7.6 m off; SLAM 0.26 m (iSAM2) and 0.36 m (batch) with the revisit factors and the
    loop search at every second keyframe (0.39 and 0.61 m without the revisit factors), 0.32 and 0.45 m
    with the odometry bias state and the loop search at every keyframe, 0.44 and 0.64 m with the
    five-start scan factors alone, 0.26 and 0.17 m with one start and the 0.03 rad/m
    wheel-heading sigma (held-out log: the settings were chosen on Intel; README, issue 13)."""
    from ragnnarok.data import carmen

    seq = carmen.read(fixture_path("real_lidar", "csail-corrected.log.gz")).frames(0, 150)
    odo = drifted_odometry(seq.odom_pose, np.random.default_rng(0))
    res = PoseGraphSLAM(SLAMConfig(optimiser={"mode": mode})).run_clouds(seq, seq.lidar, seq.pose_gt[0], odom_pose=odo)
    assert res.name == f"slam[{mode}]"
    a_odo = summarise(per_frame_errors(anchor(odo, seq.pose_gt[0]), seq.pose_gt)).ate_tr_mean
    a_slam = summarise(per_frame_errors(res.poses, seq.pose_gt)).ate_tr_mean
    assert a_odo / a_slam > 5 and a_slam < 1.0, (a_odo, a_slam)
    assert res.metrics["loop_closures"] >= 1


def test_slam_on_intel_log_removes_drift(tmp_path):
    from ragnnarok.data import carmen
    import gtsam

    seq = carmen.read(fixture_path("real_lidar", "intel-corrected.log.gz"))
    odo = drifted_odometry(seq.odom_pose, np.random.default_rng(0))
    odo_w = anchor(odo, seq.pose_gt[0])
    res = PoseGraphSLAM(SLAMConfig(optimiser={"mode": "isam2"})).run_clouds(seq, seq.lidar, seq.pose_gt[0], odom_pose=odo,
                                                             g2o_path=tmp_path / "g.g2o")
    a_odo = summarise(per_frame_errors(odo_w, seq.pose_gt)).ate_tr_mean
    a_slam = summarise(per_frame_errors(res.poses, seq.pose_gt)).ate_tr_mean
    # 0.077 m with the revisit factors (results/real, intel_s0), 0.062 m with the odometry bias state
    # alone (18a1618), 0.198 m without it (8934699)
    assert a_odo / a_slam > 5 and a_slam < 0.12, (a_odo, a_slam)
    assert res.metrics["loop_closures"] > 50
    assert res.metrics["revisit_factors"] > 500  # Intel comes back to its rooms over and over (913 at the base drift)
    graph, initial = gtsam.readG2o(str(tmp_path / "g.g2o"), False)
    assert initial.size() == res.metrics["keyframes"]
    # the export holds every factor but the prior: odometry and scan factors between consecutive
    # keyframes, the loop closures (GNC's rejected ones too) and the revisit factors
    m = res.metrics
    assert graph.size() == m["keyframes"] - 1 + m["scan_factors"] + m["loop_closures"] + m["revisit_factors"]


@pytest.mark.parametrize("fmt", ["tum", "kitti", "euroc"])
def test_an_external_trajectory_scores_like_the_back_end_that_made_it(tiny_dataset, tmp_path, fmt):
    """Dead reckoning's own trajectories, written by evo's file writers in each format, scored through a
    matrix by the `external` back end: every trajectory metric equals dead reckoning's own."""
    from pathlib import Path

    import pandas as pd
    from evo.core.trajectory import PoseTrajectory3D
    from evo.tools import file_interface

    from bench.run.config import parse_matrix
    from bench.run.executors import LocalExecutor
    from bench.run.runner import Runner
    from bench.report.write import write_report
    from localizers.backends.dead_reckoning import dead_reckoning
    from ragnnarok.data import store

    root = Path(__file__).resolve().parents[1]
    base = {"cache_dir": str(tmp_path / "cache"), "results_dir": str(tmp_path / "results"),
            "maps_dir": str(root / "maps"),
            "datasets": [{"name": "tiny", "kind": "native", "path": str(tiny_dataset), "sequences": ["*_t00"]}],
            "frontends": [{"name": "naive"}]}
    Runner(parse_matrix({**base, "name": "dr", "backends": [{"kind": "dead_reckoning"}]}), LocalExecutor(1),
           progress=False, report=write_report).run()
    files = tmp_path / "theirs"
    files.mkdir()
    for p in sorted(Path(tiny_dataset).glob("*_t00*")):
        seq = store.load(p)
        poses = dead_reckoning(seq)
        h = 0.5 * poses[:, 2]
        xyz = np.column_stack([poses[:, :2], np.zeros(len(poses))])
        quat = np.column_stack([np.cos(h), np.zeros(len(h)), np.zeros(len(h)), np.sin(h)])  # w x y z
        traj = PoseTrajectory3D(xyz, quat, np.asarray(seq.t, float))
        out = files / f"{seq.meta.name}.txt"
        if fmt == "tum":
            file_interface.write_tum_trajectory_file(str(out), traj)
        elif fmt == "kitti":
            file_interface.write_kitti_poses_file(str(out), traj)
        else:  # EuRoC's ground-truth CSV: timestamp in ns, position, quaternion w x y z
            rows = np.column_stack([np.round(np.asarray(seq.t) * 1e9), xyz, quat])
            out.write_text("#timestamp, p_x, p_y, p_z, q_w, q_x, q_y, q_z\n"
                           + "\n".join(",".join(f"{v:.9f}" for v in r) for r in rows) + "\n")
    Runner(parse_matrix({**base, "name": "ext", "backends": [
        {"kind": "external", "params": {"folder": str(files), "format": fmt, "name": "mine", "align": "none"}}]}),
        LocalExecutor(1), progress=False, report=write_report).run()
    dr = pd.read_csv(tmp_path / "results" / "dr" / "cells.csv").set_index("sequence")
    ext = pd.read_csv(tmp_path / "results" / "ext" / "cells.csv").set_index("sequence")
    dr = dr[dr.backend == "dead_reckoning"]
    ext = ext[ext.backend == "external[mine]"]
    assert len(ext) == len(dr) >= 1 and (ext.status == "ok").all()
    assert (ext.matched_share == 1.0).all()
    for col in ("ate_tr_mean", "ate_tr_rmse", "ate_hd_mean_deg", "rte_tr_mean", "rpe_tr_mean"):
        if col in dr:
            np.testing.assert_allclose(ext[col], dr.loc[ext.index, col], rtol=0, atol=1e-6, err_msg=col)


def test_an_external_trajectory_matches_frames_by_time_and_marks_the_rest_lost():
    from localizers.backends.external import match_to_frames

    t = np.arange(0, 10, 0.05)
    est_t = np.arange(0, 5, 0.1) + 0.01  # 10 Hz, half the run, 10 ms late
    est = np.column_stack([est_t, 2 * est_t, np.full(len(est_t), 3.1)])
    poses, lost = match_to_frames(est_t, est, t, 0.05, "interpolate")
    inside = t <= est_t[-1] + 0.05
    assert not lost[inside].any() and lost[~inside].all()
    within = (t > est_t[0]) & (t < est_t[-1])
    np.testing.assert_allclose(poses[within, 0], t[within], atol=1e-9)
    assert np.allclose(poses[~inside], poses[inside][-1])  # the last pose held where it is lost


def test_an_external_file_keys_its_cell_and_the_dataset_names_its_file(tiny_dataset, tmp_path):
    """Two datasets over one sequence read one file each (``{dataset}``); a rewritten file is scored
    again, not served from the cache; an unknown placeholder is refused with the ones allowed."""
    from pathlib import Path

    import pandas as pd

    from bench.run.config import ConfigError, parse_matrix
    from bench.run.executors import LocalExecutor
    from bench.run.runner import Runner
    from bench.report.write import write_report
    from localizers.backends.dead_reckoning import dead_reckoning
    from ragnnarok.data import store

    seq_dir = sorted(Path(tiny_dataset).glob("*_t00*"))[0]
    seq = store.load(seq_dir)
    truth = dead_reckoning(seq)
    files = tmp_path / "theirs"
    files.mkdir()

    def write(name: str, shift_x: float) -> None:
        h = 0.5 * truth[:, 2]
        rows = np.column_stack([seq.t, truth[:, 0] + shift_x, truth[:, 1], np.zeros(len(h)),
                                np.zeros(len(h)), np.zeros(len(h)), np.sin(h), np.cos(h)])
        np.savetxt(files / f"{name}.tum", rows)

    write("a", 0.0)
    write("b", 1.0)  # one metre off everywhere
    ext = {"kind": "external", "params": {"folder": str(files), "pattern": "{dataset}.tum", "name": "mine",
                                          "align": "none"}}
    doc = {"name": "ext", "cache_dir": str(tmp_path / "cache"), "results_dir": str(tmp_path / "results"),
           "datasets": [{"name": n, "kind": "native", "path": str(tiny_dataset), "sequences": [seq.meta.name]}
                        for n in ("a", "b")],
           "frontends": [{"name": "naive"}], "backends": [{"kind": "dead_reckoning"}, ext]}

    def run() -> tuple[pd.DataFrame, pd.DataFrame]:
        Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()
        df = pd.read_csv(tmp_path / "results" / "ext" / "cells.csv")
        return (df[df.backend == "external[mine]"].set_index("dataset"),
                df[df.backend == "dead_reckoning"].set_index("dataset"))

    first, dr = run()
    # dataset a's file is dead reckoning itself; b's is one metre off
    np.testing.assert_allclose(first.loc["a", "ate_tr_mean"], dr.loc["a", "ate_tr_mean"], atol=1e-6)
    assert abs(first.loc["b", "ate_tr_mean"] - first.loc["a", "ate_tr_mean"]) > 0.3
    write("a", 1.0)  # a rewritten file: its cell is scored again; b's is served from the cache
    second, _ = run()
    assert not bool(second.loc["a", "cached"]) and bool(second.loc["b", "cached"])
    np.testing.assert_allclose(second.loc["a", "ate_tr_mean"], first.loc["b", "ate_tr_mean"], atol=1e-9)
    bad = {**doc, "backends": [{"kind": "external", "params": {"folder": str(files), "pattern": "{run}.tum"}}]}
    with pytest.raises(ConfigError, match=r"unknown placeholder\(s\) \{run\}.*\{sequence\}, \{dataset\}"):
        parse_matrix(bad)
