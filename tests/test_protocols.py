"""Localization protocols: restart scoring, seeded plans, the batched EKF against filterpy, the
protocol end to end, latency compensation, and the paired statistics behind "A beats B"."""

from __future__ import annotations

import numpy as np
import pytest

from localizers.backends import BackEndInputs
from localizers.backends.ekf import EKFConfig, EKFLocalizer
from localizers.backends.ekf_batch import run_batch
from localizers.core.relocalization import SuccessCriterion, score_window
from localizers.protocols import KidnappedProtocol, PerturbedStartProtocol, Window, plan_windows, run_protocol
from test_backends import room_points, synthetic_sequence


def _straight(n: int, dt: float = 0.05) -> tuple[np.ndarray, np.ndarray]:
    t = np.arange(n) * dt
    gt = np.column_stack([0.3 * t, np.zeros(n), np.zeros(n)])
    return t, gt


def test_restarts_are_scored_by_the_stated_criterion():
    crit = SuccessCriterion(settle_s=10.0, lock_error_m=0.3, lock_heading_deg=10.0)
    t, gt = _straight(600)  # 30 s
    # converges: 1 m off, then exactly on track from t = 3.0 s
    est = gt.copy()
    est[t < 3.0, 1] = 1.0
    s = score_window(t, est, gt, crit)
    assert s.success and s.reacquire_s == pytest.approx(3.0) and s.ate_locked_m == pytest.approx(0.0)
    assert s.ate_all_m == pytest.approx(np.mean(t < 3.0) * 1.0)
    # never within 0.3 m: failure, no re-acquisition time, no locked ATE
    s = score_window(t, gt + [0.0, 0.5, 0.0], gt, crit)
    assert not s.success and np.isnan(s.reacquire_s) and np.isnan(s.ate_locked_m) and s.locked_share == 0
    # locked, then lost inside the last 10 s: failure although most frames were locked
    est = gt.copy()
    est[t > 25.0, 0] += 2.0
    s = score_window(t, est, gt, crit)
    assert not s.success and s.locked_share > 0.8 and s.final_error_m == pytest.approx(2.0)
    # position right but heading 20 deg off: not locked
    s = score_window(t, gt + [0.0, 0.0, np.deg2rad(20)], gt, crit)
    assert not s.success
    with pytest.raises(ValueError, match="shorter than the settle time"):
        score_window(t[:100], gt[:100], gt[:100], crit)


def test_protocol_plans_are_seeded_by_sequence_and_identical_for_every_front_end():
    t, gt = _straight(3000)  # 150 s
    p = KidnappedProtocol(magnitudes=((0.5, 10.0), (1.0, 20.0)), directions=4, restarts=3, window_s=29.0, seed=7)
    a, b = plan_windows(t, gt, "env1_office_t03", p), plan_windows(t, gt, "env1_office_t03", p)
    assert len(a) == 3 * 2 * 4
    assert all(x.start == y.start and np.array_equal(x.T_world_start, y.T_world_start) for x, y in zip(a, b))
    other = plan_windows(t, gt, "env1_office_t04", p)
    assert any(x.start != y.start for x, y in zip(a, other))
    reseeded = plan_windows(t, gt, "env1_office_t03", p.model_copy(update={"seed": 8}))
    assert any(x.start != y.start for x, y in zip(a, reseeded))
    for w in a:  # each start is off by the stated magnitude, alternating heading sign
        d, h = p.magnitudes[w.magnitude]
        off = w.T_world_start - gt[w.start]
        assert np.hypot(*off[:2]) == pytest.approx(d) and abs(off[2]) == pytest.approx(np.deg2rad(h))
        assert np.sign(off[2]) == (1 if w.direction % 2 == 0 else -1)
        assert t[w.stop - 1] - t[w.start] == pytest.approx(29.0, abs=0.06)
    starts = sorted({w.start for w in a})
    assert len(starts) == 3 and all(0 < s < 3000 - 580 for s in starts)
    ps = plan_windows(t, gt, "x", PerturbedStartProtocol(window_s=None))
    assert {w.start for w in ps} == {0} and {w.stop for w in ps} == {3000}


