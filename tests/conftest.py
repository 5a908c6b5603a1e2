"""Shared fixtures: paths to ../shared/fixtures (skipped cleanly when absent) and small simulated data."""

from __future__ import annotations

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


@pytest.fixture(scope="session")
def small_sequence():
    """A short simulated trial in the training environment (deterministic)."""
    from ragnnarok.sim.builtin import load_environment
    from ragnnarok.sim.simulator import TrialSpec, simulate_trial

    return simulate_trial(load_environment("env2_basement"), TrialSpec("env2_basement", 0, 60, 1234, 2))


@pytest.fixture
def rng():
    return np.random.default_rng(0)


@pytest.fixture(scope="session")
def tiny_dataset(tmp_path_factory):
    """The quick preset shortened to 40 frames per trial, simulated into a dataset folder."""
    import ragnnarok.sim.builtin as b
    from ragnnarok.sim.dataset import generate

    root = tmp_path_factory.mktemp("tiny") / "quick"
    p = b.make_preset("quick", 0)
    tiny = b.Preset("quick", tuple(t.__class__(**{**t.__dict__, "n_frames": 40}) for t in p.trials), "tiny")
    generate(tiny, root, workers=1, progress=False)
    return root
