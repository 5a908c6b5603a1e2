"""Transcendental functions that give the same bits on every x86-64 CPU kind.

numpy dispatches its float64 ``arctan2``, ``exp``, ``log``, ``log10``, ``power``, ``tan``,
``arcsin``, ``arccos``, ``arctan`` (and more) at import to the widest vector kernels the CPU has.
On an AVX-512 CPU those are SIMD approximations that differ from the C library's by one unit in
the last place on 0.1-8 % of inputs; on an AVX2-only CPU numpy calls the C library. Code whose
output must not depend on the CPU (the simulator: the embedded default data every run starts
from; the ICP paths whose bit-identity with the compiled kernels a test asserts) calls these
instead.

Each function is a numpy ufunc compiled by numba over float64 (float32 input is cast up, and the
result is float64) whose element kernel calls the C library's scalar function, the same code path
on AVX2 and AVX-512 CPUs (glibc picks its FMA variant on both), and the one numpy's AVX2 build
calls: on an AVX2-only CPU each result is bit-identical to numpy's (``tests/test_stable_math.py``).
Broadcasting, scalars and ``out=`` work as for numpy's ufuncs. ``sqrt``, ``+``, ``*`` and the
other correctly rounded operations need no replacement; nor do numpy's complex ``exp`` (the C
library's ``cexp``, never vectorised) and random generators (scalar C code). Decision 0025 gives the evidence.
"""

from __future__ import annotations

from typing import Any

import numpy as np

#: The ufuncs this module provides: numpy's name -> the C library's (``math``'s) name.
FUNCTIONS = {"sin": "sin", "cos": "cos", "tan": "tan", "arcsin": "asin", "arccos": "acos",
             "arctan": "atan", "arctan2": "atan2", "exp": "exp", "log": "log", "log10": "log10",
             "power": "pow"}


def _build() -> None:
    """Import the compiled ufuncs into this module's namespace (once, on first use: importing this
    module imports neither numba nor a compiler)."""
    from ragnnarok import _stable_math_kernels as k

    globals().update({name: getattr(k, name) for name in FUNCTIONS})


def __getattr__(name: str) -> Any:
    if name in FUNCTIONS:
        _build()
        return globals()[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def angle(z: np.ndarray) -> np.ndarray:
    """``np.angle`` of a complex array: :func:`arctan2` of its imaginary and real parts (rad)."""
    z = np.asarray(z)
    return __getattr__("arctan2")(z.imag, z.real)


def wrap(theta: np.ndarray) -> np.ndarray:
    """An angle wrapped to ``(-pi, pi]`` as ``arctan2(sin, cos)`` (rad)."""
    f = __getattr__
    return f("arctan2")(f("sin")(theta), f("cos")(theta))
