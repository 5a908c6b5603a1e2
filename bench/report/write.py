"""A run's report: per dataset Table II, Table III, map comparison and figures; Table I;
one ``report.md`` that links everything and states what a reader must know to trust it
(training and test environments, each model's training budget, metric conventions,
seeds, and every place our ordering differs from the paper's)."""

from __future__ import annotations

import dataclasses
import functools
import json
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml
from tqdm import tqdm

from bench.cache import Cache
from bench.records import ODOMETRY, POINTCLOUD, CellRecord
from bench.analysis.baseline_strength import mark, strength_labels
from bench.analysis.relocalization import paired_checks, window_table, write_relocalization
from bench.run.config import MatrixConfig, portable
from bench.run.datasets import SequenceRef
from bench.analysis.published import load_published, relations_lines, relations_table
from bench.analysis.table3 import CONVENTIONS as TRAJ_CONVENTIONS
from bench.analysis.table3 import TrajectoryRecord, aggregate as aggregate_trajectories, ordering_checks as t3_checks
from bench.analysis.table3 import write_reports as write_table3
from bench.palette import occupancy_from_arrays
from bench.analysis.table3 import write_trajectories
from localizers.core.metrics import PerFrameErrors
from localizers.mapping.occupancy import OccupancyMap
from ragnnarok.data.atomic import atomic_write_text
from ragnnarok.eval.pointcloud import DetectionCounts, FrameMetrics
from ragnnarok.eval.table2 import CONVENTIONS as PC_CONVENTIONS
from bench.report.metrics_section import registered_section
from bench.report.summary import summary_lines
from bench.run.report_inputs import FolderInputs, RecordingInputs, read_beside
from ragnnarok.eval.table2 import GROUP_LIST_PREFIX, PointCloudRecord, aggregate as aggregate_pointclouds, fmt_number
from ragnnarok.eval.table2 import ordering_checks as t2_checks, write_reports as write_table2

def _spec(r: CellRecord):
    from localizers.backends.discovery import get_backend_spec

    return get_backend_spec(r.backend_kind)


def pointcloud_records(records: list[CellRecord], inputs: Any) -> list[PointCloudRecord]:
    """The point-cloud cells' per-frame metrics (``inputs``: a :mod:`bench.run.report_inputs` source,
    or anything with its ``get_arrays``, such as the cache)."""
    out = []
    for r in records:
        if not r.ok or r.backend != POINTCLOUD:
            continue
        a = inputs.get_arrays("cells", r.key)
        if "chamfer" not in a:  # a recording without lidar: label-free metrics only
            continue
        counts = DetectionCounts(**r.detection_counts) if r.detection_counts else None
        out.append(PointCloudRecord(r.frontend, r.sequence, r.group, r.environment,
                                    FrameMetrics(a["n_points"], a["chamfer"], a["hausdorff"], a.get("evaluated")), counts,
                                    r.metrics["latency_median_ms"]))
    return out


def trajectory_records(records: list[CellRecord], inputs: Any) -> list[TrajectoryRecord]:
    """The tracking-protocol trajectory cells (every back end whose spec yields a trajectory)."""
    out = []
    for r in records:
        if not r.ok or r.backend == POINTCLOUD or r.protocol != "tracking":
            continue
        spec = _spec(r)
        if not spec.trajectory:
            continue
        a = inputs.get_arrays("cells", r.key)
        if "ate_tr" not in a:  # no ground truth: label-free metrics only
            continue
        out.append(TrajectoryRecord(r.frontend, r.backend, r.sequence, r.environment, r.group,
                                    PerFrameErrors(*(a[f] for f in PerFrameErrors.FIELDS)), a["poses"],
                                    a["lost"], {**r.metrics, **r.diagnostics}, spec.localizer))
    return out


@functools.lru_cache(maxsize=8)
def _reference_map(ref: SequenceRef, inputs: Any) -> OccupancyMap:
    """The map a sequence is scored against; built or loaded once per report (read-only)."""
    from localizers.mapping.occupancy import MapperConfig, build_map
    from localizers.tools.map_server import load_map

    if ref.map_mode == "ground_truth":
        seq = inputs.sequence(ref)
        return build_map(seq.pose_gt, [seq.lidar[i] for i in range(seq.n_frames)], MapperConfig(resolution=ref.map_resolution_m))
    return load_map(Path(inputs.maps_dir) / f"{ref.environment}.yaml")


MAP_COLUMNS = ("frontend", "backend", "sequence", "group", "ate_tr_mean", "precision", "recall", "f1", "chamfer_m",
               "est_cells", "ref_cells")


def map_rows(rows: list) -> pd.DataFrame:
    """One row per map-building cell: ATE and the ``map_*`` metrics without their prefix, in the order
    of ``MAP_COLUMNS`` (others after them, sorted), whatever order a record's metrics come in (a
    computed record keeps the order they were made in, one read from the cache its JSON order)."""
    df = pd.DataFrame([{"frontend": r.frontend, "backend": r.backend, "sequence": r.sequence,
                        "group": r.group, "ate_tr_mean": r.metrics.get("ate_tr_mean", float("nan")),
                        **{k[4:]: v for k, v in r.metrics.items() if k.startswith("map_")}} for r in rows])
    known = [c for c in MAP_COLUMNS if c in df.columns]
    return df[known + sorted(c for c in df.columns if c not in MAP_COLUMNS)]


