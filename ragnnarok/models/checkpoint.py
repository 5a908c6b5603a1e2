"""Safe checkpoint loading shared by every model: weights only, keys and shapes checked."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import torch


def load_state_dict(path: str | Path) -> dict[str, torch.Tensor]:
    """``torch.load(..., weights_only=True)`` (a checkpoint cannot run code); unwraps ``{'state_dict': ...}``."""
    path = Path(path)
    if not path.exists():
        raise FileNotFoundError(f"checkpoint not found: {path}")
    try:
        sd = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # unpickling errors, truncated files
        raise ValueError(f"{path}: cannot load as a weights-only checkpoint ({type(exc).__name__}: {exc})") from exc
    if isinstance(sd, dict) and "state_dict" in sd and isinstance(sd["state_dict"], dict):
        sd = sd["state_dict"]
    if not isinstance(sd, dict):
        raise ValueError(f"{path}: expected a state dict (mapping of tensors), got {type(sd).__name__}")
    return sd


def mismatches(sd: Mapping[str, torch.Tensor], expected: Mapping[str, tuple[int, ...]]) -> list[str]:
    """Human-readable list of missing, unexpected and wrongly shaped keys (empty when it fits)."""
    missing = sorted(set(expected) - set(sd))
    extra = sorted(set(sd) - set(expected))
    wrong = [f"{k}: expected {tuple(expected[k])}, found {tuple(getattr(sd[k], 'shape', ()))}" for k in expected
             if k in sd and tuple(getattr(sd[k], "shape", ())) != tuple(expected[k])]
    out = []
    if missing:
        out.append(f"missing keys {missing[:6]}{'...' if len(missing) > 6 else ''}")
    if extra:
        out.append(f"unexpected keys {extra[:6]}{'...' if len(extra) > 6 else ''}")
    if wrong:
        out.append("wrong shapes: " + "; ".join(wrong[:4]))
    return out


def load_into(model: torch.nn.Module, path: str | Path) -> torch.nn.Module:
    """Load a checked state dict into ``model`` and put it in eval mode."""
    sd = load_state_dict(path)
    bad = mismatches(sd, {k: tuple(v.shape) for k, v in model.state_dict().items()})
    if bad:
        raise ValueError(f"{path}: checkpoint is for another architecture than {type(model).__name__} "
                         f"({', '.join(bad)})")
    model.load_state_dict({k: v.to(model.state_dict()[k].dtype) for k, v in sd.items()})
    return model.eval()
