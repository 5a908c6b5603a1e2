"""Benchmark matrix configs: typed (strict pydantic), loaded from YAML, expanded into cells.

A matrix lists datasets, front ends (registered names with parameters and sweeps) and back
ends (registered names with parameters, sweeps and, for localizers, a protocol). It expands
into one *cell* per dataset sequence x front-end variant x back-end variant (one per
sequence for back ends that take no clouds), plus one point-cloud cell per sequence x
front-end variant. Unknown keys and bad values are errors that name the file, the key path
and the allowed values. Relative paths in a matrix file resolve against the file's folder
(the shipped matrices' against the project root). Shipped matrices: ``bench/quick.yaml``
(CI and demo), ``bench/paper.yaml`` (the paper's tables), ``bench/real.yaml`` (the real
laser logs in ``../shared/fixtures``) and ``bench/baselines.yaml``.
"""

from __future__ import annotations

import dataclasses
import fnmatch
import itertools
import os
from enum import Enum
from importlib import resources
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import BeforeValidator, Field, ValidationError, model_validator

from localizers.protocols import ProtocolConfig, TrackingProtocol
from ragnnarok.data.rosbag import BagTopics
from ragnnarok.config import (NAME_PATTERN, StrictConfig, choice, deep_merge, format_validation_error, is_path_field,
                              set_nested)

#: The folder that relative input paths in the shipped matrices resolve against: the project root of a
#: checkout, or the installed package's parent (where ``bench/plans`` and the checkpoints are).
PROJECT_ROOT = Path(__file__).resolve().parents[1]
#: The fixtures' place as the shipped matrices name it.
FIXTURES_PREFIX = "../shared/fixtures"


def is_checkout(root: Path = PROJECT_ROOT) -> bool:
    """Whether the package runs from a project checkout (its pyproject.toml beside it), not an install."""
    return (root / "pyproject.toml").exists() and (root / "bench" / "config.py").exists()


#: A checkout's default working folder (git-ignored): runs there never overwrite the committed
#: reference results (``results/``) and maps (``maps/``), which :func:`reference_dir` names.
CHECKOUT_WORKDIR = "work"


def workdir() -> Path:
    """Where shipped matrices and the commands' defaults write data, cache, maps and results:
    ``RAGNNAROK_HOME`` (``--workdir``) if set, else ``work/`` in a project checkout (so the
    committed reference results stay as committed), else the current folder (an installed package
    never writes into site-packages)."""
    import os

    home = os.environ.get("RAGNNAROK_HOME")
    if home:
        return Path(home).expanduser().resolve()
    return PROJECT_ROOT / CHECKOUT_WORKDIR if is_checkout() else Path.cwd().resolve()


def reference_dir() -> Path | None:
    """The committed reference (``results/<run>/``, ``maps/``) a run is compared with and its maps
    are seeded from: the project root of a checkout; ``None`` for an installed package."""
    return PROJECT_ROOT if is_checkout() else None


def fixtures_dir() -> Path:
    """The real fixtures' folder, looked up in this order: ``--fixtures`` (which sets
    ``RAGNNAROK_FIXTURES``), ``RAGNNAROK_FIXTURES``, then ``../shared/fixtures`` beside the project
    root in a checkout, or the working folder's ``fixtures/`` for an installed package."""
    import os

    env = os.environ.get("RAGNNAROK_FIXTURES")
    if env:
        return Path(env).expanduser().resolve()
    return (PROJECT_ROOT / FIXTURES_PREFIX).resolve() if is_checkout() else workdir() / "fixtures"


class ConfigError(ValueError):
    """A matrix config is invalid; the message names the file, key and allowed values."""


#: Upper bounds of counts in a matrix: far above any real run, low enough that a typo fails at
#: ``--check`` instead of running until it is killed.
MAX_FRAMES = 10_000_000  # about 6 days of radar at 20 Hz
MAX_SEED = 2**32 - 1
Name = Field(pattern=NAME_PATTERN, max_length=100)


