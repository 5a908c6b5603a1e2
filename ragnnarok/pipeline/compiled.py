"""The RaGNNarok frame step as one compiled call (:func:`ragnnarok.pipeline.kernels.frame_step`),
holding the grid window and the detection history between frames.

It computes what the numpy stages compute for the front end (:mod:`preprocess` -> :mod:`grid`
-> :mod:`graph` -> :class:`ragnnarok.models.gnn.DenseGNN` -> :mod:`history`): the same points in
the same order, tested equal frame by frame in ``tests/test_pipeline_kernels.py``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ragnnarok.data.sequence import Frame
from ragnnarok.pipeline.kernels import frame_step

STAGES = {"gnn": 0, "grid": 1, "velocity": 2}


@dataclass(frozen=True)
class StepResult:
    """One frame's output: ``points_base (K, 2)`` float32, ``detection_keep (N,)`` over the merged
    detections, ``dynamic_base (D, 3)`` float32 ``[x, y, v_radial]``, node counts of the grid."""

    points_base: NDArray[np.float32]
    detection_keep: NDArray[np.bool_]
    dynamic_base: NDArray[np.float32]
    n_nodes: int
    n_valid_nodes: int


class CompiledPipeline:
    """Stateful wrapper of :func:`~ragnnarok.pipeline.kernels.frame_step`.

    ``layers``: the GNN's ``(W_l^T, b_l, W_r^T)`` per layer (:attr:`DenseGNN.layers`; unused unless
    ``stage='gnn'``); the other arguments are :class:`ragnnarok.frontends.builtin.RaGNNarokConfig`'s.
    """

    def __init__(self, *, min_range_m: float, velocity_threshold_mps: float, velocity_test: str,
                 compensate_latency: bool, grid_resolution_m: float, grid_half_extent_m: float, grid_frames: int,
                 graph_mode: str, graph_radius_m: float, max_neighbors: int, threshold: float,
                 grid_threshold: float, history_frames: int, output_points: str, stage: str,
                 layers: list[tuple[NDArray[np.float32], ...]] | None) -> None:
        n_cells = int(round(2 * grid_half_extent_m / grid_resolution_m)) + 1
        self.prm = np.array([min_range_m, velocity_threshold_mps, velocity_test == "squared", compensate_latency,
                             grid_half_extent_m, grid_resolution_m, n_cells, grid_frames, graph_radius_m,
                             graph_mode == "knn", max_neighbors, threshold, grid_threshold, history_frames,
                             output_points == "cells"], float)
        self.stage = STAGES[stage]
        self.centres = -float(grid_half_extent_m) + float(grid_resolution_m) * np.arange(n_cells)
        self.occ = np.zeros((int(grid_frames), n_cells * n_cells), bool)
        self.seen = np.zeros(n_cells * n_cells, np.int64)
        zeros = (np.zeros((1, 1), np.float32), np.zeros(1, np.float32), np.zeros((1, 1), np.float32))
        self.weights = tuple(a for layer in (layers or [zeros] * 3) for a in layer)
        self.reset()

    def reset(self) -> None:
        self.k = 0
        self.win_pts, self.win_stamps = np.zeros((0, 2)), np.zeros(0, np.int64)
        self.hist, self.hist_lengths = np.zeros((0, 2)), np.zeros(0, np.int64)

    def step(self, frame: Frame, T_odom_base: NDArray[np.float64], v: float, omega: float) -> StepResult:
        """Process ``frame`` at odometry pose ``T_odom_base`` with wheel speed ``v`` (m/s) and yaw rate
        ``omega`` (rad/s)."""
        radars = [r for r in frame.radars.values() if len(r.points_radar)]
        n = len(radars)
        counts = np.empty(n, np.int64)
        mounts = np.empty((n, 3))
        taus = np.zeros(n)
        for i, r in enumerate(radars):
            counts[i] = len(r.points_radar)
            mounts[i] = r.T_base_radar
            if r.t_capture is not None:
                taus[i] = max(frame.t - r.t_capture, 0.0)
        det = (np.concatenate([r.points_radar for r in radars]).astype(np.float32, copy=False) if n
               else np.zeros((0, 5), np.float32))
        (out, keep, dynamic, n_nodes, n_valid, self.win_pts, self.win_stamps, self.hist,
         self.hist_lengths) = frame_step(
            det, mounts, counts, taus, float(v), float(omega), np.asarray(T_odom_base, float), self.k, self.prm,
            self.stage, self.win_pts, self.win_stamps, self.occ, self.seen, self.centres, self.hist,
            self.hist_lengths, *self.weights)
        self.k += 1
        return StepResult(out, keep, dynamic, int(n_nodes), int(n_valid))

