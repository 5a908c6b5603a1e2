"""The compiled nearest-neighbour lookups (the nearest field's, the k-d tree's exact search as a
bucket search) and the batched filters' trimming equal their numpy / scipy references: element by
element on constructed inputs and on a real laser map, and bit for bit through the filters."""

from __future__ import annotations

import numpy as np

from localizers.backends import BackEndInputs
from localizers.backends.ekf import EKFConfig
from localizers.backends.ekf_batch import run_batch, trimmed
from localizers.icp import ICPConfig
from localizers.icp.p2p import PointToPointICP
from localizers.protocols import Window
from test_backends import room_points, synthetic_sequence


def test_field_lookup_equals_numpy(rng):
    mp = room_points(0.05)
    fast = PointToPointICP(ICPConfig(nn="grid"), mp)
    ref = PointToPointICP(ICPConfig(nn="grid", nn_kernel="numpy"), mp)
    q = np.concatenate([rng.uniform(mp.min(0) - 3, mp.max(0) + 3, (20000, 2)),  # some outside the raster
                        mp[rng.integers(0, len(mp), 2000)] + rng.normal(0, 0.3, (2000, 2))])
    d1, i1 = fast._nn(q)
    d0, i0 = ref._nn(q)
    assert np.array_equal(d1, d0) and np.array_equal(i1, i0)
    assert 0.1 < np.isfinite(d0).mean() < 0.9  # both kinds of answers occur


def test_trimming_equals_stable_ranks_with_ties(rng):
    for _ in range(200):
        K, N = int(rng.integers(1, 8)), int(rng.integers(1, 300))
        d = np.round(rng.uniform(0, 0.5, (K, N)), int(rng.integers(1, 4)))  # coarse rounding: many ties
        d[rng.random((K, N)) < 0.2] = np.inf
        valid = np.isfinite(d)
        n_ok = valid.sum(1)
        keep = np.maximum(7, np.ceil(0.85 * n_ok).astype(np.int64))
        trim = n_ok > 7
        got, want = trimmed(d, valid, keep, trim, "compiled"), trimmed(d, valid, keep, trim, "numpy")
        assert np.array_equal(got, want)


def test_batched_windows_are_bit_identical_with_the_compiled_kernels():
    rng = np.random.default_rng(5)
    seq = synthetic_sequence(600, rng, n_beams=90)
    mp = room_points(0.05)
    wins = [Window(0, 600, seq.pose_gt[0] + [0.3, -0.2, 0.1], 0, 0, 0),
            Window(150, 600, seq.pose_gt[150] + [-0.6, 0.2, -0.3], 0, 1, 0),
            Window(300, 550, seq.pose_gt[300] + [0.05, 0.05, 0.0], 1, 0, 1)]
    out = {}
    for kernel in ("compiled", "numpy"):
        cfg = EKFConfig(icp=ICPConfig(nn="grid", nn_kernel=kernel))
        out[kernel] = run_batch(cfg, BackEndInputs(seq, seq.lidar, mp), wins)
    # bit for bit on every CPU kind: both paths take their arctan2 from the C library (the compiled
    # kernels, and ragnnarok.stable_math in the numpy path; numpy's own AVX-512 arctan2 differed by one
    # unit in the last place on some inputs, issue 40)
    for a, b in zip(out["compiled"], out["numpy"]):
        assert np.array_equal(a.lost, b.lost)
        ma = {k: v for k, v in a.metrics.items() if not k.endswith("_ms_per_frame")}
        mb = {k: v for k, v in b.metrics.items() if not k.endswith("_ms_per_frame")}
        assert np.array_equal(a.poses, b.poses) and ma == mb


def test_compiled_pairwise_sum_is_numpys_to_the_last_bit(rng):
    """The batched align's sums reproduce numpy's (pairwise summation), so its poses are numpy's."""
    from localizers.icp.nn_kernel import _pairwise

    for n in list(range(0, 300)) + [511, 512, 513, 1000, 1024, 4097, 20000]:
        a = rng.normal(0, 1, n) * 10.0 ** rng.integers(-3, 4)
        assert _pairwise(a, 0, n) == a.sum(), n
    assert _pairwise(np.full(1000, 0.1), 0, 1000) != sum([0.1] * 1000)  # a plain loop would differ


def _intel_map_and_scans():
    """A real map nobody here drew (the Intel log's scans at its corrected poses, every 4th scan,
    float positions, not a lattice) and the log itself."""
    from conftest import fixture_path

    from ragnnarok.data import carmen
    from ragnnarok.geometry import transform_points

    seq = carmen.read(fixture_path("real_lidar", "intel-corrected.log.gz"))
    pts = np.concatenate([transform_points(seq.pose_gt[i], seq.lidar[i]) for i in range(0, seq.n_frames, 4)])
    return seq, np.ascontiguousarray(pts[:, :2], float)


def test_bucket_search_is_the_kd_trees_answer_on_a_real_map(rng):
    seq, mp = _intel_map_and_scans()
    fast = PointToPointICP(ICPConfig(), mp)  # nn='kdtree', nn_kernel='compiled': the bucket search
    ref = PointToPointICP(ICPConfig(nn_kernel="numpy"), mp)  # scipy's cKDTree
    assert fast.buckets is not None and fast.tree is None and ref.tree is not None
    r = ICPConfig().max_correspondence_m
    near = mp[rng.integers(0, len(mp), 50000)]
    ang = rng.uniform(0, 2 * np.pi, len(near))
    q = np.concatenate([rng.uniform(mp.min(0) - 2, mp.max(0) + 2, (100000, 2)),  # some outside the map
                        near + rng.normal(0, 0.3, near.shape),
                        near + r * np.column_stack([np.cos(ang), np.sin(ang)])])  # at the bound, either side of it
    d1, i1 = fast._nn(q)
    d0, i0 = ref._nn(q)
    assert np.array_equal(d1, d0) and np.array_equal(i1, i0)
    assert 0.2 < np.isfinite(d0).mean() < 0.9  # both kinds of answers occur