def _maps_section(recs: list[dict[str, Any]], refs: dict[str, SequenceRef], cfg: MatrixConfig, inputs: Any,
                  out: Path, figures: bool) -> list[str]:
    """Radar maps (slam poses / ground-truth poses) vs the reference map: table and figure."""
    from bench.palette import map_panels_figure
    from localizers.tools.map_server import save_map

    rows = [r for r in recs if r.ok and r.backend != POINTCLOUD and _spec(r).builds_map and "map_f1" in r.metrics]
    if not rows:
        return []
    df = map_rows(rows)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "maps.csv", df.to_csv(index=False))
    lines = ["| front end | back end | sequence | ATE m | precision | recall | F1 | Chamfer m |", "|---|---|---|---|---|---|---|---|"]
    for _, r in df.iterrows():
        lines.append(f"| {r['frontend']} | {r['backend']} | {r['sequence']} | {fmt_number(r['ate_tr_mean'], 3)} | "
                     f"{fmt_number(r['precision'], 3)} | {fmt_number(r['recall'], 3)} | {fmt_number(r['f1'], 3)} | "
                     f"{fmt_number(r['chamfer_m'], 3)} |")
    seq = sorted({(refs[r.sequence].group != "unseen", r.sequence) for r in rows})[0][1]
    panels = []
    for r in rows:
        if r.sequence == seq:
            m = occupancy_from_arrays(inputs.get_arrays("cells", r.key))
            save_map(m, out / "maps" / f"{seq}_{r.frontend}_{r.backend}.yaml".replace("/", "_"))
            f1, ch = r.metrics.get("map_f1", float("nan")), r.metrics.get("map_chamfer_m", float("nan"))
            panels.append((f"{r.frontend} / {r.backend}: F1 {f1:.2f}, Chamfer {ch:.2f} m", m))
    if figures and panels:
        map_panels_figure(_reference_map(refs[seq], inputs), panels, out / "maps.png")
    return lines + ["", f"Figure (`{seq}`: the reference map, then each front end's map): ![maps](maps.png). "
                        "Maps as ROS map_server files: `maps/`."]


def _pointcloud_figure(recs: list[dict[str, Any]], refs: dict[str, SequenceRef], inputs: Any, out: Path) -> str | None:
    """One frame of one (unseen, if any) sequence: each front end's cloud over the lidar scan."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    pcs = [r for r in recs if r.ok and r.backend == POINTCLOUD and r.frontend_key]
    if not pcs:
        return None
    seq_name = sorted({(refs[r.sequence].group != "unseen", r.sequence) for r in pcs})[0][1]
    mine = [r for r in pcs if r.sequence == seq_name]
    seq = inputs.sequence(refs[seq_name])
    clouds = [inputs.clouds(r.frontend_key) for r in mine]
    # the frame nearest the middle that every front end produced (one inferring every n-th frame
    # outputs nothing between: a panel of "0 points" there would misstate it)
    every = np.ones(seq.n_frames, bool)
    for c in clouds:
        ev = c.evaluated
        if ev is not None and len(ev) == seq.n_frames:
            every &= ev.astype(bool)
    cand = np.flatnonzero(every) if every.any() else np.arange(seq.n_frames)
    i = int(cand[np.argmin(np.abs(cand - seq.n_frames // 2))])
    lidar = np.asarray(seq.lidar[i])
    cols = min(len(mine), 4)
    rows = int(np.ceil(len(mine) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 3.6 * rows), squeeze=False)
    for ax, r, c in zip(axes.ravel(), mine, clouds):
        pts = c.frame(i)
        ax.scatter(lidar[:, 0], lidar[:, 1], s=1, c="0.6", label="lidar")
        ax.scatter(pts[:, 0], pts[:, 1], s=5, c="tab:red", label=r.frontend)
        ax.plot(0, 0, "k^")
        ax.set_title(f"{r.frontend} ({len(pts)} points)", fontsize=9)
        ax.set_xlim(-10, 10)
        ax.set_ylim(-10, 10)
        ax.set_aspect("equal")
    for ax in axes.ravel()[len(mine):]:
        ax.axis("off")
    fig.suptitle(f"{seq_name}, frame {i}: clouds in the base frame (m) over the lidar scan", fontsize=10)
    from bench.palette import save_figure

    save_figure(fig, out / "pointclouds", dpi=110)
    plt.close(fig)
    return f"![point clouds](pointclouds.png) (`{seq_name}`, frame {i})"


def _families(cfg: MatrixConfig) -> dict[str, list[str]]:
    """Datasets that are one source with several seeded odometry drifts: source path -> dataset names."""
    fam: dict[str, list[str]] = {}
    for d in cfg.datasets:
        if d.odometry_drift is not None and d.path:
            fam.setdefault(d.path, []).append(d.name)
    return {k: v for k, v in fam.items() if len(v) > 1}


def slam_robustness(records: list[CellRecord], cfg: MatrixConfig, out: Path) -> list[str]:
    """Per source log and drift strength: SLAM's ATE (mean over the drift seeds and the worst seed),
    aligned ATE, relative-relations error (1 m) and closures, beside the drifted odometry's ATE."""
    by_name = {d.name: d for d in cfg.datasets}
    rows = []
    for path, names in _families(cfg).items():
        for n in names:
            d = by_name[n].odometry_drift
            for r in records:
                if r.dataset != n or not r.ok or r.backend == POINTCLOUD:
                    continue
                spec = _spec(r)
                if not spec.trajectory or (spec.localizer and r.protocol != "tracking"):
                    continue
                rows.append({"log": Path(path).name.split(".")[0], "drift": f"{d.scale_error:.0%} / {d.yaw_drift_rad_per_m:g} rad/m",
                             "seed": d.seed, "backend": r.backend, **{k: r.metrics.get(k, float("nan")) for k in (
                                 "ate_tr_mean", "ate_aligned_mean", "rre_tr_mean", "rre_tr_std", "rre_rot_mean_deg",
                                 "rre_rot_std_deg", "loop_closures", "slam_wall_s")}})
    if not rows:
        return []
    df = pd.DataFrame(rows)
    atomic_write_text(out / "slam_robustness.csv", df.to_csv(index=False))
    g = df.groupby(["log", "drift", "backend"], sort=False)
    t = g.agg(seeds=("seed", "nunique"), ate_mean=("ate_tr_mean", "mean"), ate_worst=("ate_tr_mean", "max"),
              aligned_mean=("ate_aligned_mean", "mean"), aligned_worst=("ate_aligned_mean", "max"),
              rre_tr=("rre_tr_mean", "mean"), rre_rot=("rre_rot_mean_deg", "mean"), rre_tr_std=("rre_tr_std", "mean"),
              rre_rot_std=("rre_rot_std_deg", "mean"), closures=("loop_closures", "mean"),
              wall_s=("slam_wall_s", "mean")).reset_index()
    atomic_write_text(out / "slam_robustness_summary.csv", t.to_csv(index=False))
    lines = ["| log | drift (scale / heading) | back end | seeds | ATE m mean / worst | aligned ATE m mean / worst | "
             "RRE 1 m trans m / rot deg | loop closures | wall s |", "|---|---|---|---|---|---|---|---|---|"]
    for _, r in t.iterrows():
        lines.append(f"| {r.log} | {r.drift} | {r.backend} | {r.seeds} | {fmt_number(r.ate_mean, 3)} / {fmt_number(r.ate_worst, 3)} | "
                     f"{fmt_number(r.aligned_mean, 3)} / {fmt_number(r.aligned_worst, 3)} | {fmt_number(r.rre_tr, 3)} / "
                     f"{fmt_number(r.rre_rot, 2)} | {fmt_number(r.closures, 0)} | {fmt_number(r.wall_s, 1)} |")
    rel = relations_table(t, load_published())
    atomic_write_text(out / "slam_relations.csv", rel.to_csv(index=False))
    lines += ["", "**Beside the published values** ([`slam_relations.csv`](slam_relations.csv); "
              "`bench/published/slam_relations.yaml`): Kuemmerle et al.'s (2009) relative-relations error of Graph "
              "Mapping and Cartographer's, both as Hess et al. (ICRA 2016, Table II) list them, mean +/- std over "
              "their manually verified relations; ours: mean over the drift seeds of each run's mean +/- std over "
              "the 1 m relations from the corrected poses (another set of relations: comparable in scale, not "
              "relation by relation).", ""] + relations_lines(rel)
    return lines


