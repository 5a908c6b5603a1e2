"""Benchmark matrix configs: typed (pydantic), loaded from YAML, expanded into cells.

A matrix lists datasets, front ends (registry names with parameters and sweeps) and back
ends (with parameters and sweeps). It expands into one *cell* per dataset sequence x
front-end variant x back-end variant, plus one point-cloud cell per sequence x front-end
variant. Unknown keys and bad values are errors that name the file, the key path and the
allowed values. Shipped matrices: ``bench/quick.yaml`` (CI and demo), ``bench/paper.yaml``
(the paper's tables) and ``bench/real.yaml`` (the real laser logs in ``../shared/fixtures``).
"""

from __future__ import annotations

import dataclasses
import fnmatch
import itertools
import typing
from enum import Enum
from importlib import resources
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator


class ConfigError(ValueError):
    """A matrix config is invalid; the message names the file, key and allowed values."""


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class DatasetKind(str, Enum):
    PRESET = "preset"  # a simulator preset, simulated into data_root/<preset>
    NATIVE = "native"  # a folder of native .rseq sequences
    CPSL = "cpsl"  # the authors' per-frame layout: a trial folder or a folder of trial folders
    CARMEN = "carmen"  # a CARMEN laser log (.log / .log.gz)
    ROSBAG = "rosbag"  # a ROS 1 or ROS 2 bag


class OdometryDrift(_Model):
    """Seeded drift re-integrated into a log's odometry (for logs whose odometry is already corrected)."""

    scale_error: float = 0.02
    yaw_drift_rad_per_m: float = 0.01
    seed: int = 0


class DatasetConfig(_Model):
    """One dataset of the matrix.

    ``groups`` maps a preset's splits to report groups (default: ``val`` -> seen, ``test`` ->
    unseen; the training split is never evaluated). For other kinds every sequence goes to
    ``group``. ``map``: the localization map: ``reference`` = ``maps_dir/<environment>.yaml``
    (built on demand for simulator environments), ``ground_truth`` = an occupancy map from the
    sequence's own lidar at its ground-truth poses (for real logs with corrected poses).
    """

    name: str
    kind: DatasetKind
    preset: str | None = None
    path: str | None = None
    seed: int = 0
    groups: dict[str, str] = Field(default_factory=lambda: {"val": "seen", "test": "unseen"})
    group: str = "real"
    calibration: str | None = None
    odometry_drift: OdometryDrift | None = None
    map: Literal["reference", "ground_truth"] = "reference"
    map_resolution_m: float = 0.05
    frontends: list[str] | None = None  # labels of the matrix's front ends to run here (default: all)
    backends: list[str] | None = None  # labels of the matrix's back ends to run here (default: all)
    optional: bool = False  # skip with a note, instead of failing, where the path is absent
    # evaluate only the first N frames of every sequence (for costly front ends; every front
    # end of the matrix sees the same frames)
    max_frames: int | None = Field(default=None, gt=1)

    @model_validator(mode="after")
    def _check(self) -> "DatasetConfig":
        from ragnnarok.sim.builtin import PRESETS

        if self.kind == DatasetKind.PRESET:
            if self.preset not in PRESETS:
                raise ValueError(f"preset: {self.preset!r} is not a preset; allowed: {list(PRESETS)}")
        elif not self.path:
            raise ValueError(f"path: required for kind {self.kind.value!r}")
        return self


class FrontEndVariant(_Model):
    """A registered front end with parameters; ``sweep`` maps a parameter to values (Cartesian product)."""

    name: str
    label: str | None = None
    params: dict[str, Any] = Field(default_factory=dict)
    sweep: dict[str, list[Any]] = Field(default_factory=dict)
    optional: bool = False  # skip with a note where a file it names (e.g. a checkpoint) is absent


class BackendKind(str, Enum):
    EKF = "ekf"  # EKF + ICP updates with chi-square gating, in the dataset's map
    DEAD_RECKONING = "dead_reckoning"  # odometry alone: the floor
    SLAM = "slam"  # GTSAM pose graph on the front end's own clouds (no map); its map vs the reference
    MAPPING = "mapping"  # occupancy map from the clouds at ground-truth poses vs the reference


class BackendVariant(_Model):
    """A back end; ``params`` are its config's fields (``EKFConfig``/``SLAMConfig``/``MappingParams``/
    ``DeadReckoningParams``;
    nested ICP settings as a mapping, e.g. ``icp: {engine: kiss}``); ``sweep`` as for front ends;
    ``sequences``: glob patterns of sequence names to run it on (default: all)."""

    kind: BackendKind
    label: str | None = None
    params: dict[str, Any] = Field(default_factory=dict)
    sweep: dict[str, list[Any]] = Field(default_factory=dict)
    sequences: list[str] | None = None


class LatencyConfig(_Model):
    enabled: bool = True
    frames: int = 200
    radcloud_runs: int = 30
    radarhd_runs: int = 5


