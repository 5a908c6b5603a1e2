"""Loop-closure verification of the SLAM back end on real scans: the correlative window search
that gives ICP a start when the prediction is metres off, and the aliasing test that refuses a
closure in a corridor where another pose fits as well."""

import numpy as np
import pytest

from conftest import fixture_path
from localizers.backends.slam import SLAMConfig
from localizers.backends.slam.loops import ambiguous
from localizers.icp import make_matcher
from localizers.icp.correlative import CorrelativeGrid
from ragnnarok.geometry import relative, transform_points


@pytest.fixture(scope="module")
def intel():
    from ragnnarok.data import carmen

    return carmen.read(fixture_path("real_lidar", "intel-corrected.log.gz"))


def _submap(seq, c: int, n: int = 2):
    """Scans c-n..c+n of the log in keyframe c's frame (the corrected log's poses), as SLAM builds them."""
    G = seq.pose_gt
    return np.concatenate([transform_points(relative(G[c], G[j]), seq.lidar[j]) for j in range(c - n, c + n + 1)])


def test_correlative_search_recovers_a_start_that_icp_cannot_reach(intel):
    cfg = SLAMConfig()
    c, k = 200, 212  # a real scan pair about a metre apart
    sub = _submap(intel, c)
    truth = relative(intel.pose_gt[c], intel.pose_gt[k])
    scan = intel.lidar[k]
    pred = truth + np.array([1.8, -1.2, 0.15])  # a prediction 2.2 m and 9 deg off
    icp = make_matcher(cfg.loops.icp, sub)
    direct = icp.align(scan, pred)
    assert np.hypot(*(direct.T_world_base[:2] - truth[:2])) > 0.5, "ICP alone reaches the truth: no test"
    grid = CorrelativeGrid(sub, resolution_m=0.1, hit_radius_m=cfg.loops.correlative.step_m)
    cr = grid.search(scan, pred, 3.0, 0.3, step_m=cfg.loops.correlative.step_m, yaw_step_rad=0.05)
    assert cr.score > cfg.loops.min_overlap and cr.score > cr.runner_up
    assert np.hypot(*(cr.T_map_base[:2] - truth[:2])) < 0.5
    refined = icp.align(scan, cr.T_map_base)
    assert refined.ok and refined.fitness >= cfg.loops.min_fitness
    assert np.hypot(*(refined.T_world_base[:2] - truth[:2])) < 0.1
    assert abs(refined.T_world_base[2] - truth[2]) < np.radians(2)


def test_branch_and_bound_finds_the_exhaustive_best_score_on_real_scans(intel):
    """search_bnb scores the same lattice as search: on 40 real scan pairs with predictions ~2 m off, in
    3 m and 6 m windows, its best score equals the exhaustive one and its pose scores that much. A bound
    that is not one (a pooled grid that misses a hit) stops the search early and fails this."""
    rng = np.random.default_rng(3)
    wins = 0
    for _ in range(40):
        c = int(rng.integers(5, intel.n_frames - 5))
        k = c + int(rng.integers(-3, 4))
        grid = CorrelativeGrid(_submap(intel, c), resolution_m=0.1, hit_radius_m=0.3)
        truth = relative(intel.pose_gt[c], intel.pose_gt[k])
        pred = truth + np.r_[rng.normal(0, 2.0, 2), rng.normal(0, 0.1)]
        for half in (3.0, 6.0):
            full = grid.search(intel.lidar[k], pred, half, 0.3, step_m=0.3, yaw_step_rad=0.05)
            bnb = grid.search_bnb(intel.lidar[k], pred, half, 0.3, step_m=0.3, yaw_step_rad=0.05)
            assert bnb.score == pytest.approx(full.score, abs=1e-12)
            again = grid.search(intel.lidar[k], bnb.T_map_base, 0.0, 0.0, step_m=0.3, yaw_step_rad=0.05)
            assert again.score == pytest.approx(bnb.score, abs=1e-12)  # the pose it returns has that score
            off = np.abs(bnb.T_map_base[:2] - pred[:2]).max()
            assert off <= half + 1e-9 and abs(bnb.T_map_base[2] - pred[2]) <= 0.3 + 1e-9  # inside the window
            wins += np.hypot(*(bnb.T_map_base[:2] - truth[:2])) < 0.5
    assert wins >= 50, f"the best pose is near the truth in only {wins} of 80 searches: no real test"