class DatasetKind(str, Enum):
    """The built-in dataset kinds. A matrix's ``kind`` is one of these or the name of a dataset reader
    registered by an installed package (``ragnnarok.datasets`` entry points)."""

    PRESET = "preset"  # a simulator preset, simulated into data_root/<preset>
    NATIVE = "native"  # a folder of native .rseq sequences
    CPSL = "cpsl"  # the authors' per-frame layout: a trial folder or a folder of trial folders
    CARMEN = "carmen"  # a CARMEN laser log (.log / .log.gz)
    ROSBAG = "rosbag"  # a ROS 1 or ROS 2 bag
    SIMULATE = "simulate"  # simulator trials in any floor plans (files or built-in names), data_root/<name>


#: The kinds that simulate (every other kind names a dataset reader).
SIMULATED_KINDS = ("preset", "simulate")


def _dataset_kind(v: Any) -> str:
    from ragnnarok.data.readers import available_readers

    v = getattr(v, "value", v)
    allowed = [*SIMULATED_KINDS, *available_readers()]
    if not isinstance(v, str) or v not in allowed:
        raise ValueError(f"unknown dataset kind {v!r}; allowed: {allowed}")
    return v


class OdometryDrift(StrictConfig):
    """Seeded drift re-integrated into a log's odometry (for logs whose odometry is already corrected)."""

    scale_error: float = Field(0.02, ge=-0.5, le=0.5)
    yaw_drift_rad_per_m: float = Field(0.01, ge=-1.0, le=1.0)
    seed: int = Field(0, ge=0, le=MAX_SEED)


class DatasetConfig(StrictConfig):
    """One dataset of the matrix.

    ``groups`` maps a preset's splits to report groups (default: ``val`` -> seen, ``test`` ->
    unseen; the training split is never evaluated). For other kinds every sequence goes to
    ``group``. ``map``: the localization map: ``reference`` = ``maps_dir/<environment>.yaml``
    (built on demand for simulator environments), ``ground_truth`` = an occupancy map from the
    sequence's own lidar at its ground-truth poses (for real logs with corrected poses).
    """

    name: str = Name
    kind: Annotated[str, BeforeValidator(_dataset_kind)]
    preset: str | None = None
    path: str | None = None
    seed: int = Field(0, ge=0, le=MAX_SEED)
    groups: dict[str, str] = Field(default_factory=lambda: {"val": "seen", "test": "unseen"})
    group: str = "real"
    calibration: str | None = None
    odometry_drift: OdometryDrift | None = None
    map: Literal["reference", "ground_truth"] = "reference"
    map_resolution_m: float = Field(0.05, ge=0.005, le=2.0)
    frontends: list[str] | None = None  # labels of the matrix's front ends to run here (default: all)
    backends: list[str] | None = None  # labels of the matrix's back ends to run here (default: all)
    optional: bool = False  # skip with a note, instead of failing, where the path is absent
    # drop bad frames instead of failing (None: the reader's default; refused for native folders and bags)
    repair: bool | None = None
    # kind rosbag: which topics are which stream (radars with extrinsics, imu, odometry, lidar, ground truth)
    topics: "BagTopics | None" = None
    # evaluate only the first N frames of every sequence (for costly front ends; every front
    # end of the matrix sees the same frames)
    max_frames: int | None = Field(default=None, gt=1, le=MAX_FRAMES)
    sequences: list[str] | None = None  # glob patterns of the sequence names to evaluate (default: all)
    # kind simulate: floor plans (environment YAML files or globs, relative to the matrix file, or
    # built-in names), trials per plan, frames per trial, walking people per trial, the split the
    # trials belong to (mapped to a report group by ``groups``), with the paper preset's realism
    environments: list[str] | None = None
    trials: int = Field(1, ge=1, le=1000)
    frames: int = Field(600, ge=20, le=MAX_FRAMES)
    people: int = Field(2, ge=0, le=50)
    split: str = Field("test", pattern=NAME_PATTERN)

    @model_validator(mode="after")
    def _check(self) -> "DatasetConfig":
        from ragnnarok.sim.builtin import PRESETS

        if self.kind == DatasetKind.SIMULATE:
            if not self.environments:
                raise ValueError("environments: required for kind 'simulate' (floor-plan files, globs or "
                                 "built-in names)")
            if self.split not in self.groups:
                raise ValueError(f"split: {self.split!r} has no report group in groups {self.groups}")
        elif self.environments is not None:
            raise ValueError(f"environments: for kind 'simulate', not {self.kind!r}")
        if self.kind == DatasetKind.PRESET:
            if self.preset not in PRESETS:
                raise ValueError(f"preset: {self.preset!r} is not a preset; allowed: {list(PRESETS)}")
        elif not self.path and self.kind != DatasetKind.SIMULATE:
            raise ValueError(f"path: required for kind {self.kind!r}")
        if self.kind in SIMULATED_KINDS:
            if self.repair:
                raise ValueError(f"repair: not available for kind {self.kind!r}: simulated data has nothing to repair")
            return self
        from ragnnarok.data.readers import get_reader

        spec = get_reader(self.kind)
        for key, given in (("topics", self.topics), ("calibration", self.calibration)):
            if given is not None and key not in spec.options:
                raise ValueError(f"{key}: not an option of the {self.kind!r} reader (its options: {list(spec.options)})")
        if self.repair and spec.no_repair:
            raise ValueError(f"repair: not available for kind {self.kind!r}: {spec.no_repair}")
        return self


