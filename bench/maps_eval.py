"""Radar maps vs the lidar reference map (the paper's Figure 7) as numbers and a picture.

For one sequence and each front end: an occupancy map from the front end's clouds with
(a) the EKF + ICP poses in the reference map (localization) and (b) pose-graph SLAM run
on the front end's own clouds and the wheel odometry (no map given). Each map is compared
with the environment's lidar reference map: occupied-cell precision/recall within a
tolerance and symmetric map-to-map Chamfer.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from bench.maps import reference_map
from bench.reference_map import SIMULATOR_SLAM
from ragnnarok.config import deep_merge
from localizers.backends.ekf import EKFConfig, EKFLocalizer
from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
from localizers.core.metrics import per_frame_errors, summarise
from localizers.mapping.occupancy import MapperConfig, build_map, compare_maps
from localizers.tools.map_server import save_map
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.data.sequence import Sequence
from ragnnarok.frontends.discovery import create_frontend
from ragnnarok.frontends.run import run_frontend


def evaluate_maps(seq: Sequence, frontends: list[str], out: str | Path, maps_dir: str | Path = "maps",
                  resolution: float = 0.1, tolerance_m: float = 0.2) -> pd.DataFrame:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    ref = reference_map(seq.meta.environment, maps_dir)
    ref_pts = ref.occupied_points()
    cfg = MapperConfig(resolution=resolution, max_range_m=10.0)
    rows, panels = [], []
    for fe in frontends:
        run = run_frontend(create_frontend(fe), seq)
        scans = [run.clouds[i] for i in range(seq.n_frames)]
        loc = EKFLocalizer(EKFConfig()).run_clouds(seq, run.clouds, ref_pts, seq.pose_gt[0])
        slam = PoseGraphSLAM(SLAMConfig(**deep_merge(SIMULATOR_SLAM, {
            "keyframes": {"dist_m": 0.3}, "scan": {"submap_keyframes": 10}, "loops": {"min_gap": 60}}))
        ).run_clouds(seq, run.clouds, seq.pose_gt[0])
        for how, poses in (("ekf_in_map", loc.poses), ("slam", slam.poses)):
            m = build_map(poses, scans, cfg)
            save_map(m, out / f"{seq.meta.name}_{fe}_{how}.yaml")
            c = compare_maps(m, ref, tolerance_m)
            ate = summarise(per_frame_errors(poses, seq.pose_gt)).ate_tr_mean
            rows.append({"frontend": fe, "poses": how, "ate_tr_mean": ate, **c})
            panels.append((f"{fe} / {how}", m))
    df = pd.DataFrame(rows)
    atomic_write_text(out / "map_comparison.csv", df.to_csv(index=False))
    lines = [f"# Maps from front-end clouds vs the lidar reference ({seq.meta.name})", "",
             f"Occupied-cell precision/recall within {tolerance_m} m; Chamfer = 0.5 (mean NN est->ref + "
             "mean NN ref->est) between occupied cell centres; radar maps at "
             f"{resolution} m. `ekf_in_map`: poses from EKF + ICP in the reference map; `slam`: GTSAM pose "
             "graph on the front end's own clouds and wheel odometry (no map).", "",
             "| front end | poses | ATE m | precision | recall | F1 | Chamfer m | cells |", "|---|---|---|---|---|---|---|---|"]
    for _, r in df.iterrows():
        lines.append(f"| {r['frontend']} | {r['poses']} | {r['ate_tr_mean']:.3f} | {r['precision']:.3f} | "
                     f"{r['recall']:.3f} | {r['f1']:.3f} | {r['chamfer_m']:.3f} | {r['est_cells']} |")
    lines += ["", "Figure: `maps.png` (reference map, then each front end's maps)."]
    atomic_write_text(out / "map_comparison.md", "\n".join(lines) + "\n")
    map_panels_figure(ref, panels, out / "maps.png")
    return df


def map_panels_figure(ref, panels, path: Path) -> None:
    """The reference map, then one panel per ``(title, OccupancyMap)``, as a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bench.palette import draw_occupancy, save_figure

    n = len(panels) + 1
    cols = 3
    rows = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows))
    axes = np.atleast_1d(axes).ravel()
    for ax, (title, m) in zip(axes, [("lidar reference", ref)] + panels):
        draw_occupancy(ax, m, unknown=0.8)
        ax.set_title(title, fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    for ax in axes[n:]:
        ax.axis("off")
    save_figure(fig, Path(path).with_suffix(""), dpi=110)
    plt.close(fig)
