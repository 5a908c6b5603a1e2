"""What this CPU can do natively: detected at run time, never assumed.

bfloat16 is fast only where the CPU has native bf16 instructions (Intel AMX ``amx_bf16`` or AVX-512
``avx512_bf16``). Elsewhere PyTorch emulates it: on an AMD EPYC with AVX2 only, a RadCloud training
step under bf16 autocast took 40-97 s against 2.2-5 s in fp32 (docs/decisions/0015).
"""

from __future__ import annotations

import functools
from pathlib import Path

#: CPU flags (``/proc/cpuinfo``) that mean native bfloat16 arithmetic.
BF16_FLAGS = ("amx_bf16", "avx512_bf16")


@functools.lru_cache(maxsize=1)
def cpu_flags() -> frozenset[str]:
    """The CPU's feature flags (Linux ``/proc/cpuinfo``; empty where unreadable)."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return frozenset()
    for line in text.splitlines():
        if line.startswith(("flags", "Features")):
            return frozenset(line.split(":", 1)[1].split())
    return frozenset()


def native_bf16() -> bool:
    """Whether this CPU computes bfloat16 natively (AMX or AVX-512 BF16)."""
    return any(f in cpu_flags() for f in BF16_FLAGS)


def resolve_bf16(choice: bool | str) -> bool:
    """``True``/``False`` as given; ``"auto"``: :func:`native_bf16`."""
    if choice == "auto":
        return native_bf16()
    if isinstance(choice, bool):
        return choice
    raise ValueError(f"bf16: expected true, false or 'auto', got {choice!r}")


#: The vector extensions a run's numbers can depend on, in the order they are reported.
VECTOR_FLAGS = ("avx2", "fma", "avx512f", "avx512bw", "avx512dq", "avx512vl", "avx512_vnni", "avx512_bf16",
                "avx512_fp16", "amx_tile", "amx_bf16", "amx_int8")


@functools.lru_cache(maxsize=1)
def cpu_model() -> str:
    """The CPU's model name (Linux ``/proc/cpuinfo``; empty where unreadable)."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return ""
    for line in text.splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return ""


def cpu_kind(flags: frozenset[str] | None = None) -> str:
    """``'amx'``, ``'avx512_bf16'``, ``'avx512'``, ``'avx2'`` or ``'other'``: the widest kind of
    vector unit, which decides numpy's, oneDNN's and ONNX Runtime's kernels."""
    f = cpu_flags() if flags is None else flags
    if "amx_bf16" in f:
        return "amx"
    if "avx512_bf16" in f:
        return "avx512_bf16"
    if "avx512f" in f:
        return "avx512"
    return "avx2" if "avx2" in f else "other"


#: The int8 dot-product instructions, widest first, that ONNX Runtime's int8 kernels (MLAS) choose
#: among at run time. Each computes the same quantised products with different intermediate
#: saturation, so an int8 engine's outputs can differ between them.
INT8_KERNELS = (("amx_int8", "amx"), ("avx512_vnni", "avx512_vnni"), ("avx_vnni", "avx_vnni"),
                ("avx512bw", "avx512"), ("avx2", "avx2"))


def int8_kernels(flags: frozenset[str] | None = None) -> str:
    """The widest int8 instruction family of this CPU (:data:`INT8_KERNELS`; ``'other'`` without
    AVX2): part of an int8 engine's identity."""
    f = cpu_flags() if flags is None else flags
    return next((name for flag, name in INT8_KERNELS if flag in f), "other")


def numpy_dispatch() -> list[str] | None:
    """The vector extensions numpy's ufuncs dispatch to here (``AVX2``, ``FMA3``, ``AVX512*``), from
    its runtime feature table; None for a numpy without that (private) table."""
    try:
        import numpy as np

        feats = np._core._multiarray_umath.__cpu_features__  # type: ignore[attr-defined]
    except (ImportError, AttributeError):
        return None
    return sorted(k for k, v in feats.items() if v and k.startswith(("AVX512", "AVX2", "FMA3")))


def machine_record() -> dict:
    """What ``environment.json`` records of the machine: the CPU model, its vector extensions and
    kind, the BLAS libraries and kernels (threadpoolctl), numpy's dispatch, and ONNX Runtime's
    version and providers (each None where unavailable)."""
    out: dict = {"cpu_model": cpu_model(), "cpu_kind": cpu_kind(), "int8_kernels": int8_kernels(),
                 "vector_extensions": [f for f in VECTOR_FLAGS if f in cpu_flags()]}
    try:
        import scipy.linalg  # noqa: F401  (loads the BLAS builds threadpoolctl can then see)
        from threadpoolctl import threadpool_info

        out["blas"] = [{k: i.get(k) for k in ("internal_api", "version", "architecture", "threading_layer")}
                       for i in threadpool_info() if i.get("user_api") == "blas"]
    except Exception:  # threadpoolctl absent or unable to inspect: recorded as unknown
        out["blas"] = None
    out["numpy_dispatch"] = numpy_dispatch()
    try:
        import onnxruntime as ort

        out["onnxruntime"] = {"version": ort.__version__, "providers": ort.get_available_providers()}
    except Exception:  # not installed
        out["onnxruntime"] = None
    return out