def test_batched_ekf_equals_filterpy_window_by_window():
    rng = np.random.default_rng(3)
    seq = synthetic_sequence(900, rng, n_beams=90)
    mp = room_points(0.05)
    inputs = BackEndInputs(seq, seq.lidar, mp)
    cfg = EKFConfig()
    wins = [Window(0, 900, seq.pose_gt[0].copy(), 0, 0, 0),
            Window(100, 700, seq.pose_gt[100] + [0.4, -0.3, 0.1], 0, 1, 0),
            Window(250, 900, seq.pose_gt[250] + [-0.8, 0.2, -0.3], 1, 0, 1),
            Window(250, 800, seq.pose_gt[250] + [0.05, 0.05, 0.0], 1, 1, 1)]
    sig = [np.array([0.05, 0.05, 0.02]), np.array([0.35, 0.35, 0.1]), np.array([0.6, 0.6, 0.3]), np.array([0.1, 0.1, 0.05])]
    batch = run_batch(cfg, inputs, wins, sig)
    for w, s, got in zip(wins, sig, batch):
        ref = EKFLocalizer(cfg.model_copy(update={"init_sigma": tuple(s)})).run_clouds(
            seq.frames(w.start, w.stop), seq.lidar.slice(w.start, w.stop), mp, w.T_world_start)
        assert np.abs(got.poses - ref.poses).max() < 1e-8
        assert np.array_equal(got.lost, ref.lost)
        for k in ("gated_share", "icp_fail_share", "nis_mean"):
            assert got.metrics[k] == pytest.approx(ref.metrics[k], rel=1e-9, abs=1e-12), k


def test_kidnapped_protocol_end_to_end_small_errors_reacquire_and_large_do_not():
    rng = np.random.default_rng(5)
    seq = synthetic_sequence(2400, rng, n_beams=90)  # 120 s circling in a room
    ekf = EKFLocalizer(EKFConfig(r_sigma=(0.1, 0.1, 0.05)))
    inputs = BackEndInputs(seq, seq.lidar, room_points(0.05))
    proto = KidnappedProtocol(magnitudes=((0.3, 5.0), (3.0, 120.0)), directions=4, restarts=2, window_s=30.0)
    res = run_protocol(ekf, inputs, proto)
    a = res.arrays
    assert len(a["success"]) == 2 * 2 * 4
    small, large = a["magnitude_m"] == 0.3, a["magnitude_m"] == 3.0
    assert a["success"][small].mean() == 1.0 and a["success"][large].mean() < 0.5
    ok = a["success"] > 0.5
    assert (a["reacquire_s"][ok] <= 30.0 - proto.success.settle_s + 0.05).all() and np.isnan(a["reacquire_s"][~ok]).all()
    assert res.metrics["success_rate"] == pytest.approx(a["success"].mean())
    assert res.metrics["ate_locked_mean"] < 0.3 < res.metrics["ate_all_mean"]
    again = run_protocol(ekf, inputs, proto)  # seeded: the same restarts, the same outcome
    assert np.array_equal(again.arrays["success"], a["success"])


