"""The result every back end returns."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray


@dataclass
class BackEndResult:
    """``poses``: ``(N, 3)`` estimated ``T_world_base`` at the sequence's timestamps ``t``.

    ``lost``: per frame, whether the back end considered itself lost (diverged).
    ``diagnostics``: engine-specific per-run numbers (gated share, mean NIS, timings...).
    """

    name: str
    t: NDArray[np.float64]
    poses: NDArray[np.float64]
    lost: NDArray[np.bool_]
    diagnostics: dict[str, Any] = field(default_factory=dict)