class _Sweepable(StrictConfig):
    params: dict[str, Any] = Field(default_factory=dict)
    sweep: dict[str, list[Any]] = Field(default_factory=dict)

    @model_validator(mode="after")
    def _sweeps_not_empty(self) -> "_Sweepable":
        for k, v in self.sweep.items():
            if not v:
                raise ValueError(f"sweep.{k}: an empty list of values (give at least one)")
            if k in self.params:
                raise ValueError(f"sweep.{k}: also set in params; give it in one place")
        return self


class FrontEndVariant(_Sweepable):
    """A registered front end with parameters; ``sweep`` maps a parameter to values (Cartesian product)."""

    name: str
    label: str | None = None
    optional: bool = False  # skip with a note where a file it names (e.g. a checkpoint) is absent


class BackendVariant(_Sweepable):
    """A registered back end (``ragnnarok backends`` lists them); ``params`` are its config's fields
    (nested ones as mappings, e.g. ``icp: {engine: kiss}``); ``sweep`` as for front ends;
    ``sequences``: glob patterns of sequence names to run it on (default: all); ``protocol``:
    how a localizer is started and scored (``tracking``, ``perturbed_start``, ``kidnapped``);
    ``preset``: named settings (``bench/presets/<kind>/<name>.yaml``) that ``params`` override."""

    kind: str
    label: str | None = None
    preset: str | None = None  # named settings (bench/presets/<kind>/<name>.yaml) under this entry's params
    sequences: list[str] | None = None
    protocol: ProtocolConfig = Field(default_factory=TrackingProtocol)


class LatencyConfig(StrictConfig):
    enabled: bool = True
    frames: int = Field(200, ge=1, le=100_000)
    radcloud_runs: int = Field(30, ge=1, le=10_000)
    radarhd_runs: int = Field(5, ge=1, le=1_000)