def test_latency_compensation_recovers_the_no_latency_cloud_in_a_turn():
    from ragnnarok.data.sequence import Ragged, RadarStream, Sequence, SequenceMeta
    from ragnnarok.frontends import create_frontend
    from ragnnarok.geometry import compose, invert, transform_points

    v, w, tau = 0.3, 1.9, 0.027  # a fast turn; the scan was measured 27 ms before the frame
    targets_world = np.array([[4.0, 0.5], [3.0, -1.0], [2.0, 2.0]])
    T_now = np.array([1.0, 2.0, 0.7])
    th = w * tau  # the robot's motion over tau (exact arc), then the pose at capture time
    step = np.array([v / w * np.sin(th), v / w * (1 - np.cos(th)), th])
    T_then = compose(T_now, invert(step))
    T_base_radar = np.array([0.147, 0.0, 0.0])
    pr = transform_points(invert(compose(T_then, T_base_radar)), targets_world)
    det = np.column_stack([pr, np.zeros((3, 1)), np.zeros((3, 1)), np.full((3, 1), 20.0)])
    t = np.array([0.0, 0.05])
    radar = RadarStream("front", T_base_radar, Ragged.from_list([det, det], 5), t_capture=t - tau)
    imu = Ragged.from_list([np.array([[ti, 0, 0, w, 0, 0, 9.8]]) for ti in t], 7, np.float64)
    seq = Sequence(SequenceMeta("turn"), t, np.tile([v, w], (2, 1)), imu, Ragged.from_list([np.zeros((0, 2))] * 2, 2),
                   {"front": radar})
    expected = transform_points(invert(T_now), targets_world)  # the cloud a latency-free radar gives now
    got = create_frontend("naive").process(seq.frame(1)).points_base
    raw = create_frontend("naive", {"compensate_latency": False}).process(seq.frame(1)).points_base
    assert np.abs(got - expected).max() < 1e-5
    assert np.hypot(*(raw - expected).T).max() > 0.15  # 4 m away, 0.05 rad of turn: about 0.2 m


def test_paired_comparison_is_honest_about_significance():
    from ragnnarok.stats import paired_comparison, wilson_ci

    rng = np.random.default_rng(0)
    base = rng.random(40)
    clear = paired_comparison(base - 0.2, base)  # A lower in every pair
    assert clear.significant and clear.a_better == 40 and clear.ci[1] < 0
    up = paired_comparison(base + 0.2, base, higher_is_better=True)  # A higher in every pair, higher is better
    assert up.significant and up.a_better == 40 and up.mean_diff == pytest.approx(0.2)
    noise = paired_comparison(base + rng.normal(0, 0.01, 40), base + rng.normal(0, 0.01, 40))
    assert not noise.significant and "not significant" in noise.verdict()
    lo, hi = wilson_ci(9, 10)
    assert 0.55 < lo < 0.9 < hi <= 1.0


def test_report_verdict_says_whether_the_papers_ordering_appears():
    """Constructed restarts over 8 trials: RaGNNarok re-acquires where Naive fails on 3 of 10 paired
    restarts of every trial (0 the other way): significant over trials; the same table with the roles
    swapped is reported reversed; a 1-restart difference is 'not significant'."""
    import pandas as pd

    from bench.relocalization import paired_checks, verdict

    rows = []
    for trial in range(8):
        for r in range(10):
            mag = (0.5, 10.0) if r < 5 else (1.0, 20.0)
            both = r in (0, 1, 5)  # both re-acquire; RaGNNarok alone on r in (2, 3, 6) of each trial
            for fe, ok in (("ragnnarok", both or r in (2, 3, 6)), ("naive", both)):
                rows.append({"frontend": fe, "backend": "ekf[p2p]/kidnapped", "group": "unseen",
                             "sequence": f"env1_t{trial}", "restart_id": r, "success": float(ok),
                             "magnitude_m": mag[0], "magnitude_deg": mag[1]})
    win = pd.DataFrame(rows)
    [line] = verdict(win)
    assert "RaGNNarok re-acquires 60% of 80 restarts, Naive 30%" in line and "+30 points" in line
    assert "Wilcoxon signed-rank test over 8 trials p = 0.0078" in line and "ahead in 8 trials, Naive in 0" in line
    assert "restarts: 24 vs 0 discordant" in line and "appears (significant)" in line
    assert "0.5 m / 10 deg 80% vs 40%*" in line and "1 m / 20 deg 40% vs 20%*" in line
    [check] = paired_checks(win)  # the report's ordering line names both sides of the paired difference
    assert "is above Naive's 30.0% (paper: above)" in check
    assert ("over 8 trials p = 0.00781 (RaGNNarok better in 8, Naive in 0 trials; pairs: RaGNNarok better in 24, "
            "Naive in 0 of 80), mean difference RaGNNarok - Naive +0.3") in check
    swapped = win.assign(frontend=win.frontend.map({"ragnnarok": "naive", "naive": "ragnnarok"}))
    assert "is reversed (significant)" in verdict(swapped)[0]
    naive_ok = win[win.frontend == "naive"].set_index(["sequence", "restart_id"]).success
    one = win.copy()
    rag = one.frontend == "ragnnarok"
    one.loc[rag, "success"] = naive_ok.loc[list(zip(one[rag].sequence, one[rag].restart_id))].to_numpy()
    one.loc[rag & (one.sequence == "env1_t0") & (one.restart_id == 2), "success"] = 1.0  # one discordant restart
    assert "points the paper's way but is not significant" in verdict(one)[0] and "1 vs 0 discordant" in verdict(one)[0]


