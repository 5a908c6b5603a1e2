"""Table I's text: the latency rows a run measured (``latency.json``) beside the paper's values."""

from __future__ import annotations

import os

PAPER_TABLE1 = {"RaGNNarok": (7.3, 1.3), "RadCloud": (178.5, 8.2), "RadarHD": (290.7, 33.3)}


def report(rows: list[dict], command: str = ".venv/bin/ragnnarok bench-latency") -> str:
    lines = ["# Inference time (the paper's Table I), measured on this machine's CPU", "",
             f"Command: `{command}`. One process, one run; median and 90th percentile "
             "per frame.", "",
             "| model | threads | median ms | p90 ms | ratio to RaGNNarok (numpy), same threads |", "|---|---|---|---|---|"]
    for r in rows:
        base = next(x for x in rows if x["threads"] == r["threads"] and x["model"].endswith("(numpy fast path)"))
        lines.append(f"| {r['model']} | {r['threads']} | {r['median_ms']:.3f} | {r['p90_ms']:.3f} | "
                     f"{r['median_ms'] / base['median_ms']:.1f}x |")
    loads = [r["load_1min"] for r in rows if "load_1min" in r]
    if loads:
        lines += ["", f"Load average (1 min) while measured: {min(loads):.2f} to {max(loads):.2f} on "
                      f"{os.cpu_count()} cores; above the core count the timings include waiting for a core."]
    pi = ", ".join(f"{k} {v[0]} ms" for k, v in PAPER_TABLE1.items())
    gpu = ", ".join(f"{k} {v[1]} ms" for k, v in PAPER_TABLE1.items())
    lines += ["", f"The paper (Table I): Raspberry Pi 5: {pi}; desktop GPU (T1000): {gpu}. "
              "No GPU was lent to this task, so there is no GPU column."]
    return "\n".join(lines)
