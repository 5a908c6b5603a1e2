"""Back-end registration: the spec and the decorator (discovery is in :mod:`.discovery`).

Inside the repository::

    @register_backend("ekf", EKFConfig, needs_map=True, localizer=True, reports=("nis_mean", ...),
                      label=lambda cfg: f"ekf[{cfg.icp.engine}]")
    class EKFLocalizer: ...

From another package, declare in its ``pyproject.toml``::

    [project.entry-points."ragnnarok.backends"]
    my_backend = "my_pkg.backend:MyBackEnd"

where ``MyBackEnd`` is a class with a ``Config`` attribute (a :class:`BackEndConfig`
subclass), takes the config in ``__init__``, implements ``run(inputs) -> BackEndResult``
and may set the spec's flags as class attributes (``needs_map``, ``needs_clouds``,
``trajectory``, ``builds_map``, ``localizer``, ``reports``). The entry point may also name
a :class:`BackEndSpec` directly. Every spec is checked when it is registered or discovered.
This module imports nothing but the interface, so a back end's code digest (part of its
cells' cache keys) covers its own modules and not every other registered back end.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from localizers.backends.base import BackEnd, BackEndConfig

@dataclass(frozen=True)
class BackEndSpec:
    """What a back end is and needs.

    ``needs_clouds``: consumes a front end's clouds (False: one cell per sequence, e.g. dead
    reckoning); ``needs_map``: gets the dataset's prior map; ``trajectory``: its poses are
    scored against ground truth (Table III); ``builds_map``: its result carries a map that
    is compared with the reference map; ``localizer``: it can start from any given pose in a
    prior map, so the localization protocols (tracking, perturbed starts, kidnapped
    restarts) apply to it; ``reports``: the scalar metrics every result carries;
    ``label``: the family label from a config (default: the name); ``input_files``: for a back
    end that reads files of its own (another system's trajectories), ``(config, dataset, sequence)
    -> paths`` of the files one cell reads: their content is part of that cell's cache key;
    ``row_source``: for a back end that takes no clouds, what its rows name in the front-end
    column (default ``odometry``; ``external``: the estimate's name).
    """

    name: str
    cls: type
    config_cls: type[BackEndConfig]
    needs_clouds: bool = True
    needs_map: bool = False
    trajectory: bool = True
    builds_map: bool = False
    localizer: bool = False
    reports: tuple[str, ...] = ()
    label: Callable[[Any], str] | None = None
    input_files: Callable[[Any, str, str], list[Any]] | None = None
    source: str = "builtin"
    row_source: Callable[[Any], str] | None = None

    def build(self, params: dict[str, Any] | BackEndConfig | None = None) -> BackEnd:
        """This back end, built from ``params`` (validated by its config). Building from the spec,
        not through discovery, keeps a cell's code digest to its own back end's modules."""
        from ragnnarok.config import validate_config
        from ragnnarok.plugins import build_component

        cfg = validate_config(self.config_cls, params, f"back end {self.name!r}")
        return build_component("back end", self.name, self.cls, cfg, BackEnd, "name, run(inputs)")

    def family_label(self, cfg: BackEndConfig) -> str:
        return self.label(cfg) if self.label is not None else self.name

    def check(self) -> "BackEndSpec":
        """Raise ``TypeError`` naming what is wrong with this spec."""
        where = f"back end {self.name!r} ({self.source})"
        if not (isinstance(self.config_cls, type) and issubclass(self.config_cls, BackEndConfig)):
            raise TypeError(f"{where}: its config must subclass localizers.backends.BackEndConfig, "
                            f"got {self.config_cls!r}")
        if not callable(getattr(self.cls, "run", None)):
            raise TypeError(f"{where}: {self.cls!r} has no run(inputs) method")
        if not isinstance(self.reports, tuple) or not all(isinstance(r, str) for r in self.reports):
            raise TypeError(f"{where}: reports must be a tuple of metric names, got {self.reports!r}")
        if self.localizer and not (self.needs_map and self.trajectory):
            raise TypeError(f"{where}: a localizer needs a map and yields a trajectory")
        if self.input_files is not None and not callable(self.input_files):
            raise TypeError(f"{where}: input_files must be a function (config, dataset, sequence) -> paths")
        if not (self.trajectory or self.builds_map or self.reports):
            raise TypeError(f"{where}: yields nothing to score (no trajectory, no map, no metrics)")
        return self


_REGISTRY: dict[str, BackEndSpec] = {}
FLAGS = ("needs_clouds", "needs_map", "trajectory", "builds_map", "localizer", "reports", "input_files")


def register_backend(name: str, config_cls: type[BackEndConfig], *, source: str = "builtin",
                     label: Callable[[Any], str] | None = None, **flags: Any) -> Callable[[type], type]:
    """Class decorator: register a back end under ``name`` (flags: see :class:`BackEndSpec`)."""

    def deco(cls: type) -> type:
        if name in _REGISTRY and _REGISTRY[name].cls is not cls:
            raise ValueError(f"back end {name!r} is already registered by {_REGISTRY[name].cls.__module__}")
        _REGISTRY[name] = BackEndSpec(name, cls, config_cls, label=label, source=source, **flags).check()
        return cls

    return deco