class MatrixConfig(_Model):
    """The whole matrix. Paths are relative to the working directory."""

    name: str
    description: str = ""
    seed: int = 0
    data_root: str = "data"
    cache_dir: str = "cache"
    maps_dir: str = "maps"
    results_dir: str = "results"
    datasets: list[DatasetConfig]
    frontends: list[FrontEndVariant]
    backends: list[BackendVariant] = Field(default_factory=list)
    latency: LatencyConfig = Field(default_factory=lambda: LatencyConfig(enabled=False))
    figures: bool = True


# ------------------------------------------------------------------------------------------ loading

def _format_errors(src: str, err: ValidationError) -> str:
    lines = [f"{src}: invalid benchmark matrix"]
    for e in err.errors():
        loc = ".".join(str(x) for x in e["loc"]) or "<top>"
        msg = e["msg"]
        if e["type"] == "extra_forbidden":
            msg = "unknown key"
        if e["type"] == "missing":
            lines.append(f"  {loc}: required")
        elif e["type"] == "value_error":
            lines.append(f"  {loc}: {msg.removeprefix('Value error, ')}")
        else:
            lines.append(f"  {loc}: {msg} (got {e.get('input')!r})")
    return "\n".join(lines)


def builtin_matrices() -> dict[str, Path]:
    """The matrices shipped in the package: ``quick``, ``paper``, ``real``."""
    root = resources.files("bench")
    return {p.name[:-5]: Path(str(p)) for p in root.iterdir() if p.name.endswith(".yaml")}


def load_matrix(path_or_name: str | Path) -> MatrixConfig:
    """Load a matrix from a YAML file, or a shipped one by name (``quick``, ``paper``, ``real``)."""
    p = Path(path_or_name)
    if not p.exists():
        shipped = builtin_matrices()
        if str(path_or_name) not in shipped:
            raise ConfigError(f"{path_or_name}: no such file, and not a shipped matrix; shipped: {sorted(shipped)}")
        p = shipped[str(path_or_name)]
    try:
        doc = yaml.safe_load(p.read_text())
    except yaml.YAMLError as e:
        raise ConfigError(f"{p}: not valid YAML: {e}") from e
    if not isinstance(doc, dict):
        raise ConfigError(f"{p}: expected a mapping at the top level, found {type(doc).__name__}")
    return parse_matrix(doc, str(p))


def parse_matrix(doc: dict[str, Any], src: str = "<matrix>") -> MatrixConfig:
    """Validate a matrix mapping, including every front end's and back end's parameters."""
    try:
        cfg = MatrixConfig.model_validate(doc)
    except ValidationError as e:
        raise ConfigError(_format_errors(src, e)) from None
    labels = [v.label or v.name for v in cfg.frontends]
    for i, ds in enumerate(cfg.datasets):
        for key, wanted, have in (("frontends", ds.frontends, labels),
                                  ("backends", ds.backends, [backend_family_label(b) for b in cfg.backends])):
            for w in wanted or []:
                if w not in have:
                    raise ConfigError(f"{src}: datasets.{i}.{key}: {w!r} is not in the matrix; allowed: {have}")
    resolve(cfg, src)  # every front end's and back end's parameters, unique labels
    names = [d.name for d in cfg.datasets]
    if len(set(names)) != len(names):
        raise ConfigError(f"{src}: datasets: names must be unique, got {names}")
    return cfg


# ---------------------------------------------------------------------------------------- expansion

def _product(params: dict[str, Any], sweep: dict[str, list[Any]]) -> list[tuple[dict[str, Any], dict[str, Any]]]:
    if not sweep:
        return [(dict(params), {})]
    keys = sorted(sweep)
    out = []
    for values in itertools.product(*(sweep[k] for k in keys)):
        chosen = dict(zip(keys, values))
        out.append(({**params, **chosen}, chosen))
    return out


def _suffix(chosen: dict[str, Any]) -> str:
    return "[" + ",".join(f"{k}={v}" for k, v in chosen.items()) + "]" if chosen else ""


@dataclasses.dataclass(frozen=True)
class ResolvedFrontEnd:
    """One front-end variant: label (unique in the matrix), registry name, validated params."""

    label: str
    name: str
    params: dict[str, Any]
    optional: bool = False


@dataclasses.dataclass(frozen=True)
class ResolvedBackend:
    label: str
    kind: BackendKind
    config: Any  # EKFConfig | SLAMConfig | MappingParams | DeadReckoningParams
    sequences: tuple[str, ...] | None = None
    family: str = ""

    def applies_to(self, sequence: str) -> bool:
        return self.sequences is None or any(fnmatch.fnmatch(sequence, p) for p in self.sequences)


def expand_frontend(fe: FrontEndVariant, where: str = "frontends") -> list[ResolvedFrontEnd]:
    from ragnnarok.frontends.registry import available_frontends

    specs = available_frontends()
    if fe.name not in specs:
        raise ConfigError(f"{where}.name: unknown front end {fe.name!r}; allowed: {sorted(specs)}")
    out = []
    for params, chosen in _product(fe.params, fe.sweep):
        try:
            cfg = specs[fe.name].config_cls(**params)
        except ValidationError as e:
            raise ConfigError(_format_errors(f"{where}.params ({fe.name})", e)) from None
        out.append(ResolvedFrontEnd((fe.label or fe.name) + _suffix(chosen), fe.name, cfg.model_dump(), fe.optional))
    return out


