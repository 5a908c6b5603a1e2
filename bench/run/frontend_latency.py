"""Per-frame latency of the whole RaGNNarok front end on one core: the compiled frame step, the
numpy reference steps and the torch / torch_geometric GNN engines in one process, with the compiled
step's split by stage and an arithmetic floor.

Two schedules, each front end keeping its own state: interleaved frame by frame (the order rotates
every frame; every engine sees the same load, and also the others' traffic through the caches
between two of its frames) and in blocks of ``BLOCK`` consecutive frames per engine (the order
rotates every block), as a front end runs over a sequence in a matrix.

The split replays each frame's inputs through the stage kernels one by one
(:mod:`ragnnarok.pipeline.kernels`); "Python" is the rest of ``process`` (dead reckoning, the yaw
rate, gathering the radars' detections, the output). The floor counts the arithmetic of the graph
(pairwise distances and a linear-time selection per node) and of the sparse GNN at the median node
count and divides it by this core's float32 matrix-product rate measured in the same run.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, field

import numpy as np
from threadpoolctl import threadpool_limits

ENGINES = {
    "compiled": {"kernels": "compiled"},
    "numpy": {"kernels": "numpy"},
    "torch": {"kernels": "numpy", "engine": "torch"},
    "pyg": {"kernels": "numpy", "engine": "pyg"},
}
STAGES = ("preprocess", "grid", "graph", "gnn", "kept + history")
BLOCK = 100  # frames per engine in a row, the block schedule


@dataclass
class LatencyResult:
    sequence: str
    graph_mode: str
    frames: int
    latency_ms: dict[str, np.ndarray]  # engine -> per frame
    nodes: np.ndarray
    split_ms: dict[str, np.ndarray] = field(default_factory=dict)  # compiled: stage -> per frame
    gflops: float = float("nan")
    floor_kflop: float = float("nan")
    floor_us: float = float("nan")
    load: tuple[float, float, float] = (0.0, 0.0, 0.0)
    block_ms: dict[str, np.ndarray] = field(default_factory=dict)  # engine -> per frame, block schedule


def _stage_times(args: tuple) -> list[float]:
    """Seconds per stage of one :func:`frame_step` call, replayed stage by stage."""
    from ragnnarok.pipeline import kernels as K

    (det, mounts, counts, taus, v, w, T, k, prm, stage, win_pts, win_stamps, occ, seen, centres, hist,
     hist_lengths, *W) = args
    t = [time.perf_counter()]
    P, keep, static = K.preprocess_kernel(det, mounts, counts, taus, v, w, prm[0], prm[1], prm[2] > 0, prm[3] > 0)
    sel = keep & static
    static_pts = K._rows(P, sel, 2)
    t.append(time.perf_counter())
    _, _, nodes, ucell = K.grid_update_kernel(win_pts, win_stamps, static_pts, T, k, int(prm[7]), prm[4], prm[5],
                                              int(prm[6]), centres, occ, seen)
    t.append(time.perf_counter())
    if len(nodes):
        n_cells = int(prm[6])
        start, nbr = K.lattice_neighbours_kernel(nodes[:, :2], ucell // n_cells, ucell % n_cells, prm[8], prm[9] > 0,
                                                 int(prm[10]))
        t.append(time.perf_counter())
        valid = K.gnn_kernel(nodes, start, nbr, *W) > np.float32(prm[11])
    else:
        t.append(time.perf_counter())
        valid = np.zeros(0, bool)
    t.append(time.perf_counter())
    det_keep = K.kept_detections_kernel(P, sel, ucell[valid], prm[4], prm[5], int(prm[6]))
    K.history_kernel(hist, hist_lengths, int(prm[13]), K._rows(P, det_keep, 2), T)
    t.append(time.perf_counter())
    return list(np.diff(t))


def _gflops() -> float:
    """This core's float32 matrix-product rate (GFLOP/s, 512^2, one thread, best of 20)."""
    a = np.random.default_rng(0).random((512, 512), dtype=np.float32)
    best = np.inf
    for _ in range(20):
        t0 = time.perf_counter()
        a @ a
        best = min(best, time.perf_counter() - t0)
    return 2 * 512**3 / best / 1e9


def _floor_flops(n: int, k: int) -> float:
    """Arithmetic of one frame's graph (5 per distance, about 3 per element for the selection) and
    sparse GNN (mean aggregation over ``n * k`` edges, the three layers' products) at ``n`` nodes."""
    e = n * min(k, max(n - 1, 0))
    graph = n * n * 5 + n * n * 3
    gnn = e * (4 + 16 + 1) + 2 * n * (2 * 4 * 16 + 2 * 16 * 16 + 2 * 16 * 1)
    return float(graph + gnn)


