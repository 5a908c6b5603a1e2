"""Per-frame latency of the whole RaGNNarok front end on one core (bench.run.frontend_latency).

    .venv/bin/python scripts/bench_frontend.py [--dataset work/data/paper] [--frames 1500] [--out results/frontend_latency.md]

Runs the compiled frame step, the numpy reference steps and the torch / torch_geometric GNN engines
interleaved over the first test trial, and writes the medians, the compiled step's split and the
arithmetic floor. The authors' checkpoint is used when present (latency does not depend on the
weights), else the shipped one.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

from bench.run.frontend_latency import measure, report  # noqa: E402
from ragnnarok.frontends.builtin import default_checkpoint_path  # noqa: E402
from ragnnarok.sim.dataset import load_dataset  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dataset", type=Path, default=Path("work/data/paper"))
    ap.add_argument("--frames", type=int, default=1500)
    ap.add_argument("--graph-mode", default="knn")
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args()
    seq = load_dataset(a.dataset, split="test")[0]
    authors = Path("../shared/fixtures/authors_checkpoints/RaGNNarok_final_RaGNNarok_ds.pth")
    ck = str(authors if authors.exists() else default_checkpoint_path())
    text = report(measure(seq, ck, a.frames, a.graph_mode), ".venv/bin/python scripts/bench_frontend.py "
                  "--out results/frontend_latency.md")
    print(text)
    if a.out:
        a.out.write_text(text + "\n")


if __name__ == "__main__":
    main()