def test_branch_and_bound_keeps_its_bound_near_a_thinly_padded_grid_edge():
    """A block whose first translation puts the scan left of the grid, while a later one puts it on the
    map: the pooled grid cannot bound that block (out there it is all misses), so a grid padded less
    than a block spans must not be searched by blocks. The wall at x = 0 is found either way."""
    y = np.arange(-2.0, 2.0, 0.05)
    wall = np.column_stack([np.zeros_like(y), y])
    grid = CorrelativeGrid(wall, resolution_m=0.1, hit_radius_m=0.3, pad_m=0.5)
    pred = np.array([-1.5, 0.0, 0.0])  # the true pose is 1.5 m (five steps) to the right
    full = grid.search(wall, pred, 2.0, 0.0, step_m=0.3, yaw_step_rad=0.05)
    bnb = grid.search_bnb(wall, pred, 2.0, 0.0, step_m=0.3, yaw_step_rad=0.05)
    assert full.score == 1.0 and abs(full.T_map_base[0]) < 0.31
    assert bnb.score == full.score and abs(bnb.T_map_base[0]) < 0.31


def test_correlative_grid_refuses_an_empty_map_and_scores_an_empty_scan_zero():
    with pytest.raises(ValueError, match="no points"):
        CorrelativeGrid(np.full((4, 2), np.nan))
    grid = CorrelativeGrid(_corridor(-2, 2))
    for search in (grid.search, grid.search_bnb):
        r = search(np.zeros((0, 2)), np.array([0.5, 0.0, 0.1]), 1.0, 0.1)
        assert r.score == 0.0 and r.runner_up == 0.0 and np.allclose(r.T_map_base, [0.5, 0.0, 0.1])


def _corridor(x0: float, x1: float, step: float = 0.05, half_width: float = 1.0):
    x = np.arange(x0, x1, step)
    return np.concatenate([np.column_stack([x, np.full_like(x, -half_width)]),
                           np.column_stack([x, np.full_like(x, half_width)])])


def test_aliasing_test_refuses_a_corridor_match_and_keeps_a_distinctive_one(intel):
    cfg = SLAMConfig()
    # a featureless 20 m corridor: a 6 m piece of it fits equally well anywhere along it
    corridor_map = _corridor(-10, 10)
    scan = _corridor(-3, 3)
    m = make_matcher(cfg.loops.icp, corridor_map)
    r = m.align(scan, np.array([0.05, 0.02, 0.0]))
    assert r.ok and r.fitness >= cfg.loops.min_fitness
    assert ambiguous(m, scan, r, cfg.loops)
    # a real office scan against its own neighbourhood: corners pin it down
    c, k = 200, 206
    sub = _submap(intel, c)
    truth = relative(intel.pose_gt[c], intel.pose_gt[k])
    m = make_matcher(cfg.loops.icp, sub)
    r = m.align(intel.lidar[k], truth)
    assert r.ok and r.fitness >= cfg.loops.min_fitness
    assert not ambiguous(m, intel.lidar[k], r, cfg.loops)


def test_compiled_icp_and_branch_and_bound_equal_the_numpy_loops_on_real_scans(intel):
    """The numba loops do what the numpy ones do: on 60 real scan pairs from starts up to ~1 m and 6 deg
    off, the same usable / converged flags, pairs and iterations, poses, RMSE and covariance to rounding;
    the compiled branch and bound returns the very same pose, score and runner-up."""
    from localizers.icp import p2l

    if p2l._kernel is None:
        pytest.skip("numba is not installed")
    cfg = SLAMConfig().loops.icp
    rng = np.random.default_rng(11)
    for _ in range(60):
        c = int(rng.integers(5, intel.n_frames - 5))
        k = c + int(rng.integers(-6, 7))
        sub = _submap(intel, c)
        start = relative(intel.pose_gt[c], intel.pose_gt[k]) + np.r_[rng.normal(0, 0.4, 2), rng.normal(0, 0.1)]
        m = make_matcher(cfg, sub)
        fast, slow = m.align(intel.lidar[k], start), m.align_numpy(intel.lidar[k], start)
        assert (fast.ok, fast.converged, fast.n_pairs, fast.iterations) == (slow.ok, slow.converged, slow.n_pairs,
                                                                            slow.iterations)
        assert np.allclose(fast.T_world_base, slow.T_world_base, atol=1e-9, rtol=0)
        assert fast.rmse == pytest.approx(slow.rmse, abs=1e-9) or not np.isfinite(slow.rmse)
        if slow.covariance is not None:
            assert np.allclose(fast.covariance, slow.covariance, atol=1e-12, rtol=1e-7)
        grid = CorrelativeGrid(sub, resolution_m=0.1, hit_radius_m=0.3)
        a = grid.search_bnb(intel.lidar[k], start, 6.0, 0.5, step_m=0.3, yaw_step_rad=0.05)
        b = grid.search_bnb(intel.lidar[k], start, 6.0, 0.5, step_m=0.3, yaw_step_rad=0.05, compiled=False)
        assert np.array_equal(a.T_map_base, b.T_map_base) and (a.score, a.runner_up) == (b.score, b.runner_up)