class MatrixConfig(StrictConfig):
    """The whole matrix. Relative paths resolve against ``base_dir`` (see :func:`load_matrix`)."""

    name: str = Name
    description: str = ""
    seed: int = Field(0, ge=0, le=MAX_SEED)
    data_root: str = "data"
    cache_dir: str = "cache"
    maps_dir: str = "maps"
    results_dir: str = "results"
    datasets: list[DatasetConfig] = Field(min_length=1)
    # empty where no back end needs clouds (external trajectories against a ground-truth file)
    frontends: list[FrontEndVariant] = Field(default_factory=list)
    backends: list[BackendVariant] = Field(default_factory=list)
    latency: LatencyConfig = Field(default_factory=lambda: LatencyConfig(enabled=False))
    figures: bool = True
    map_tolerance_m: float = Field(0.2, gt=0, le=10.0)  # occupied cells within this distance count as matched
    # how the reference maps of simulated environments are built from their mapping trial: lidar SLAM
    # (``slam``, the paper's procedure) or the same scans at the true poses (``ground_truth``: a control
    # that shows how much of a localization verdict is the map pipeline's)
    map_source: Literal["slam", "ground_truth"] = "slam"
    # the mapping run's route: ``random`` (a two-minute drive to random goals, the paper's kind of
    # mapping run) or ``coverage`` (a tour within 3 m of every part of the plan and back; decision 0026)
    map_route: Literal["random", "coverage"] = "random"
    # the name of a run beside this one (the same results folder) whose claims are this run's under a
    # control condition (bench/studies/generalisation_true_maps.yaml: the same trials in true-pose maps);
    # the environment-level section then shows each claim's verdict there beside this run's
    control: str | None = None
    # shipped components (their paths are in this repository or ../shared): a missing one is an
    # error unless the entry is optional; an optional one is skipped with a loud note
    base_dir: str | None = None


# ------------------------------------------------------------------------------------------ loading

def builtin_matrices() -> dict[str, Path]:
    """The matrices shipped in the package: ``quick``, ``paper``, ``real``, ``baselines``."""
    root = resources.files("bench")
    return {p.name[:-5]: Path(str(p)) for p in root.iterdir() if p.name.endswith(".yaml")}


def load_matrix(path_or_name: str | Path) -> MatrixConfig:
    """Load a matrix from a YAML file (relative paths against its folder), or a shipped one by name
    (``quick``, ``paper``, ``real``, ``baselines``; relative paths against the project root)."""
    p = Path(path_or_name)
    shipped = builtin_matrices()
    if p.exists() and p.is_file():
        base = p.resolve().parent
    elif str(path_or_name) in shipped:
        p, base = shipped[str(path_or_name)], PROJECT_ROOT
    else:
        raise ConfigError(f"{path_or_name}: no such file, and not a shipped matrix; shipped: {sorted(shipped)}")
    from ragnnarok.strict_yaml import load as load_yaml

    try:
        doc = load_yaml(p.read_text(), str(p))
    except yaml.YAMLError as e:
        raise ConfigError(f"{p}: not valid YAML: {e}") from None
    except ValueError as e:  # a repeated key, with both line numbers
        raise ConfigError(str(e)) from None
    if not isinstance(doc, dict):
        raise ConfigError(f"{p}: expected a mapping at the top level, found {type(doc).__name__}")
    if "base_dir" in doc:
        raise ConfigError(f"{p}: base_dir: set by the loader (the matrix file's folder), not in the file")
    if base == PROJECT_ROOT and str(path_or_name) in shipped:
        doc = _shipped_paths(doc)
    elif os.environ.get("RAGNNAROK_HOME"):  # --workdir: a user matrix's outputs go there too; inputs stay beside it
        doc = _outputs_under_workdir(doc, base, str(p))
    return parse_matrix({**doc, "base_dir": str(base)}, str(p))


