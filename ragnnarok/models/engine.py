"""Inference engines for the baseline networks: one torch module, several ways to run it.

``torch``: the module in fp32 (the reference). ``onnx``: the same module exported to ONNX (in
memory, opset 17) and run by ONNX Runtime's CPU provider in fp32; its logits agree with the
reference to about 1e-5 (tests/test_engines.py). ``torch_bf16``: the module's weights and input in
bfloat16, channels-last, where the CPU computes bf16 natively (``ragnnarok.hardware``); elsewhere it
is refused, since emulated bf16 is many times slower than fp32 (docs/decisions/0015). ``onnx_int8``:
the ONNX graph quantised by ONNX Runtime's static quantisation (QDQ, per-channel int8 weights, uint8
activations, min-max ranges; the first and last convolution kept in fp32) on calibration inputs the front end draws from the training environment
only, kept under ``$XDG_CACHE_HOME/ragnnarok/int8/`` by a key of the fp32 graph, the calibration
recipe and ONNX Runtime's version (docs/decisions/0027). ``auto``:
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
from pathlib import Path

import numpy as np
from numpy.typing import NDArray
import torch


class Engine(str, enum.Enum):
    TORCH = "torch"
    ONNX = "onnx"
    TORCH_BF16 = "torch_bf16"
    ONNX_INT8 = "onnx_int8"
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
    if e in (Engine.ONNX, Engine.ONNX_INT8) and not _onnx_available():
        raise ValueError(f"engine {e.value}: onnx and onnxruntime are not installed (pip install onnx onnxruntime)")
    return e


def engine_identity(engine: Engine) -> dict[str, str]:
    """What a cell's key records of the engine that ran: its name and, for ``onnx_int8``, the int8
    instruction family of this CPU (:func:`ragnnarok.hardware.int8_kernels`), whose kernels round
    the quantised products differently: an int8 result from one family is never served to another."""
    from ragnnarok.hardware import int8_kernels

    out = {"engine": engine.value}
    if engine is Engine.ONNX_INT8:
        out["int8_kernels"] = int8_kernels()
    return out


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


def _session(graph: bytes | str):
    import onnxruntime as ort

    so = ort.SessionOptions()
    so.intra_op_num_threads = max(1, torch.get_num_threads())  # the caller's thread budget (a worker: 1)
    so.inter_op_num_threads = 1
    so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    return ort.InferenceSession(graph, so, providers=["CPUExecutionProvider"])


def _onnx_runner(graph: bytes | str) -> Runner:
    """An ONNX Runtime runner of ``graph`` (the model's bytes, or a model file's path)."""
    sess = _session(graph)

    def run(x: NDArray[np.float32]) -> NDArray[np.float32]:
        return sess.run(None, {"x": np.ascontiguousarray(x, np.float32)})[0]
    return run


#: ONNX Runtime's static quantisation settings of ``onnx_int8`` (part of its models' key).
INT8_SETTINGS = {"format": "QDQ", "per_channel": True, "weights": "QInt8", "activations": "QUInt8",
                 "calibration": "MinMax", "fp32_layers": "first and last convolution"}


def int8_cache_dir() -> Path:
    """Where quantised models are kept: ``$XDG_CACHE_HOME/ragnnarok/int8`` (the CLI points
    ``XDG_CACHE_HOME`` into the working folder), else ``~/.cache/ragnnarok/int8``."""
    import os

    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "ragnnarok" / "int8"


def int8_model(model: torch.nn.Module, example: NDArray[np.float32], calibration: Callable[[], list],
               recipe: str, cache_dir: Path | None = None) -> Path:
    """The int8 ONNX model of ``model`` (built once, then read from ``cache_dir``): ``calibration()``
    returns the inputs (float32, batch axis 1) whose activation ranges set the scales; ``recipe``
    names how they are drawn (its digest is part of the key, the inputs are not recomputed for a hit)."""
    import hashlib
    import tempfile

    import onnxruntime as ort
    from onnxruntime.quantization import CalibrationDataReader, CalibrationMethod, QuantFormat, QuantType, quantize_static
    from onnxruntime.quantization.shape_inference import quant_pre_process

    from ragnnarok.data.atomic import atomic_write_bytes

    graph = onnx_bytes(model, example)
    key = hashlib.sha256(graph + f"\0{recipe}\0{ort.__version__}\0{sorted(INT8_SETTINGS.items())}".encode()).hexdigest()
    out = (cache_dir or int8_cache_dir()) / f"{key[:32]}.onnx"
    if out.exists():
        return out
    inputs = calibration()
    if not inputs:
        raise ValueError(f"onnx_int8: the calibration ({recipe}) gave no inputs")

    class _Reader(CalibrationDataReader):
        def __init__(self) -> None:
            self._it = iter(inputs)

        def get_next(self):
            x = next(self._it, None)
            return None if x is None else {"x": np.ascontiguousarray(x, np.float32)}

    with tempfile.TemporaryDirectory() as d, warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the quantiser's notes on pre-processing and opset
        fp32, pre, q = Path(d) / "fp32.onnx", Path(d) / "pre.onnx", Path(d) / "int8.onnx"
        fp32.write_bytes(graph)
        quant_pre_process(str(fp32), str(pre))
        import onnx

        convs = [n.name for n in onnx.load(str(pre)).graph.node if n.op_type in ("Conv", "ConvTranspose")]
        quantize_static(str(pre), str(q), _Reader(), quant_format=QuantFormat.QDQ, per_channel=True,
                        weight_type=QuantType.QInt8, activation_type=QuantType.QUInt8,
                        calibrate_method=CalibrationMethod.MinMax, nodes_to_exclude=[convs[0], convs[-1]])
        out.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(out, q.read_bytes())
    return out


class LazyEngine:
    """A model run by one engine, built on the first call; ``example_shape`` (no batch axis) traces
    the ONNX export. Input and output are float32 arrays with a leading batch axis. ``onnx_int8``
    needs ``calibration`` (a callable returning calibration inputs) and its ``recipe`` (a name of how
    they are drawn: :func:`int8_model`)."""

    def __init__(self, model: torch.nn.Module, choice: Engine | str, example_shape: tuple[int, ...],
                 calibration: Callable[[], list] | None = None, recipe: str = "") -> None:
        self.model = model
        self.engine = resolve_engine(choice)
        self.example_shape = example_shape
        self.calibration, self.recipe = calibration, recipe
        if self.engine is Engine.ONNX_INT8 and calibration is None:
            raise ValueError("engine onnx_int8: this model has no calibration inputs")
        self._run: Runner | None = None

    def __call__(self, x: NDArray[np.float32]) -> NDArray[np.float32]:
        if self._run is None:
            if self.engine is Engine.ONNX:
                self._run = _onnx_runner(onnx_bytes(self.model, np.zeros((1, *self.example_shape), np.float32)))
            elif self.engine is Engine.ONNX_INT8:
                self._run = _onnx_runner(str(int8_model(self.model, np.zeros((1, *self.example_shape), np.float32),
                                                        self.calibration, self.recipe)))
            elif self.engine is Engine.TORCH_BF16:
                self._run = _bf16_runner(self.model)
            else:
                self._run = _torch_runner(self.model)
        return self._run(x)