def test_compiled_line_normals_equal_numpy_on_real_maps(intel):
    """The compiled normals (p2l_kernel.line_normals: a bucket-grid k-nearest search, numpy's
    summation order) must equal p2l.line_normals: bit for bit except where two neighbours are
    exactly equally far (the k-d tree may order those the other way: a last-bit difference). Dense
    five-scan maps and sparse ones (every 10th point, neighbours beyond the first ring of buckets,
    which catches a search that stops too early) and tiny ones (fewer points than k)."""
    from localizers.icp import p2l_kernel
    from localizers.icp.p2l import line_normals

    identical = 0
    maps = []
    for s in range(0, 900, 30):
        dense = np.concatenate([transform_points(intel.pose_gt[j], np.asarray(intel.lidar[j], float))
                                for j in range(s, s + 5)])
        maps += [dense, dense[::10], dense[:5]]
    for m in maps:
        want_n, want_lin = line_normals(m)
        got_n, got_lin = p2l_kernel.line_normals(m, min(8, len(m)), 0.25)
        assert np.abs(got_n - want_n).max() <= 1e-15 and np.array_equal(got_lin, want_lin)
        identical += np.array_equal(got_n, want_n)
    assert identical >= 0.9 * len(maps)


def test_k_nearest_search_equals_brute_force_with_index_ties():
    """p2l_kernel._k_nearest (the normals' search: square rings of buckets, stopped by the query's
    distance to the searched square's nearest open side) must return the k nearest by (squared
    distance, index), as a full sort does: on clustered maps with lone far points (rings many
    buckets wide, stopped at the grid's edges), on a lattice (exact ties) and for every cell size
    from finer than the spacing to coarser than the map."""
    from localizers.icp import p2l_kernel

    rng = np.random.default_rng(7)
    clusters = np.concatenate([c + rng.normal(0, 0.05, (40, 2)) for c in rng.uniform(-5, 5, (6, 2))])
    lone = rng.uniform(-12, 12, (15, 2))
    lattice = np.stack(np.meshgrid(np.arange(12) * 0.1, np.arange(9) * 0.1), -1).reshape(-1, 2)
    for m in (np.concatenate([clusters, lone]), lattice, lone[:9]):
        for cell in (0.03, 0.1, 0.25, 1.0, 30.0):
            ox, oy, nx, ny, starts, items = p2l_kernel.build_grid(m, cell)
            k = min(8, len(m))
            bd, bj = np.empty(k), np.empty(k, np.int64)
            for i in range(len(m)):
                p2l_kernel._k_nearest(m[i, 0], m[i, 1], m, ox, oy, nx, ny, cell, starts, items, k, bd, bj)
                d2 = (m[:, 0] - m[i, 0]) ** 2 + (m[:, 1] - m[i, 1]) ** 2
                want = np.lexsort((np.arange(len(m)), d2))[:k]
                assert np.array_equal(bj, want), (cell, i)
                assert np.array_equal(bd, d2[want])


