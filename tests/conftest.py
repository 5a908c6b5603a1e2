"""Shared fixtures: paths to ../shared/fixtures (skipped cleanly when absent) and small simulated data."""

from __future__ import annotations

import contextlib
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
FIXTURES = ROOT.parent / "shared" / "fixtures"


def fixture_path(*parts: str) -> Path:
    p = FIXTURES.joinpath(*parts)
    if not p.exists():
        pytest.skip(f"real-data fixture not available: {p}")
    return p


@contextlib.contextmanager
def restored_registries(*pairs):
    """Snapshot ``(registry dict, Discovery)`` pairs and restore them after a test that installs
    plugins; the plugin demo's module and the code digests' memo are dropped with it."""
    from ragnnarok import codehash

    for _, discovery in pairs:
        discovery.ensure_loaded()  # built-ins registered before the snapshot
    saved = [(dict(reg), d.loaded) for reg, d in pairs]
    try:
        yield
    finally:
        for (reg, d), (items, loaded) in zip(pairs, saved):
            reg.clear()
            reg.update(items)
            d.loaded = loaded
        sys.modules.pop("ragnnarok_plugin_demo", None)
        codehash.clear_caches()


@pytest.fixture(scope="session")
def small_sequence():
    """A short simulated trial in the training environment (deterministic)."""
    from ragnnarok.sim.builtin import load_environment
    from ragnnarok.sim.simulator import TrialSpec, simulate_trial

    return simulate_trial(load_environment("env2_basement"), TrialSpec("env2_basement", 0, 60, 1234, 2))


@pytest.fixture
def rng():
    return np.random.default_rng(0)


def tiny_preset(n_frames: int):
    """The quick preset (same trials, splits and seeds) with ``n_frames`` per trial."""
    import ragnnarok.sim.builtin as b

    p = b.make_preset("quick", 0)
    return b.Preset("quick", tuple(t.__class__(**{**t.__dict__, "n_frames": n_frames}) for t in p.trials), "tiny")


@pytest.fixture(scope="session")
def tiny_dataset(tmp_path_factory):
    """The quick preset shortened to 40 frames per trial, simulated into a dataset folder."""
    from ragnnarok.sim.dataset import generate

    root = tmp_path_factory.mktemp("tiny") / "quick"
    generate(tiny_preset(40), root, workers=1, progress=False)
    return root
