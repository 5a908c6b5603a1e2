"""Extension seams: outside back-end and front-end packages through the runner, a cache keyed by
the code that ran, labels from the current plan, typed metrics, strict configs, layering."""

from __future__ import annotations

import ast
import importlib
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from bench.run.config import ConfigError, parse_matrix
from bench.run.executors import LocalExecutor
from bench.run.runner import Runner, load_cells
from bench.report.write import write_report
from ragnnarok import codehash

ROOT = Path(__file__).resolve().parents[1]

DEMO = ROOT / "examples" / "plugin_demo"  # the README's plugin example, tested as it is


def _install(tmp_path: Path, monkeypatch, source: str | None = None, groups: tuple[str, ...] = ("ragnnarok.frontends",
             "ragnnarok.backends")) -> Path:
    """The demo package (optionally with changed source) outside this repository, with a real
    dist-info declaring the entry points of its pyproject.toml."""
    import tomllib

    pkg = tmp_path / "ragnnarok_plugin_demo"
    pkg.mkdir(exist_ok=True)
    src = (DEMO / "ragnnarok_plugin_demo" / "__init__.py").read_text() if source is None else source
    (pkg / "__init__.py").write_text(src)
    eps = tomllib.loads((DEMO / "pyproject.toml").read_text())["project"]["entry-points"]
    info = tmp_path / "ragnnarok_plugin_demo-0.1.0.dist-info"
    info.mkdir(exist_ok=True)
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: ragnnarok-plugin-demo\nVersion: 0.1.0\n")
    (info / "entry_points.txt").write_text("".join(f"[{g}]\n" + "".join(f"{k} = {v}\n" for k, v in eps[g].items())
                                                   for g in groups))
    (info / "RECORD").write_text("ragnnarok_plugin_demo/__init__.py,,\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    return pkg / "__init__.py"


def _demo_source() -> str:
    return (DEMO / "ragnnarok_plugin_demo" / "__init__.py").read_text()


@pytest.fixture
def registries():
    """Restore both registries (and the code digests' memo) after a test that installs plugins."""
    from conftest import restored_registries

    from localizers.backends import discovery as bd
    from localizers.backends import registry as br
    from ragnnarok.frontends import discovery as fd
    from ragnnarok.frontends import registry as fr

    with restored_registries((br._REGISTRY, bd._DISCOVERY), (fr._REGISTRY, fd._DISCOVERY)):
        yield


def _matrix(tiny_dataset: Path, tmp: Path, frontends, backends) -> dict:
    return {"name": "t", "cache_dir": str(tmp / "cache"), "results_dir": str(tmp / "results"),
            "maps_dir": str(ROOT / "maps"),
            "datasets": [{"name": "tiny", "kind": "native", "path": str(tiny_dataset)}],
            "frontends": frontends, "backends": backends}


def test_outside_backend_package_reaches_table3(tiny_dataset, tmp_path, monkeypatch, registries):
    from localizers.backends import available_backends, load_entry_points

    _install(tmp_path, monkeypatch, groups=("ragnnarok.backends",))
    assert "offset_odometry" in load_entry_points()
    spec = available_backends()["offset_odometry"]
    assert spec.source == "entry-point:ragnnarok-plugin-demo" and spec.trajectory and not spec.needs_map
    doc = _matrix(tiny_dataset, tmp_path, [{"name": "naive"}],
                  [{"kind": "offset_odometry", "sweep": {"offset_m": [0.25, 0.5]}}, {"kind": "dead_reckoning"}])
    with pytest.raises(ConfigError, match=r"backends.0.params.offset_m: Input should be a valid number"):
        parse_matrix({**doc, "backends": [{"kind": "offset_odometry", "params": {"offset_m": "far"}}]})
    s = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()
    assert s.failed == 0
    t3 = pd.read_csv(tmp_path / "results" / "t" / "tiny" / "table3.csv")
    rows = t3[t3.backend.str.startswith("offset_odometry")]
    assert set(rows.backend) == {"offset_odometry[offset_m=0.25]", "offset_odometry[offset_m=0.5]"}
    dr = t3[(t3.frontend == "odometry")].set_index("group")["ate_tr_mean"]
    for off in (0.25, 0.5):
        got = rows[rows.backend == f"offset_odometry[offset_m={off}]"].set_index("group")["ate_tr_mean"]
        # the offset adds to the dead-reckoning error; never less than the offset minus the drift
        assert (got > off - dr).all() and (got < off + dr + 1e-6).all()
    cells = load_cells(tmp_path / "results" / "t")
    assert (cells.loc[cells.backend_kind == "offset_odometry", "offset_m"].isin([0.25, 0.5])).all()


def test_a_backend_that_breaks_its_spec_fails_its_cell_loudly(tiny_dataset, tmp_path, monkeypatch, registries):
    from localizers.backends import load_entry_points

    broken = _demo_source().replace('metrics={"offset_m": self.cfg.offset_m}', "metrics={}")
    assert broken != _demo_source()
    _install(tmp_path, monkeypatch, broken, groups=("ragnnarok.backends",))
    load_entry_points()
    doc = _matrix(tiny_dataset, tmp_path, [{"name": "naive"}], [{"kind": "offset_odometry"}])
    s = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()
    cells = load_cells(tmp_path / "results" / "t")
    bad = cells[cells.backend_kind == "offset_odometry"]
    assert s.failed == 3 and bad.error.str.contains(r"did not report \['offset_m'\]").all()


def test_a_bad_backend_spec_is_refused_at_discovery(tmp_path, monkeypatch, registries):
    from localizers.backends import load_entry_points

    bad = _demo_source().replace("class Config(BackEndConfig):", "class Config:")
    assert bad != _demo_source()
    _install(tmp_path, monkeypatch, bad, groups=("ragnnarok.backends",))
    with pytest.raises(TypeError, match="offset_odometry.*Config attribute subclassing localizers.backends.BackEndConfig"):
        load_entry_points()


def test_changed_plugin_code_reruns_exactly_its_cells(tiny_dataset, tmp_path, monkeypatch, registries):
    from ragnnarok.frontends import load_entry_points

    src = _install(tmp_path, monkeypatch, groups=("ragnnarok.frontends",))
    load_entry_points()
    doc = _matrix(tiny_dataset, tmp_path, [{"name": "naive"}, {"name": "snr_threshold"}], [{"kind": "ekf"}])
    s1 = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()
    assert (s1.computed, s1.cached) == (12, 0)
    before = load_cells(tmp_path / "results" / "t").set_index("cell_id")
    # the plugin's process() changes (its distribution's version does not): its cells must rerun
    changed = _demo_source().replace("keep = p[:, 4] >= self.cfg.min_snr_db", "keep = p[:, 4] >= self.cfg.min_snr_db + 10")
    assert changed != _demo_source()
    src.write_text(changed)
    mod = importlib.reload(sys.modules["ragnnarok_plugin_demo"])
    from ragnnarok.frontends import registry

    registry._REGISTRY["snr_threshold"] = registry.FrontEndSpec("snr_threshold", mod.SnrThreshold, mod.SnrThreshold.Config,
                                                                "entry-point:ragnnarok-plugin-demo")
    codehash.clear_caches()  # a new process would start with an empty memo
    s2 = Runner(parse_matrix(doc), LocalExecutor(1), progress=False, report=write_report).run()
    assert (s2.computed, s2.cached) == (6, 6)  # the plugin's 3 point-cloud + 3 EKF cells, nothing of naive
    after = load_cells(tmp_path / "results" / "t").set_index("cell_id")
    plug = [c for c in after.index if "/snr_threshold/" in c and c.endswith("pointcloud")]
    assert (after.loc[plug, "avg_points"] < before.loc[plug, "avg_points"]).all()
    assert after.loc[after.frontend == "naive", "cached"].all()


def test_relabelled_frontend_on_a_shared_cache_shows_the_new_label(tiny_dataset, tmp_path):
    doc = _matrix(tiny_dataset, tmp_path, [{"name": "naive"}, {"name": "ragnnarok_grid", "label": "grid_a"}],
                  [{"kind": "ekf"}])
    Runner(parse_matrix(doc), LocalExecutor(2), progress=False, report=write_report).run()
    doc["frontends"][1]["label"] = "grid_b"
    s = Runner(parse_matrix(doc), LocalExecutor(2), progress=False, report=write_report).run()
    assert s.computed == 0 and s.cached == 12  # same computation: every cell from the cache
    cells = load_cells(tmp_path / "results" / "t")
    assert "grid_b" in set(cells.frontend) and "grid_a" not in set(cells.frontend)
    assert all("/grid_b/" in c for c in cells.cell_id if "grid" in c)
    t2 = pd.read_csv(tmp_path / "results" / "t" / "tiny" / "table2.csv")
    assert "grid_b" in set(t2.frontend) and "grid_a" not in set(t2.frontend)


def test_nis_and_every_promised_metric_reach_metrics_csv(tiny_dataset, tmp_path):
    from localizers.backends.ekf import EKF_REPORTS

    doc = _matrix(tiny_dataset, tmp_path, [{"name": "lidar"}], [{"kind": "ekf"}])
    Runner(parse_matrix(doc), LocalExecutor(2), progress=False, report=write_report).run()
    m = pd.read_csv(tmp_path / "results" / "t" / "metrics.csv")
    ekf = m[m.backend_kind == "ekf"]
    for name in EKF_REPORTS:
        assert (ekf.metric == name).sum() == 3, name
    nis = ekf[ekf.metric == "nis_mean"]["value"]
    assert np.isfinite(nis).all() and (nis > 0).all()


@pytest.mark.parametrize("params, expected", [
    ({"motion_model": "magic"}, "backends.0.params.motion_model: 'magic' is not allowed; allowed: ['velocity', "
                                "'odometry_increment']"),
    ({"gate_probability": 7}, "backends.0.params.gate_probability: Input should be less than 1"),
    ({"gate_probability": True}, "backends.0.params.gate_probability: Input should be a valid number"),
    ({"r_sigma": [0.5, -0.5, 0.2]}, "backends.0.params.r_sigma.1: Input should be greater than 0"),
    ({"icp": {"min_pairs": 7.5}}, "backends.0.params.icp.min_pairs: Input should be a valid integer"),
    ({"icp": {"enigne": "p2p"}}, "backends.0.params.icp.enigne: unknown key for ICPConfig; allowed: ["),
])
def test_backend_configs_are_strict(tiny_dataset, tmp_path, params, expected):
    doc = _matrix(tiny_dataset, tmp_path, [{"name": "naive"}], [{"kind": "ekf", "params": params}])
    with pytest.raises(ConfigError) as e:
        parse_matrix(doc, "m.yaml")
    assert expected in str(e.value), str(e.value)


@pytest.mark.parametrize("backend, expected", [
    ({"kind": "slam", "params": {"scan": {"submap_keyframes": 2.5}}}, "backends.0.params.scan.submap_keyframes: Input should be a valid integer"),
    ({"kind": "ekf", "sweep": {"gate_probability": []}}, "backends.0.sweep.gate_probability: an empty list of values"),
    ({"kind": "slam", "protocol": {"kind": "kidnapped"}}, "protocol: 'kidnapped' applies to localizers only"),
    ({"kind": "ekf", "protocol": {"kind": "teleport"}}, "backends.0.protocol: 'teleport' is not allowed"),
    ({"kind": "ekf", "protocol": {"kind": "kidnapped", "magnitudes": []}}, "magnitudes: Tuple should have at least 1 item"),
])
def test_matrix_entries_are_strict(tiny_dataset, tmp_path, backend, expected):
    doc = _matrix(tiny_dataset, tmp_path, [{"name": "naive"}], [backend])
    with pytest.raises(ConfigError) as e:
        parse_matrix(doc, "m.yaml")
    assert expected in str(e.value), str(e.value)


#: Which top-level parts each part of the suite may import (data flows one way: data -> front end ->
#: back end -> metrics -> report). Unlisted project modules are not allowed at all.
LAYERS = {
    "ragnnarok": set(),  # the package's own __init__ (its version)
    "ragnnarok.config": set(), "ragnnarok.geometry": {"ragnnarok.stable_math"}, "ragnnarok.codehash": set(), "ragnnarok.stats": set(),
    "ragnnarok.plugins": set(), "ragnnarok.ego_velocity": set(), "ragnnarok.hardware": set(), "ragnnarok.inertial": {"ragnnarok.stable_math"},
    "ragnnarok.selection": {"ragnnarok.numba_cache"}, "ragnnarok.numba_cache": set(),
    # the C library's transcendental functions as ufuncs (decision 0025), under everything that must
    # give the same bits on every CPU
    "ragnnarok.stable_math": {"ragnnarok._stable_math_kernels"}, "ragnnarok._stable_math_kernels": {"ragnnarok.numba_cache"},
    "ragnnarok.data": {"ragnnarok.config", "ragnnarok.geometry", "ragnnarok.plugins"},
    "ragnnarok.metrics": {"ragnnarok.plugins", "ragnnarok.ego_velocity", "ragnnarok.inertial"},  # the registry and label-free metrics
    "ragnnarok.odometry": {"ragnnarok.data", "ragnnarok.geometry", "ragnnarok.stable_math"},
    "ragnnarok.sim": {"ragnnarok.config", "ragnnarok.data", "ragnnarok.geometry", "ragnnarok.codehash",
                      "ragnnarok.stable_math"},
    "ragnnarok.adc": {"ragnnarok.data", "ragnnarok.geometry", "ragnnarok.sim"},
    "ragnnarok.pipeline": {"ragnnarok.data", "ragnnarok.geometry", "ragnnarok.odometry", "ragnnarok.selection",
                           "ragnnarok.numba_cache"},
    "ragnnarok.models": {"ragnnarok.config", "ragnnarok.data", "ragnnarok.geometry", "ragnnarok.odometry",
                         "ragnnarok.pipeline", "ragnnarok.adc", "ragnnarok.codehash", "ragnnarok.hardware"},
    "ragnnarok.frontends": {"ragnnarok.config", "ragnnarok.data", "ragnnarok.geometry", "ragnnarok.odometry",
                            "ragnnarok.pipeline", "ragnnarok.models", "ragnnarok.adc", "ragnnarok.plugins",
                            "ragnnarok.ego_velocity",
                            # the baselines' int8 calibration frames: a simulated training-environment trial
                            "ragnnarok.sim", "ragnnarok.codehash"},
    "ragnnarok.eval": {"ragnnarok.data", "ragnnarok.geometry", "ragnnarok.frontends", "ragnnarok.models", "ragnnarok.pipeline",
                       "ragnnarok.stats"},
    "ragnnarok.plot": {"ragnnarok.data", "ragnnarok.geometry", "ragnnarok.sim"},
    "localizers": {"ragnnarok.config", "ragnnarok.data", "ragnnarok.geometry", "ragnnarok.odometry", "ragnnarok.stats",
                   "ragnnarok.plugins", "ragnnarok.ego_velocity", "ragnnarok.inertial", "ragnnarok.selection",
                   "ragnnarok.numba_cache", "ragnnarok.stable_math"},
    "bench": {"ragnnarok", "localizers"},
}


PROJECT_PACKAGES = ("ragnnarok", "localizers", "bench")


def _part(mod: str) -> str:
    for p in sorted(LAYERS, key=len, reverse=True):
        if mod == p or mod.startswith(p + "."):
            return p
    return mod


def test_layering_is_one_way():
    bad = []
    for pkg in ("ragnnarok", "localizers", "bench"):
        for f in sorted((ROOT / pkg).rglob("*.py")):
            mod = ".".join(f.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")
            mine = _part(mod)
            allowed = LAYERS[mine]
            for node in ast.walk(ast.parse(f.read_text())):
                names = []
                if isinstance(node, ast.Import):
                    names = [a.name for a in node.names]
                elif isinstance(node, ast.ImportFrom) and node.module in PROJECT_PACKAGES and not node.level:
                    names = [f"{node.module}.{a.name}" for a in node.names]  # from ragnnarok import stable_math
                elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
                    names = [node.module]
                for n in names:
                    if n.split(".")[0] not in ("ragnnarok", "localizers", "bench"):
                        continue
                    target = _part(n)
                    if target == mine or target in allowed or any(target.startswith(a + ".") for a in allowed) \
                            or (n == "ragnnarok" and "ragnnarok" in allowed):
                        continue
                    bad.append(f"{mod} imports {n}")
    assert not bad, "\n".join(bad)


def test_a_backend_cell_digests_its_own_backend_code_not_every_registered_one():
    """A change to the SLAM module must not invalidate the EKF cells (and so on): each back end's
    cell digest covers its own module and what it imports, not the built-in registry's imports of
    every other back end (a whole paper matrix once reran after a SLAM-only refactor)."""
    from bench.run.config import ResolvedBackend
    from localizers.backends.discovery import available_backends
    from localizers.protocols import KidnappedProtocol

    specs = {n: s for n, s in available_backends().items() if s.source == "builtin"}
    assert {"ekf", "slam", "mapping", "dead_reckoning"} <= set(specs)
    modules = {n: s.cls.__module__ for n, s in specs.items()}
    for name, spec in specs.items():
        protocols = [None, KidnappedProtocol()] if spec.localizer else [None]
        for protocol in protocols:
            be = ResolvedBackend(name, name, spec.config_cls(), *([protocol] if protocol else []))
            closure = set(codehash.code_modules(*Runner.backend_roots(be)))
            assert modules[name] in closure
            others = {m for n, m in modules.items() if n != name and m != modules[name]}
            assert not (closure & others), (name, protocol, sorted(closure & others))


def test_a_cell_digests_the_icp_engine_its_config_selects_and_no_other():
    """The ICP engine is chosen by a string in the config, so no import names it: the config
    declares it (ICPConfig.selected_code) and the cell digest follows. An edit to the laser
    logs' point-to-line ICP must not rerun the EKF cells that use point-to-point ICP or KISS-ICP."""
    from bench.run.config import ResolvedBackend
    from localizers.backends.discovery import get_backend_spec
    from localizers.icp.base import ENGINES, ICPConfig, make_matcher

    engines = {e: ENGINES[e].partition(":")[0] for e in ENGINES}
    ekf = get_backend_spec("ekf")
    for engine, module in engines.items():
        be = ResolvedBackend("ekf", "ekf", ekf.config_cls(icp=ICPConfig(engine=engine)))
        closure = set(codehash.code_modules(*Runner.backend_roots(be)))
        assert module in closure, engine
        others = set(engines.values()) - {module, "localizers.icp.p2p"}  # the batched EKF uses p2p itself
        assert not (closure & others), (engine, sorted(closure & others))
    slam = ResolvedBackend("slam", "slam", get_backend_spec("slam").config_cls())
    assert engines["p2l"] in set(codehash.code_modules(*Runner.backend_roots(slam)))
    # what make_matcher builds is what the config declares
    square = np.array([[x, y] for x in np.linspace(0, 4, 41) for y in (0.0, 4.0)] +
                      [[x, y] for y in np.linspace(0, 4, 41) for x in (0.0, 4.0)])
    for engine in engines:
        try:
            m = make_matcher(ICPConfig(engine=engine), square)
        except ImportError:  # open3d where its wheel is missing
            continue
        assert type(m).__module__ in ICPConfig(engine=engine).selected_code(), engine


def test_named_settings_are_defined_once_and_matrices_name_them():
    """A matrix entry's `preset` is the same YAML file library code loads: the shipped matrices resolve
    to the configs their presets define, and an unknown preset is an error naming the allowed ones."""
    from bench.run.config import ConfigError, load_matrix, parse_matrix, resolve
    from bench.run.logs import SPARSE_LOG_EKF
    from bench.reference_map import REFERENCE_MAP_SLAM, SIMULATOR_SLAM
    from bench.presets import available_presets, preset_params

    assert set(available_presets("slam")) >= {"simulator", "reference_map", "radar_simulator"}
    assert SIMULATOR_SLAM == preset_params("slam", "simulator")
    assert REFERENCE_MAP_SLAM == preset_params("slam", "reference_map")
    _, bes = resolve(load_matrix("quick"))
    slam = next(b for b in bes if b.name == "slam")
    from localizers.backends.slam import SLAMConfig

    assert slam.config == SLAMConfig(**preset_params("slam", "radar_simulator"))
    _, bes = resolve(load_matrix("real"))
    ekf = next(b for b in bes if b.name == "ekf")
    assert ekf.config == SPARSE_LOG_EKF.model_copy(update={"icp": SPARSE_LOG_EKF.icp.model_copy(update={"engine": "p2p"})})
    with pytest.raises(ConfigError, match=r"backends\.0\.preset: unknown slam preset 'nope'; allowed: \["):
        parse_matrix({"name": "x", "datasets": [{"name": "d", "kind": "preset", "preset": "quick"}],
                      "frontends": [{"name": "naive"}], "backends": [{"kind": "slam", "preset": "nope"}]}, "m.yaml")


def _bench_imports() -> dict[str, set[str]]:
    """Each ``bench`` module's imports of other ``bench`` modules (top level and inside functions)."""
    graph: dict[str, set[str]] = {}
    mods = {".".join(f.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__"): f
            for f in (ROOT / "bench").rglob("*.py")}
    for mod, f in mods.items():
        deps = set()
        for node in ast.walk(ast.parse(f.read_text())):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
                names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            deps |= {n for n in names if n in mods and n != mod and n != "bench"}
        graph[mod] = deps
    return graph


def test_no_import_circle_inside_bench():
    """Execution and presentation one way: no module of ``bench`` reaches itself through its imports
    (a package's ``__init__`` that only names its commands excepted: ``bench.cli``)."""
    graph = _bench_imports()
    circles = []
    for start in sorted(graph):
        stack, seen = [(start, (start,))], set()
        while stack:
            node, path = stack.pop()
            for d in sorted(graph.get(node, ())):
                if d == start:
                    circles.append(" -> ".join(path + (d,)))
                elif d not in seen and not d.startswith("bench.cli"):
                    seen.add(d)
                    stack.append((d, path + (d,)))
    assert not circles, "\n".join(sorted(set(circles))[:20])


#: bench's rooms, bottom to top; a module imports only from its own room and the rooms below it.
#: The shared modules (records, cache, presets, palette, scoring, reference_map) are bench's own
#: top-level files (decision 0029).
ROOMS = ("shared", "run", "analysis", "report", "workflows", "cli")
#: What the report room may take from the run room: the typed config of the run it reports on, the
#: sequence records its sections are about and what it read of them (readers of a results folder),
#: nothing that computes.
REPORT_READS_FROM_RUN = {"bench.run.config", "bench.run.datasets", "bench.run.manifest",
                         "bench.run.report_inputs"}


def _room(mod: str) -> str:
    parts = mod.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in ROOMS else "shared"


def test_bench_rooms_import_one_way():
    """run -> analysis -> report -> workflows -> cli, each importing only from the rooms below it;
    the report room reads only configs and sequence records from the run room (the runner takes
    its report stage as an argument instead of importing it)."""
    graph = _bench_imports()
    assert {_room(m) for m in graph} == set(ROOMS), sorted({_room(m) for m in graph})  # every room is there
    upward = [f"{m} -> {d}" for m, deps in graph.items() for d in deps
              if ROOMS.index(_room(d)) > ROOMS.index(_room(m))]
    assert not upward, upward
    report_from_run = sorted({d for m, deps in graph.items() if _room(m) == "report" for d in deps
                              if _room(d) == "run" and d != "bench.run"})
    assert set(report_from_run) <= REPORT_READS_FROM_RUN, report_from_run
    shared = sorted(m for m in graph if _room(m) == "shared" and m != "bench")
    assert shared == ["bench.cache", "bench.palette", "bench.presets", "bench.records", "bench.reference_map",
                      "bench.scoring"], shared
