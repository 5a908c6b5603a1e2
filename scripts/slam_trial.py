"""A paired trial of two SLAM settings on a real laser log over seeded odometry drifts.

    .venv/bin/python scripts/slam_trial.py --set optimiser.gnc_unknowns=loops_and_scans
        [--base optimiser.gnc_unknowns=loops] [--log intel] [--seeds 0-8]
        [--drifts 0.02,0.01 0.04,0.02 0.06,0.03 0.08,0.04]
        [--workers 2] [--csv results/slam_trials/NAME.csv] [--out results/slam_trials/NAME.md]

Each seed-drift pair is one draw of the drifted odometry (``ragnnarok.odometry.drifted_odometry``,
as the real matrix draws it); both settings run SLAM on it: the base (the defaults with ``--base``
applied; without it, the defaults of the checkout) and the trial (the defaults with ``--set``). The unit of replication is the draw: every figure is paired over draws, with an
exact sign test and a bootstrap CI of the mean difference (``ragnnarok.stats.paired_comparison``).
Measures: the mean ATE against the log's corrected poses (unaligned, as ``ragnnarok bench real``),
after an SE(2) alignment (the map's shape), and the relative-relations error (1 m relations). All
draws of one log share that log, so a verdict is about that log; the held-out logs are the check
that it carries over. One thread per run; ``--workers`` runs in parallel.
"""

from __future__ import annotations

import argparse
import csv
import functools
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

for _v in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import numpy as np  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
LOGS = ROOT.parent / "shared" / "fixtures" / "real_lidar"
MEASURES = ("ate_m", "ate_aligned_m", "rre_m")


@functools.lru_cache(maxsize=1)
def _read(log: str):
    """The log, read once per worker process (every job of a trial reads the same one)."""
    from ragnnarok.data import carmen

    return carmen.read(log)


def _run(job: tuple[str, int, float, float, str, dict]) -> dict:
    """One SLAM run: (log file, seed, drift scale, drift yaw rad/m, variant name, overrides)."""
    import time

    from localizers.backends.slam import PoseGraphSLAM, SLAMConfig
    from localizers.core.metrics import aligned_ate, relative_relations_error
    from ragnnarok.odometry import drifted_odometry

    log, seed, scale, yaw, variant, overrides = job
    seq = _read(log)
    odo = drifted_odometry(seq.odom_pose, np.random.default_rng(seed), scale, yaw)
    t = time.perf_counter()
    res = PoseGraphSLAM(SLAMConfig(**overrides)).run_clouds(seq, seq.lidar, seq.pose_gt[0], odom_pose=odo)
    wall = time.perf_counter() - t
    P = np.asarray(res.poses, float)
    return {"log": Path(log).name.split("-corrected")[0], "seed": seed, "drift_scale": scale, "drift_yaw": yaw,
            "variant": variant, "ate_m": float(np.hypot(*(P[:, :2] - seq.pose_gt[:, :2]).T).mean()),
            "ate_aligned_m": float(aligned_ate(P, seq.pose_gt).mean()),
            "rre_m": float(relative_relations_error(P, seq.pose_gt, 1.0)["rre_tr_mean"]),
            "wall_s": wall, "loop_closures": float(res.metrics["loop_closures"]),
            "scan_factors_rejected_by_gnc": float(res.diagnostics.get("scan_factors_rejected_by_gnc", 0))}


def _seeds(text: str) -> list[int]:
    lo, _, hi = text.partition("-")
    return list(range(int(lo), int(hi or lo) + 1))


