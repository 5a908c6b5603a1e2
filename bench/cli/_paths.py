"""The commands' default paths: under the working folder (``--workdir``, ``RAGNNAROK_HOME``; a
checkout's ``work/``), resolved when a command runs, after ``--workdir`` is parsed."""

from __future__ import annotations

from pathlib import Path
from typing import Callable


class _Default:
    """A click default that is computed when the command runs and reads as ``WORKDIR/<rel>`` in ``--help``."""

    def __init__(self, rel: str, many: bool) -> None:
        self.rel, self.many = rel, many

    def __call__(self) -> Path | list[Path]:
        from bench.run.config import workdir

        p = workdir() / self.rel
        return [p] if self.many else p

    def __repr__(self) -> str:
        return f"WORKDIR/{self.rel}"


def wd(rel: str, many: bool = False) -> Callable[[], Path | list[Path]]:
    """A default of ``<workdir>/rel`` (a list of one path with ``many``)."""
    return _Default(rel, many)
