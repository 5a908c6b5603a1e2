"""Per-frame latency of the whole RaGNNarok front end (grid update, graph, GNN, history), one core.

    .venv/bin/python scripts/bench_frontend.py [--dataset data/paper] [--frames 1500] [--out results/frontend_latency.md]

Runs the front end over the first test trial with each GNN engine (numpy fast path,
our torch module, torch_geometric's SAGEConv) in this one process with one thread,
and reports the median and 90th percentile per frame overall, at typical node counts
(the middle 50 %) and at the largest (top 5 %), with the speed-ups of the numpy path
measured in the same run. The authors' checkpoint is used when present (the graph and
latency do not depend on the weights), else the shipped one.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import torch  # noqa: E402

from ragnnarok.frontends import create_frontend  # noqa: E402
from ragnnarok.frontends.builtin import default_checkpoint_path  # noqa: E402
from ragnnarok.sim.dataset import load_dataset  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dataset", type=Path, default=Path("data/paper"))
    ap.add_argument("--frames", type=int, default=1500)
    ap.add_argument("--graph-mode", default="knn")
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args()
    torch.set_num_threads(1)
    seq = load_dataset(a.dataset, split="test")[0]
    authors = Path("../shared/fixtures/authors_checkpoints/RaGNNarok_final_RaGNNarok_ds.pth")
    ck = str(authors if authors.exists() else default_checkpoint_path())
    n = min(a.frames, seq.n_frames)
    frames = [seq.frame(i) for i in range(n)]
    res = {}
    for engine in ("numpy", "torch", "pyg"):
        fe = create_frontend("ragnnarok", {"checkpoint": ck, "engine": engine, "graph_mode": a.graph_mode})
        fe.reset(seq.meta)
        lat, nodes = [], []
        import time

        for fr in frames:
            t0 = time.perf_counter()
            out = fe.process(fr)
            lat.append(time.perf_counter() - t0)
            nodes.append(out.extra["n_nodes"])
        res[engine] = (np.array(lat) * 1e3, np.array(nodes))
    nodes = res["numpy"][1]
    typical = (nodes >= np.percentile(nodes, 25)) & (nodes <= np.percentile(nodes, 75))
    largest = nodes >= np.percentile(nodes, 95)
    lines = [f"# RaGNNarok front-end latency (one thread, {seq.meta.name}, {n} frames, graph '{a.graph_mode}')", "",
             "Command: `.venv/bin/python scripts/bench_frontend.py`", "",
             f"Nodes per frame: median {np.median(nodes):.0f}, typical (25-75 %) {nodes[typical].min()}-"
             f"{nodes[typical].max()}, largest 5 % >= {nodes[largest].min()} (max {nodes.max()}).", "",
             "| engine | median ms | p90 ms | typical median ms | largest median ms | largest p90 ms | "
             "numpy speed-up (median) |", "|---|---|---|---|---|---|---|"]
    base = np.median(res["numpy"][0])
    for engine, (lat, _) in res.items():
        lines.append(f"| {engine} | {np.median(lat):.3f} | {np.percentile(lat, 90):.3f} | "
                     f"{np.median(lat[typical]):.3f} | {np.median(lat[largest]):.3f} | "
                     f"{np.percentile(lat[largest], 90):.3f} | {np.median(lat) / base:.2f}x |")
    lines += ["", "Paper (Table I): 7.3 ms on a Raspberry Pi 5, 1.3 ms on a desktop GPU (T1000), model inference."]
    text = "\n".join(lines)
    print(text)
    if a.out:
        a.out.write_text(text + "\n")


if __name__ == "__main__":
    main()