def stride_notes(pcr: list[PointCloudRecord], cfg: MatrixConfig) -> list[str]:
    """One line per front end that skips frames by design (``evaluated`` false there, e.g. RadarHD's
    ``infer_every``): the frames it is scored on, of how many, and the parameters that set it."""
    scored: dict[str, list[int]] = {}
    for r in pcr:
        if r.frames.evaluated is None:
            continue
        m = r.frames.mask()
        tot = scored.setdefault(r.label, [0, 0])
        tot[0] += int(m.sum())
        tot[1] += len(m)
    lines = []
    for label, (n, total) in scored.items():
        if n == total:
            continue
        entry = next((f for f in cfg.frontends if label == (f.label or f.name)
                      or label.startswith(f"{f.label or f.name}[")), None)
        given = f" (`{', '.join(f'{k}: {v}' for k, v in entry.params.items())}`)" if entry and entry.params else ""
        lines.append(f"- `{label}`{given} is scored on {n:,} of {total:,} frames ({100 * n / max(total, 1):.1f} %): it "
                     "outputs nothing on the others by design, and its back ends get no cloud there.")
    return lines


def _table_body(md_file: Path) -> list[str]:
    """Our rows and the paper's rows of a table file, headings demoted for the report."""
    md = md_file.read_text().splitlines()
    body = md[md.index("## Ours") + 2:md.index("## Ordering checks")]
    return [("#### " + x[3:]) if x.startswith("## ") else x for x in body
            if not x.startswith(GROUP_LIST_PREFIX)]  # the dataset's section lists its groups once above


def _rel(p: Path | str) -> str:
    """A path as a committed report shows it: relative to the project (``shared/fixtures/...`` for the
    fixtures), never one machine's absolute path."""
    from bench.run.config import PROJECT_ROOT, fixtures_dir

    q = Path(p).resolve()
    for base, prefix in ((fixtures_dir(), "shared/fixtures"), (PROJECT_ROOT, ""), (Path.cwd().resolve(), "")):
        try:
            rel = q.relative_to(base)
        except ValueError:
            continue
        return f"{prefix}/{rel}" if prefix else str(rel)
    return str(p)


def training_notes(artifact_paths: dict[str, list[Path]], read: Any = None) -> list[str]:
    """Where each model front end's weights come from (``artifact_paths``: per front-end label,
    the files it loads): training environments and budget. ``read(path, name)``: the text of the
    file ``name`` beside ``path`` or None (default: read it there)."""
    read = read or read_beside
    notes = []
    for label, paths in artifact_paths.items():
        for p in paths:
            tc, sj = read(p, "train_config.yaml"), read(p, "summary.json")
            info = yaml.safe_load(tc) if tc is not None else {}
            summ = json.loads(sj) if sj is not None else info.get("summary", {})
            if not info and not summ:
                notes.append(f"- `{label}`: `{_rel(p)}`: no training record beside it (the authors' checkpoints were "
                             "trained by the authors on their real dataset, not on this simulator).")
                continue
            envs = info.get("train_environments") or sorted({t.split("_t")[0] for t in summ.get("train_trials", [])})
            epochs = summ.get("epochs_run", summ.get("epochs"))
            if summ.get("partial_last_epoch"):
                epochs = f"{epochs} (the last one partial)"
            plateau = summ.get("budget_note") or ("best epoch = last epoch: validation loss still falling"
                                                  if summ.get("best_epoch") == epochs else "stopped after the best epoch")
            cmd = info.get("command") or summ.get("command") or "not recorded"
            notes.append(f"- `{label}`: `{_rel(p)}`; trained on {', '.join(envs) or '?'}; {epochs} epochs, "
                         f"{summ.get('wall_s', float('nan')):.0f} s wall, "
                         f"{summ.get('train_graphs', summ.get('train_samples', '?'))} training samples; {plateau}. "
                         f"Command: `{cmd}`.")
    return notes


