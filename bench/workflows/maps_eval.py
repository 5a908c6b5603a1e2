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

from bench.run.config import DatasetConfig, FrontEndVariant
from bench.run.maps import reference_map
from bench.palette import map_panels_figure
from bench.reference_map import SIMULATOR_SLAM
from bench.run.single import backend, run_small
from localizers.mapping.occupancy import MapperConfig, build_map, compare_maps
from localizers.tools.map_server import save_map
from ragnnarok.config import deep_merge
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.data.sequence import SequenceMeta

#: The radar SLAM of the figure: the simulator's, with denser keyframes and submaps for sparse clouds.
MAPS_SLAM = deep_merge(SIMULATOR_SLAM, {"keyframes": {"dist_m": 0.3}, "scan": {"submap_keyframes": 10},
                                        "loops": {"min_gap": 60}})
POSES = {"ekf_in_map": ("ekf", {}), "slam": ("slam", MAPS_SLAM)}  # back-end label -> (kind, params)


def evaluate_maps(dataset: str | Path, sequence: SequenceMeta, frontends: list[str], out: str | Path,
                  maps_dir: str | Path = "maps", resolution: float = 0.1, tolerance_m: float = 0.2,
                  cache_dir: str | Path | None = None) -> pd.DataFrame:
    """Each front end's clouds on one sequence of a native dataset folder, localized by EKF + ICP in
    the reference map and by radar SLAM, through the runner (its cells and cache); each map built
    from the cells' poses compared with the reference. Writes ``map_comparison.csv|md``, the maps,
    ``maps.png`` and the run's folder into ``out``."""
    out = Path(out)
    ds = DatasetConfig(name="maps", kind="native", path=str(Path(dataset).resolve()), group="maps",
                       sequences=[sequence.name])
    run = run_small(f"maps_{sequence.name}", ds, [FrontEndVariant(name=fe) for fe in frontends],
                    [backend(kind, label, params) for label, (kind, params) in POSES.items()], out, cache_dir,
                    maps_dir)
    ref = reference_map(sequence.environment, maps_dir)
    cfg = MapperConfig(resolution=resolution, max_range_m=10.0)
    rows, panels = [], []
    for fe in frontends:
        for how in POSES:
            rec = run.cell(fe, how)
            clouds = run.clouds(rec)
            m = build_map(run.poses(rec), [clouds[i] for i in range(clouds.n_frames)], cfg)
            save_map(m, out / f"{sequence.name}_{fe}_{how}.yaml")
            rows.append({"frontend": fe, "poses": how, "ate_tr_mean": rec.metrics["ate_tr_mean"],
                         **compare_maps(m, ref, tolerance_m)})
            panels.append((f"{fe} / {how}", m))
    df = pd.DataFrame(rows)
    atomic_write_text(out / "map_comparison.csv", df.to_csv(index=False))
    lines = [f"# Maps from front-end clouds vs the lidar reference ({sequence.name})", "",
             f"Occupied-cell precision/recall within {tolerance_m} m; Chamfer = 0.5 (mean NN est->ref + "
             "mean NN ref->est) between occupied cell centres; radar maps at "
             f"{resolution} m. `ekf_in_map`: poses from EKF + ICP in the reference map; `slam`: GTSAM pose "
             "graph on the front end's own clouds and wheel odometry (no map). The cells: "
             f"`{run.run_dir.name}/`.", "",
             "| front end | poses | ATE m | precision | recall | F1 | Chamfer m | cells |", "|---|---|---|---|---|---|---|---|"]
    for _, r in df.iterrows():
        lines.append(f"| {r['frontend']} | {r['poses']} | {r['ate_tr_mean']:.3f} | {r['precision']:.3f} | "
                     f"{r['recall']:.3f} | {r['f1']:.3f} | {r['chamfer_m']:.3f} | {r['est_cells']} |")
    lines += ["", "Figure: `maps.png` (reference map, then each front end's maps)."]
    atomic_write_text(out / "map_comparison.md", "\n".join(lines) + "\n")
    map_panels_figure(ref, panels, out / "maps.png")
    return df
