"""The front-end interface: a sequence's frames in order in, a 2D point cloud per frame out."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

import numpy as np
from numpy.typing import NDArray
from ragnnarok.config import StrictConfig
from ragnnarok.data.sequence import Frame, SequenceMeta


class FrontEndConfig(StrictConfig):
    """Base of every front end's typed config: frozen, strict, unknown keys are errors."""


@dataclass
class FrontEndOutput:
    """One frame's output.

    ``points_base``: ``(N, 2)`` cloud in the base frame (m).
    ``scores``: optional per-point score (e.g. GNN probability).
    ``detection_keep``: optional ``(D,)`` flag per merged radar detection of this frame
    (order of :meth:`Frame.radar_points_base`): whether the front end keeps it. Enables
    per-detection precision/recall against truth labels.
    ``dynamic_base``: optional ``(M, 3)`` ``[x, y, v_radial]`` detections judged dynamic.
    ``evaluated``: False for a frame the front end skips by design (e.g. a model run on every
    n-th frame only); its empty cloud is not scored as the front end's output.
    """

    points_base: NDArray[np.float32]
    scores: NDArray[np.float32] | None = None
    detection_keep: NDArray[np.bool_] | None = None
    dynamic_base: NDArray[np.float32] | None = None
    extra: dict[str, Any] = field(default_factory=dict)
    evaluated: bool = True


@runtime_checkable
class FrontEnd(Protocol):
    """What every front end implements. ``reset`` is called before each sequence."""

    name: str

    def reset(self, meta: SequenceMeta) -> None: ...

    def process(self, frame: Frame) -> FrontEndOutput: ...


@runtime_checkable
class UsesFiles(Protocol):
    """A front end whose output depends on files besides its config (e.g. a checkpoint).

    Benchmark caching fingerprints the files' contents, so retraining a checkpoint in
    place reruns what depends on it.
    """

    def artifact_paths(self) -> list[Path]: ...


@runtime_checkable
class RuntimeDependent(Protocol):
    """A front end whose output depends on a choice made on the running machine (e.g. an inference
    engine picked by ``auto``): ``runtime_identity`` names what was chosen, and benchmark caching
    keys the front end's cells on it, so one machine's numbers are never served to another."""

    def runtime_identity(self) -> dict[str, str]: ...