def _outputs_under_workdir(doc: dict[str, Any], base: Path | None = None, src: str = "<matrix>") -> dict[str, Any]:
    """The relative output folders (data, cache, maps, results) of a matrix under :func:`workdir`.

    A folder the matrix file names inside the checkout's own working folder (``../../work/cache``
    from ``bench/studies/``) is the same folder under ``--workdir``; any other relative folder is
    taken relative to the working folder, and one that would leave it is an error naming the field."""
    out = dict(doc)
    home = workdir()
    checkout_work = (PROJECT_ROOT / CHECKOUT_WORKDIR).resolve()
    for k, default in (("data_root", "data"), ("cache_dir", "cache"), ("maps_dir", "maps"), ("results_dir", "results")):
        v = out.get(k, default)
        if not isinstance(v, str) or Path(v).is_absolute():
            continue
        beside = (base / v).resolve() if base is not None else None
        if beside is not None and beside.is_relative_to(checkout_work):
            out[k] = str(home / beside.relative_to(checkout_work))
            continue
        target = (home / v).resolve()
        if not target.is_relative_to(home):
            raise ConfigError(f"{src}: {k}: {v!r} leaves the working folder {home} (--workdir); give it relative "
                              "to that folder or as an absolute path")
        out[k] = str(target)
    return out


def _shipped_paths(doc: dict[str, Any]) -> dict[str, Any]:
    """A shipped matrix's paths: outputs under :func:`workdir`, fixtures under :func:`fixtures_dir`."""
    out = _outputs_under_workdir(doc)

    def fix(v: Any) -> Any:
        if isinstance(v, str) and v.startswith(FIXTURES_PREFIX + "/"):
            return str(fixtures_dir() / v[len(FIXTURES_PREFIX) + 1:])
        if isinstance(v, dict):
            return {k: fix(x) for k, x in v.items()}
        if isinstance(v, list):
            return [fix(x) for x in v]
        return v

    return {k: (fix(v) if k in ("datasets", "frontends") else v) for k, v in out.items()}


def _abs(base: Path, v: str | None) -> str | None:
    if v is None or Path(v).is_absolute():
        return v
    return str((base / v).resolve())


def parse_matrix(doc: dict[str, Any], src: str = "<matrix>") -> MatrixConfig:
    """Validate a matrix mapping, including every front end's and back end's parameters; relative
    paths become absolute against ``base_dir`` (default: the working folder)."""
    try:
        cfg = MatrixConfig.model_validate(doc)
    except ValidationError as e:
        raise ConfigError(format_validation_error(src, e, "invalid benchmark matrix", MatrixConfig)) from None
    cfg = _absolute_paths(cfg)
    fes, bes = resolve(cfg, src)  # every front end's and back end's parameters, unique labels
    fe_labels = list(dict.fromkeys(f.family for f in fes))
    be_labels = list(dict.fromkeys(b.family for b in bes))
    if not fes:
        needing = [b.label for b in bes if b.spec.needs_clouds]
        if not bes or needing:
            raise ConfigError(f"{src}: frontends: at least one front end is needed "
                              + (f"(back end(s) {needing} take clouds)" if needing else "(there is no back end either)"))
    for i, ds in enumerate(cfg.datasets):
        for key, wanted, have in (("frontends", ds.frontends, fe_labels), ("backends", ds.backends, be_labels)):
            for w in wanted or []:
                if w not in have:
                    raise ConfigError(f"{src}: datasets.{i}.{key}: {w!r} is not in the matrix; allowed: {have}")
    names = [d.name for d in cfg.datasets]
    if len(set(names)) != len(names):
        raise ConfigError(f"{src}: datasets: names must be unique, got {names}")
    return cfg


