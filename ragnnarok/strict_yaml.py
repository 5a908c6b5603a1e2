"""YAML for configs: safe (no ``!!python`` tags) and strict (a repeated key is an error, not a merge).

``load(text, source)`` parses with PyYAML's safe loader, refusing a mapping that names a key twice
with both line numbers: ``matrix.yaml: duplicate key 'frontends' at line 9 (first at line 4)``.
"""

from __future__ import annotations

from typing import Any

import yaml


class DuplicateKeyError(ValueError):
    """A YAML mapping repeats a key."""


class _StrictLoader(yaml.SafeLoader):
    pass


def _mapping(loader: _StrictLoader, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
    seen: dict[Any, int] = {}
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        try:
            hash(key)
        except TypeError:
            continue  # PyYAML refuses unhashable keys itself, with its own message
        line = key_node.start_mark.line + 1
        if key in seen:
            raise DuplicateKeyError(f"duplicate key {key!r} at line {line} (first at line {seen[key]})")
        seen[key] = line
    return loader.construct_mapping(node, deep=deep)


_StrictLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _mapping)


def load(text: str, source: str = "<yaml>") -> Any:
    """Parse ``text``; raises ``ValueError`` naming ``source`` for invalid YAML or a repeated key."""
    try:
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506  (a SafeLoader subclass)
    except DuplicateKeyError as e:
        raise DuplicateKeyError(f"{source}: {e}") from None