def test_scan_factors_do_not_keep_the_odometry_heading_error(intel):
    """A scan factor's match started 0.015 rad off (one keyframe step of the matrix's twice-the-base
    heading drift) ends where the match from the true relative pose ends: with five
    starts (the simulator presets' and reference maps') it keeps under 5 % of that error on average
    over 150 real Intel keyframes, while a single start (the real logs' default, where the odometry
    bias state absorbs the heading drift: decision 0020) keeps a large share: it stops in a local
    minimum near its start, which is how the odometry's heading drift leaked into the scan factors."""
    from localizers.backends.slam import PoseGraphSLAM
    from localizers.backends.slam.diagnostics import start_error_kept

    def kept(cfg: SLAMConfig) -> float:
        share, missing = start_error_kept(PoseGraphSLAM(cfg), intel.lidar, intel.pose_gt, 0.015, n_keyframes=151)
        assert missing == 0, f"{missing} keyframes: no scan factor at the true pose"
        return share

    single = kept(SLAMConfig())
    assert single > 0.1, f"one start keeps only {single:.1%} of the start error: no test"
    assert kept(SLAMConfig(scan={"start_yaw_offsets_rad": (-0.035, -0.0175, 0.0175, 0.035)})) < 0.05


def test_warm_started_nearest_search_is_the_brute_force_answer(intel, rng):
    """p2l_kernel._nearest (the first search) and _nearest_from on finer buckets from a start point
    (the last iteration's nearest, a random point, none) return the brute-force answer: the nearest
    map point within the correspondence distance, ties to the lower index, and its squared distance
    to the bit. On a real map with points doubled (exact ties), queries near the map, far from it
    and on bucket edges."""
    from localizers.icp import p2l_kernel as K

    m = np.concatenate([transform_points(intel.pose_gt[j], np.asarray(intel.lidar[j], float)) for j in range(200, 205)])
    m = np.concatenate([m, m[::7]])  # duplicates: exact ties
    cell = 0.5
    ox, oy, nx, ny, starts, items = K.build_grid(m, cell)
    fine = K.build_grid(m, cell / 2)
    q = np.concatenate([m[rng.integers(0, len(m), 3000)] + rng.normal(0, 0.05, (3000, 2)),
                        m[rng.integers(0, len(m), 1000)] + rng.normal(0, 0.4, (1000, 2)),
                        np.column_stack([ox + cell * rng.integers(0, nx, 500), oy + cell * rng.integers(0, ny, 500)])])
    found = 0
    for qx, qy in q:
        d2 = (m[:, 0] - qx) ** 2 + (m[:, 1] - qy) ** 2
        j = int(np.argmin(d2))  # the first of equal minima: the lower index
        want = (j, d2[j]) if d2[j] < cell * cell else (-1, cell * cell)
        found += want[0] >= 0
        assert K._nearest(qx, qy, m, ox, oy, nx, ny, cell, starts, items, cell * cell) == want
        for j0 in (want[0], int(rng.integers(0, len(m))), -1):
            # from a start on the finer buckets: the answer, or -1 where there is no start or it is out of reach
            got = K._nearest_from(qx, qy, m, *fine[:4], cell / 2, *fine[4:], cell * cell, j0)
            assert got == (want if j0 >= 0 and d2[j0] < cell * cell else (-1, cell * cell))
    assert 0.5 * len(q) < found < len(q)  # queries with and without a map point in reach


def test_slam_reading_only_the_submaps_poses_between_loop_searches_changes_nothing(intel):
    """Between loop searches the graph reads iSAM2's estimate of the next submap's keyframes only
    (PoseGraph.update(full=False)); every pose is the same, to the last bit, as reading all of them
    at every keyframe (a prefix of the Intel log with its loop search, bias state and revisits)."""
    from localizers.backends.slam import PoseGraphSLAM
    from localizers.backends.slam import graph as G
    from ragnnarok.odometry import drifted_odometry

    seq = intel.frames(0, 1200)
    odo = drifted_odometry(seq.odom_pose, np.random.default_rng(1), 0.02, 0.01)
    cfg = SLAMConfig(loops={"min_gap": 20})
    fast = PoseGraphSLAM(cfg).run_clouds(seq, seq.lidar, seq.pose_gt[0], odom_pose=odo)
    update = G.PoseGraph.update
    try:
        G.PoseGraph.update = lambda self, k, full=True: update(self, k, True)
        ref = PoseGraphSLAM(cfg).run_clouds(seq, seq.lidar, seq.pose_gt[0], odom_pose=odo)
    finally:
        G.PoseGraph.update = update
    assert fast.metrics["loop_closures"] > 0
    assert np.array_equal(fast.poses, ref.poses)


