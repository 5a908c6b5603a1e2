"""The scripts' ``--set KEY=VALUE`` arguments as nested params (a helper of this folder, as
``worktree.py`` is)."""

from __future__ import annotations

from typing import Any


def settings_from_pairs(items: list[str]) -> dict[str, Any]:
    """Nested params from ``KEY=VALUE`` arguments (``["loops.every=3"]`` -> ``{"loops": {"every": 3}}``;
    each value read as YAML). Raises ``ValueError`` naming the first item without a key and an ``=``."""
    import yaml

    from ragnnarok.config import from_dotted

    flat: dict[str, Any] = {}
    for item in items:
        key, eq, value = item.partition("=")
        if not eq or not key:
            raise ValueError(f"{item!r}: expected KEY=VALUE")
        flat[key] = yaml.safe_load(value)
    return from_dotted(flat)
