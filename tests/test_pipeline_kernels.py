"""The compiled RaGNNarok frame step equals the numpy reference: kernel by kernel on constructed
inputs, and frame by frame on a simulated trial and on the real TI radar bag."""

from __future__ import annotations

import numpy as np
import pytest

from ragnnarok.frontends.discovery import create_frontend
from ragnnarok.pipeline import kernels as K
from ragnnarok.selection import kth_smallest
from ragnnarok.pipeline.graph import neighbor_matrix


def _lists_to_matrix(start, nbr, n):
    A = np.zeros((n, n), bool)
    for i in range(n):
        A[i, nbr[start[i]:start[i + 1]]] = True
    return A


def test_quickselect_equals_numpy_partition(rng):
    for _ in range(500):
        a = rng.random(rng.integers(1, 200))
        a[rng.random(len(a)) < 0.1] = np.inf
        if rng.random() < 0.5:
            a = np.round(a, 1)  # many ties
        k = int(rng.integers(0, len(a)))
        assert kth_smallest(a.copy(), k) == np.partition(a, k)[k]


@pytest.mark.parametrize("layout", ["lattice", "random", "clustered"])
@pytest.mark.parametrize("mode,radius,k", [("knn", 10.0, 32), ("knn", 1.5, 8), ("full", 10.0, 32), ("knn", 3.0, 200)])
def test_neighbour_lists_are_the_reference_neighbour_sets(rng, layout, mode, radius, k):
    """Including lattice rows whose distances tie (the reference breaks ties by node index), rows
    with fewer than k nodes within the radius, and graphs smaller than k."""
    for n in (0, 1, 2, 20, 33, 34, 107, 178):
        if layout == "lattice":
            cells = np.sort(rng.choice(51 * 51, n, replace=False))
            c = -5 + 0.2 * np.arange(51)
            pos = np.column_stack([c[cells // 51], c[cells % 51]]).astype(np.float32)
        elif layout == "random":
            pos = rng.uniform(-5, 5, (n, 2)).astype(np.float32)
        else:
            pos = (rng.normal(0, 0.3, (n, 2)) + rng.choice([-3.0, 3.0], (n, 1))).astype(np.float32)
        start, nbr = K.neighbours_kernel(pos, radius, mode == "knn", k)
        assert np.array_equal(_lists_to_matrix(start, nbr, n), neighbor_matrix(pos, radius, mode, k))
        assert all(np.all(np.diff(nbr[start[i]:start[i + 1]]) > 0) for i in range(n))


@pytest.mark.parametrize("res,radius,k", [(0.2, 10.0, 32), (0.1, 10.0, 32), (0.2, 1.0, 16), (0.2, 10.0, 5),
                                         (0.2, 0.5, 8), (0.05, 10.0, 32)])
def test_lattice_neighbour_lists_equal_the_generic_kernel_on_grid_nodes(rng, res, radius, k):
    """Grid nodes (cell centres, float32 as the grid makes them), sparse and dense, walls and blobs;
    rows with fewer than k nodes inside a small radius, and a fine grid whose distance bins are coarsened."""
    n_cells = int(round(10 / res)) + 1
    centres = -5 + res * np.arange(n_cells)
    for trial in range(60):
        n = int(rng.integers(1, 250))
        if trial % 3 == 0:  # a few straight walls: many equal distances
            ix = np.concatenate([np.full(n, rng.integers(0, n_cells)), rng.integers(0, n_cells, n)])
            iy = np.concatenate([rng.integers(0, n_cells, n), np.full(n, rng.integers(0, n_cells))])
            cells = np.unique(ix * n_cells + iy)
        else:
            cells = np.sort(rng.choice(n_cells * n_cells, n, replace=False))
        pos = np.column_stack([centres[cells // n_cells], centres[cells % n_cells]]).astype(np.float32)
        got = K.lattice_neighbours_kernel(pos, cells // n_cells, cells % n_cells, radius, True, k)
        ref = K.neighbours_kernel(pos, radius, True, k)
        assert np.array_equal(got[0], ref[0]) and np.array_equal(got[1], ref[1])


def test_gnn_kernel_scores_the_reference_to_float32_rounding(rng):
    from conftest import fixture_path

    from ragnnarok.models.gnn import DenseGNN, load_checkpoint
    from ragnnarok.pipeline.gnn_kernel import gnn_kernel

    model = load_checkpoint(fixture_path("authors_checkpoints", "RaGNNarok_final_RaGNNarok_ds.pth"))
    dense = DenseGNN(model)
    weights = [a for layer in dense.layers for a in layer]
    for n in (1, 5, 40, 107, 178):
        cells = rng.choice(51 * 51, n, replace=False)
        c = -5 + 0.2 * np.arange(51)
        x = np.column_stack([c[cells // 51], c[cells % 51], np.zeros(n), rng.integers(1, 21, n) / 20]).astype(np.float32)
        ref = dense(x, neighbor_matrix(x[:, :2]))
        got = gnn_kernel(x, *K.neighbours_kernel(x[:, :2], 10.0, True, 32), *weights)
        assert got.dtype == np.float32 and np.abs(got - ref).max() < 1e-6
        assert n < 40 or ref.std() > 0.01  # a real spread of scores, not a constant that would match anyway


def _compare_runs(seq, cfg):
    """Both paths over every frame; every output field equal. Returns the points kept in all."""
    fa = create_frontend("ragnnarok", {**cfg, "kernels": "compiled"})
    fb = create_frontend("ragnnarok", {**cfg, "kernels": "numpy"})
    assert fa._compiled is not None and fb._compiled is None
    fa.reset(seq.meta)
    fb.reset(seq.meta)
    kept = 0
    for i in range(seq.n_frames):
        frame = seq.frame(i)
        a, b = fa.process(frame), fb.process(frame)
        assert a.points_base.dtype == b.points_base.dtype and np.array_equal(a.points_base, b.points_base), i
        assert np.array_equal(a.detection_keep, b.detection_keep), i
        assert np.array_equal(a.dynamic_base, b.dynamic_base) and a.extra == b.extra, i
        kept += len(b.points_base)
    return kept


@pytest.mark.parametrize("cfg", [
    {},
    {"stage": "grid"},
    {"stage": "velocity"},
    {"output_points": "cells", "velocity_test": "squared", "min_range_m": 1.0, "threshold": 0.3},
    {"compensate_latency": False, "graph_mode": "full", "grid_resolution_m": 0.1, "grid_frames": 7,
     "history_frames": 3},
    {"stage": "grid", "grid_threshold": 0.35},  # not a float32 number: compared as numpy does
])
def test_compiled_front_end_equals_the_numpy_steps_frame_by_frame(small_sequence, cfg):
    assert _compare_runs(small_sequence, cfg) > 100


def test_compiled_front_end_equals_the_numpy_steps_on_the_real_ti_bag():
    """Real detections nobody here produced (TI IWR6843AOP, Doppler + IMU motion, no wheels)."""
    from conftest import fixture_path

    from bench.run.config import load_matrix
    from ragnnarok.data.loaders import load_any

    fixture_path("real_radar", "ti_mmwave_rospkg_demo.bag")
    ds = next(d for d in load_matrix("real").datasets if d.name == "ti_radar_bag")
    seq = load_any(ds.path, calibration=ds.calibration, topics=ds.topics)
    assert _compare_runs(seq, {"motion_source": "radar_doppler_imu"}) > 1000
