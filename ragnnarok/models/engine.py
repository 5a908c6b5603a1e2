"""Inference engines for the baseline networks: one torch module, several ways to run it.

``torch``: the module in fp32 (the reference). ``onnx``: the same module exported to ONNX (in
memory, opset 17) and run by ONNX Runtime's CPU provider in fp32; its logits agree with the
reference to about 1e-5 (tests/test_engines.py). ``torch_bf16``: the module's weights and input in
bfloat16, channels-last, where the CPU computes bf16 natively (``ragnnarok.hardware``); elsewhere it
is refused, since emulated bf16 is many times slower than fp32 (docs/decisions/0015). ``auto``:
``torch_bf16`` where the CPU has native bf16, else ``onnx`` (else ``torch`` where ONNX Runtime is not
installed). An engine is built on first use, so planning a matrix exports nothing, and its resolved
name is part of a front end's cache identity (``runtime_identity``), so ``auto`` never serves one
machine's numbers to another.
"""

from __future__ import annotations

import enum
import io
import warnings
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray
import torch


class Engine(str, enum.Enum):
    TORCH = "torch"
    ONNX = "onnx"
    TORCH_BF16 = "torch_bf16"
    AUTO = "auto"


def _onnx_available() -> bool:
    try:
        import onnx  # noqa: F401
        import onnxruntime  # noqa: F401
    except ImportError:
        return False
    return True


def resolve_engine(choice: Engine | str) -> Engine:
    """The engine that ``choice`` runs on this machine (``auto`` decided here; never ``auto``)."""
    from ragnnarok.hardware import native_bf16

    e = Engine(choice)
    if e is Engine.AUTO:
        return Engine.TORCH_BF16 if native_bf16() else (Engine.ONNX if _onnx_available() else Engine.TORCH)
    if e is Engine.TORCH_BF16 and not native_bf16():
        raise ValueError("engine torch_bf16: this CPU has no native bfloat16 (amx_bf16 / avx512_bf16), where "
                         "PyTorch emulates it many times slower than fp32; use 'onnx', 'torch' or 'auto'")
    if e is Engine.ONNX and not _onnx_available():
        raise ValueError("engine onnx: onnx and onnxruntime are not installed (pip install onnx onnxruntime)")
    return e


Runner = Callable[[NDArray[np.float32]], NDArray[np.float32]]


def _torch_runner(model: torch.nn.Module) -> Runner:
    model.eval()

    def run(x: NDArray[np.float32]) -> NDArray[np.float32]:
        with torch.no_grad():
            return model(torch.from_numpy(np.ascontiguousarray(x, np.float32))).numpy()
    return run


def _bf16_runner(model: torch.nn.Module) -> Runner:
    m = model.eval().to(torch.bfloat16).to(memory_format=torch.channels_last)

    def run(x: NDArray[np.float32]) -> NDArray[np.float32]:
        t = torch.from_numpy(np.ascontiguousarray(x, np.float32)).to(torch.bfloat16)
        with torch.no_grad():
            return m(t.contiguous(memory_format=torch.channels_last)).float().numpy()
    return run


def onnx_bytes(model: torch.nn.Module, example: NDArray[np.float32]) -> bytes:
    """``model`` as an ONNX graph (opset 17, batch axis dynamic), traced on ``example``."""
    buf = io.BytesIO()
    with warnings.catch_warnings():  # the TorchScript exporter's deprecation and tracer notes
        warnings.simplefilter("ignore")
        torch.onnx.export(model.eval(), (torch.from_numpy(np.ascontiguousarray(example, np.float32)),), buf,
                          dynamo=False, opset_version=17, input_names=["x"], output_names=["y"],
                          dynamic_axes={"x": {0: "batch"}, "y": {0: "batch"}})
    return buf.getvalue()


def _onnx_runner(model: torch.nn.Module, example: NDArray[np.float32]) -> Runner:
    import onnxruntime as ort

    so = ort.SessionOptions()
    so.intra_op_num_threads = max(1, torch.get_num_threads())  # the caller's thread budget (a worker: 1)
    so.inter_op_num_threads = 1
    so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    sess = ort.InferenceSession(onnx_bytes(model, example), so, providers=["CPUExecutionProvider"])

    def run(x: NDArray[np.float32]) -> NDArray[np.float32]:
        return sess.run(None, {"x": np.ascontiguousarray(x, np.float32)})[0]
    return run


class LazyEngine:
    """A model run by one engine, built on the first call; ``example_shape`` (no batch axis) traces
    the ONNX export. Input and output are float32 arrays with a leading batch axis."""

    def __init__(self, model: torch.nn.Module, choice: Engine | str, example_shape: tuple[int, ...]) -> None:
        self.model = model
        self.engine = resolve_engine(choice)
        self.example_shape = example_shape
        self._run: Runner | None = None

    def __call__(self, x: NDArray[np.float32]) -> NDArray[np.float32]:
        if self._run is None:
            if self.engine is Engine.ONNX:
                self._run = _onnx_runner(self.model, np.zeros((1, *self.example_shape), np.float32))
            elif self.engine is Engine.TORCH_BF16:
                self._run = _bf16_runner(self.model)
            else:
                self._run = _torch_runner(self.model)
        return self._run(x)
