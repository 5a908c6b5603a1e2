"""Which SLAM settings build reference maps that hold up on floor plans nobody tuned on?

For every built-in environment and every shipped procedural plan (bench/plans), the mapping trial
(the same one `bench/run/maps.py` maps: trial 99, its own seed) is simulated once, and each candidate
SLAM setting maps it. Each map is scored against the map of the same scans at the true poses: the
occupancy F1 within 0.1 m, the occupied-cell ratio, the mapping run's ATE and mean heading error.
No localization trial is used, so no test trial informs the choice.

    .venv/bin/python scripts/reference_map_study.py --out results/reference_map_study

Writes ``<out>.csv`` (one row per environment and candidate) and ``<out>.md`` (the summary, with a
paired sign test over environments of each candidate against the pinned settings).
"""

from __future__ import annotations

import argparse
import os
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import numpy as np
import pandas as pd

from bench.reference_map import SIMULATOR_ODOMETRY, SIMULATOR_SLAM, mapping_trial
from bench.run.config import PROJECT_ROOT
from ragnnarok.config import deep_merge
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.sim.builtin import BUILTIN

#: The candidates: the pinned settings (PINNED); the real-log defaults (aliasing test, correlative loop search,
#: multi-start scan factors, revisit factors, GNC) with the simulator's odometry model; and the
#: real-log defaults as they are (with the odometry bias state).
#: The reference-map settings before decision 0012 (then bench/maps.REFERENCE_MAP_SLAM).
PINNED = deep_merge(SIMULATOR_SLAM, {"loops": {"max_per_keyframe": 3, "ambiguity_m": 0.0, "correlative": {"half_width_m": 0.0}},
                                     "icp_kernel": "numpy", "scan": {"start_yaw_offsets_rad": ()},
                                     "odometry": {"sigma_per_m": (0.05, 0.05, 0.03)}})

CANDIDATES = {
    "pinned": PINNED,
    "simulator+revisits": {**SIMULATOR_ODOMETRY},
    "real_log_defaults": {},
}


def _one(env: str, env_file: str | None, seed: int) -> list[dict]:
    from threadpoolctl import threadpool_limits

    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
    from localizers.core.metrics import per_frame_errors, summarise
    from localizers.mapping.occupancy import MapperConfig, build_map, compare_maps

    threadpool_limits(1)
    seq = mapping_trial(env, seed, env_file=env_file)
    scans = [seq.lidar[i] for i in range(seq.n_frames)]
    truth = build_map(seq.pose_gt, scans, MapperConfig(resolution=0.05))
    rows = []
    for name, over in CANDIDATES.items():
        res = PoseGraphSLAM(SLAMConfig(**over)).run_clouds(seq, seq.lidar, seq.pose_gt[0])
        s = summarise(per_frame_errors(res.poses, seq.pose_gt))
        m = build_map(res.poses, scans, MapperConfig(resolution=0.05))
        c = compare_maps(m, truth, tolerance_m=0.1)
        rows.append({"environment": env, "candidate": name, "ate_m": s.ate_tr_mean, "heading_deg": s.ate_hd_mean_deg,
                     "f1": c["f1"], "chamfer_m": c["chamfer_m"], "cell_ratio": c["est_cells"] / max(c["ref_cells"], 1),
                     "closures": float(res.metrics.get("loop_closures", np.nan)),
                     "slam_s": float(res.metrics.get("slam_wall_s", np.nan))})
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default="results/reference_map_study")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--plans", default=str(PROJECT_ROOT / "bench" / "plans" / "plan_*.yaml"),
                    help="glob of the generated plans to map (default: all 30 shipped)")
    a = ap.parse_args()
    from ragnnarok.sim.dataset import resolve_environments

    envs = {**{e: None for e in BUILTIN}, **resolve_environments([a.plans])}
    rows: list[dict] = []
    import time

    t0 = time.perf_counter()
    with ProcessPoolExecutor(a.workers) as ex:
        futs = [ex.submit(_one, e, f, a.seed) for e, f in envs.items()]
        for k, f in enumerate(as_completed(futs), 1):
            rows += f.result()
            print(f"{k}/{len(futs)} environments, {time.perf_counter() - t0:.0f} s", flush=True)
    df = pd.DataFrame(rows).sort_values(["environment", "candidate"])
    out = Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out.with_suffix(".csv"), df.to_csv(index=False))
    atomic_write_text(out.with_suffix(".md"), summary(df))
    print(summary(df))


def summary(df: pd.DataFrame) -> str:
    from bench.reference_map import MAX_CELL_RATIO, MAX_MAP_HEADING_DEG, MIN_MAP_F1
    from ragnnarok.stats import paired_comparison

    lines = ["# Reference-map SLAM on the mapping trials of every built-in and generated plan", "",
             "Command: `.venv/bin/python scripts/reference_map_study.py`. Each candidate maps the same mapping trial "
             "per environment; scores are against the map of the same scans at the true poses. Flagged: F1 < "
             f"{MIN_MAP_F1}, cell ratio > {MAX_CELL_RATIO} or heading error > {MAX_MAP_HEADING_DEG} deg.", "",
             "| candidate | environments | F1 median (min) | heading error deg median (max) | ATE m median (max) | "
             "flagged | SLAM s median |", "|---|---|---|---|---|---|---|"]
    for name, d in df.groupby("candidate", sort=False):
        flagged = ((d.f1 < MIN_MAP_F1) | (d.cell_ratio > MAX_CELL_RATIO) | (d.heading_deg > MAX_MAP_HEADING_DEG)).sum()
        lines.append(f"| {name} | {len(d)} | {d.f1.median():.2f} ({d.f1.min():.2f}) | {d.heading_deg.median():.2f} "
                     f"({d.heading_deg.max():.2f}) | {d.ate_m.median():.3f} ({d.ate_m.max():.3f}) | {flagged} | "
                     f"{d.slam_s.median():.1f} |")
    base = df[df.candidate == "pinned"].set_index("environment")
    lines += ["", "Paired over environments against `pinned` (exact sign test; the environment is the unit):", ""]
    for name, d in df.groupby("candidate", sort=False):
        if name == "pinned":
            continue
        d = d.set_index("environment").loc[base.index]
        for col, higher in (("f1", True), ("heading_deg", False)):
            pc = paired_comparison(d[col].to_numpy(), base[col].to_numpy(), higher_is_better=higher, unit="environments")
            lines.append(f"- {name} vs pinned, {col}: {pc.verdict(name, 'pinned')}.")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
