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