def report(rows: list[dict], label: str, command: str, base_label: str = "defaults") -> str:
    """The paired comparison of the two variants in ``rows`` (markdown)."""
    from ragnnarok.stats import paired_comparison

    key = lambda r: (r["seed"], r["drift_scale"], r["drift_yaw"])  # noqa: E731
    base = {key(r): r for r in rows if r["variant"] == base_label}
    trial = {key(r): r for r in rows if r["variant"] == label}
    pairs = sorted(set(base) & set(trial))
    log = rows[0]["log"] if rows else "?"
    out = [f"# SLAM trial on {log}: `{label}` against `{base_label}`", "", f"Command: `{command}`", "",
           f"{len(pairs)} seed-drift draws of the odometry, each run with both settings (one thread each).", "",
           "| measure | base (mean) | trial (mean) | verdict |", "|---|---|---|---|"]
    for m in MEASURES + ("wall_s",):
        a = np.array([trial[p][m] for p in pairs])
        b = np.array([base[p][m] for p in pairs])
        c = paired_comparison(a, b, unit="draws")
        out.append(f"| {m} | {b.mean():.4f} | {a.mean():.4f} | {c.verdict('trial', 'base')} |")
    out += ["", "| drift (scale, rad/m) | " + " | ".join(f"{m} base / trial" for m in MEASURES) + " |",
            "|---" * (len(MEASURES) + 1) + "|"]
    for d in sorted({(p[1], p[2]) for p in pairs}):
        ps = [p for p in pairs if (p[1], p[2]) == d]
        cells = [f"{np.mean([base[p][m] for p in ps]):.4f} / {np.mean([trial[p][m] for p in ps]):.4f}" for m in MEASURES]
        out.append(f"| {d[0]:g}, {d[1]:g} | " + " | ".join(cells) + " |")
    rej = [trial[p]["scan_factors_rejected_by_gnc"] for p in pairs]
    if any(rej):
        out += ["", f"Scan factors the trial's GNC switched off: median {np.median(rej):.0f}, max {max(rej):.0f} per run."]
    return "\n".join(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--set", action="append", required=True, metavar="KEY=VALUE",
                    help="a SLAMConfig field of the trial, dotted (value read as YAML)")
    ap.add_argument("--base", action="append", default=[], metavar="KEY=VALUE",
                    help="a SLAMConfig field of the base (default: the checkout's defaults)")
    ap.add_argument("--log", default="intel")
    ap.add_argument("--seeds", default="0-8", help="a range, e.g. 0-8")
    ap.add_argument("--drifts", nargs="+", default=["0.02,0.01", "0.04,0.02", "0.06,0.03", "0.08,0.04"],
                    metavar="SCALE,YAW")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--logs-dir", type=Path, default=LOGS)
    ap.add_argument("--csv", type=Path, help="write every run's figures here (and resume from it)")
    ap.add_argument("--out", type=Path, help="write the report here")
    a = ap.parse_args()
    from settings import settings_from_pairs  # this folder's helper

    try:
        trial_ov, base_ov = settings_from_pairs(a.set), settings_from_pairs(a.base)
    except ValueError as e:
        sys.exit(f"error: --set/--base: {e}")
    label, base_label = ", ".join(a.set), ", ".join(a.base) or "defaults"
    if label == base_label:
        sys.exit("error: the trial and the base are the same settings")
    log = a.logs_dir / f"{a.log}-corrected.log.gz"
    if not log.exists():
        sys.exit(f"error: {log}: no such log")
    drifts = [tuple(float(x) for x in d.split(",")) for d in a.drifts]
    done: list[dict] = []
    if a.csv and a.csv.exists():  # resume: keep the runs already written
        with a.csv.open() as f:
            done = [{k: (v if k in ("log", "variant") else float(v)) for k, v in r.items()} for r in csv.DictReader(f)]
        for r in done:
            r["seed"] = int(r["seed"])
    have = {(r["seed"], r["drift_scale"], r["drift_yaw"], r["variant"]) for r in done}
    jobs = [(str(log), s, sc, yw, name, ov) for s in _seeds(a.seeds) for sc, yw in drifts
            for name, ov in ((base_label, base_ov), (label, trial_ov))
            if (s, sc, yw, name) not in have]
    rows = list(done)
    with ProcessPoolExecutor(a.workers) as ex:
        for i, r in enumerate(ex.map(_run, jobs), 1):
            rows.append(r)
            print(f"[{i}/{len(jobs)}] seed {r['seed']} drift {r['drift_scale']:g},{r['drift_yaw']:g} {r['variant']}: "
                  f"aligned ATE {r['ate_aligned_m']:.4f} m, RRE {r['rre_m']:.4f} m, {r['wall_s']:.1f} s", flush=True)
            if a.csv:
                a.csv.parent.mkdir(parents=True, exist_ok=True)
                tmp = a.csv.with_suffix(".tmp")
                with tmp.open("w", newline="") as f:
                    w = csv.DictWriter(f, fieldnames=list(rows[0]))
                    w.writeheader()
                    w.writerows(rows)
                tmp.replace(a.csv)
    command = ("scripts/slam_trial.py " + " ".join(f"--set {s}" for s in a.set)
               + "".join(f" --base {s}" for s in a.base) + f" --log {a.log} --seeds {a.seeds}")
    text = report(rows, label, command, base_label)
    print(text)
    if a.out:
        a.out.parent.mkdir(parents=True, exist_ok=True)
        a.out.write_text(text + "\n")


if __name__ == "__main__":
    main()
