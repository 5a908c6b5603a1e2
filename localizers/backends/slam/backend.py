"""The pose-graph SLAM back end: the orchestrator over the parts of this package."""

from __future__ import annotations

import time
from contextlib import contextmanager
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from localizers.backends.base import BackEndInputs, BackEndResult
from localizers.backends.odometry_bias import corrected_increment
from localizers.backends.slam.config import SLAMConfig
from localizers.backends.slam.factors import keyframes, match_scan, submap
from localizers.backends.slam.graph import PoseGraph, final_stage
from localizers.backends.slam.loops import LoopSearch
from localizers.core.radar_inertial import radar_inertial_odometry
from localizers.mapping.occupancy import build_map
from ragnnarok.data.errors import MissingInput
from ragnnarok.data.sequence import Ragged, Sequence
from ragnnarok.geometry import compose, invert, relative

SLAM_REPORTS = ("keyframes", "scan_factors", "loop_closures", "loop_candidates_tested", "loops_rejected_by_gnc",
                "loops_rejected_ambiguous", "loop_correlative_searches", "revisit_factors", "revisits_rejected_by_gnc",
                "slam_wall_s", "scan_matching_s", "loop_search_s", "revisit_s", "optimisation_s")


class _Clock(dict):
    """Seconds spent per stage (``with clock("scan_matching_s"): ...``)."""

    @contextmanager
    def __call__(self, stage: str):
        t0 = time.perf_counter()
        try:
            yield
        finally:
            self[stage] = self.get(stage, 0.0) + time.perf_counter() - t0


class PoseGraphSLAM:
    """GTSAM pose-graph SLAM on one front end's clouds and the odometry (no prior map)."""

    name = "slam"

    def __init__(self, cfg: SLAMConfig = SLAMConfig()) -> None:
        self.cfg = cfg

    def keyframes(self, odom_pose: NDArray[np.floating]) -> NDArray[np.int64]:
        """Indices of the keyframes of ``odom_pose`` (N, 3): :func:`factors.keyframes`."""
        return keyframes(odom_pose, self.cfg.keyframes)

    def match_scan(self, points_submap, points_base, guess, prev_motion=None):
        """The scan factor's match (:func:`factors.match_scan` with this config)."""
        return match_scan(self.cfg.scan, self.cfg.icp_kernel, points_submap, points_base, guess, prev_motion)

    def run(self, inputs: BackEndInputs) -> BackEndResult:
        if inputs.clouds is None:
            raise ValueError(f"{inputs.seq.meta.name}: SLAM needs a front end's clouds")
        seq = inputs.seq
        start = inputs.T_world_start if inputs.T_world_start is not None else (
            seq.pose_gt[0] if seq.pose_gt is not None else np.zeros(3))
        odom_pose = None
        if self.cfg.odometry.source == "rio":  # radar + IMU recordings: the odometry from the radar's Doppler
            odom_pose, _ = radar_inertial_odometry(seq, start, self.cfg.odometry.rio)
        res = self.run_clouds(seq, inputs.clouds, start, odom_pose)
        res.map = build_map(res.poses, [inputs.clouds[i] for i in range(seq.n_frames)], self.cfg.map)
        return res

    def run_clouds(self, seq: Sequence, clouds: Ragged, T_world_start: NDArray[np.floating],
                   odom_pose: NDArray[np.floating] | None = None, g2o_path: str | Path | None = None) -> BackEndResult:
        """Optimise the graph of ``seq`` (odometry: ``odom_pose`` or the sequence's own): per
        keyframe an odometry factor, a scan factor against the submap before it and, every
        ``loops.every`` keyframes, the loop closures found; then the final GNC and revisit pass."""
        cfg, clock, t_start = self.cfg, _Clock(), time.perf_counter()
        odo = _odometry(seq, odom_pose)
        kf = self.keyframes(odo)
        scans = [np.asarray(clouds[i], float) for i in kf]
        g = PoseGraph(cfg, T_world_start)
        loops = LoopSearch(cfg.loops, scans, cfg.icp_kernel)
        path_len, prev_motion, n_scan, closures = np.zeros(len(kf)), np.zeros(3), 0, []

        def searches_loops(j: int) -> bool:  # keyframe j runs the loop search
            return j % cfg.loops.every == 0 and j > cfg.loops.min_gap

        for k in range(1, len(kf)):
            raw = relative(odo[kf[k - 1]], odo[kf[k]])
            path_len[k] = path_len[k - 1] + float(np.hypot(raw[0], raw[1]))
            d_odo = g.odometry(k, raw)
            with clock("scan_matching_s"):
                sub = submap(g.est, scans, k - 1, range(max(0, k - cfg.scan.submap_keyframes), k))
                r = self.match_scan(sub, scans[k], d_odo, prev_motion)
                if r is not None:
                    prev_motion, n_scan = r.T_world_base, n_scan + 1
                    cov = r.covariance if (cfg.scan.covariance == "icp" and r.covariance is not None) else None
                    g.scan(k, r.T_world_base, cov)
                g.keyframe(k, compose(g.est[-1], r.T_world_base if r is not None else d_odo))
            with clock("loop_search_s"):
                if searches_loops(k):
                    for cl in loops.close(k, np.array(g.est), path_len):
                        g.loop(cl.c, cl.k, cl.T_c_k)
                        closures.append((int(kf[cl.c]), int(kf[cl.k]), *cl.T_c_k, cl.fitness, cl.rmse,
                                         cl.start_offset_rad))
            with clock("optimisation_s"):  # all poses only where the next keyframe searches for loops
                full = searches_loops(k + 1)
                if full or (k + 1) % cfg.optimiser.isam2_every == 0:
                    g.update(k, full=full)
        with clock("optimisation_s"):
            stage = final_stage(g, g.solve(), scans)
        clock["optimisation_s"] -= stage.revisit_s
        kf_poses = np.array([[stage.result.atPose2(j).x(), stage.result.atPose2(j).y(), stage.result.atPose2(j).theta()]
                             for j in range(len(kf))])
        if g2o_path is not None:
            _write_g2o(stage, g2o_path)
        metrics = {"keyframes": float(len(kf)), "scan_factors": float(n_scan), "loop_closures": float(len(closures)),
                   "loop_candidates_tested": float(loops.tested), "loops_rejected_by_gnc": float(stage.loops_rejected),
                   "loops_rejected_ambiguous": float(loops.ambiguous),
                   "loop_correlative_searches": float(loops.correlative_searches),
                   "revisit_factors": float(stage.revisits), "revisits_rejected_by_gnc": float(stage.revisits_rejected),
                   "slam_wall_s": time.perf_counter() - t_start, "scan_matching_s": clock.get("scan_matching_s", 0.0),
                   "loop_search_s": clock.get("loop_search_s", 0.0), "revisit_s": stage.revisit_s,
                   "optimisation_s": clock.get("optimisation_s", 0.0)}
        return BackEndResult(f"slam[{cfg.optimiser.mode}]", np.asarray(seq.t, float),
                             frame_poses(kf, kf_poses, odo, stage.kf_bias if cfg.odometry.bias else None),
                             np.zeros(seq.n_frames, bool), metrics,
                             {"mode": cfg.optimiser.mode, "robust": cfg.optimiser.robust, "closures": closures,
                              "keyframe_frames": kf.tolist(),
                              **({"scan_factors_rejected_by_gnc": stage.scans_rejected}
                                 if cfg.optimiser.gnc_unknowns == "loops_and_scans" else {}),
                              **({"odometry_bias": stage.kf_bias.tolist()} if cfg.odometry.bias else {})})


