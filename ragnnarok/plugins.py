"""Discovery of registered components: built-ins plus an entry-point group, checked on discovery.

Front ends (``ragnnarok.frontends``) and back ends (``ragnnarok.backends``) each keep a
``name -> spec`` registry that their decorator fills; a :class:`Discovery` adds the built-ins
(by importing their modules) and the entry points of installed packages (each turned into a spec
and checked by a function of the component kind), once, on the first lookup.
"""

from __future__ import annotations

import dataclasses
from importlib import metadata
from typing import Any, Callable, Generic, TypeVar

S = TypeVar("S")


class Discovery(Generic[S]):
    """Lookups over ``registry`` (shared with the kind's decorator) for entry-point ``group``.

    An entry point names a spec (``spec_type``: renamed to the entry point's name), or a module
    object that registered itself on import under the entry point's name, or any other object,
    which ``from_object(ep, obj, source)`` turns into a spec. Each spec is checked (its ``check()``)
    on discovery."""

    def __init__(self, kind: str, group: str, registry: dict[str, S], load_builtins: Callable[[], None],
                 from_object: Callable[[metadata.EntryPoint, Any, str], S], spec_type: type | None = None) -> None:
        self.kind, self.group, self.registry = kind, group, registry
        self._load_builtins, self._from_object, self.spec_type = load_builtins, from_object, spec_type
        self.loaded = False

    def _from_entry_point(self, ep: metadata.EntryPoint, source: str) -> S:
        obj = ep.load()
        if self.spec_type is not None and isinstance(obj, self.spec_type):
            spec = dataclasses.replace(obj, name=ep.name, source=source)
        elif ep.name in self.registry:  # the module registered itself on import
            spec = dataclasses.replace(self.registry[ep.name], source=source)
        else:
            spec = self._from_object(ep, obj, source)
        check = getattr(spec, "check", None)
        return check() if callable(check) else spec

    def load_entry_points(self) -> list[str]:
        """Import the components declared by installed packages; returns the names added."""
        self._load_builtins()
        added = []
        for ep in metadata.entry_points(group=self.group):
            known = self.registry.get(ep.name)
            if known is not None and getattr(known, "source", "") == "builtin":
                raise ValueError(f"entry point {ep.name!r} ({ep.value}) would replace the built-in {self.kind} "
                                 f"{ep.name!r}")
            if known is not None:
                continue
            dist = getattr(ep, "dist", None)
            self.registry[ep.name] = self._from_entry_point(ep, f"entry-point:{dist.name if dist else ep.value}")
            added.append(ep.name)
        self.loaded = True
        return added

    def ensure_loaded(self) -> None:
        self._load_builtins()
        if not self.loaded:
            self.load_entry_points()

    def available(self) -> dict[str, S]:
        self.ensure_loaded()
        return dict(sorted(self.registry.items()))

    def get(self, name: str) -> S:
        self.ensure_loaded()
        if name not in self.registry:
            raise KeyError(f"unknown {self.kind} {name!r}; allowed: {sorted(self.registry)}")
        return self.registry[name]


def require(cond: bool, message: str) -> None:
    """Raise ``TypeError(message)`` unless ``cond`` (a plugin that breaks its kind's contract)."""
    if not cond:
        raise TypeError(message)


__all__ = ["Discovery", "require"]


def build_component(kind: str, name: str, cls: type, cfg: Any, protocol: type, members: str) -> Any:
    """``cls(cfg)`` (``cfg``: its validated config); ``TypeError`` naming the ``kind`` and the
    ``members`` of ``protocol`` when the instance does not implement it."""
    obj = cls(cfg)
    if not isinstance(obj, protocol):
        raise TypeError(f"{kind} {name!r} ({cls.__name__}) does not implement the {protocol.__name__} protocol "
                        f"({members})")
    return obj