def _absolute_paths(cfg: MatrixConfig) -> MatrixConfig:
    from ragnnarok.frontends.discovery import available_frontends

    base = Path(cfg.base_dir or ".").resolve()
    specs = available_frontends()
    fes = []
    for fe in cfg.frontends:
        spec = specs.get(fe.name)
        if spec is None:
            fes.append(fe)
            continue

        def fix(d: dict[str, Any]) -> dict[str, Any]:
            return {k: (_abs(base, v) if isinstance(v, str) and is_path_field(spec.config_cls, k) else v)
                    for k, v in d.items()}

        fes.append(fe.model_copy(update={"params": fix(fe.params),
                                         "sweep": {k: [fix({k: x})[k] for x in v] for k, v in fe.sweep.items()}}))
    from ragnnarok.sim.builtin import BUILTIN

    def env_entry(e: str) -> str:
        return e if e in BUILTIN else str(_abs(base, e))

    from localizers.backends.discovery import available_backends

    bspecs = available_backends()
    bes = []
    for be in cfg.backends:  # path fields of back-end configs (an external back end's folder) too
        spec = bspecs.get(be.kind)
        if spec is None:
            bes.append(be)
            continue
        bes.append(be.model_copy(update={"params": {k: (_abs(base, v) if isinstance(v, str) and
                                                        is_path_field(spec.config_cls, k) else v)
                                                    for k, v in be.params.items()}}))
    dss = [d.model_copy(update={"path": _abs(base, d.path), "calibration": _abs(base, d.calibration),
                                "environments": [env_entry(e) for e in d.environments] if d.environments else None})
           for d in cfg.datasets]
    dirs = {k: _abs(base, getattr(cfg, k)) for k in ("data_root", "cache_dir", "maps_dir", "results_dir")}
    return cfg.model_copy(update={"frontends": fes, "backends": bes, "datasets": dss, "base_dir": str(base), **dirs})


def with_overrides(cfg: MatrixConfig, **dirs: str | Path | None) -> MatrixConfig:
    """``cfg`` with output folders replaced (``cache_dir=...``, ``results_dir=...``; relative to the
    working folder, as given on a command line)."""
    upd = {k: str(Path(v).resolve()) for k, v in dirs.items() if v is not None}
    return cfg.model_copy(update=upd)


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
    family: str = ""  # the matrix entry's label (before sweep suffixes)


@dataclasses.dataclass(frozen=True)
class ResolvedBackend:
    """One back-end variant: label (unique), registered name, validated config, protocol."""

    label: str
    name: str
    config: Any  # the spec's config class
    protocol: Any = dataclasses.field(default_factory=TrackingProtocol)
    sequences: tuple[str, ...] | None = None
    family: str = ""

    @property
    def spec(self):
        from localizers.backends.discovery import get_backend_spec

        return get_backend_spec(self.name)

    def applies_to(self, sequence: str) -> bool:
        return self.sequences is None or any(fnmatch.fnmatch(sequence, p) for p in self.sequences)


#: Bounds on every number in a front end's or back end's params: no real run needs a count above
#: ten million or a magnitude above a million (m, s, rad, or a ratio), so a typo fails at --check.
MAX_PARAM_COUNT = 10_000_000
MAX_PARAM_MAGNITUDE = 1e6


def _check_bounds(value: Any, path: str) -> None:
    if isinstance(value, bool):
        return
    if isinstance(value, int) and abs(value) > MAX_PARAM_COUNT:
        raise ConfigError(f"{path}: {value} is beyond any real run (counts are at most {MAX_PARAM_COUNT:,})")
    if isinstance(value, float) and abs(value) > MAX_PARAM_MAGNITUDE:
        raise ConfigError(f"{path}: {value:g} is beyond any real run (magnitudes are at most {MAX_PARAM_MAGNITUDE:g})")
    if isinstance(value, dict):
        for k, v in value.items():
            _check_bounds(v, f"{path}.{k}")
    elif isinstance(value, (list, tuple)):
        for i, v in enumerate(value):
            _check_bounds(v, f"{path}.{i}")


def _validate(cls: type, params: dict[str, Any], where: str) -> Any:
    """``where`` is ``"<src>: <key path>"``; errors name the full key path below it."""
    src, _, path = where.rpartition(": ")
    try:
        cfg = cls.model_validate(params)
    except ValidationError as e:
        raise ConfigError(format_validation_error(src or where, e, f"invalid {cls.__name__}", cls, path)) from None
    _check_bounds(cfg.model_dump(mode="python"), where)
    return cfg