def _odometry(seq: Sequence, odom_pose: NDArray[np.floating] | None) -> NDArray[np.float64]:
    """The odometry pose per frame (N, 3): ``odom_pose`` or the sequence's own."""
    if odom_pose is None and seq.odom_pose is None:
        raise MissingInput(f"{seq.meta.name}: SLAM needs an odometry pose per frame (odom_pose)")
    odo = np.asarray(odom_pose if odom_pose is not None else seq.odom_pose, float)
    if len(odo) != seq.n_frames:
        raise ValueError(f"{seq.meta.name}: {len(odo)} odometry poses for {seq.n_frames} frames")
    return odo


def frame_poses(kf: NDArray[np.int64], kf_poses: NDArray[np.float64], odo: NDArray[np.float64],
                kf_bias: NDArray[np.float64] | None) -> NDArray[np.float64]:
    """Per-frame poses: the last keyframe's optimised pose composed with the odometry increment
    since it (corrected by that keyframe's bias, where given)."""
    owner = np.searchsorted(kf, np.arange(len(odo)), side="right") - 1
    inc = compose(invert(odo[kf[owner]]), odo)
    if kf_bias is not None:
        inc = corrected_increment(inc, kf_bias[owner])
    return compose(kf_poses[owner], inc)


def _write_g2o(stage, path: str | Path) -> None:
    """The pose graph (without the prior) and the final estimate as a g2o file."""
    import gtsam

    export = gtsam.NonlinearFactorGraph()
    for i in range(1, stage.pose_graph.size()):
        export.add(stage.pose_graph.at(i))
    gtsam.writeG2o(export, stage.result, str(path))