def test_isam2_every_few_keyframes_updates_less_and_still_solves_every_keyframe(intel):
    """``optimiser.isam2_every: 3``: the factors go to iSAM2 at every third keyframe and before each
    loop search (which reads every pose), not at every keyframe; the factors of the keyframes after
    the last update go in at the final solve, so every keyframe has its optimised pose (the prefix
    ends on a keyframe that is not an update's), and the map stays the one of updates at every
    keyframe to centimetres (an Intel prefix with its loop closures)."""
    from localizers.backends.slam import PoseGraphSLAM
    from localizers.backends.slam import graph as G
    from localizers.core.metrics import aligned_ate
    from ragnnarok.odometry import drifted_odometry

    seq = intel.frames(0, 1200)
    odo = drifted_odometry(seq.odom_pose, np.random.default_rng(1), 0.02, 0.01)
    flush, updates = G.PoseGraph._flush, []

    def counted(self):
        updates.append(self.graph.size())
        flush(self)

    res = {}
    try:
        G.PoseGraph._flush = counted
        for every in (1, 3):
            updates.clear()
            cfg = SLAMConfig(loops={"min_gap": 20, "every": 6}, revisits={"enabled": False},
                             optimiser={"isam2_every": every})
            res[every] = PoseGraphSLAM(cfg).run_clouds(seq, seq.lidar, seq.pose_gt[0], odom_pose=odo), len(updates)
    finally:
        G.PoseGraph._flush = flush
    n_kf = res[1][0].metrics["keyframes"]
    assert n_kf % 3 != 0, "the prefix's last keyframe is an update's: no test of the final flush"
    assert res[1][1] == n_kf  # the prior, then one update per keyframe after the first
    assert res[3][1] <= n_kf / 3 + 2
    assert res[3][0].metrics["loop_closures"] > 0
    ate = {e: float(aligned_ate(r.poses, seq.pose_gt).mean()) for e, (r, _) in res.items()}
    assert np.isfinite(res[3][0].poses).all() and abs(ate[3] - ate[1]) < 0.01, ate


def test_gnc_switches_off_a_wrong_scan_factor_only_where_scan_factors_are_unknowns(intel):
    """``optimiser.gnc_unknowns: loops_and_scans``: a scan match made 1 m wrong (as a failed match in
    a corridor would be) is switched off by the final GNC, so it does the map's shape less than half
    the damage it does with the scan factors known inliers (``loops``), where it stays in at full
    weight (the damage: the aligned ATE with the wrong match minus without it, each mode on its own)."""
    import dataclasses

    from localizers.backends.slam import PoseGraphSLAM
    from localizers.core.metrics import aligned_ate

    class OneWrongMatch(PoseGraphSLAM):
        calls, wrong_at = 0, 150

        def match_scan(self, *a, **kw):
            r = super().match_scan(*a, **kw)
            type(self).calls += 1
            if r is not None and type(self).calls == self.wrong_at:
                r = dataclasses.replace(r, T_world_base=r.T_world_base + np.array([1.0, 0.0, 0.0]))
            return r

    seq = intel.frames(0, 900)
    ate, rejected = {}, {}
    for mode in ("loops", "loops_and_scans"):
        for wrong in (True, False):
            OneWrongMatch.calls, OneWrongMatch.wrong_at = 0, 150 if wrong else -1
            res = OneWrongMatch(SLAMConfig(optimiser={"gnc_unknowns": mode}, revisits={"enabled": False})).run_clouds(
                seq, seq.lidar, seq.pose_gt[0])
            ate[mode, wrong] = float(aligned_ate(res.poses, seq.pose_gt).mean())
            rejected[mode, wrong] = res.diagnostics.get("scan_factors_rejected_by_gnc")
    assert rejected["loops", True] is None and rejected["loops_and_scans", True] >= 1
    damage = {mode: ate[mode, True] - ate[mode, False] for mode in ("loops", "loops_and_scans")}
    assert damage["loops"] > 0.005  # the wrong match matters where it cannot be switched off
    assert damage["loops_and_scans"] < 0.5 * damage["loops"]