def expand_frontend(fe: FrontEndVariant, where: str = "frontends") -> list[ResolvedFrontEnd]:
    from ragnnarok.frontends.discovery import available_frontends

    specs = available_frontends()
    if fe.name not in specs:
        raise ConfigError(f"{where}.name: unknown front end {fe.name!r}; allowed: {sorted(specs)}")
    out = []
    family = fe.label or fe.name
    for params, chosen in _product(fe.params, fe.sweep):
        cfg = _validate(specs[fe.name].config_cls, params, f"{where}.params")
        out.append(ResolvedFrontEnd(family + _suffix(chosen), fe.name, cfg.model_dump(), fe.optional, family))
    return out


def backend_family_label(be: BackendVariant, cfg: Any = None) -> str:
    """The label of a back-end entry (before sweep suffixes): its own, or the spec's family label
    from the base config, with the protocol kind appended where it is not ``tracking``."""
    from localizers.backends.discovery import get_backend_spec

    if be.label:
        return be.label
    spec = get_backend_spec(be.kind)
    base = spec.family_label(cfg if cfg is not None else spec.config_cls.model_validate(be.params))
    return base if be.protocol.kind == "tracking" else f"{base}/{be.protocol.kind}"


def expand_backend(be: BackendVariant, where: str = "backends") -> list[ResolvedBackend]:
    from localizers.backends.discovery import available_backends

    specs = available_backends()
    if be.kind not in specs:
        raise ConfigError(f"{where}.kind: unknown back end {be.kind!r}; allowed: {sorted(specs)}")
    spec = specs[be.kind]
    if be.preset is not None:
        from bench.presets import preset_params

        try:
            base = preset_params(be.kind, be.preset)
        except ValueError as e:
            raise ConfigError(f"{where}.preset: {e}") from None
        be = be.model_copy(update={"params": deep_merge(base, be.params), "preset": None})
    if be.protocol.kind != "tracking" and not spec.localizer:
        raise ConfigError(f"{where}.protocol: {be.protocol.kind!r} applies to localizers only; back end "
                          f"{be.kind!r} is not one (protocols apply to: {sorted(k for k, s in specs.items() if s.localizer)})")
    base_cfg = _validate(spec.config_cls, be.params, f"{where}.params")
    family = backend_family_label(be, base_cfg)
    out = []
    for params, chosen in _product({}, be.sweep):
        merged = dict(be.params)
        for k, v in params.items():
            merged = set_nested(merged, k, v)
        cfg = _validate(spec.config_cls, merged, f"{where}.params")
        out.append(ResolvedBackend(family + _suffix(chosen), be.kind, cfg, be.protocol,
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


def portable(value: Any, base: str | Path | None) -> Any:
    """``value`` with every absolute path string under ``base``'s parent written relative to ``base``
    (``/home/me/suite/work/maps`` -> ``work/maps``, ``/home/me/shared/x`` -> ``../shared/x``), recursively
    through lists and dicts, so that committed outputs carry no machine's folders."""
    if base is None:
        return value
    if isinstance(value, dict):
        return {k: portable(v, base) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return type(value)(portable(v, base) for v in value)
    if isinstance(value, (str, Path)) and os.path.isabs(str(value)):
        root = os.path.abspath(str(base))
        if os.path.abspath(str(value)).startswith(os.path.dirname(root) + os.sep) or os.path.abspath(str(value)) == root:
            return os.path.relpath(os.path.abspath(str(value)), root)
    return value


def dump_resolved(cfg: MatrixConfig) -> str:
    """The expanded config as YAML (every default filled in), written next to each run's results;
    paths relative to the matrix's folder (``base_dir``, written as ``.``)."""
    fes, bes = resolve(cfg)
    doc = cfg.model_dump(mode="json")
    doc["expanded"] = {"frontends": [dataclasses.asdict(f) for f in fes],
                       "backends": [{"label": b.label, "kind": b.name, "sequences": list(b.sequences or []) or None,
                                     "protocol": b.protocol.model_dump(mode="json"),
                                     "config": b.config.model_dump(mode="json")} for b in bes]}
    return yaml.safe_dump(portable(doc, cfg.base_dir), sort_keys=False)
