"""Compare the baselines' inference engines with torch fp32 (issue 29; docs/decisions/0018).

    .venv/bin/ragnnarok bench engines
    .venv/bin/python scripts/compare_engines.py work/results/engines --reference results/paper --out results/engines.md --time

``--time`` adds each network's time per inference on each engine, one thread, the engines
interleaved round by round (run it on an idle machine).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from bench.run.engine_check import check_engines, time_engines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=Path, help="a run of bench/engines.yaml")
    ap.add_argument("--reference", type=Path, default=Path("results/paper"), help="the run whose trials give the spread")
    ap.add_argument("--out", type=Path, default=None, help="write the Markdown table here")
    ap.add_argument("--time", action="store_true", help="also time each network on each engine (one thread)")
    a = ap.parse_args()
    text = check_engines(a.run, a.reference).markdown(str(a.run), str(a.reference))
    if a.time:
        t = time_engines()
        piv = t.pivot(index="frontend", columns="engine", values="ms")
        text += ("\nTime per inference on this CPU (median ms, one thread, network only, the engines interleaved "
                 f"round by round over {int(t.inferences.iloc[0])} inferences each; `--time`):\n\n"
                 "| network | " + " | ".join(piv.columns) + " | onnx / onnx_int8 |\n|---|" + "---|" * (len(piv.columns) + 1)
                 + "\n" + "\n".join(f"| {fe} | " + " | ".join(f"{v:.1f}" for v in row) +
                                     f" | {row['onnx'] / row['onnx_int8']:.2f}x |" for fe, row in piv.iterrows()) + "\n")
    if a.out:
        a.out.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