def test_compiled_point_to_point_align_is_the_numpy_align_to_the_last_bit(rng):
    """The whole alignment with the bucket search (two compiled calls per iteration around numpy's
    trimming) against the numpy steps with scipy's k-d tree: real Intel scans from starts up to
    0.5 m and 0.2 rad off, under the tracking settings and the real logs' (20 iterations)."""
    import dataclasses

    seq, mp = _intel_map_and_scans()
    for cfg in (ICPConfig(), ICPConfig(trim_ratio=0.8, min_pairs=20, max_iterations=20), ICPConfig(trim_ratio=1.0)):
        fast = PointToPointICP(cfg, mp)
        ref = PointToPointICP(cfg.model_copy(update={"nn_kernel": "numpy"}), mp)
        improved = 0
        for _ in range(150):
            i = int(rng.integers(0, seq.n_frames))
            T0 = seq.pose_gt[i] + rng.uniform(-1, 1, 3) * [0.5, 0.5, 0.2]
            a, b = fast.align(seq.lidar[i], T0), ref.align(seq.lidar[i], T0)
            for f in dataclasses.fields(a):
                va, vb = getattr(a, f.name), getattr(b, f.name)
                assert np.array_equal(va, vb) if isinstance(va, np.ndarray) else va == vb or (va != va and vb != vb), f.name
            gt = seq.pose_gt[i, :2]
            improved += np.hypot(*(a.T_world_base[:2] - gt)) < np.hypot(*(T0[:2] - gt))
        assert improved > 75  # real alignments that move toward the truth, not early exits
    assert fast.align(seq.lidar[0][:3], seq.pose_gt[0]).ok is False  # too few points: the same early exit


def test_engines_score_with_the_bucket_search_as_with_the_kd_tree():
    """KISS-ICP's and open3d's results are scored (pairs, fitness, RMSE) against the map through
    the bucket search: the same scores as through scipy's k-d tree, on real Intel scans."""
    from localizers.icp.base import score
    from localizers.icp.buckets import BucketIndex, exact_index
    from localizers.icp.kiss import KissICPMatcher
    from scipy.spatial import cKDTree

    seq, mp = _intel_map_and_scans()
    assert isinstance(KissICPMatcher(ICPConfig(engine="kiss"), mp).tree, BucketIndex)
    assert isinstance(exact_index(mp, "numpy", 0.5), cKDTree)
    fast, ref = exact_index(mp, "compiled", 0.5), cKDTree(mp)
    rng = np.random.default_rng(3)
    for i in rng.integers(0, seq.n_frames, 200):
        T = seq.pose_gt[i] + rng.normal(0, [0.2, 0.2, 0.05])
        assert score(seq.lidar[i], T, fast, 0.5) == score(seq.lidar[i], T, ref, 0.5)
    q = np.concatenate([mp[:50] + 0.1, mp[:50] + mp.max(0) - mp.min(0) + 10.0])  # near the map, and far outside
    d1, i1 = fast.query(q, distance_upper_bound=0.5)
    d0, i0 = ref.query(q, distance_upper_bound=0.5)
    assert np.isfinite(d0).any() and np.isinf(d0).any()
    assert np.array_equal(d1, d0) and np.array_equal(i1, i0)  # "none" is the index past the map, as the tree says


def test_bucket_search_on_a_lattice_map_ties_only_between_equally_near_points():
    """Queries at the corners of a lattice map's cells are equally near four map points: the
    distance is the k-d tree's, the index one of the nearest (the lowest), the rest the same."""
    mp = room_points(0.05)
    fast = PointToPointICP(ICPConfig(), mp)
    ref = PointToPointICP(ICPConfig(nn_kernel="numpy"), mp)
    q = mp + 0.025
    d1, i1 = fast._nn(q)
    d0, i0 = ref._nn(q)
    assert np.array_equal(d1, d0)
    f = np.isfinite(d0)
    assert np.array_equal(np.hypot(*(q[f] - mp[i1[f]]).T), np.hypot(*(q[f] - mp[i0[f]]).T))
    assert (i1 != i0).any()  # real ties, answered differently, equally near


def test_ekf_tracking_on_a_real_log_is_bit_identical_with_the_bucket_search():
    """The tracking filter (filterpy EKF + point-to-point ICP, as in the paper matrix's tracking
    cells) over 400 real scans of the Intel log in its own map, with the real logs' EKF settings:
    the same poses and metrics either way."""
    from bench.run.logs import SPARSE_LOG_EKF
    from localizers.backends.ekf import EKFLocalizer

    seq, mp = _intel_map_and_scans()
    seq = seq.frames(0, 400)
    out = {}
    for kernel in ("compiled", "numpy"):
        cfg = SPARSE_LOG_EKF.model_copy(update={"icp": SPARSE_LOG_EKF.icp.model_copy(update={"nn_kernel": kernel})})
        out[kernel] = EKFLocalizer(cfg).run_clouds(seq, seq.lidar, mp, seq.pose_gt[0] + [0.2, -0.1, 0.05])
    a, b = out["compiled"], out["numpy"]
    assert np.array_equal(a.poses, b.poses) and np.array_equal(a.lost, b.lost)
    assert {k: v for k, v in a.metrics.items() if not k.endswith("_ms_per_frame")} == \
           {k: v for k, v in b.metrics.items() if not k.endswith("_ms_per_frame")}
    assert np.abs(a.poses[-1, :2] - seq.pose_gt[-1, :2]).max() < 0.5  # it tracked: the test is not vacuous
