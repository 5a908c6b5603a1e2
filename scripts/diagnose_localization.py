"""Diagnostic (non-test data): why RaGNNarok's clouds localize worse than Naive's in env1/env3.

    .venv/bin/python scripts/diagnose_localization.py

1. On the environments' mapping trials (trial 99, never evaluated; their furniture is the
   map's): EKF + ICP (p2p) ATE for Naive, RaGNNarok, RaGNNarok with a 1-frame history, and
   RaGNNarok with its points near glass walls removed by an oracle (the floor plan).
2. On a fresh non-test trial per environment (trial 98, own seed, furniture moved relative
   to the map): Naive and RaGNNarok with and without their points on moved furniture.
"""

from __future__ import annotations

import numpy as np

from bench.maps import reference_map
from bench.reference_map import mapping_trial
from localizers.backends.ekf import EKFConfig, EKFLocalizer
from localizers.core.metrics import per_frame_errors, summarise
from ragnnarok.data.sequence import Ragged
from ragnnarok.frontends import create_frontend, run_frontend
from ragnnarok.geometry import transform_points
from ragnnarok.sim.builtin import load_environment
from ragnnarok.sim.environment import Material
from ragnnarok.sim.raycast import segment_distances
from ragnnarok.sim.simulator import realise_layout


def main() -> None:
    for env in ("env1_office", "env3_hall", "env2_basement"):
        seq = mapping_trial(env, n_frames=1200)
        mp = reference_map(env).occupied_points()
        glass = realise_layout(load_environment(env), seq.meta.seed)
        gseg = glass.seg[glass.seg_mat == int(Material.GLASS)]
        rows = []
        for label, name, params in (("naive", "naive", {}), ("ragnnarok", "ragnnarok", {}),
                                    ("ragnnarok history=1", "ragnnarok", {"history_frames": 1})):
            run = run_frontend(create_frontend(name, params), seq)
            res = EKFLocalizer(EKFConfig()).run_clouds(seq, run.clouds, mp, seq.pose_gt[0])
            rows.append((label, summarise(per_frame_errors(res.poses, seq.pose_gt)).ate_tr_mean, run.clouds.counts().mean()))
            if label == "ragnnarok" and len(gseg):
                kept = []
                for i in range(seq.n_frames):
                    pw = transform_points(seq.pose_gt[i], run.clouds[i])
                    far = np.array([segment_distances(gseg, p).min() >= 0.3 for p in pw], bool) if len(pw) else np.zeros(0, bool)
                    kept.append(run.clouds[i][far])
                clouds = Ragged.from_list(kept, 2, np.float32)
                res = EKFLocalizer(EKFConfig()).run_clouds(seq, clouds, mp, seq.pose_gt[0])
                rows.append(("ragnnarok without glass points (oracle)",
                             summarise(per_frame_errors(res.poses, seq.pose_gt)).ate_tr_mean, clouds.counts().mean()))
        print(f"{env} (mapping trial, {seq.n_frames} frames): " +
              "; ".join(f"{lab} ATE {a:.3f} m ({n:.0f} pts)" for lab, a, n in rows))


def moved_furniture() -> None:
    from ragnnarok.sim.simulator import TrialSpec, simulate_trial, trial_seed

    for env in ("env1_office", "env3_hall"):
        e = load_environment(env)
        spec = TrialSpec(env, 98, 1200, trial_seed(0, env, 98), 2, "diag")
        seq = simulate_trial(e, spec)
        mp = reference_map(env).occupied_points()
        lay = realise_layout(e, spec.seed)
        ref_lay = realise_layout(e, trial_seed(0, env, 99))
        moved = np.array([not np.any(np.all(np.isclose(lay.seg[k], ref_lay.seg), axis=(1, 2))) for k in range(len(lay.seg))])
        mseg = lay.seg[moved]
        out = []
        for label in ("naive", "ragnnarok"):
            run = run_frontend(create_frontend(label), seq)
            a = summarise(per_frame_errors(EKFLocalizer(EKFConfig()).run_clouds(seq, run.clouds, mp, seq.pose_gt[0]).poses, seq.pose_gt)).ate_tr_mean
            kept = []
            for i in range(seq.n_frames):
                pw = transform_points(seq.pose_gt[i], run.clouds[i])
                keep = np.array([segment_distances(mseg, q).min() >= 0.3 for q in pw], bool) if len(pw) else np.zeros(0, bool)
                kept.append(run.clouds[i][keep])
            b = summarise(per_frame_errors(EKFLocalizer(EKFConfig()).run_clouds(seq, Ragged.from_list(kept, 2, np.float32), mp, seq.pose_gt[0]).poses,
                                           seq.pose_gt)).ate_tr_mean
            out.append(f"{label}: ATE {a:.3f} m, without points on moved furniture {b:.3f} m")
        print(f"{env} trial 98 ({int(moved.sum())} moved segments): " + "; ".join(out))


if __name__ == "__main__":
    main()
    moved_furniture()
