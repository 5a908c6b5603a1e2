"""Compare the baselines' inference engines with torch fp32 (issue 29; docs/decisions/0018).

    .venv/bin/ragnnarok bench engines
    .venv/bin/python scripts/compare_engines.py work/results/engines --reference results/paper --out results/engines.md
"""

from __future__ import annotations

import argparse
from pathlib import Path

from bench.engine_check import check_engines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", type=Path, help="a run of bench/engines.yaml")
    ap.add_argument("--reference", type=Path, default=Path("results/paper"), help="the run whose trials give the spread")
    ap.add_argument("--out", type=Path, default=None, help="write the Markdown table here")
    a = ap.parse_args()
    text = check_engines(a.run, a.reference).markdown(str(a.run), str(a.reference))
    if a.out:
        a.out.write_text(text)
    print(text)


if __name__ == "__main__":
    main()
