"""``ragnnarok bench M --check``: what a matrix would run, without running anything.

Lists the datasets with their sequence counts (presets from their definition, folders and
files from what is on disk), the front-end and back-end variants, the number of cells, every
skip with its reason (an optional dataset or front end whose file is absent) and every input
path that does not exist (which would fail the run).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from bench.run.config import DatasetConfig, DatasetKind, MatrixConfig, resolve


@dataclass
class PlanCheck:
    sequences: dict[str, int] = field(default_factory=dict)
    frontends: list[str] = field(default_factory=list)
    backends: list[str] = field(default_factory=list)
    cells: int = 0
    skipped: list[str] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)
    maps: dict[str, str] = field(default_factory=dict)  # environment -> 'current', 'to build', 'found'
    poor_maps: list[str] = field(default_factory=list)  # maps below the stated quality, with why
    unreachable: list[str] = field(default_factory=list)  # plan regions the robot cannot reach (warnings)
    plans_checked: set[str] = field(default_factory=set)

    @property
    def ok(self) -> bool:
        return not self.missing


def _sequence_envs(ds: DatasetConfig) -> dict[str, tuple[str, str | None]] | None:
    """``{sequence: (environment, floor-plan file or None)}`` as far as known before running (None: the
    path is absent; environments of converted sources are not known before conversion: '')."""
    from ragnnarok.sim.builtin import BUILTIN, builtin_path

    if ds.kind == DatasetKind.SIMULATE:
        from ragnnarok.sim.dataset import resolve_environments

        files = resolve_environments(ds.environments)
        return {f"{e}_t{i:02d}": (e, f) for e, f in files.items() for i in range(ds.trials)}
    if ds.kind == DatasetKind.PRESET:
        from ragnnarok.sim.builtin import make_preset
        from ragnnarok.sim.dataset import trial_name

        return {trial_name(t): (t.environment, str(builtin_path(t.environment)))
                for t in make_preset(ds.preset, ds.seed).trials if t.split in ds.groups}
    names = _sequence_names(ds)
    if names is None:
        return None
    if ds.kind == DatasetKind.NATIVE:
        from ragnnarok.data import store

        p = Path(ds.path)
        out = {}
        for n in names:
            q = p if store.is_sequence_dir(p) else p / f"{n}{store.SUFFIX}"
            try:
                env = store.load(q).meta.environment
            except Exception:  # noqa: BLE001  (unreadable: the run will say so)
                env = ""
            out[n] = (env, str(builtin_path(env)) if env in BUILTIN else None)
        return out
    return {n: ("", None) for n in names}


def _sequence_names(ds: DatasetConfig) -> list[str] | None:
    """Sequence names of a dataset as far as they are known before running (None: path absent)."""
    if ds.kind == DatasetKind.SIMULATE:
        envs = _sequence_envs(ds)
        return None if envs is None else list(envs)
    if ds.kind == DatasetKind.PRESET:
        from ragnnarok.sim.builtin import make_preset
        from ragnnarok.sim.dataset import trial_name

        return [trial_name(t) for t in make_preset(ds.preset, ds.seed).trials if t.split in ds.groups]
    p = Path(ds.path)
    if not p.exists():
        return None
    if ds.kind == DatasetKind.NATIVE:
        from ragnnarok.data import store

        return [p.stem] if store.is_sequence_dir(p) else [q.stem for q in sorted(p.glob(f"*{store.SUFFIX}"))]
    from ragnnarok.data.errors import DataError
    from ragnnarok.data.readers import get_reader

    try:
        return [q.name.split(".")[0] for q in get_reader(ds.kind).recordings(p)]
    except DataError:  # nothing readable there: the run will say so
        return []


def check_matrix(cfg: MatrixConfig) -> PlanCheck:
    from ragnnarok.frontends.base import UsesFiles
    from ragnnarok.frontends.discovery import create_frontend

    out = PlanCheck()
    fes, bes = resolve(cfg)
    usable = []
    for fe in fes:
        try:
            inst = create_frontend(fe.name, fe.params)
            paths = [Path(p) for p in inst.artifact_paths()] if isinstance(inst, UsesFiles) else []
            absent = [p for p in paths if not p.exists()]
            if absent:
                raise FileNotFoundError(f"{absent[0]} not found")
            usable.append(fe)
        except (FileNotFoundError, ValueError, OSError) as e:  # absent, unreadable or not a checkpoint
            from bench.run.runner import first_line

            (out.skipped if fe.optional else out.missing).append(f"front end {fe.label}: {first_line(e)}")
    out.frontends = [f.label for f in usable]
    out.backends = [b.label for b in bes]
    for ds in cfg.datasets:
        for what, path in (("path", ds.path), ("calibration", ds.calibration)):
            if path and not Path(path).exists():
                (out.skipped if ds.optional and what == "path" else out.missing).append(
                    f"dataset {ds.name}: {what} {path} does not exist")
        try:
            envs = _sequence_envs(ds)
        except Exception as e:  # noqa: BLE001  (a glob that matches nothing, a file that is no plan)
            out.missing.append(f"dataset {ds.name}: {e}")
            continue
        if envs is None:
            continue
        if ds.kind == DatasetKind.SIMULATE:
            _check_reachability(out, {f for _, f in envs.values() if f})
        names = list(envs)
        if ds.sequences is not None:
            import fnmatch

            names = [n for n in names if any(fnmatch.fnmatch(n, p) for p in ds.sequences)]
        out.sequences[ds.name] = len(names)
        mine_fe = [f for f in usable if ds.frontends is None or f.family in ds.frontends]
        for name in names:
            mine_be = [b for b in bes if (ds.backends is None or b.family in ds.backends) and b.applies_to(name)]
            with_clouds = sum(b.spec.needs_clouds for b in mine_be)
            out.cells += len(mine_fe) * (1 + with_clouds) + (len(mine_be) - with_clouds)
            if ds.map == "reference" and any(b.spec.needs_map for b in mine_be):
                _check_map(cfg, out, ds.name, name, *envs[name])
    return out


def _check_reachability(out: PlanCheck, plan_files: set[str]) -> None:
    """Warn, per plan file, of every region the robot fits in but cannot reach (each plan once)."""
    from ragnnarok.sim.builtin import load_environment
    from ragnnarok.sim.reachability import reachability_warnings

    for f in sorted(plan_files - out.plans_checked):
        out.unreachable += reachability_warnings(load_environment(f), f)
    out.plans_checked |= plan_files


def _check_map(cfg: MatrixConfig, out: PlanCheck, ds: str, seq: str, env: str, env_file: str | None) -> None:
    """Record whether ``env``'s reference map is current, will be built, or cannot exist (missing)."""
    import json

    from bench.run.maps import map_is_current, reference_seed
    from bench.reference_map import map_key, map_quality

    if not env or env in out.maps:
        return
    side = Path(cfg.maps_dir) / f"{env}.json"
    have = (Path(cfg.maps_dir) / f"{env}.yaml").exists()
    info = json.loads(side.read_text()) if side.exists() else {}
    if env_file:
        key = map_key(env, cfg.seed, 0.05, cfg.map_source, env_file, cfg.map_route)
        here = map_is_current(Path(cfg.maps_dir), env, key)
        seed = None if here else reference_seed(env, key)
        if seed is not None:  # the committed map is this computation: copied, not rebuilt
            info = json.loads(seed.with_suffix(".json").read_text())
        out.maps[env] = "current" if here else "current (committed)" if seed is not None else "to build"
    elif have:
        out.maps[env] = "found"
    else:
        out.missing.append(f"dataset {ds}: {seq} is in environment {env!r}, which has no reference map in "
                           f"{cfg.maps_dir} and no floor plan to build one, so its map-based cells could not run")
        return
    why = map_quality(info) if out.maps[env] != "to build" else []
    if why:
        out.poor_maps.append(f"{env}: " + "; ".join(why))


