"""Whether a faster inference engine may replace the torch fp32 reference (issue 29's criterion).

Reads a run of ``bench/engines.yaml`` (each baseline front end once per engine, on the validation
trial) and a reference run (the committed paper matrix). For every baseline, Table II metric and
EKF tracking metric, it puts the engine's difference from torch fp32 beside the trial-to-trial
standard deviation of the same metric over the reference run's evaluated trials. An engine is
adopted for a front end only where every difference is below that spread. The torch cells are also
checked against the reference run's own validation cell: the same computation, so equal.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

#: What the criterion looks at: Table II's point-cloud metrics and the tracking ATE / RTE.
POINTCLOUD_METRICS = ("avg_points", "chamfer_mean", "chamfer_p90", "hausdorff_mean", "hausdorff_p90")
TRACKING_METRICS = ("ate_tr_mean", "ate_hd_mean_deg", "rte_tr_mean")
_LABEL = re.compile(r"^(?P<fe>[a-z_]+)\[engine=(?P<engine>[a-z0-9_]+)\]$")


@dataclass
class EngineCheck:
    table: pd.DataFrame  # frontend, engine, backend, metric, reference (torch), value, diff, trial_sd, within
    torch_checked: int  # torch fp32 values also in the reference run (its validation cells)
    torch_equal: int  # of those, the ones equal to the reference run's (the same computation)
    verdict: dict[tuple[str, str], bool]  # (front end, engine) -> every difference within the spread
    machine: str = ""  # the CPU the run ran on (its environment.json)
    latency: pd.DataFrame | None = None  # frontend, engine, median ms per frame in the run

    def markdown(self, run: str, reference: str) -> str:
        lines = ["# Inference engines against torch fp32 (validation trial)", "",
                 f"Run `{run}` (`ragnnarok bench engines`) on {self.machine or 'an unrecorded CPU'}, spread from "
                 f"`{reference}`: the standard deviation of each metric over that run's evaluated trials (the same "
                 "front end and back end). `scripts/compare_engines.py` writes this file.", "",
                 "| front end | engine | cell | metric | torch fp32 | engine | difference | trial sd | within |",
                 "|---|---|---|---|---|---|---|---|---|"]
        for r in self.table.itertuples():
            lines.append(f"| {r.frontend} | {r.engine} | {r.backend} | {r.metric} | {r.reference:.6g} | "
                         f"{r.value:.6g} | {r.diff:+.3g} | {r.trial_sd:.3g} | {'yes' if r.within else '**no**'} |")
        lines += ["", "Verdicts (adopted where every difference is within the trial spread):", ""]
        lines += [f"- {fe} on {eng}: {'within the spread' if ok else 'NOT within the spread'}"
                  for (fe, eng), ok in sorted(self.verdict.items())]
        lines += ["", f"Torch fp32 values equal to the reference run's own cells of this trial: "
                  f"{self.torch_equal} of {self.torch_checked}.", ""]
        if self.latency is not None and not self.latency.empty:
            lines += ["Front end time per frame in this run (median ms over its frames, render and encode included; "
                      "RadarHD infers on every 20th frame only, so its median is a frame it renders and does not "
                      "infer on; one thread per worker beside other workers: the run's own timing, not a benchmark):", "",
                      "| front end | " + " | ".join(self.latency.columns) + " |",
                      "|---|" + "---|" * len(self.latency.columns)]
            for fe, row in self.latency.iterrows():
                lines.append(f"| {fe} | " + " | ".join(f"{v:.1f}" for v in row) + " |")
            lines.append("")
        return "\n".join(lines)


def _metrics(run_dir: Path) -> pd.DataFrame:
    m = pd.read_csv(run_dir / "metrics.csv")
    return m[m.status == "ok"][["sequence", "frontend", "backend", "metric", "value"]]


def check_engines(run_dir: str | Path, reference_dir: str | Path) -> EngineCheck:
    """Compare every engine of ``run_dir`` with torch fp32 against the spread of ``reference_dir``."""
    run, ref = _metrics(Path(run_dir)), _metrics(Path(reference_dir))
    parsed = run.frontend.str.extract(_LABEL)
    if parsed.fe.isna().any():
        bad = sorted(run.frontend[parsed.fe.isna()].unique())
        raise ValueError(f"{run_dir}: front end labels without an engine: {bad} (run bench/engines.yaml)")
    run = run.assign(fe=parsed.fe, engine=parsed.engine)
    wanted = run[((run.backend == "pointcloud") & run.metric.isin(POINTCLOUD_METRICS))
                 | (run.backend.str.startswith("ekf") & run.metric.isin(TRACKING_METRICS))]
    torch_rows = wanted[wanted.engine == "torch"].set_index(["sequence", "fe", "backend", "metric"]).value
    rows, checked, equal = [], 0, 0
    for (seq, fe, be, metric), v_ref in torch_rows.items():
        trials = ref[(ref.frontend == fe) & (ref.backend == be) & (ref.metric == metric)]
        committed = trials[trials.sequence == seq].value
        if len(committed):
            checked += 1
            equal += int(np.isclose(committed.iloc[0], v_ref, rtol=1e-12, atol=0))
        sd = float(trials.value.std(ddof=1)) if len(trials) > 1 else float("nan")
        for r in wanted[(wanted.sequence == seq) & (wanted.fe == fe) & (wanted.backend == be)
                        & (wanted.metric == metric) & (wanted.engine != "torch")].itertuples():
            d = float(r.value - v_ref)
            rows.append({"frontend": fe, "engine": r.engine, "backend": be, "metric": metric, "reference": v_ref,
                         "value": float(r.value), "diff": d, "trial_sd": sd, "within": bool(abs(d) < sd)})
    table = pd.DataFrame(rows)
    if table.empty:
        raise ValueError(f"{run_dir}: no engine other than torch to compare")
    verdict = {k: bool(g.within.all()) for k, g in table.groupby(["frontend", "engine"])}
    lat = run[(run.backend == "pointcloud") & (run.metric == "latency_median_ms")].drop_duplicates(
        ["fe", "engine"]).pivot(index="fe", columns="engine", values="value")
    return EngineCheck(table, checked, equal, verdict, _machine(Path(run_dir)), lat)


def _machine(run_dir: Path) -> str:
    """The CPU model and kind of a run (``environment.json``), in words."""
    import json

    try:
        m = json.loads((run_dir / "environment.json").read_text()).get("machine", {})
    except (OSError, ValueError):
        return ""
    ext = ", ".join(m.get("vector_extensions") or [])
    return f"{m.get('cpu_model', '?')} ({m.get('cpus', '?')} cores; {ext or 'no vector extensions recorded'})"


def time_engines(engines: tuple[str, ...] = ("torch", "onnx", "onnx_int8"), n_inputs: int = 8, rounds: int = 5,
                 ) -> pd.DataFrame:
    """Per-inference time of each baseline network on each engine, one thread, the engines
    interleaved round by round (A B C A B C ...) so that load and clock changes fall on all of them:
    frontend, engine, median ms over every inference of every round. Inputs: the first ``n_inputs``
    int8 calibration inputs (a dense network's time does not depend on their content)."""
    import time

    import torch

    from ragnnarok.frontends.baselines import RadarHDConfig, RadarHDFrontEnd, RadCloudConfig, RadCloudFrontEnd

    before = torch.get_num_threads()
    torch.set_num_threads(1)
    rows = []
    try:
        for who, make in (("radcloud", lambda e: RadCloudFrontEnd(RadCloudConfig(engine=e))),
                          ("radarhd", lambda e: RadarHDFrontEnd(RadarHDConfig(engine=e)))):
            run = {e: make(e).net for e in engines}  # each network as its front end builds it
            xs = run[engines[0]].calibration()[:n_inputs]
            for e in engines:  # build (export, quantise) and warm up outside the timing
                run[e](xs[0])
            times: dict[str, list[float]] = {e: [] for e in engines}
            for _ in range(rounds):
                for e in engines:
                    for x in xs:
                        t0 = time.perf_counter()
                        run[e](x)
                        times[e].append(time.perf_counter() - t0)
            rows += [{"frontend": who, "engine": e, "ms": 1e3 * float(np.median(v)), "inferences": len(v)}
                     for e, v in times.items()]
    finally:
        torch.set_num_threads(before)
    return pd.DataFrame(rows)