def latency_table(cfg: MatrixConfig, run_dir: Path) -> list[str]:
    """Table I from the rows the run measured (``latency.json``; cached per machine by the run)."""
    from bench.report.table1 import report

    rows = json.loads((run_dir / "latency.json").read_text())["rows"]
    text = report(rows, f"ragnnarok bench {cfg.name} (latency stage)")
    atomic_write_text(run_dir / "table1.md", text + "\n")
    atomic_write_text(run_dir / "table1.csv", pd.DataFrame(rows, columns=["model", "threads", "median_ms", "p90_ms"]
                                                        ).to_csv(index=False))  # the columns of latency.json's rows
    tex = ["\\begin{tabular}{lrrr}", "\\hline", "Model & Threads & Median ms & p90 ms \\\\", "\\hline"]
    tex += [f"{r['model'].replace('_', chr(92) + '_')} & {r['threads']} & {r['median_ms']:.3f} & {r['p90_ms']:.3f} \\\\"
            for r in rows]
    tex += ["\\hline", "\\end{tabular}"]
    atomic_write_text(run_dir / "table1.tex", "\n".join(tex) + "\n")
    return text.splitlines()[2:]


def compute_time(records: list[CellRecord], out: Path | None = None) -> list[str]:
    """Where a fresh run of this matrix spends its time: one-core seconds per front end (each
    front-end artifact counted once, as long as it took when it was computed) and per back end
    and protocol (every cell's own time), as recorded when each cell was computed, so it holds
    for cached cells too. Simulation, reference maps and Table I are not cells and not included."""
    ok = [r for r in records if r.ok]
    if not ok:
        return []
    fe: dict[str, dict[str, float]] = {}
    for r in ok:
        if r.frontend_key and r.frontend_wall_s is not None:
            d = fe.setdefault(r.frontend, {})
            d[r.frontend_key] = max(d.get(r.frontend_key, 0.0), r.frontend_wall_s)
    rows = [("front end", k, len(v), sum(v.values())) for k, v in fe.items()]
    be: dict[str, list[float]] = {}
    for r in ok:
        name = "point-cloud scoring" if r.backend == POINTCLOUD else (
            r.backend if r.protocol == "tracking" else f"{r.backend} / {r.protocol}")
        be.setdefault(name, []).append(r.wall_s)
    rows += [("back end", k, len(v), sum(v)) for k, v in be.items()]
    rows.sort(key=lambda x: -x[3])
    total = sum(x[3] for x in rows)
    df = pd.DataFrame(rows, columns=["stage", "component", "runs", "core_s"])
    if out is not None:
        atomic_write_text(out / "compute_time.csv", df.to_csv(index=False))
    lines = [f"One-core time a fresh cache would spend on the cells ({total / 60:.1f} core-minutes in all; on "
             f"two cores at best {total / 120:.1f} minutes, plus simulation and reference maps), as measured when "
             "each cell was computed ([`compute_time.csv`](compute_time.csv)):", "",
             "| stage | component | runs | core-minutes | share |", "|---|---|---|---|---|"]
    lines += [f"| {a} | {b} | {n} | {t / 60:.1f} | {t / total:.0%} |" for a, b, n, t in rows if t >= 0.005 * total]
    rest = [x for x in rows if x[3] < 0.005 * total]
    if rest:
        lines.append(f"| (other) | {len(rest)} components | {sum(x[2] for x in rest)} | "
                     f"{sum(x[3] for x in rest) / 60:.1f} | {sum(x[3] for x in rest) / total:.0%} |")
    return lines


def reference_map_lines(envs: list[str], maps_dir: str, out_csv: Path | None = None, source: str = "slam") -> list[str]:
    """The quality of each reference map the dataset localizes in: the mapping run's errors and the
    map against the map of the same scans at the true poses, flagged below the stated quality; with
    several maps, their distribution."""
    import json

    from bench.reference_map import COVERAGE_M, MAX_CELL_RATIO, MAX_MAP_HEADING_DEG, MIN_COVERAGE, MIN_MAP_F1, map_quality

    rows = []
    for env in envs:
        side = Path(maps_dir) / f"{env}.json"
        if not side.exists():
            continue
        info = json.loads(side.read_text())
        q = info.get("quality") or {}
        rows.append({"environment": env, "ate": info.get("slam_ate_mean_m", float("nan")),
                     "heading": info.get("slam_heading_mean_deg", float("nan")),
                     "f1": q.get("f1_vs_true_poses", float("nan")), "chamfer": q.get("chamfer_vs_true_poses_m", float("nan")),
                     "ratio": q.get("occupied_cells", np.nan) / max(q.get("occupied_cells_true_poses", 0), 1) if q else np.nan,
                     "coverage": info.get("coverage_share", np.nan), "route": info.get("route", "random"),
                     "flag": "; ".join(map_quality(info)) or ("ok" if q else "not scored (built before map scoring)")})
    if not rows:
        return []
    df = pd.DataFrame(rows)
    if out_csv is not None:
        atomic_write_text(out_csv, df.rename(columns={"ate": "mapping_ate_m", "heading": "heading_deg",
                                                      "chamfer": "chamfer_m", "ratio": "cell_ratio"}).to_csv(index=False))
    routes = ", ".join(sorted(set(df.route)))
    built = ("lidar SLAM on each environment's mapping trial" if source == "slam" else
             "each environment's mapping trial's scans at the true poses, a control")
    out = [f"Reference maps ({built}, {routes} route; quality against the map of "
           f"the same scans at the true poses; coverage: the share of the plan within {COVERAGE_M:g} m of the mapping run; "
           f"flagged below F1 {MIN_MAP_F1}, above {MAX_CELL_RATIO}x the occupied cells, "
           f"{MAX_MAP_HEADING_DEG} deg mean heading error or below {MIN_COVERAGE:.0%} coverage):", ""]
    if len(df) > 6:
        f = df[np.isfinite(df.f1)]
        flagged = df[~df.flag.isin(["ok"])]
        out += [f"- {len(df)} maps: F1 median {f.f1.median():.2f} (range {f.f1.min():.2f}-{f.f1.max():.2f}), occupied "
                f"cells median {f.ratio.median():.2f}x the true-pose map (max {f.ratio.max():.2f}x), heading error median "
                f"{df.heading.median():.2f} deg (max {df.heading.max():.2f})"
                + (f", coverage median {df.coverage.median():.0%} (min {df.coverage.min():.0%})"
                   if df.coverage.notna().any() else "") + f"; {len(flagged)} flagged"
                + (": " + ", ".join(f"{r.environment} ({r.flag})" for r in flagged.itertuples()) if len(flagged) else "")
                + ".", ""]
        return out
    out += ["| environment | mapping ATE m | heading error deg | F1 vs true-pose map | Chamfer m | occupied cells ratio | "
            "coverage | quality |", "|---|---|---|---|---|---|---|---|"]
    for r in df.itertuples():
        cov = f"{r.coverage:.0%}" if np.isfinite(r.coverage) else "-"
        out.append(f"| {r.environment} | {fmt_number(r.ate, 3)} | {fmt_number(r.heading, 2)} | {fmt_number(r.f1, 2)} | "
                   f"{fmt_number(r.chamfer, 3)} | {fmt_number(r.ratio, 2)} | {cov} | {r.flag} |")
    return out + [""]


