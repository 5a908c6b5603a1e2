"""Wall time of a benchmark matrix from an empty cache, this checkout against another commit.

    .venv/bin/python scripts/bench_matrix_speed.py --against 586db87 [--matrix scripts/matrices/worker_threads.yaml]
                                                   [--workers 2] [--repeats 1]

Each repeat runs the whole matrix once per version, alternately (the other version first), each
with a fresh cache and results folder in a temporary directory, so both see the same machine; the
table gives each version's wall times, their median ratio, and whether every non-timing metric of
every cell is the same in both. The other version is a temporary ``git worktree`` of ``--against``
run with this checkout's Python environment (removed afterwards). The default matrix is a slice of
the paper matrix (``scripts/matrices/worker_threads.yaml``); 586db87 is the last commit before the
benchmark workers were limited to one native thread each.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd

from bench.analysis.compare import TIMING

ROOT = Path(__file__).resolve().parents[1]


def _run(tree: Path, matrix: Path, out: Path, workers: int) -> float:
    t = time.perf_counter()
    subprocess.run([sys.executable, "-c", _CLI, str(tree), "bench", str(matrix), "--cache-dir", str(out / "cache"),
                    "--results-dir", str(out / "results"), "--workers", str(workers)],
                   cwd=tree, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t


def _metrics(out: Path) -> pd.DataFrame:
    m = pd.concat(pd.read_csv(p) for p in (out / "results").glob("*/metrics.csv"))
    return m[~m.metric.str.contains(TIMING, regex=True)][["cell_id", "metric", "value"]]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--against", required=True, help="a commit to compare with")
    ap.add_argument("--matrix", type=Path, default=ROOT / "scripts" / "matrices" / "worker_threads.yaml")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=1)
    a = ap.parse_args()
    matrix = a.matrix.resolve()
    from worktree import worktree  # this folder's helper

    with tempfile.TemporaryDirectory() as tmp, worktree(a.against, Path(tmp) / "other") as other:
        trees = {a.against: other, "this checkout": ROOT}
        walls: dict[str, list[float]] = {name: [] for name in trees}
        for rep in range(a.repeats):
            for i, (name, tree) in enumerate(trees.items()):
                out = Path(tmp) / f"run-{rep}-{i}"
                walls[name].append(_run(tree, matrix, out, a.workers))
                print(f"repeat {rep + 1}/{a.repeats} {name}: {walls[name][-1]:.0f} s", file=sys.stderr, flush=True)
        last = a.repeats - 1
        x, y = _metrics(Path(tmp) / f"run-{last}-0"), _metrics(Path(tmp) / f"run-{last}-1")
        m = x.merge(y, on=["cell_id", "metric"], how="outer", suffixes=("_other", "_this"))
        same = bool(((m.value_other == m.value_this) | (m.value_other.isna() & m.value_this.isna())).all())
    print(f"Matrix {a.matrix} from an empty cache, {a.workers} workers, {a.repeats} alternating repeat(s):\n")
    print("| version | wall s (each repeat) | median s |\n|---|---|---|")
    for name, w in walls.items():
        print(f"| {name} | {', '.join(f'{v:.0f}' for v in w)} | {statistics.median(w):.0f} |")
    ratio = statistics.median(walls[a.against]) / statistics.median(walls["this checkout"])
    print(f"\nspeed-up of this checkout over {a.against}: {ratio:.2f}x; "
          f"every non-timing metric the same in both: {'yes' if same else 'NO'} ({len(m)} values)")


if __name__ == "__main__":
    main()