def test_correlated_restarts_do_not_make_a_verdict_significant():
    """Restarts of one trial are not independent. Six trials of 60 restarts: in one trial RaGNNarok
    re-acquires every restart and Naive none; in the other five Naive is ahead on two restarts each.
    A restart-level sign test calls that significant (60 vs 10 pairs); over trials it is 1 trial
    against 5, and the report must say not significant."""
    import pandas as pd

    from bench.relocalization import verdict
    from ragnnarok.stats import paired_comparison

    rows = []
    for trial in range(6):
        for r in range(60):
            if trial == 0:
                ok = {"ragnnarok": True, "naive": False}
            else:
                ok = {"ragnnarok": r < 20, "naive": r < 22}
            for fe in ("ragnnarok", "naive"):
                rows.append({"frontend": fe, "backend": "ekf[p2p]/kidnapped", "group": "unseen",
                             "sequence": f"env1_t{trial}", "restart_id": r, "success": float(ok[fe]),
                             "magnitude_m": 1.0, "magnitude_deg": 20.0})
    win = pd.DataFrame(rows)
    a = win[win.frontend == "ragnnarok"].success.to_numpy()
    b = win[win.frontend == "naive"].success.to_numpy()
    trials = win[win.frontend == "ragnnarok"].sequence.to_numpy()
    naive_test = paired_comparison(a, b, higher_is_better=True)  # restarts treated as independent
    assert naive_test.significant and naive_test.p < 1e-6
    trial_test = paired_comparison(a, b, trials, higher_is_better=True)
    assert not trial_test.significant and (trial_test.a_better, trial_test.b_better) == (1, 5)
    assert (trial_test.pairs_a_better, trial_test.pairs_b_better) == (60, 10)
    [line] = verdict(win)
    assert "points the paper's way but is not significant" in line and "over 6 trials" in line


@pytest.mark.parametrize("test, n", [("Wilcoxon signed-rank test", 29), ("sign test", 36)])
def test_the_detectable_difference_is_found_four_times_in_five(test, n):
    """The stated power is the power the test has: at a true mean difference equal to the detectable
    one, the exact test over ``n`` normal units reaches p < 0.05 in about 80 % of draws (and the
    verdict line says so); below the smallest ``n`` whose best outcome reaches 0.05 nothing is."""
    from scipy.stats import binomtest, wilcoxon

    from ragnnarok.stats import detectable_difference, paired_comparison

    delta = detectable_difference(1.0, n, test)
    rng = np.random.default_rng(0)
    hits = 0
    for _ in range(600):
        d = rng.normal(delta, 1.0, n)
        p = (wilcoxon(d).pvalue if test.startswith("Wilcoxon")
             else binomtest(int((d > 0).sum()), n, 0.5).pvalue)
        hits += p < 0.05
    assert 0.72 <= hits / 600 <= 0.88, hits / 600
    assert detectable_difference(1.0, 5, test) is None and detectable_difference(1.0, 6, test) is not None
    x = rng.normal(0, 1, n)
    pc = paired_comparison(x + delta / 2, x, clusters=np.arange(n) if test.startswith("Wilcoxon") else None,
                           unit="trials")
    assert f"[power: {n} trials detect |A - B| >= " in pc.verdict()
