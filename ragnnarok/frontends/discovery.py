"""Front-end discovery: the built-ins plus the ``ragnnarok.frontends`` entry-point group.

From another package, declare in its ``pyproject.toml``::

    [project.entry-points."ragnnarok.frontends"]
    my_frontend = "my_pkg.frontend:MyFrontEnd"

where ``MyFrontEnd`` has a ``Config`` attribute (a :class:`FrontEndConfig` subclass) and
takes the config in ``__init__``. Entry points are loaded on the first lookup; each is
checked (a class with a ``Config``, the ``FrontEnd`` protocol) when it is discovered.
"""

from __future__ import annotations

from importlib import metadata
from pathlib import Path
from typing import Any

from ragnnarok.config import load_yaml, validate_config
from ragnnarok.frontends import registry as _reg
from ragnnarok.frontends.base import FrontEnd, FrontEndConfig
from ragnnarok.frontends.registry import FrontEndSpec
from ragnnarok.plugins import Discovery, build_component, require

ENTRY_POINT_GROUP = "ragnnarok.frontends"


def _load_builtins() -> None:
    import ragnnarok.frontends.baselines  # noqa: F401  (registers on import)
    import ragnnarok.frontends.builtin  # noqa: F401


def _from_object(ep: metadata.EntryPoint, obj: Any, source: str) -> FrontEndSpec:
    cfg = getattr(obj, "Config", None)
    require(isinstance(cfg, type) and issubclass(cfg, FrontEndConfig),
            f"entry point {ep.name!r} ({ep.value}) must be a class with a Config attribute subclassing "
            "ragnnarok.frontends.FrontEndConfig")
    for method in ("reset", "process"):
        require(callable(getattr(obj, method, None)), f"entry point {ep.name!r} ({ep.value}) has no {method}() method "
                "(the FrontEnd protocol: name, reset(meta), process(frame))")
    return FrontEndSpec(ep.name, obj, cfg, source)


_DISCOVERY = Discovery("front end", ENTRY_POINT_GROUP, _reg._REGISTRY, _load_builtins, _from_object, FrontEndSpec)


def load_entry_points() -> list[str]:
    """Import front ends declared by installed packages; returns the names added."""
    return _DISCOVERY.load_entry_points()


def available_frontends() -> dict[str, FrontEndSpec]:
    return _DISCOVERY.available()


def get_spec(name: str) -> FrontEndSpec:
    return _DISCOVERY.get(name)


def create_frontend(name: str, params: dict[str, Any] | FrontEndConfig | None = None) -> FrontEnd:
    """Build a registered front end from its name and parameters (validated by its config)."""
    spec = get_spec(name)
    cfg = validate_config(spec.config_cls, params, f"front end {name!r}")
    return build_component("front end", name, spec.cls, cfg, FrontEnd, "name, reset(meta), process(frame)")


def load_frontend_yaml(path: str | Path) -> tuple[str, FrontEndConfig]:
    """Read ``{name: ..., params: {...}}`` from YAML (safe loader) and validate the params."""
    d = load_yaml(path)
    if not isinstance(d, dict) or "name" not in d:
        raise ValueError(f"{path}: expected a mapping with key 'name' (and optional 'params')")
    spec = get_spec(str(d["name"]))
    return spec.name, validate_config(spec.config_cls, d.get("params") or {}, str(path))