@dataclasses.dataclass
class _Verdicts:
    """What the dataset sections concluded, for the run's summary and its "before citing" section."""

    differences: list[str] = dataclasses.field(default_factory=list)  # where the paper's ordering does NOT hold
    agreements: list[str] = dataclasses.field(default_factory=list)
    not_judged: list[str] = dataclasses.field(default_factory=list)  # lines about a baseline below its strength


@dataclasses.dataclass(frozen=True)
class _Context:
    """What every dataset section reads."""

    run_dir: Path
    cfg: MatrixConfig
    records: list[Any]
    by_name: dict[str, SequenceRef]
    inputs: Any  # bench.run.report_inputs: RecordingInputs in a run, FolderInputs in a rebuild
    artifact_paths: dict[str, list[Path]]


def write_report(run_dir: Path, cfg: MatrixConfig, records: list[dict[str, Any]], refs: list[SequenceRef],
                 cache: Cache | FolderInputs, summary: Any, artifact_paths: dict[str, list[Path]],
                 progress: bool = True) -> Path:
    """``report.md``: a summary of the paper's claims, then each section the results contain.

    ``cache``: the run's cache, whose arrays (with the sequences, reference maps and training records
    the report reads) are copied into ``run_dir/inputs/`` as they are read; or a finished run's
    :class:`~bench.run.report_inputs.FolderInputs`, to write its report again from its folder alone."""
    run_dir = Path(run_dir)
    _reference_map.cache_clear()  # maps may have been rebuilt since the last report in this process
    inputs = cache if isinstance(cache, FolderInputs) else RecordingInputs(
        run_dir, cache, cfg.maps_dir, [r.environment for r in refs if r.map_mode != "ground_truth"])
    lines = _preamble(cfg, json.loads((run_dir / "environment.json").read_text()), summary)
    summary_at = len(lines)  # the summary goes here once the sections below have drawn their verdicts
    lines += _status_lines(records, summary) + _real_log_lines(records, cfg, run_dir)
    ctx = _Context(run_dir, cfg, records, {r.name: r for r in refs}, inputs, artifact_paths)
    verdicts = _Verdicts()
    datasets = _report_datasets(cfg, records)
    for ds in tqdm(datasets, desc="report", disable=not progress or not sys.stderr.isatty()):
        lines += _dataset_lines(ds, [r for r in refs if r.dataset == ds.name], ctx, verdicts)
    if cfg.latency.enabled:
        lines += ["## Inference time (Table I): [`md`](table1.md), [`csv`](table1.csv), [`tex`](table1.tex)", ""]
        lines += latency_table(cfg, run_dir) + [""]
    ct = compute_time([r for r in records if isinstance(r, CellRecord)], run_dir)
    if ct:
        lines += ["## Compute time", ""] + ct + [""]
    lines += _citing_lines(cfg, artifact_paths, verdicts, inputs)
    inputs.close()
    lines[summary_at:summary_at] = summary_lines(run_dir, [d.name for d in datasets], cfg.control)
    atomic_write_text(run_dir / "report.md", "\n".join(lines) + "\n")
    return run_dir / "report.md"


def _preamble(cfg: MatrixConfig, env: dict[str, Any], summary: Any) -> list[str]:
    return [f"# Benchmark report: `{cfg.name}`", "", cfg.description, "",
            f"Config: [`config.yaml`](config.yaml) (expanded, every default filled in). Versions and machine: "
            f"[`environment.json`](environment.json); git commit `{env['git'].get('commit')}`"
            f"{' (with uncommitted changes)' if env['git'].get('dirty') else ''}. Per-cell results: "
            "[`cells.csv`](cells.csv) / `cells.parquet` (one row per cell), [`metrics.csv`](metrics.csv) / "
            "`metrics.parquet` (tidy: one row per cell and metric), `cells/*.json`.", "",
            f"Cells: {summary.cells} ({summary.computed} computed in this run, {summary.cached} from the cache, "
            f"{summary.failed} failed).", ""]


def _status_lines(records: list[Any], summary: Any) -> list[str]:
    """Failed, not applicable and skipped cells, each with its reason."""
    lines: list[str] = []
    for title, rows in (("Failed cells", [r for r in records if r.status == "failed"]),
                        ("Not applicable", [r for r in records if r.status == "not_applicable"])):
        if rows:
            lines += [f"## {title}", ""] + [f"- `{r.cell_id}`: {r.error}" for r in rows] + [""]
    if summary.skipped:
        lines += ["## Skipped", ""] + [f"- {s}" for s in summary.skipped] + [""]
    return lines


def _real_log_lines(records: list[Any], cfg: MatrixConfig, run_dir: Path) -> list[str]:
    """The SLAM robustness section over drift seeds (real logs): every trajectory back end's rows."""
    rob = slam_robustness(records, cfg, run_dir)
    if not rob:
        return []
    lines = ["## Pose-graph SLAM on the real logs: every drift seed and strength", "",
             "ATE against the logs' corrected poses without alignment (start at the first corrected pose), "
             "after a rigid alignment, and the relative-relations error of Kuemmerle et al. (2009): relations "
             "between poses 1 m apart along the path, taken from the corrected poses. Per log, the first "
             "dataset has its own section below; the others are summarised here "
             "([`slam_robustness.csv`](slam_robustness.csv)).", ""] + rob + [""]
    return lines


