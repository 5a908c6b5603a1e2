"""Metric registration: one function per metric, reaching metrics.csv, the tables and the report.

A metric is a function of one kind's inputs that returns named floats:

- ``pointcloud``: :class:`PointCloudInputs` (a front end's run on a sequence), once per
  point-cloud cell;
- ``trajectory``: :class:`TrajectoryInputs` (a back end's poses, the truth where there is one),
  once per cell whose back end yields a trajectory;
- ``map``: :class:`MapInputs` (a built map, the reference map where there is one), once per cell
  whose back end builds a map.

Inside the repository::

    @register_metric("doppler", MetricKind.POINTCLOUD, needs_truth=False, description="...")
    def doppler(inputs: PointCloudInputs) -> dict[str, float]: ...

From another package, declare in its ``pyproject.toml``::

    [project.entry-points."ragnnarok.metrics"]
    my_metric = "my_pkg.metrics:my_metric"

where ``my_metric`` is a function decorated with :func:`metric` (which sets its kind and
needs), or a :class:`MetricSpec`. Its values go to ``metrics.csv`` as ``<name>.<key>``; the
report's "Registered metrics" section tabulates them per front end, back end and group. A metric
that ``needs_truth`` is skipped where the sequence has none (a recording without ground truth), so
label-free metrics still run there. Every spec is checked when it is registered or discovered, and
the runner puts every registered metric's code into the cells' cache keys.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from enum import Enum
from importlib import metadata
from typing import Any, Callable

from ragnnarok.plugins import Discovery, require


class MetricKind(str, Enum):
    POINTCLOUD = "pointcloud"
    TRAJECTORY = "trajectory"
    MAP = "map"


@dataclass(frozen=True)
class PointCloudInputs:
    """``run``: :class:`ragnnarok.frontends.run.FrontEndRun` (``clouds``: base-frame points per frame,
    ``keep``: per merged detection, or None); ``seq``: the :class:`ragnnarok.data.Sequence`."""

    run: Any
    seq: Any


@dataclass(frozen=True)
class TrajectoryInputs:
    """``poses``: ``(N, 3)`` ``T_world_base`` estimates; ``truth``: ``(N, 3)`` or None; ``t``: ``(N,)`` s;
    ``seq``: the sequence."""

    poses: Any
    truth: Any
    t: Any
    seq: Any


@dataclass(frozen=True)
class MapInputs:
    """``map``: the built :class:`localizers.mapping.occupancy.OccupancyMap`; ``reference``: the
    reference map or None; ``seq``: the sequence."""

    map: Any
    reference: Any
    seq: Any


_NAME = re.compile(r"^[a-z][a-z0-9_]*$")


@dataclass(frozen=True)
class MetricSpec:
    """A registered metric: ``fn(inputs) -> {key: float}``; ``needs_truth``: only where the sequence
    has ground truth (poses for trajectories, lidar scans for clouds, a reference map for maps)."""

    name: str
    kind: MetricKind
    fn: Callable[[Any], dict[str, float]]
    needs_truth: bool = True
    description: str = ""
    source: str = "builtin"

    def check(self) -> "MetricSpec":
        where = f"metric {self.name!r} ({self.source})"
        require(bool(_NAME.match(self.name)), f"{where}: a name is lower-case letters, digits and '_'")
        require(isinstance(self.kind, MetricKind), f"{where}: kind must be one of {[k.value for k in MetricKind]}")
        require(callable(self.fn), f"{where}: {self.fn!r} is not callable")
        return self

    def compute(self, inputs: Any) -> dict[str, float]:
        """``{"<name>.<key>": value}``; a ``TypeError`` naming the metric when it returns anything but
        a mapping of names to numbers."""
        out = self.fn(inputs)
        where = f"metric {self.name!r} ({self.source})"
        if not isinstance(out, dict):
            raise TypeError(f"{where} returned {type(out).__name__}, expected a dict of floats")
        res = {}
        for k, v in out.items():
            if not (isinstance(k, str) and _NAME.match(k)):
                raise TypeError(f"{where} returned the key {k!r}: keys are lower-case names")
            try:
                res[f"{self.name}.{k}"] = float(v)
            except (TypeError, ValueError):
                raise TypeError(f"{where}: {k} = {v!r} is not a number") from None
            if not math.isfinite(res[f"{self.name}.{k}"]):
                raise TypeError(f"{where}: {k} = {res[f'{self.name}.{k}']} is not finite (a metric leaves out "
                                "a value it cannot compute)")
        return res


_REGISTRY: dict[str, MetricSpec] = {}


def register_metric(name: str, kind: MetricKind | str, needs_truth: bool = True, description: str = ""):
    """Decorator: register ``fn`` as the metric ``name`` (see the module docstring)."""

    def deco(fn: Callable[[Any], dict[str, float]]):
        spec = MetricSpec(name, MetricKind(kind), fn, needs_truth, description or (fn.__doc__ or "").strip().split("\n")[0])
        known = _REGISTRY.get(name)
        if known is not None and known.fn is not fn:
            raise ValueError(f"metric {name!r} is registered twice ({known.fn.__module__} and {fn.__module__})")
        _REGISTRY[name] = spec.check()
        fn.metric_spec = spec  # type: ignore[attr-defined]
        return fn

    return deco


def metric(kind: MetricKind | str, needs_truth: bool = True, description: str = ""):
    """Decorator for a plugin's metric function: sets its kind and needs; the entry point's name is
    its name."""

    def deco(fn):
        fn.metric_kind, fn.metric_needs_truth, fn.metric_description = MetricKind(kind), needs_truth, description
        return fn

    return deco


def _load_builtins() -> None:
    import ragnnarok.metrics.label_free  # noqa: F401  (registers the label-free metrics)


def _from_object(ep: metadata.EntryPoint, obj: Any, source: str) -> MetricSpec:
    require(callable(obj) and hasattr(obj, "metric_kind"),
            f"metric entry point {ep.name!r} ({ep.value}) must name a MetricSpec or a function decorated with "
            "ragnnarok.metrics.metric(kind, needs_truth)")
    desc = obj.metric_description or (obj.__doc__ or "").strip().split("\n")[0]
    return MetricSpec(ep.name, obj.metric_kind, obj, obj.metric_needs_truth, desc, source)


DISCOVERY = Discovery("metric", "ragnnarok.metrics", _REGISTRY, _load_builtins, _from_object, MetricSpec)


def available_metrics(kind: MetricKind | str | None = None) -> dict[str, MetricSpec]:
    """Every registered metric (built-in and from installed packages), by name; of one kind if given."""
    specs = DISCOVERY.available()
    return {k: s for k, s in specs.items() if kind is None or s.kind == MetricKind(kind)}


def compute_metrics(kind: MetricKind | str, inputs: Any, has_truth: bool) -> dict[str, float]:
    """Every registered metric of ``kind`` on ``inputs`` (those that need truth only ``has_truth``)."""
    out: dict[str, float] = {}
    for spec in available_metrics(kind).values():
        if spec.needs_truth and not has_truth:
            continue
        out.update(spec.compute(inputs))
    return out


def metric_code_roots() -> list[Any]:
    """The registered metrics' functions: roots of the code digest in every cell's cache key."""
    return [s.fn for s in available_metrics().values()]


__all__ = ["MetricKind", "MetricSpec", "PointCloudInputs", "TrajectoryInputs", "MapInputs", "register_metric",
           "metric", "available_metrics", "compute_metrics", "metric_code_roots"]
