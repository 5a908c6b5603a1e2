"""Reference maps per environment on disk: built where stale, copied from the committed ones
where those are the same computation, loaded for the back ends.

Maps are ROS map_server files ``<maps_dir>/<env>.yaml`` + ``.pgm``, with ``<env>.json`` beside
each: how it was built (source, seed, the SLAM trajectory's ATE against the truth, its quality)
and :func:`bench.reference_map.map_key`, the key of the computation. A map whose key differs
from the current one is rebuilt (:mod:`bench.reference_map`), so a map from older code is never
used; a checkout's committed ``maps/`` with the current key is copied instead of rebuilt.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from bench.reference_map import BUILTIN, MapRoute, MapSource, build_reference_map, map_key
from localizers.mapping.occupancy import OccupancyMap
from localizers.tools.map_server import load_map, save_map
from ragnnarok.data.atomic import atomic_write_text


def build_reference_maps(out: str | Path = "maps", seed: int = 0, resolution: float = 0.05,
                         envs: tuple[str, ...] = BUILTIN, force: bool = False,
                         source: MapSource = "slam", progress: bool = False,
                         env_files: dict[str, str] | None = None, workers: int | None = 1,
                         route: MapRoute = "random") -> dict[str, Path]:
    """Build (or reuse, where its key is current) the reference map of every environment in ``envs``
    (built-in names, or names with their floor-plan file in ``env_files``).

    With ``progress``, one bar (a plain line outside a terminal) counts the maps that have to be
    built: each is a 2,400-frame simulation and a lidar SLAM run, about 3 minutes on one core (a
    ``coverage`` route takes as many frames as its tour, up to five times that).
    """
    from bench.run.progress import progress as bar

    out = Path(out)
    paths = {env: out / f"{env}.yaml" for env in envs}
    stale = []
    for env in envs:
        key = map_key(env, seed, resolution, source, (env_files or {}).get(env), route)
        if force or not (map_is_current(out, env, key) or _seed_from_reference(out, env, key)):
            stale.append((env, key))
    if not stale:
        return paths
    names = [e for e, _ in stale]  # a log line names up to three, else counts them (each line repeats the label)
    pb = bar(len(stale), f"reference maps ({', '.join(names) if len(names) <= 3 else f'{len(names)} environments'})",
             enabled=progress)
    jobs = [(env, seed, resolution, source, (env_files or {}).get(env), route) for env, _ in stale]
    workers = min(len(jobs), workers or os.cpu_count() or 1)
    if workers > 1:  # one map per process, one native thread each (as the benchmark workers)
        from concurrent.futures import ProcessPoolExecutor, as_completed

        from bench.run.executors import _die_with_parent

        ex = ProcessPoolExecutor(workers, initializer=_die_with_parent, initargs=(os.getpid(),))
        try:
            futs = {ex.submit(_build_one, *j): k for k, j in enumerate(jobs)}
            for f in as_completed(futs):
                env, key = stale[futs[f]]
                m, info = f.result()
                save_map(m, paths[env])
                atomic_write_text(out / f"{env}.json", json.dumps({**info, "key": key}, indent=1))
                pb.update()
        finally:  # Ctrl-C / SIGTERM / an error: stop the workers now, not after their maps
            for proc in list(getattr(ex, "_processes", {}).values()):
                if proc.is_alive():
                    proc.terminate()
            ex.shutdown(wait=True, cancel_futures=True)
    else:
        for (env, key), j in zip(stale, jobs):
            m, info = _build_one(*j)
            save_map(m, paths[env])
            atomic_write_text(out / f"{env}.json", json.dumps({**info, "key": key}, indent=1))
            pb.update()
    pb.close()
    return paths


def map_is_current(folder: Path, env: str, key: str) -> bool:
    """Whether ``folder`` holds ``env``'s map (``.yaml``, ``.pgm``, ``.json``) made under ``key``."""
    side = folder / f"{env}.json"
    try:
        return (folder / f"{env}.yaml").exists() and json.loads(side.read_text()).get("key") == key
    except (OSError, ValueError):
        return False


def reference_seed(env: str, key: str) -> Path | None:
    """The committed map of ``env`` (a checkout's ``maps/``) if it was made under ``key``, else ``None``."""
    from bench.run.config import reference_dir

    ref = reference_dir()
    return ref / "maps" / f"{env}.yaml" if ref is not None and map_is_current(ref / "maps", env, key) else None


def _seed_from_reference(out: Path, env: str, key: str) -> bool:
    """Copy ``env``'s committed map into ``out`` where its key is the current one (the same
    computation: no rebuild, and the committed files are never written); whether it did."""
    import shutil

    src = reference_seed(env, key)
    if src is None or src.parent.resolve() == out.resolve():
        return False
    out.mkdir(parents=True, exist_ok=True)
    for ext in (".pgm", ".yaml", ".json"):  # the .json (with the key) last: a half copy is not current
        tmp = out / f".{env}{ext}.tmp-{os.getpid()}"
        shutil.copyfile(src.with_suffix(ext), tmp)
        os.replace(tmp, out / f"{env}{ext}")
    return True


def _build_one(env: str, seed: int, resolution: float, source: MapSource, env_file: str | None,
               route: MapRoute = "random"):
    return build_reference_map(env, seed, resolution, source, env_file, route)


def reference_map(env: str, maps_dir: str | Path = "maps", env_file: str | None = None) -> OccupancyMap:
    p = Path(maps_dir) / f"{env}.yaml"
    if not p.exists():
        build_reference_maps(maps_dir, envs=(env,), env_files={env: env_file} if env_file else None)
    return load_map(p)