def _report_datasets(cfg: MatrixConfig, records: list[Any]) -> list[Any]:
    """The datasets with a section of their own (a family's followers are summarised with its first)."""
    followers = {n for names in _families(cfg).values() for n in names[1:]}
    return [d for d in cfg.datasets if any(r.dataset == d.name for r in records) and d.name not in followers]


def _dataset_lines(ds: Any, mine: list[SequenceRef], ctx: _Context, verdicts: _Verdicts) -> list[str]:
    """One dataset's section: Table II, Table III, registered metrics, re-acquisition, generalisation,
    maps; its ordering checks go to ``verdicts``."""
    recs = [r for r in ctx.records if r.dataset == ds.name]
    out = ctx.run_dir / ds.name
    out.mkdir(parents=True, exist_ok=True)
    groups: dict[str, set[str]] = {}
    for r in mine:
        groups.setdefault(r.group, set()).add(r.environment)
    lines = [f"## Dataset `{ds.name}` ({ds.kind}{': ' + ds.preset if ds.preset else ''}"
             f"{': ' + _rel(ds.path) if ds.path else ''})", "",
             "Evaluated groups: " + "; ".join(f"**{g}** = {', '.join(sorted(e))} ({sum(r.group == g for r in mine)} "
                                              "sequences)" for g, e in groups.items()) + ".", ""]
    flagged: dict[str, str] = {}
    if ds.map == "reference":
        from bench.analysis.generalisation import flagged_maps, map_flags

        lines += reference_map_lines(sorted({r.environment for r in mine}), ctx.inputs.maps_dir, out / "reference_maps.csv",
                                     ctx.cfg.map_source)
        flagged = flagged_maps(map_flags(out))
    simulated_radar = bool(mine) and all(r.simulated for r in mine)  # the paper's rows are comparable only there
    t2_lines, t2, per_seq, weak = _table2_part(ds, recs, out, ctx, simulated_radar)
    t3_lines, trs, t3 = _table3_part(ds, recs, out, ctx, simulated_radar)
    lines += (t2_lines + t3_lines + evo_lines(recs, ctx.cfg, out) + cpu_sensitivity_lines(recs)
              + radar_inertial_lines(recs, out) + registered_section(recs, out, ds.name, ctx.inputs, ctx.cfg.figures))
    win = window_table(recs, ctx.inputs)
    # the trial-level verdicts of localization leave out the trials in flagged reference maps (the
    # tables keep them); Table II's clouds do not use the map
    trs_v = [r for r in trs if r.environment not in flagged]
    win_v = win[~win.environment.isin(set(flagged))] if flagged and not win.empty else win
    if flagged and (len(trs_v) < len(trs) or len(win_v) < len(win)):
        n_seq = len({r.name for r in mine if r.environment in flagged})
        lines += [f"**Localization verdicts below leave out the {n_seq} sequence(s) in reference maps flagged below "
                  f"the stated quality** ({', '.join(sorted(flagged))}); the tables include them.", ""]
    lines += _reacquisition_part(ds, win, trs, out, ctx, weak, win_v)
    lines += _generalisation_part(ds, mine, per_seq, trs, win, out, ctx)
    ml = _maps_section(recs, ctx.by_name, ctx.cfg, ctx.inputs, out, ctx.cfg.figures)
    if ml:
        lines += ["### Maps from front-end clouds vs the reference map (Figure 7)", "",
                  "`slam[...]`: GTSAM pose graph on the front end's own clouds and the odometry (no map given), "
                  "map at the SLAM poses; `mapping`: map at the ground-truth poses. Occupied cells matched "
                  "within 0.2 m; Chamfer = mean of both one-way means between occupied cell centres.", ""]
        lines += [x.replace("(maps.png)", f"({ds.name}/maps.png)").replace("`maps/`", f"`{ds.name}/maps/`")
                  for x in ml] + [""]
    t3_v = t3 if len(trs_v) == len(trs) or t3 is None else (aggregate_trajectories(trs_v) if trs_v else None)
    _collect_verdicts(ds.name, t2, per_seq, t3_v, trs_v, win_v, weak, out, ctx, verdicts)
    return lines


def cpu_sensitivity_lines(recs: list[Any]) -> list[str]:
    """A note under the tables where rows of the CPU-sensitive front ends appear
    (:data:`bench.analysis.compare.CPU_SENSITIVE_FRONTENDS`)."""
    from bench.analysis.compare import CPU_SENSITIVE_FRONTENDS, SENSITIVE_SPREAD_SHARE

    names = sorted({r.frontend for r in recs if r.frontend.split("[")[0] in CPU_SENSITIVE_FRONTENDS})
    if not names:
        return []
    return [f"CPU-sensitive rows: {', '.join(names)}. Their networks' thresholded outputs flip with the CPU's "
            f"vector kernels, so on another CPU kind their values may differ by up to {SENSITIVE_SPREAD_SHARE:g}x "
            "the spread over sequences; the verdicts are what reproduce "
            "(docs/decisions/0022-reproduction-across-machines.md).", ""]