@dataclasses.dataclass(frozen=True)
class DeadReckoningParams:
    """``source``: ``integrate`` (wheel speed + yaw rate frame by frame) or ``odom_pose`` (the
    sequence's own odometry poses, e.g. a log's, anchored at the first ground-truth pose)."""

    yaw_rate_source: Literal["gyro", "wheel"] = "gyro"
    source: Literal["integrate", "odom_pose"] = "integrate"


@dataclasses.dataclass(frozen=True)
class MappingParams:
    """Occupancy mapping of a front end's clouds (at ground-truth poses for the ``mapping`` back
    end, at the SLAM poses for ``slam``) and its comparison with the reference map: occupied
    cells within ``tolerance_m`` count as matched."""

    resolution: float = 0.1
    max_range_m: float = 10.0
    tolerance_m: float = 0.2


def backend_config_class(kind: BackendKind) -> type:
    from localizers.backends.ekf import EKFConfig
    from localizers.backends.slam import SLAMConfig

    return {BackendKind.EKF: EKFConfig, BackendKind.SLAM: SLAMConfig, BackendKind.MAPPING: MappingParams,
            BackendKind.DEAD_RECKONING: DeadReckoningParams}[kind]


def build_dataclass(cls: type, params: dict[str, Any], where: str) -> Any:
    """Build a (possibly nested) frozen dataclass config from a mapping; unknown keys and
    Literal values outside the allowed set are errors naming the key and the allowed values."""
    fields = {f.name: f for f in dataclasses.fields(cls)}
    hints = typing.get_type_hints(cls)
    kwargs = {}
    for k, v in params.items():
        if k not in fields:
            raise ConfigError(f"{where}.{k}: unknown key for {cls.__name__}; allowed: {sorted(fields)}")
        t = hints[k]
        if dataclasses.is_dataclass(t):
            if not isinstance(v, dict):
                raise ConfigError(f"{where}.{k}: expected a mapping of {t.__name__} fields, got {v!r}")
            v = build_dataclass(t, v, f"{where}.{k}")
        elif typing.get_origin(t) is Literal:
            allowed = typing.get_args(t)
            if v not in allowed:
                raise ConfigError(f"{where}.{k}: {v!r} is not allowed; allowed: {list(allowed)}")
        elif typing.get_origin(t) is tuple:
            n = len(typing.get_args(t))
            if not isinstance(v, (list, tuple)) or len(v) != n:
                raise ConfigError(f"{where}.{k}: expected a list of {n} numbers, got {v!r}")
            v = tuple(float(x) for x in v)
        elif t in (float, int) and not isinstance(v, (int, float)):
            raise ConfigError(f"{where}.{k}: expected a number, got {v!r}")
        elif t is str and not isinstance(v, str):
            raise ConfigError(f"{where}.{k}: expected a string, got {v!r}")
        kwargs[k] = float(v) if t is float else v
    return cls(**kwargs)


def backend_family_label(be: BackendVariant) -> str:
    if be.label:
        return be.label
    if be.kind == BackendKind.EKF:
        engine = (be.params.get("icp") or {}).get("engine", "p2p")
        return f"ekf[{engine}]"
    if be.kind == BackendKind.SLAM:
        return f"slam[{be.params.get('mode', 'isam2')}]"
    return be.kind.value


def expand_backend(be: BackendVariant, where: str = "backends") -> list[ResolvedBackend]:
    cls = backend_config_class(be.kind)
    family = backend_family_label(be)
    out = []
    for params, chosen in _product(be.params, be.sweep):
        cfg = build_dataclass(cls, params, f"{where}.params")
        out.append(ResolvedBackend(family + _suffix(chosen), be.kind, cfg,
                                   tuple(be.sequences) if be.sequences else None, family))
    return out


def resolve(cfg: MatrixConfig, src: str = "<matrix>") -> tuple[list[ResolvedFrontEnd], list[ResolvedBackend]]:
    """All front-end and back-end variants of the matrix; labels must be unique."""
    fes = [v for i, fe in enumerate(cfg.frontends) for v in expand_frontend(fe, f"{src}: frontends.{i}")]
    bes = [v for i, be in enumerate(cfg.backends) for v in expand_backend(be, f"{src}: backends.{i}")]
    for kind, labels in (("front end", [f.label for f in fes]), ("back end", [b.label for b in bes])):
        dup = sorted({x for x in labels if labels.count(x) > 1})
        if dup:
            raise ConfigError(f"{src}: {kind} labels must be unique (give each a 'label'); repeated: {dup}")
    return fes, bes


def dump_resolved(cfg: MatrixConfig) -> str:
    """The expanded config as YAML (every default filled in), written next to each run's results."""
    fes, bes = resolve(cfg)
    doc = cfg.model_dump(mode="json")
    doc["expanded"] = {"frontends": [dataclasses.asdict(f) for f in fes],
                       "backends": [{"label": b.label, "kind": b.kind.value, "sequences": b.sequences,
                                     "config": dataclasses.asdict(b.config)} for b in bes]}
    return yaml.safe_dump(doc, sort_keys=False)
