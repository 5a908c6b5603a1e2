"""Export a finished run for the ecosystem: evo-ready trajectory files.

``export_evo(run_dir, out)`` copies the run's TUM trajectories (every scored estimate and the ground
truth, as the report wrote them) into ``out/<dataset>/<front end>__<back end>/<sequence>.tum`` and
``out/<dataset>/ground_truth/<sequence>.tum``. It writes ``index.csv``, one row per estimate with
its files and the suite's own ATE, and ``evo_commands.sh``, whose ``evo_ape tum GT EST`` lines (no
alignment, translation part, as the suite's ATE) reproduce that ATE.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import pandas as pd

from ragnnarok.data.atomic import atomic_write_text


def export_evo(run_dir: str | Path, out: str | Path) -> Path:
    """Write the evo-ready files of ``run_dir`` under ``out``; returns the index file."""
    run_dir, out = Path(run_dir), Path(out)
    cells = pd.read_csv(run_dir / "cells.csv")
    cells["folder"] = (cells.frontend.astype(str) + "__" + cells.backend.astype(str)).str.replace("/", "_")
    rows = []
    for traj in sorted(run_dir.glob("*/trajectories")):
        ds = traj.parent.name
        gt_dir = traj / "ground_truth"
        for est in sorted(p for p in traj.iterdir() if p.is_dir() and p.name != "ground_truth"):
            for f in sorted(est.glob("*.tum")):
                gt = gt_dir / f.name
                if not gt.exists():
                    continue
                dst, dgt = out / ds / est.name / f.name, out / ds / "ground_truth" / f.name
                dst.parent.mkdir(parents=True, exist_ok=True)
                dgt.parent.mkdir(parents=True, exist_ok=True)
                shutil.copyfile(f, dst)
                shutil.copyfile(gt, dgt)
                c = cells[(cells.dataset == ds) & (cells.sequence == f.stem) & (cells.folder == est.name)]
                rows.append({"dataset": ds, "sequence": f.stem, "estimate": est.name,
                             "frontend": c.frontend.iloc[0] if len(c) else None,
                             "backend": c.backend.iloc[0] if len(c) else None,
                             "ground_truth_file": str(dgt.relative_to(out)), "estimate_file": str(dst.relative_to(out)),
                             "ate_tr_mean": float(c.ate_tr_mean.iloc[0]) if len(c) and "ate_tr_mean" in c else None})
    if not rows:
        raise FileNotFoundError(f"{run_dir}: no trajectories to export (the run wrote no TUM files)")
    index = pd.DataFrame(rows)
    atomic_write_text(out / "index.csv", index.to_csv(index=False))
    cmds = ["#!/usr/bin/env bash", "# evo_ape without alignment, translation part: the suite's ATE (index.csv)",
            "set -euo pipefail", 'cd "$(dirname "$0")"']
    cmds += [f"evo_ape tum '{r.ground_truth_file}' '{r.estimate_file}'  # suite ATE {r.ate_tr_mean:.6f} m"
             for r in index.itertuples()]
    atomic_write_text(out / "evo_commands.sh", "\n".join(cmds) + "\n")
    return out / "index.csv"
