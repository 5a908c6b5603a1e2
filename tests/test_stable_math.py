"""The embedded default data is the same on every CPU: ``ragnnarok.stable_math`` computes the C
library's results on any vector extension, the simulator and the bit-identical ICP paths call no
dispatched numpy transcendental, and a freshly simulated quick preset has the committed digests.

Regenerate the digests (after a deliberate simulator change, with every simulator matrix rerun):
``.venv/bin/python tests/test_stable_math.py --write``.
"""

from __future__ import annotations

import ast
import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from ragnnarok import stable_math as sm

ROOT = Path(__file__).resolve().parents[1]
DIGESTS = ROOT / "tests" / "data" / "quick_preset_digests.json"
#: Code whose output must not depend on the CPU's vector extensions (decision 0025).
STABLE_CODE = (sorted((ROOT / "ragnnarok" / "sim").glob("*.py")) + sorted((ROOT / "localizers" / "icp").glob("*.py"))
               + [ROOT / "ragnnarok" / "geometry.py", ROOT / "ragnnarok" / "inertial.py",
                  ROOT / "ragnnarok" / "odometry.py", ROOT / "localizers" / "backends" / "ekf_batch.py"])
DISPATCHED = set(sm.FUNCTIONS) | {"angle", "tanh", "exp2", "log2", "log1p", "expm1", "sinh", "cosh", "cbrt",
                                  "arcsinh", "arccosh", "arctanh", "float_power"}


def _inputs(name: str, rng: np.random.Generator) -> tuple[np.ndarray, ...]:
    n = 20_000
    wide = np.concatenate([rng.uniform(-50, 50, n), rng.normal(0, 1e-4, 200), [0.0, -0.0, math.pi, -math.pi]])
    if name in ("arcsin", "arccos"):
        return (np.concatenate([rng.uniform(-1, 1, n), [-1.0, 1.0, 0.0]]),)
    if name in ("log", "log10"):
        return (np.concatenate([rng.uniform(1e-9, 1e4, n), np.exp(rng.uniform(-700, 700, 200)), [1.0]]),)
    if name == "power":
        base = np.concatenate([rng.uniform(1e-6, 50, n), np.full(204, 10.0)])
        return base, np.concatenate([rng.uniform(-8, 8, n), rng.uniform(-30, 30, 204)])
    if name == "arctan2":
        return np.concatenate([rng.uniform(-50, 50, n), rng.normal(0, 1e-4, 200), [0.0, 0.0, 1.0, -1.0]]), wide
    if name == "exp":
        return (np.concatenate([rng.uniform(-700, 700, n), wide]),)
    return (wide,)


@pytest.mark.parametrize("name", sorted(sm.FUNCTIONS))
def test_each_function_is_the_c_librarys_to_the_last_bit(name, rng):
    """What holds on every CPU kind: the compiled ufunc gives the C library's scalar result (what
    Python's ``math`` calls), element by element, broadcasting like numpy's."""
    args = _inputs(name, rng)
    f = getattr(math, sm.FUNCTIONS[name])
    want = np.array([f(*v) for v in zip(*args)])
    got = getattr(sm, name)(*args)
    assert got.dtype == np.float64 and got.shape == want.shape
    assert np.array_equal(got, want), f"{name}: {int((got != want).sum())} of {len(want)} values differ"
    assert getattr(sm, name)(*(a[:6].reshape(2, 3) for a in args)).shape == (2, 3)  # arrays of any shape
    assert float(getattr(sm, name)(*(float(a[3]) for a in args))) == want[3]  # and scalars


def test_on_a_cpu_without_avx512_each_function_is_numpys(rng):
    """Where numpy dispatches no AVX-512 kernel (the committed runs' CPU), switching to these
    functions changed no value: each equals numpy's ufunc to the last bit."""
    from ragnnarok.hardware import numpy_dispatch

    found = numpy_dispatch() or ()
    if any(k.startswith(("AVX512", "X86_V4")) for k in found):
        pytest.skip(f"numpy dispatches AVX-512 kernels here ({', '.join(found)}); they are not the C library's")
    for name in sorted(sm.FUNCTIONS):
        args = _inputs(name, rng)
        assert np.array_equal(getattr(sm, name)(*args), getattr(np, name)(*args)), name
    z = np.exp(1j * rng.uniform(-9, 9, 5000))
    assert np.array_equal(sm.angle(z), np.angle(z))


