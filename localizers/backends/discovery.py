"""Back-end discovery: the built-ins plus the ``ragnnarok.backends`` entry-point group."""

from __future__ import annotations

from importlib import metadata
from typing import Any

from localizers.backends import registry as _reg
from localizers.backends.base import BackEnd, BackEndConfig
from localizers.backends.registry import FLAGS, BackEndSpec
from ragnnarok.plugins import Discovery, require

ENTRY_POINT_GROUP = "ragnnarok.backends"


def _load_builtins() -> None:
    import localizers.backends.builtin  # noqa: F401  (registers on import)


def _from_object(ep: metadata.EntryPoint, obj: Any, source: str) -> BackEndSpec:
    cfg = getattr(obj, "Config", None)
    require(isinstance(obj, type) and isinstance(cfg, type) and issubclass(cfg, BackEndConfig),
            f"entry point {ep.name!r} ({ep.value}) must be a BackEndSpec or a class with a Config attribute "
            "subclassing localizers.backends.BackEndConfig")
    flags = {k: getattr(obj, k) for k in FLAGS if hasattr(obj, k)}
    if "reports" in flags:
        flags["reports"] = tuple(flags["reports"])
    return BackEndSpec(ep.name, obj, cfg, source=source, **flags)


_DISCOVERY = Discovery("back end", ENTRY_POINT_GROUP, _reg._REGISTRY, _load_builtins, _from_object, BackEndSpec)


def load_entry_points() -> list[str]:
    """Import back ends declared by installed packages; returns the names added."""
    return _DISCOVERY.load_entry_points()


def available_backends() -> dict[str, BackEndSpec]:
    return _DISCOVERY.available()


def get_backend_spec(name: str) -> BackEndSpec:
    return _DISCOVERY.get(name)


def create_backend(name: str, params: dict[str, Any] | BackEndConfig | None = None) -> BackEnd:
    """Build a registered back end from its name and parameters (validated by its config)."""
    return get_backend_spec(name).build(params)
