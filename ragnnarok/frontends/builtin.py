"""Built-in front ends: ``naive``, ``lidar``, ``ragnnarok`` and its ablations.

``ragnnarok_velocity``: range gate + static-velocity filter only (no grid, no history).
``ragnnarok_grid``: the full pipeline with the GNN replaced by ``p >= grid_threshold``
on the occupancy probability, so the GNN's own contribution is measurable.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Literal

import numpy as np
from numpy.typing import NDArray

from ragnnarok.config import PathStr
from ragnnarok.data.errors import MissingInput
from ragnnarok.data.sequence import Frame, SequenceMeta
from ragnnarok.frontends.base import FrontEndConfig, FrontEndOutput
from ragnnarok.frontends.registry import register_frontend
from ragnnarok.pipeline.graph import neighbor_matrix
from ragnnarok.pipeline.grid import OccupancyHistory
from ragnnarok.pipeline.history import DetectionHistory
from ragnnarok.odometry import DeadReckoning, frame_yaw_rate, radar_points_now
from ragnnarok.pipeline.preprocess import preprocess

DEFAULT_CHECKPOINT = "ragnnarok_sim_paper"


def default_checkpoint_path() -> Path:
    """The checkpoint shipped in the package (trained on the simulator's paper preset, environment 2).

    Its folder also holds the training log, config and the command that produced it.
    """
    return Path(str(resources.files("ragnnarok.models") / "checkpoints" / DEFAULT_CHECKPOINT / "model.pth"))


class NaiveConfig(FrontEndConfig):
    """``compensate_latency``: move each detection to where it is at the frame's time, using its
    radar's capture timestamp and the odometry (as a real pipeline would)."""

    compensate_latency: bool = True
    yaw_rate_source: Literal["gyro", "wheel"] = "gyro"


@register_frontend("naive", NaiveConfig)
class Naive:
    """Both radars merged into the base frame, nothing removed (the paper's baseline)."""

    name = "naive"

    def __init__(self, cfg: NaiveConfig) -> None:
        self.cfg = cfg

    def reset(self, meta: SequenceMeta) -> None:
        pass

    def process(self, frame: Frame) -> FrontEndOutput:
        p = radar_points_now(frame, self.cfg.yaw_rate_source) if self.cfg.compensate_latency else frame.radar_points_base()
        ok = np.isfinite(p[:, :2]).all(1)
        return FrontEndOutput(p[ok, :2].astype(np.float32), detection_keep=ok)


class OracleConfig(NaiveConfig):
    """``keep``: which truth labels pass (default: valid static detections only)."""

    keep: Literal["valid_static", "valid"] = "valid_static"


@register_frontend("oracle", OracleConfig)
class Oracle:
    """A perfect ghost remover, for diagnosis only: the radar detections whose truth label is valid
    (static, or static and dynamic), nothing else. Needs truth labels (simulated data)."""

    name = "oracle"

    def __init__(self, cfg: OracleConfig) -> None:
        self.cfg = cfg

    def reset(self, meta: SequenceMeta) -> None:
        pass

    def process(self, frame: Frame) -> FrontEndOutput:
        from ragnnarok.data.sequence import DetectionLabel

        p = radar_points_now(frame, self.cfg.yaw_rate_source) if self.cfg.compensate_latency else frame.radar_points_base()
        lab = frame.radar_labels()
        if len(lab) and (lab < 0).all():
            raise MissingInput(f"frame {frame.index}: the oracle front end needs truth labels (simulated data)")
        ok = lab == DetectionLabel.VALID_STATIC
        if self.cfg.keep == "valid":
            ok |= lab == DetectionLabel.VALID_DYNAMIC
        ok &= np.isfinite(p[:, :2]).all(1)
        return FrontEndOutput(p[ok, :2].astype(np.float32), detection_keep=ok)


class LidarConfig(FrontEndConfig):
    pass


@register_frontend("lidar", LidarConfig)
class Lidar:
    """The reference lidar scan itself (an upper bound for any radar front end)."""

    name = "lidar"

    def __init__(self, cfg: LidarConfig) -> None:
        self.cfg = cfg

    def reset(self, meta: SequenceMeta) -> None:
        pass

    def process(self, frame: Frame) -> FrontEndOutput:
        return FrontEndOutput(np.asarray(frame.lidar_base, np.float32))


class RaGNNarokConfig(FrontEndConfig):
    """Every value of the pipeline; defaults are the paper's. Where the authors' code differs:

    - ``min_range_m``: paper 1.5 m; authors' node code 1.0 m.
    - ``velocity_threshold_mps`` / ``velocity_test``: paper ``|v - v_hat| > 0.05`` is dynamic
      (``'abs'``); code ``(v - v_hat)^2 < 0.05`` is static (``'squared'``, about 0.22 m/s).
    - ``grid_resolution_m``: paper and checkpoint names 0.2 m; later ROS YAML 0.1 m.
    - ``graph_mode``: ``'knn'`` (nearest 32 within the radius, the stand-in for
      torch-cluster's capped radius graph) or ``'full'`` (every pair within the radius).
    - ``compensate_latency``: move detections to the frame's time with their radar's capture
      timestamp and the odometry (a real pipeline does; off reproduces the uncompensated cloud).
    - ``motion_source``: where the platform's motion (the velocity test's ego-velocity and the
      grid's frame-to-frame alignment) comes from: ``'wheel'`` (the paper: wheel speed and the
      gyro), ``'radar_doppler'`` (speed and yaw rate fitted to the radars' Doppler velocities,
      :mod:`ragnnarok.ego_velocity`; no odometry, no IMU) or ``'radar_doppler_imu'`` (Doppler
      speed, gyro yaw rate): for radar + IMU recordings of a wheeled robot; ``'radar_doppler_3d'``
      for platforms that also move sideways or vertically (handheld rigs, drones): the base's 3D
      velocity from REVE's Doppler fit (:func:`ragnnarok.ego_velocity.frame_ego_velocity`), its
      planar part with the gyro's yaw rate integrated into the grid's odometry, and the velocity
      test ``|v_r + u . v_sensor| <= threshold`` with each detection's 3D direction ``u``. (The
      prediction is subtracted from each Doppler before the pipeline's own test, which then runs
      at zero motion: the dynamic points carry the Doppler residual, and no latency is
      compensated.)
    - ``kernels``: ``'compiled'`` runs a frame (preprocessing, grid, graph, GNN, history) as one
      numba call (:mod:`ragnnarok.pipeline.compiled`; the same points as the numpy steps, GNN
      scores to about 1e-7) where ``engine='numpy'``; ``'numpy'``, or another engine, runs the
      numpy reference steps.
    - ``output_points``: ``'detections'`` (default) keeps this frame's static detections whose
      cell the GNN calls valid, at their measured positions, in the 10-frame history ("we keep
      a list of valid detections"; about 10 per frame x 10 frames, the paper's ~109 points);
      ``'cells'`` keeps every valid cell centre of the 20-frame grid instead.
    """

    min_range_m: float = 1.5
    velocity_threshold_mps: float = 0.05
    velocity_test: Literal["abs", "squared"] = "abs"
    yaw_rate_source: Literal["gyro", "wheel"] = "gyro"
    grid_resolution_m: float = 0.2
    grid_half_extent_m: float = 5.0
    grid_frames: int = 20
    graph_mode: Literal["knn", "full"] = "knn"
    graph_radius_m: float = 10.0
    max_neighbors: int = 32
    threshold: float = 0.5
    history_frames: int = 10
    checkpoint: PathStr | None = None
    engine: Literal["numpy", "torch", "pyg"] = "numpy"
    stage: Literal["gnn", "grid", "velocity"] = "gnn"
    grid_threshold: float = 0.5
    output_points: Literal["detections", "cells"] = "detections"
    compensate_latency: bool = True
    motion_source: Literal["wheel", "radar_doppler", "radar_doppler_imu", "radar_doppler_3d"] = "wheel"
    kernels: Literal["compiled", "numpy"] = "compiled"


class RaGNNarok:
    """The RaGNNarok pipeline (reference.md s.1-2); see :class:`RaGNNarokConfig`."""

    name = "ragnnarok"

    def __init__(self, cfg: RaGNNarokConfig) -> None:
        self.cfg = cfg
        # with the Doppler alone, the yaw rate is the Doppler fit's (carried as the frame's odometry)
        self._yaw_source = "wheel" if cfg.motion_source == "radar_doppler" else cfg.yaw_rate_source
        self.dr = DeadReckoning(self._yaw_source)
        self._last_motion = (0.0, 0.0)
        self._last_v3, self._T3, self._t3 = np.zeros(3), np.zeros(3), None
        self.grid = OccupancyHistory(cfg.grid_resolution_m, cfg.grid_half_extent_m, cfg.grid_frames)
        self.history = DetectionHistory(cfg.history_frames)
        self._infer = None
        dense = None
        if cfg.stage == "gnn":
            from ragnnarok.models.gnn import DenseGNN, load_checkpoint

            path = Path(cfg.checkpoint) if cfg.checkpoint else default_checkpoint_path()
            if not path.exists():
                raise FileNotFoundError(f"RaGNNarok checkpoint not found: {path} (train one with "
                                        "`ragnnarok train` or pass checkpoint=...)")
            self.model = load_checkpoint(path)
            self.checkpoint_path = path
            if cfg.engine == "numpy":
                dense = DenseGNN(self.model)
                self._infer = lambda nodes: dense(nodes, self._neighbours(nodes))
            else:
                import torch

                from ragnnarok.models.gnn import pyg_forward, pyg_layers
                from ragnnarok.pipeline.graph import edge_index_from_matrix

                convs = pyg_layers(self.model) if cfg.engine == "pyg" else None

                def infer(nodes):
                    with torch.no_grad():
                        xt = torch.from_numpy(np.asarray(nodes, np.float32))
                        ei = torch.from_numpy(edge_index_from_matrix(self._neighbours(nodes)))
                        out = pyg_forward(convs, xt, ei) if convs is not None else self.model(xt, ei)
                    return out.numpy()

                self._infer = infer
        self._compiled = None
        if cfg.kernels == "compiled" and cfg.engine == "numpy":
            from ragnnarok.pipeline.compiled import CompiledPipeline

            self._compiled = CompiledPipeline(
                layers=dense.layers if dense is not None else None,
                **cfg.model_dump(include={"min_range_m", "velocity_threshold_mps", "velocity_test",
                                          "compensate_latency", "grid_resolution_m", "grid_half_extent_m",
                                          "grid_frames", "graph_mode", "graph_radius_m", "max_neighbors",
                                          "threshold", "grid_threshold", "history_frames", "output_points",
                                          "stage"}))

    def _neighbours(self, nodes: np.ndarray) -> np.ndarray:
        return neighbor_matrix(nodes[:, :2], self.cfg.graph_radius_m, self.cfg.graph_mode, self.cfg.max_neighbors)

    def artifact_paths(self) -> list[Path]:
        return [self.checkpoint_path] if self.cfg.stage == "gnn" else []

    def reset(self, meta: SequenceMeta) -> None:
        self.dr.reset()
        self.grid.reset()
        self.history.reset()
        if self._compiled is not None:
            self._compiled.reset()
        self._last_motion = (0.0, 0.0)
        self._last_v3, self._T3, self._t3 = np.zeros(3), np.zeros(3), None

    def _with_radar_motion(self, frame: Frame) -> Frame:
        """``frame`` with its odometry replaced by the motion fitted to its Doppler velocities (the
        last fit held where a frame has too few detections)."""
        import dataclasses

        from ragnnarok.ego_velocity import frame_base_motion

        fit = frame_base_motion(frame, use_gyro=self.cfg.motion_source == "radar_doppler_imu")
        if fit.ok:
            self._last_motion = (float(fit.params[0]), float(fit.params[1]))
        return dataclasses.replace(frame, odom=np.array(self._last_motion))

    def _with_3d_motion(self, frame: Frame) -> tuple[Frame, NDArray[np.float64]]:
        """``frame`` with each detection's Doppler replaced by its residual against the 3D ego-velocity
        (the last fit held where a frame has none), and ``T_odom_base`` from that velocity's planar
        part and the gyro's yaw rate."""
        import dataclasses

        from ragnnarok.ego_velocity import frame_ego_velocity, static_radial

        fit = frame_ego_velocity(frame)
        if fit.ok:
            self._last_v3 = fit.v_base
        v = self._last_v3
        omega = np.mean(frame.imu[:, 1:4], axis=0) if len(frame.imu) else np.zeros(3)
        radars = {}
        for name, r in frame.radars.items():
            p = np.array(r.points_radar, dtype=np.float64)
            if len(p):
                p[:, 3] = p[:, 3] - static_radial(r, v, omega)
            radars[name] = dataclasses.replace(r, points_radar=p.astype(np.float32))
        if self._t3 is not None:
            dt = frame.t - self._t3
            x, y, th = self._T3
            c, s_ = np.cos(th), np.sin(th)
            th_new = th + float(omega[2]) * dt
            self._T3 = np.array([x + (c * v[0] - s_ * v[1]) * dt, y + (s_ * v[0] + c * v[1]) * dt,
                                 np.arctan2(np.sin(th_new), np.cos(th_new))])
        self._t3 = frame.t
        return dataclasses.replace(frame, radars=radars), self._T3.copy()

    def process(self, frame: Frame) -> FrontEndOutput:
        cfg = self.cfg
        if cfg.motion_source == "radar_doppler_3d":
            frame, T = self._with_3d_motion(frame)
            v = w = 0.0  # the Doppler already carries the residual against the 3D motion
        else:
            if cfg.motion_source != "wheel":
                frame = self._with_radar_motion(frame)
            w = frame_yaw_rate(frame, self._yaw_source) if frame.odom is not None else 0.0
            T = self.dr.update(frame, yaw_rate=w)  # without odometry it names the frame and stops
            v = float(frame.odom[0])  # type: ignore[index]  (DeadReckoning checked it exists)
        if self._compiled is not None:
            r = self._compiled.step(frame, T, v, w)
            extra = {} if cfg.stage == "velocity" else {"n_nodes": r.n_nodes, "n_valid_nodes": r.n_valid_nodes}
            return FrontEndOutput(r.points_base, detection_keep=r.detection_keep, dynamic_base=r.dynamic_base,
                                  extra=extra)
        pre = preprocess(frame, v, w, cfg.min_range_m, cfg.velocity_threshold_mps, cfg.velocity_test,
                         cfg.compensate_latency)
        sel = pre.keep_range & pre.static
        dyn = pre.keep_range & ~pre.static
        dynamic = pre.points_base[dyn][:, :3].astype(np.float32)
        static_pts = pre.points_base[sel, :2]
        if cfg.stage == "velocity":
            return FrontEndOutput(static_pts.astype(np.float32), detection_keep=sel, dynamic_base=dynamic)
        g = self.grid.update(T, static_pts)
        if cfg.stage == "grid":
            scores = g.nodes[:, 3]
            keep = scores >= cfg.grid_threshold
        else:
            scores = self._infer(g.nodes) if len(g.nodes) else np.zeros(0, np.float32)
            keep = scores > cfg.threshold
        det_keep = self.grid.kept_detections(pre.points_base, sel, g.cells[keep])
        current = pre.points_base[det_keep, :2] if cfg.output_points == "detections" else g.nodes[keep, :2]
        out = self.history.update(T, current)
        return FrontEndOutput(out, detection_keep=det_keep, dynamic_base=dynamic,
                              extra={"n_nodes": int(len(g.nodes)), "n_valid_nodes": int(keep.sum())})


register_frontend("ragnnarok", RaGNNarokConfig)(RaGNNarok)


class RaGNNarokGridConfig(RaGNNarokConfig):
    stage: Literal["gnn", "grid", "velocity"] = "grid"


class RaGNNarokVelocityConfig(RaGNNarokConfig):
    stage: Literal["gnn", "grid", "velocity"] = "velocity"


@register_frontend("ragnnarok_grid", RaGNNarokGridConfig)
class RaGNNarokGridOnly(RaGNNarok):
    name = "ragnnarok_grid"


@register_frontend("ragnnarok_velocity", RaGNNarokVelocityConfig)
class RaGNNarokVelocityOnly(RaGNNarok):
    name = "ragnnarok_velocity"
