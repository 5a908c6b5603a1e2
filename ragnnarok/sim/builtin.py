"""The three built-in environments and the simulation presets.

The paper trains on environment 2 and tests on environments 1 and 3; the presets
keep that convention: env2 trials are split by trial into training and validation,
env1 and env3 trials are test ("unseen") data.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from ragnnarok.sim.environment import Environment
from ragnnarok.sim.simulator import TrialSpec, trial_seed

BUILTIN = ("env1_office", "env2_basement", "env3_hall")
TRAIN_ENV = "env2_basement"


def builtin_path(name: str) -> Path:
    return Path(str(resources.files("ragnnarok.sim") / "environments" / f"{name}.yaml"))


def load_environment(name_or_path: str | Path) -> Environment:
    """A built-in environment by name (``env1_office``, ``env2``...) or a YAML file path."""
    s = str(name_or_path)
    for b in BUILTIN:
        if s == b or s == b.split("_")[0]:
            return Environment.load(builtin_path(b))
    return Environment.load(Path(s))


@dataclass(frozen=True)
class Preset:
    name: str
    trials: tuple[TrialSpec, ...]
    description: str

    @property
    def n_frames(self) -> int:
        return sum(t.n_frames for t in self.trials)


def _split_frames(total: int, n: int) -> list[int]:
    base = total // n
    return [base + (1 if i < total - base * n else 0) for i in range(n)]


#: The simulator presets :func:`make_preset` builds.
PRESETS = ("quick", "paper")


def make_preset(name: str, seed: int = 0) -> Preset:
    """``quick``: 4 short trials (CI and demo). ``paper``: 33 trials, 57,641 frames.

    ``paper`` follows the paper's dataset sizes: environment 2 gives 5,400 training
    frames (3 trials) and 1,801 validation frames (1 trial); environments 1 and 3 give
    the 50,440 test frames (14 and 15 trials), about 1.3 km in all.
    """
    specs: list[TrialSpec] = []
    if name == "quick":
        # trial indices as in the paper preset's splits (env2: 0 is a training trial, 3 the validation
        # trial), so no quick trial shares its seed (furniture layout, route) with a trial the shipped
        # models were trained on and then evaluated as "seen"
        plan = [("env1_office", [(0, "test")]), ("env2_basement", [(0, "train"), (3, "val")]),
                ("env3_hall", [(0, "test")])]
        desc = "quick: env1 1x300, env2 2x300 (train t00, val t03), env3 1x300 frames"
        for env, trials in plan:
            for i, sp in trials:
                specs.append(TrialSpec(env, i, 300, trial_seed(seed, env, i), 2, sp))
    elif name == "paper":
        env1 = _split_frames(24360, 14)
        env3 = _split_frames(50440 - 24360, 15)
        plan = [("env1_office", env1, "test"), ("env2_basement", [1800, 1800, 1800, 1801], None),
                ("env3_hall", env3, "test")]
        desc = "paper: 33 trials, 57,641 frames; env2 5,400 train + 1,801 val; env1+env3 50,440 test"
        for env, lengths, split in plan:
            for i, n in enumerate(lengths):
                sp = split or ("train" if i < 3 else "val")
                specs.append(TrialSpec(env, i, n, trial_seed(seed, env, i), 1 + (i % 3), sp))
    else:
        raise ValueError(f"unknown preset {name!r}; allowed: {list(PRESETS)}")
    return Preset(name, tuple(specs), desc)