def _numpy_calls(path: Path) -> list[str]:
    """``np.<f>(...)`` calls of a dispatched transcendental in a file (numpy's complex ``exp``, the C
    library's ``cexp``, allowed: its argument multiplies by an imaginary literal)."""
    tree = ast.parse(path.read_text(), str(path))
    out = []
    for node in ast.walk(tree):
        if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                and isinstance(node.func.value, ast.Name) and node.func.value.id in ("np", "numpy")
                and node.func.attr in DISPATCHED):
            complex_arg = any(isinstance(c, ast.Constant) and isinstance(c.value, complex)
                              for a in node.args for c in ast.walk(a))
            if not (node.func.attr == "exp" and complex_arg):
                out.append(f"{path.relative_to(ROOT)}:{node.lineno}: np.{node.func.attr}")
        if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow):
            # array ** non-integer (or array exponent) is numpy's dispatched power
            e = node.right
            if not (isinstance(e, ast.Constant) and isinstance(e.value, int)) and not (
                    isinstance(node.left, ast.Constant) and _constant(e)):
                out.append(f"{path.relative_to(ROOT)}:{node.lineno}: ** {ast.unparse(e)}")
    return out


def _constant(node: ast.AST) -> bool:
    return all(isinstance(n, (ast.Constant, ast.BinOp, ast.UnaryOp, ast.operator, ast.unaryop)) for n in ast.walk(node))


def test_the_cpu_stable_code_calls_no_dispatched_numpy_transcendental():
    bad = [c for p in STABLE_CODE for c in _numpy_calls(p)]
    assert not bad, "use ragnnarok.stable_math (decision 0025):\n" + "\n".join(bad)


def _quick_digests() -> dict[str, str]:
    from ragnnarok.data.sequence import sequence_digest
    from ragnnarok.sim.builtin import load_environment, make_preset
    from ragnnarok.sim.simulator import SimConfig, simulate_trial

    return {f"{s.environment}_t{s.trial:02d}": sequence_digest(simulate_trial(load_environment(s.environment), s,
                                                                              SimConfig()))
            for s in make_preset("quick").trials}


def test_a_freshly_simulated_quick_preset_has_the_committed_digests():
    """The quick preset (4 trials, 1,200 frames: the main job's data) is bit-identical to the one
    the committed digests were taken from, on this CPU whatever its vector extensions."""
    committed = json.loads(DIGESTS.read_text())
    from ragnnarok.sim.simulator import generator_version

    got = _quick_digests()
    differ = sorted(k for k in committed["trials"] if got.get(k) != committed["trials"][k])
    assert not differ and set(got) == set(committed["trials"]), (
        f"simulated trials {differ} differ from {DIGESTS.name} (written at generator {committed['generator_version']}, "
        f"now {generator_version()}): a simulator change (rerun its matrices, then --write) or a CPU-dependent call")


ONE_TRIAL = """
import json, sys
from ragnnarok.data.sequence import sequence_digest
from ragnnarok.sim.builtin import load_environment, make_preset
from ragnnarok.sim.simulator import SimConfig, simulate_trial
s = next(t for t in make_preset("quick").trials if (t.environment, t.trial) == ("env1_office", 0))
print(sequence_digest(simulate_trial(load_environment(s.environment), s, SimConfig())))
"""


@pytest.mark.xfail(strict=True, raises=AssertionError, reason="decision 0025, 'Known dependence': numpy's complex multiply and absolute "
                                       "are dispatched (FMA on x86-64-v3 and up); the simulator's radar still calls "
                                       "them, so a baseline-SSE numpy gives other rear-radar SNRs")
def test_a_trial_simulated_with_numpys_dispatch_held_at_sse_has_the_committed_digest():
    """The simulator's output must not depend on numpy's dispatch at all: with numpy held at its
    x86-64-v2 baseline (``NPY_DISABLE_CPU_FEATURES`` naming x86-64-v3 and up, on a CPU that has them) a quick trial is
    the committed one. It is not yet: this fails on AVX2 machines (2 of 8,906 rear-radar SNR values
    of env1_office_t00 differ, by 0.16 dB), so it is marked a strict expected failure that passes
    the day the dependence is gone and then must lose its mark."""
    import os
    import subprocess

    if not getattr(np._core._multiarray_umath, "__cpu_features__", {}).get("X86_V3"):
        pytest.skip("numpy dispatches nothing above x86-64-v2 on this CPU: nothing to hold back")
    committed = json.loads(DIGESTS.read_text())["trials"]["env1_office_t00"]
    env = {**os.environ, "NPY_DISABLE_CPU_FEATURES": "X86_V3 X86_V4 AVX512_ICL AVX512_SPR"}
    got = subprocess.run([sys.executable, "-c", ONE_TRIAL], capture_output=True, text=True, check=True, env=env,
                         cwd=ROOT).stdout.strip()
    assert got == committed


if __name__ == "__main__" and sys.argv[1:] == ["--write"]:
    from ragnnarok.hardware import numpy_dispatch
    from ragnnarok.sim.simulator import generator_version

    DIGESTS.parent.mkdir(exist_ok=True)
    DIGESTS.write_text(json.dumps({"generator_version": generator_version(), "numpy_dispatch": list(numpy_dispatch() or ()),
                                   "trials": _quick_digests()}, indent=1) + "\n")
    print(f"wrote {DIGESTS}")