def evo_lines(recs: list[Any], cfg: Any, out: Path) -> list[str]:
    """External trajectories as evo scores them (``evo_ape_*``, ``evo_rpe_*``), one row per cell,
    with each back end's association, alignment and plane in the header (``<dataset>/evo.csv``)."""
    rows = [r for r in recs if isinstance(r, CellRecord) and r.ok and "evo_ape_rmse_m" in r.metrics]
    if not rows:
        return []
    from bench.run.config import resolve

    how = {}
    for be in resolve(cfg)[1]:
        c = be.config
        if hasattr(c, "max_diff_s") and hasattr(c, "plane"):
            how[be.label] = f"nearest stamp within {c.max_diff_s:g} s, align {c.align}, {c.plane}"
    cols = ["evo_pairs", "evo_ape_rmse_m", "evo_ape_mean_m", "evo_ape_median_m", "evo_ape_max_m",
            "evo_rpe_rmse_m", "evo_rpe_mean_m", "evo_scale"]
    df = pd.DataFrame([{"frontend": r.frontend, "backend": r.backend, "sequence": r.sequence,
                        "scored_as": how.get(r.backend, ""), **{c: r.metrics.get(c, float("nan")) for c in cols}}
                       for r in rows])
    atomic_write_text(out / "evo.csv", df.to_csv(index=False))
    lines = ["### As evo scores it: [`csv`](" + out.name + "/evo.csv)", "",
             "evo's own association, alignment, APE and RPE (translation part, m; RPE between consecutive "
             "associated poses), called through evo's Python API: the numbers `evo_ape` / `evo_rpe` print "
             "with the same flags (docs/extending.md).", "",
             "| estimate | back end | sequence | scored as | pairs | APE RMSE | APE mean | APE median | APE max "
             "| RPE RMSE | RPE mean | scale |", "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in df.itertuples():
        lines.append(f"| {r.frontend} | {r.backend} | {r.sequence} | {r.scored_as} | {int(r.evo_pairs)} | "
                     f"{r.evo_ape_rmse_m:.6f} | {r.evo_ape_mean_m:.6f} | {r.evo_ape_median_m:.6f} | {r.evo_ape_max_m:.6f} | "
                     f"{r.evo_rpe_rmse_m:.6f} | {r.evo_rpe_mean_m:.6f} | {r.evo_scale:.4f} |")
    return lines + [""]


def radar_inertial_lines(recs: list[Any], out: Path) -> list[str]:
    """Radar-inertial odometry against the truth, where a dataset has both: per back end and group,
    the Doppler ego-speed error (mean, 90th percentile, share of frames with a fit) and the mean ATE,
    beside wheel dead reckoning's (``<dataset>/radar_inertial.csv``)."""
    rows = [{"backend": r.backend, "group": r.group, "sequence": r.sequence, **r.metrics} for r in recs
            if isinstance(r, CellRecord) and r.ok and r.frontend == ODOMETRY
            and ("doppler_speed_error_mps_mean" in r.metrics or r.backend_kind == "dead_reckoning")]
    if not any("doppler_speed_error_mps_mean" in r for r in rows):
        return []
    cols = ["doppler_speed_error_mps_mean", "doppler_speed_error_mps_p90", "doppler_fitted_share", "ate_tr_mean"]
    df = pd.DataFrame(rows).reindex(columns=["backend", "group", "sequence", *cols])
    t = df.groupby(["backend", "group"], sort=False).agg(sequences=("sequence", "nunique"),
                                                        **{c: (c, "mean") for c in cols}).reset_index()
    atomic_write_text(out / "radar_inertial.csv", t.to_csv(index=False))
    lines = [f"### Radar-inertial odometry against the truth: [`csv`]({out.name}/radar_inertial.csv)", "",
             "The Doppler ego-speed (fitted to each scan's static detections) against the true forward speed, "
             "and the trajectory's mean ATE, beside wheel dead reckoning; means over each group's sequences.", "",
             "| back end | group | sequences | speed error mean m/s | speed error p90 m/s | frames with a fit | "
             "ATE mean m |", "|---|---|---|---|---|---|---|"]
    for r in t.itertuples():
        lines.append(f"| {r.backend} | {r.group} | {r.sequences} | {fmt_number(r.doppler_speed_error_mps_mean, 4)} | "
                     f"{fmt_number(r.doppler_speed_error_mps_p90, 4)} | {fmt_number(r.doppler_fitted_share, 3)} | "
                     f"{fmt_number(r.ate_tr_mean, 3)} |")
    return lines + [""]


def _labels(cfg: MatrixConfig) -> list[str]:
    return [f.label or f.name for f in cfg.frontends] + ["odometry"]


def _table2_part(ds: Any, recs: list[Any], out: Path, ctx: _Context, simulated_radar: bool):
    """Table II and the point-cloud figure: ``(lines, table, per-sequence table, weak baselines)``."""
    pcr = pointcloud_records(recs, ctx.inputs)
    # a table with nothing to compare (the lidar scored against itself) is left out
    if not (pcr and any(r.frames.n_points.size for r in pcr) and {r.label for r in pcr} != {"lidar"}):
        return [], None, None, {}
    t2, per_seq = aggregate_pointclouds(pcr)
    write_table2(t2, per_seq, out, {"dataset": ds.name, "command": f"ragnnarok bench {ctx.cfg.name}",
                                    "train_environments": "see 'Models' below"}, paper_rows=simulated_radar)
    lines = [f"### Point-cloud quality (Table II): [`md`]({ds.name}/table2.md), [`csv`]({ds.name}/table2.csv), "
             f"[`tex`]({ds.name}/table2.tex)", ""] + _table_body(out / "table2.md")
    weak = strength_labels(t2, ctx.artifact_paths, ctx.inputs.training_record) if simulated_radar else {}  # bench/analysis/baseline_strength.py
    for label, why in weak.items():
        lines += [f"**{label} is not at its published strength** ({why}): its rows stand, and no ordering "
                  "verdict is drawn from it (every line comparing with it says so).", ""]
    strided = stride_notes(pcr, ctx.cfg)
    if strided:
        lines += ["Front ends run on a stride:", ""] + strided + [""]
    fig = _pointcloud_figure(recs, ctx.by_name, ctx.inputs, out) if ctx.cfg.figures else None
    if fig:
        lines += [fig.replace("(pointclouds.png)", f"({ds.name}/pointclouds.png)"), ""]
    return lines, t2, per_seq, weak


def _table3_part(ds: Any, recs: list[Any], out: Path, ctx: _Context, simulated_radar: bool):
    """Table III, its figures and the TUM trajectories: ``(lines, records, table)``."""
    trs = trajectory_records(recs, ctx.inputs)
    if not trs:
        return [], trs, None
    t3 = aggregate_trajectories(trs)
    gt_of, t_of = {}, {}
    for name in {r.sequence for r in trs}:
        s = ctx.inputs.sequence(ctx.by_name[name])
        gt_of[name], t_of[name] = np.asarray(s.pose_gt), np.asarray(s.t)
    map_of = {}
    if any(ctx.by_name[n].map_mode == "ground_truth" for n in gt_of):
        first = sorted({(r.group != "unseen", r.sequence) for r in trs})[0][1]
        map_of = {first: _reference_map(ctx.by_name[first], ctx.inputs)}
    write_table3(t3, trs, out, {"dataset": ds.name, "command": f"ragnnarok bench {ctx.cfg.name}",
                                   "maps_shown": portable(ctx.cfg.maps_dir, ctx.cfg.base_dir)}, ctx.inputs.maps_dir,
                 gt_of, map_of, ctx.cfg.figures, paper_rows=simulated_radar, labels=_labels(ctx.cfg))
    write_trajectories(trs, t_of, gt_of, out)
    lines = [f"### Trajectory errors (Table III): [`md`]({ds.name}/table3.md), [`csv`]({ds.name}/table3.csv), "
             f"[`tex`]({ds.name}/table3.tex); TUM trajectories for evo: `{ds.name}/trajectories/`", ""]
    lines += _table_body(out / "table3.md")
    if ctx.cfg.figures:
        lines += [f"![ATE per frame: each front end's ECDF]({ds.name}/ate_histogram.png) ([svg]({ds.name}/ate_histogram.svg))", "",
                  f"![trajectories]({ds.name}/trajectories.png) ([svg]({ds.name}/trajectories.svg))", ""]
    return lines, trs, t3


def _reacquisition_part(ds: Any, win: pd.DataFrame, trs: list[Any], out: Path, ctx: _Context,
                        weak: dict[str, str], verdict_win: pd.DataFrame | None = None) -> list[str]:
    """The kidnapped and perturbed-start restarts: tables, trial-level tests, basin and per-trial figures."""
    if win.empty:
        return []
    from bench.analysis.table3 import per_sequence

    rl = write_relocalization(win, out, _labels(ctx.cfg), ctx.cfg.figures,
                              per_sequence([r for r in trs if r.localizer]) if trs else None, weak, verdict_win)
    lines = [f"### Re-acquisition from wrong starts (Table III, discriminating protocol): "
             f"[`md`]({ds.name}/relocalization.md), [`csv`]({ds.name}/relocalization.csv), "
             f"[`tex`]({ds.name}/relocalization.tex); one row per restart: `{ds.name}/windows.csv.gz`", ""] + rl + [""]
    if ctx.cfg.figures:
        lines += [f"![convergence basin]({ds.name}/basin.png) ([svg]({ds.name}/basin.svg))", "",
                  f"![per-trial distributions]({ds.name}/per_trial.png) ([svg]({ds.name}/per_trial.svg))", ""]
    return lines


def _generalisation_part(ds: Any, mine: list[SequenceRef], per_seq, trs: list[Any], win: pd.DataFrame, out: Path,
                         ctx: _Context) -> list[str]:
    """The paper's claims tested with the environment as the unit (datasets of three or more)."""
    env_of = {r.name: r.environment for r in mine}
    if len(set(env_of.values())) < 3:
        return []
    from bench.analysis.generalisation import claims_with_maps, control_csv, map_flags, write_generalisation
    from bench.analysis.table3 import per_sequence

    tps = per_sequence([r for r in trs if r.localizer and "/" not in r.backend]) if trs else None
    gl = write_generalisation(claims_with_maps(env_of, map_flags(out), per_seq, tps, win if not win.empty else None),
                              out, ds.name, ctx.cfg.figures, control=ctx.cfg.control,
                              control_at=control_csv(out.parent.parent, ctx.cfg.control, ds.name))
    if not gl:
        return []
    return ["### Generalisation across environments (the environment as the unit): "
            f"[`md`]({ds.name}/generalisation.md), [`csv`]({ds.name}/generalisation.csv)", ""] + gl + [""]


def _collect_verdicts(name: str, t2, per_seq, t3, trs: list[Any], win: pd.DataFrame, weak: dict[str, str], out: Path,
                      ctx: _Context, verdicts: _Verdicts) -> None:
    from bench.analysis.table3 import per_sequence

    checks = ((t2_checks(t2, per_seq) if t2 is not None else []) +
              (t3_checks(t3, per_sequence(trs)) if t3 is not None else []) + paired_checks(win))
    for c in checks:
        c, named = mark(c, weak)
        (verdicts.not_judged if named else verdicts.differences if "NOT" in c else verdicts.agreements).append(
            f"- `{name}`: {c}")


def _citing_lines(cfg: MatrixConfig, artifact_paths: dict[str, list[Path]], verdicts: _Verdicts, inputs: Any) -> list[str]:
    """"What to know before citing these numbers": models, splits, conventions, seeds, orderings."""
    seeds = [f"matrix seed {cfg.seed}"] + [f"dataset `{d.name}` simulated with seed {d.seed}" for d in cfg.datasets
                                           if d.preset] + [f"dataset `{d.name}` odometry drift seed {d.odometry_drift.seed}"
                                                           for d in cfg.datasets if d.odometry_drift]
    lines = ["## What to know before citing these numbers", "",
             "**Models** (which environments each was trained on, and its budget):", ""] + (training_notes(artifact_paths, inputs.training_record) or ["- none"])
    lines += ["", "**Tested on**: the groups listed per dataset above. Models never see test sequences in training; "
              "simulator presets split by environment as the paper does (train and validate on env2_basement; "
              "test on env1_office and env3_hall). Nothing was tuned on test sequences.", "",
              "**Metric conventions**:", "", f"- Point clouds: {PC_CONVENTIONS}", f"- Trajectories: {TRAJ_CONVENTIONS}",
              "", f"**Seeds**: {'; '.join(seeds)}; every front end's own seed is in `config.yaml`.", "",
              "**Where our ordering differs from the paper's** (no row is hidden):", ""] + (verdicts.differences or ["- none found"])
    lines += ["", "**Where it agrees**, and the seen-to-unseen gaps:", ""] + (verdicts.agreements or ["- none"])
    if verdicts.not_judged:
        lines += ["", "**Not judged**: comparisons with a baseline below its published strength (labelled above):",
                  ""] + verdicts.not_judged
    return lines + ["", "The paper's tables were measured on real data from the authors' robots; ours on the data "
                    "named above. Side-by-side paper rows are in each table's file."]
