"""The paper's Table I: per-frame inference time of RaGNNarok and the baselines, one run.

Measured here on this machine's CPU, one thread and all threads, in one process:
RaGNNarok's GNN on a typical graph (our numpy fast path and torch_geometric's SAGEConv),
RadCloud's U-Net on its (40, 64, 48) input (model forward only, and with the input encoding),
RadarHD's UNet1 on its (41, 256, 64) input (forward only, and with the encoding of the new
frame's cube; the 40 older images are kept from earlier frames). Each baseline is timed on the
torch fp32 reference and on ONNX Runtime, the front ends' default engine (ragnnarok.models.engine).
Inference time does not depend on the weights.
"""

from __future__ import annotations

import os
import time
from typing import Any

import numpy as np
import torch
from threadpoolctl import threadpool_limits


def _time(fn, n: int, warm: int = 3) -> np.ndarray:
    for _ in range(warm):
        fn()
    out = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return 1e3 * np.array(out)


def _load() -> float:
    """The machine's 1-minute load average (NaN where the platform has none): beside every timing."""
    try:
        return float(os.getloadavg()[0])
    except (AttributeError, OSError):
        return float("nan")


def measure(frames: int = 200, radcloud_runs: int = 30, radarhd_runs: int = 5) -> list[dict]:
    from ragnnarok.adc.render import RADARHD, RADCLOUD, render_cube
    from ragnnarok.models.engine import LazyEngine, resolve_engine
    from ragnnarok.models.gnn import DenseGNN, RaGNNarokGNN, pyg_forward, pyg_layers
    from ragnnarok.models.radarhd import RadarHDUNet, encode_frame
    from ragnnarok.models.radcloud import RadCloudUNet, encode_cube
    from ragnnarok.pipeline.graph import edge_index_from_matrix, neighbor_matrix

    rng = np.random.default_rng(0)
    cells = rng.choice(51 * 51, 107, replace=False)  # the median node count of the paper preset
    c = -5 + 0.2 * np.arange(51)
    x = np.column_stack([c[cells // 51], c[cells % 51], np.zeros(107), rng.integers(1, 21, 107) / 20]).astype(np.float32)
    gnn = RaGNNarokGNN().eval()
    dense = DenseGNN(gnn)
    convs = pyg_layers(gnn)
    unet = RadCloudUNet().eval()
    hd = RadarHDUNet().eval()
    paths = np.column_stack([rng.uniform(1, 8, 160), rng.uniform(-1, 1, 160), rng.uniform(-1, 1, (160, 2)),
                             rng.normal(0, 10, (160, 2)), np.zeros((160, 2))])
    cube = render_cube(paths, RADCLOUD, rng)
    xin = np.ascontiguousarray(encode_cube(cube).transpose(2, 0, 1)[None])
    hd_cube = render_cube(paths, RADARHD, rng)
    hd_hist = np.stack([encode_frame(hd_cube, RADARHD.range_res_m)] * 41).astype(np.float32)
    rows = []
    # one thread and every core this process may use, for torch and for numpy's BLAS alike: the
    # environment (OMP_NUM_THREADS, a benchmark worker's limit) must not turn "all" into one
    all_cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    def gnn_np():
        dense(x, neighbor_matrix(x[:, :2]))

    def gnn_pyg():
        with torch.no_grad():
            pyg_forward(convs, torch.from_numpy(x), torch.from_numpy(edge_index_from_matrix(neighbor_matrix(x[:, :2]))))

    def baselines(engine: str):
        """The baselines' timed steps on ``engine``, built under the current thread setting."""
        rc = LazyEngine(unet, engine, xin.shape[1:])
        net = LazyEngine(hd, engine, hd_hist.shape)

        def rc_model():
            rc(xin)

        def rc_full():
            rc(np.ascontiguousarray(encode_cube(cube).transpose(2, 0, 1)[None]))

        def hd_model():
            net((hd_hist / 255.0)[None])

        def hd_full():
            hd_hist[-1] = encode_frame(hd_cube, RADARHD.range_res_m)
            net((hd_hist / 255.0)[None])

        return ((f"RadCloud U-Net forward ({engine})", rc_model, radcloud_runs),
                (f"RadCloud encoding + U-Net ({engine})", rc_full, radcloud_runs),
                (f"RadarHD UNet1 forward ({engine})", hd_model, radarhd_runs),
                (f"RadarHD encoding + UNet1 ({engine})", hd_full, radarhd_runs))

    try:
        engines = ["torch", resolve_engine("onnx").value]
    except ValueError:  # ONNX Runtime not installed: the reference alone
        engines = ["torch"]
    torch_before = torch.get_num_threads()
    try:
        for threads in sorted({1, all_cores}):
            torch.set_num_threads(threads)
            with threadpool_limits(threads):  # numpy's BLAS too; restored on the way out
                timed = [("RaGNNarok GNN + graph (numpy fast path)", gnn_np, frames),
                         ("RaGNNarok GNN + graph (torch_geometric)", gnn_pyg, frames)]
                for e in engines:
                    timed += baselines(e)
                for name, fn, n in timed:
                    t = _time(fn, n, warm=1 if n < 10 else 3)
                    rows.append({"model": name, "threads": threads, "median_ms": float(np.median(t)),
                                 "p90_ms": float(np.percentile(t, 90)), "load_1min": _load()})
    finally:
        torch.set_num_threads(torch_before)  # the caller's setting
    return rows


def cached_rows(latency: Any, cache: Any, env: dict[str, Any]) -> list[dict]:
    """Table I's rows for the matrix's ``latency`` settings, measured once per machine, code and
    package versions (cached under that key, so a rerun on the same machine reuses them); ``env``:
    the run's :func:`bench.run.provenance.environment_info`."""
    import platform

    from bench.cache import key_of
    from ragnnarok.codehash import code_digest

    key = key_of("latency", code_digest(measure), platform.node(), env["machine"], env["packages"],
                 latency.model_dump())
    got = cache.get_json("latency", key)
    if got is None:
        got = {"rows": measure(latency.frames, latency.radcloud_runs, latency.radarhd_runs)}
        cache.put_json("latency", key, got)
    return got["rows"]