def measure(seq, checkpoint: str, frames: int = 1500, graph_mode: str = "knn", warmup: int = 50) -> LatencyResult:
    """Run every engine over the first ``frames`` frames of ``seq``, interleaved, on one thread."""
    import torch

    import ragnnarok.pipeline.compiled as compiled_mod
    from ragnnarok.frontends import create_frontend

    n = min(frames, seq.n_frames)
    fr = [seq.frame(i) for i in range(n)]
    fes = {name: create_frontend("ragnnarok", {"checkpoint": checkpoint, "graph_mode": graph_mode, **cfg})
           for name, cfg in ENGINES.items()}
    torch_threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        with threadpool_limits(1):
            for fe in fes.values():  # compile / load the kernels, warm the caches
                fe.reset(seq.meta)
                for f in fr[:warmup]:
                    fe.process(f)
                fe.reset(seq.meta)
            lat = {name: np.zeros(n) for name in fes}
            nodes = np.zeros(n, int)
            names = list(fes)
            for i, f in enumerate(fr):
                for j in range(len(names)):
                    name = names[(i + j) % len(names)]
                    t0 = time.perf_counter()
                    out = fes[name].process(f)
                    lat[name][i] = time.perf_counter() - t0
                    if name == "numpy":
                        nodes[i] = out.extra["n_nodes"]
            block = {name: np.zeros(n) for name in fes}
            for fe in fes.values():
                fe.reset(seq.meta)
            for b, lo in enumerate(range(0, n, BLOCK)):
                for j in range(len(names)):
                    name = names[(b + j) % len(names)]
                    fe, t = fes[name], block[name]
                    for i in range(lo, min(lo + BLOCK, n)):
                        t0 = time.perf_counter()
                        fe.process(fr[i])
                        t[i] = time.perf_counter() - t0
            # the compiled step's split: capture each frame's kernel inputs, then replay them by stage
            captured: list[tuple] = []
            step = compiled_mod.frame_step

            def capture(*args):
                captured.append(args)
                return step(*args)

            compiled_mod.frame_step = capture
            try:
                fe = fes["compiled"]
                fe.reset(seq.meta)
                for f in fr:
                    fe.process(f)
            finally:
                compiled_mod.frame_step = step
            for args in captured[:warmup]:
                _stage_times(args)
            split = np.array([_stage_times(args) for args in captured]) * 1e3
            gflops = _gflops()
    finally:
        torch.set_num_threads(torch_threads)
    flops = _floor_flops(int(np.median(nodes)), fes["compiled"].cfg.max_neighbors)
    return LatencyResult(seq.meta.name, graph_mode, n, {k: v * 1e3 for k, v in lat.items()}, nodes,
                         {s: split[:, i] for i, s in enumerate(STAGES)}, gflops, flops / 1e3,
                         flops / (gflops * 1e9) * 1e6, os.getloadavg(), {k: v * 1e3 for k, v in block.items()})


def report(r: LatencyResult, command: str) -> str:
    nodes = r.nodes
    typical = (nodes >= np.percentile(nodes, 25)) & (nodes <= np.percentile(nodes, 75))
    largest = nodes >= np.percentile(nodes, 95)
    base = np.median(r.latency_ms["numpy"])
    lines = [f"# RaGNNarok front-end latency (one thread, {r.sequence}, {r.frames} frames, graph '{r.graph_mode}')", "",
             f"Command: `{command}`. The engines run in one process, interleaved frame by frame (the columns "
             f"without a note), then in blocks of {BLOCK} consecutive frames each (the order rotating every "
             "block), as a front end runs over a sequence in a matrix: between two frames of one engine the "
             "others pass through the caches only in the first schedule. Load average "
             f"while measuring {r.load[0]:.2f} / {r.load[1]:.2f} / {r.load[2]:.2f} (1 / 5 / 15 min).", "",
             f"Nodes per frame: median {np.median(nodes):.0f}, typical (25-75 %) {nodes[typical].min()}-"
             f"{nodes[typical].max()}, largest 5 % >= {nodes[largest].min()} (max {nodes.max()}).", "",
             f"| engine | median ms | p90 ms | typical median ms | largest median ms | largest p90 ms | "
             f"numpy / engine (median) | median ms, blocks of {BLOCK} | p90 ms, blocks of {BLOCK} |",
             "|---|---|---|---|---|---|---|---|---|"]
    for name, lat in r.latency_ms.items():
        blk = r.block_ms.get(name)
        warm = f"{np.median(blk):.3f} | {np.percentile(blk, 90):.3f}" if blk is not None else "- | -"
        lines.append(f"| {name} | {np.median(lat):.3f} | {np.percentile(lat, 90):.3f} | "
                     f"{np.median(lat[typical]):.3f} | {np.median(lat[largest]):.3f} | "
                     f"{np.percentile(lat[largest], 90):.3f} | {base / np.median(lat):.2f}x | {warm} |")
    comp = np.median(r.latency_ms["compiled"])
    kernel = sum(np.median(v) for v in r.split_ms.values())
    lines += ["", "'compiled' is the default (`kernels: compiled`): the frame step as one numba call, the same "
              "points as 'numpy' (the reference steps; `tests/test_pipeline_kernels.py`).", "",
              "Split of the compiled step (median per frame; the stages replayed one by one from the captured "
              "inputs):", "", "| part | median ms | share of the compiled median |", "|---|---|---|"]
    for s, v in r.split_ms.items():
        lines.append(f"| {s} | {np.median(v):.4f} | {np.median(v) / comp:.0%} |")
    lines.append(f"| Python (odometry, inputs, output) | {max(comp - kernel, 0.0):.4f} | "
                 f"{max(comp - kernel, 0.0) / comp:.0%} |")
    lines += ["", f"Arithmetic floor at the median {np.median(nodes):.0f} nodes: graph and sparse GNN "
              f"{r.floor_kflop:.0f} kFLOP at this core's float32 rate "
              f"({r.gflops:.0f} GFLOP/s, 512^2 matrix product) = {r.floor_us:.1f} us; the compiled median is "
              f"{comp * 1e3 / r.floor_us:.0f}x above it.", "",
              "Paper (Table I): 7.3 ms on a Raspberry Pi 5, 1.3 ms on a desktop GPU (T1000), model inference."]
    return "\n".join(lines)
