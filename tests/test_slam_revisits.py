"""Revisit factors of the SLAM back end (localizers/backends/slam/revisits.py): which earlier
keyframes a keyframe is matched against, and the matches on real Intel scans at the log's
corrected poses, with the correction gate that refuses a large jump."""

import numpy as np
import pytest

from conftest import fixture_path
from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
from localizers.backends.slam.factors import make_matcher as slam_matcher
from localizers.backends.slam.revisits import candidates, revisit_matches
from localizers.icp import make_matcher
from ragnnarok.geometry import relative, wrap_angle


def _out_and_back(step: float = 0.5, n: int = 40, dy: float = 0.2) -> np.ndarray:
    """Keyframes east along y = 0 for n steps, then back west along y = dy (world frame, m, rad)."""
    out = np.column_stack([step * np.arange(n), np.zeros(n), np.zeros(n)])
    back = np.column_stack([step * np.arange(n - 1, -1, -1), np.full(n, dy), np.full(n, np.pi)])
    return np.vstack([out, back])


def test_candidates_are_the_earlier_visit_nearest_first_one_per_visit():
    P = _out_and_back()
    k = 69  # on the way back at x = 5 m: the outbound keyframe 10 is 0.2 m away
    c = candidates(P, k, radius_m=3.0, min_gap=10, n_max=3)
    assert c[0] == 10
    assert all(j <= k - 11 for j in c)  # its submap (+/- 2) stays min_gap away from k
    assert all(abs(a - b) >= 10 for i, a in enumerate(c) for b in c[:i])
    # on the outbound leg nothing earlier lies within 3 m but the last min_gap keyframes, which are excluded
    assert candidates(P, 30, radius_m=3.0, min_gap=10, n_max=3) == []
    # the turn at the far end: keyframes 39 and 40 share x = 19.5 m, but 40 is too near 39 in the sequence
    assert candidates(P, 40, radius_m=3.0, min_gap=10, n_max=3) == []


@pytest.fixture(scope="module")
def intel_keyframes():
    from ragnnarok.data import carmen

    seq = carmen.read(fixture_path("real_lidar", "intel-corrected.log.gz"))
    kf = PoseGraphSLAM(SLAMConfig()).keyframes(seq.odom_pose)[:300]
    return seq.pose_gt[kf], [np.asarray(seq.lidar[i], float) for i in kf]


def _run(P, scans, max_correction):
    cfg = SLAMConfig()
    return revisit_matches(P, scans, lambda pts: make_matcher(cfg.loops.icp, pts), radius_m=cfg.revisits.radius_m,
                           min_gap=cfg.loops.candidate_gap, n_candidates=cfg.loops.candidates,
                           min_fitness=cfg.loops.min_fitness, max_rmse_m=cfg.loops.max_rmse_m,
                           max_correction=max_correction, min_points=cfg.loops.icp.min_pairs)


def _error(P_ref, m):
    E = relative(relative(P_ref[m.c], P_ref[m.k]), m.T_c_k)
    return float(np.hypot(E[0], E[1])), abs(float(wrap_angle(E[2])))


def test_revisit_matches_on_real_scans_agree_with_the_corrected_poses(intel_keyframes):
    P, scans = intel_keyframes
    matches = _run(P, scans, (0.3, 0.05))
    assert len(matches) > 100  # the first 300 Intel keyframes run twice round the same rooms
    err = np.array([_error(P, m) for m in matches])
    # the corrected poses and ICP disagree by about 2 cm on consecutive scans (the poses' own noise)
    assert np.median(err[:, 0]) < 0.05 and np.median(err[:, 1]) < np.deg2rad(1.0), np.median(err, axis=0)
    assert all(m.k - m.c > SLAMConfig().loops.candidate_gap for m in matches)


def test_revisit_gate_refuses_a_keyframe_moved_beyond_it(intel_keyframes):
    P, scans = intel_keyframes
    ks = sorted({m.k for m in _run(P, scans, (0.3, 0.05))})
    k = ks[len(ks) // 2]  # a keyframe that has revisit matches at the corrected poses
    moved = P.copy()
    moved[k, :2] += [0.4, 0.0]  # within ICP's reach (0.5 m), beyond the 0.3 m gate
    gated = [m for m in _run(moved, scans, (0.3, 0.05)) if m.k == k]
    assert gated == []
    # without the gate ICP pulls it back: the matches exist, and they undo the move
    free = [m for m in _run(moved, scans, (10.0, 10.0)) if m.k == k]
    assert free and all(_error(P, m)[0] < 0.1 for m in free)


def test_revisit_factors_need_the_final_gnc():
    with pytest.raises(ValueError, match="final_gnc"):
        SLAMConfig(optimiser={"final_gnc": False})
    assert not SLAMConfig(optimiser={"final_gnc": False}, revisits={"enabled": False}).optimiser.final_gnc


def test_a_matcher_without_covariance_gives_the_same_fit(intel_keyframes):
    """The revisit pass skips the ICP covariance it does not use; the fit itself must not change."""
    P, scans = intel_keyframes
    cfg = SLAMConfig()
    sub = scans[0]
    start = relative(P[0], P[1]) + np.array([0.05, -0.03, 0.02])
    with_cov = slam_matcher(cfg.loops.icp, sub, cfg.icp_kernel).align(scans[1], start)
    without = slam_matcher(cfg.loops.icp, sub, cfg.icp_kernel, covariance=False).align(scans[1], start)
    assert with_cov.ok and with_cov.covariance is not None and without.covariance is None
    assert np.array_equal(with_cov.T_world_base, without.T_world_base)
    assert (with_cov.fitness, with_cov.rmse, with_cov.iterations) == (without.fitness, without.rmse, without.iterations)
