"""Named back-end settings, defined once as YAML (``bench/presets/<kind>/<name>.yaml``).

A preset is ``{description, extends (optional), params}``; ``extends`` names another preset of the
same kind whose params come first (nested settings merge key by key). A matrix entry names one (``{kind: slam, preset: simulator,
params: {...}}``: its own params override the preset's), and library code loads the same file
(:func:`preset_params`), so a value lives in one place. Why a value was chosen is a decision record.
"""

from __future__ import annotations

import functools
from importlib import resources
from typing import Any

import yaml


def available_presets(kind: str) -> list[str]:
    d = resources.files("bench") / "presets" / kind
    return sorted(p.name[:-5] for p in d.iterdir() if p.name.endswith(".yaml")) if d.is_dir() else []


@functools.lru_cache(maxsize=None)
def _load(kind: str, name: str) -> dict[str, Any]:
    f = resources.files("bench") / "presets" / kind / f"{name}.yaml"
    if not f.is_file():
        raise ValueError(f"unknown {kind} preset {name!r}; allowed: {available_presets(kind)}")
    from ragnnarok.config import deep_merge
    from ragnnarok.strict_yaml import load

    doc = load(f.read_text(), str(f)) or {}
    params = dict(doc.get("params") or {})
    if doc.get("extends"):
        params = deep_merge(_load(kind, doc["extends"]), params)
    return params


def preset_params(kind: str, name: str) -> dict[str, Any]:
    """The params of preset ``name`` for back-end ``kind`` (a fresh dict; ``extends`` resolved)."""
    import copy

    return copy.deepcopy(_load(kind, name))