def check_plan(cfg: MatrixConfig, show_config: bool = False) -> str:
    """The text ``--check`` prints."""
    from bench.run.config import dump_resolved

    c = check_matrix(cfg)
    lines = [f"matrix {cfg.name}: {c.cells} cells",
             "datasets: " + ", ".join(f"{k} ({v} sequences)" for k, v in c.sequences.items()),
             f"front ends ({len(c.frontends)}): {', '.join(c.frontends)}",
             f"back ends ({len(c.backends)}): {', '.join(c.backends) or '-'}",
             f"results: {Path(cfg.results_dir) / cfg.name}; cache: {cfg.cache_dir}"]
    if 0 < len(c.maps) <= 3:  # each with its state
        lines.append("reference maps: " + ", ".join(f"{e} ({st})" for e, st in sorted(c.maps.items())))
    elif c.maps:  # grouped by state, each name once
        by: dict[str, list[str]] = {}
        for e, st in sorted(c.maps.items()):
            by.setdefault(st, []).append(e)
        lines.append("reference maps: " + "; ".join(f"{len(es)} {st}: {', '.join(es)}" for st, es in by.items()))
    lines += [f"reference map below quality: {m}" for m in c.poor_maps]
    lines += [f"warning: {u}" for u in c.unreachable]
    lines += [f"skipped: {s}" for s in c.skipped]
    lines += [f"missing (the run would fail): {m}" for m in c.missing]
    if show_config:
        lines += ["", dump_resolved(cfg)]
    return "\n".join(lines)
