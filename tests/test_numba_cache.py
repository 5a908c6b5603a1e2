"""numba's cache is named by the compiled sources, so an edited callee is never served stale from it.

Each run is a fresh process (as a later run of the suite is): a package whose cached caller
calls a cached callee in another file; after an edit to the callee alone, the caller's result
is the new callee's."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from pathlib import Path

RUN = """
import sys
from pathlib import Path
from ragnnarok.numba_cache import configure
folder = configure((Path(sys.argv[1]) / "kpkg",), base=sys.argv[2])
sys.path.insert(0, sys.argv[1])
from kpkg.caller import g
print(g(), folder.name)
"""


def _write(root: Path, value: int) -> None:
    pkg = root / "kpkg"
    pkg.mkdir(exist_ok=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "callee.py").write_text(f"from numba import njit\n\n\n@njit(cache=True)\ndef f():\n    return {value}\n")
    (pkg / "caller.py").write_text(textwrap.dedent("""\
        from numba import njit

        from kpkg.callee import f


        @njit(cache=True)
        def g():
            return f() + 1000
        """))


def _run(root: Path, base: Path) -> tuple[int, str]:
    out = subprocess.run([sys.executable, "-c", RUN, str(root), str(base)], capture_output=True, text=True,
                         check=True).stdout.split()
    return int(out[0]), out[1]


def test_an_edited_callee_is_not_served_from_the_cache(tmp_path):
    base = tmp_path / "cache"
    _write(tmp_path, 1)
    assert _run(tmp_path, base)[0] == 1001
    v1, folder1 = _run(tmp_path, base)  # from the cache
    assert v1 == 1001 and any((base / folder1).rglob("*.nbi"))  # numba did cache there
    _write(tmp_path, 22)  # the callee alone changes; the caller's file is untouched
    v2, folder2 = _run(tmp_path, base)
    assert v2 == 1022 and folder2 != folder1


LATE_IMPORT = """
import os, sys
from pathlib import Path
import numba
import ragnnarok.selection  # a module with cached kernels configures the cache
first = Path(numba.config.CACHE_DIR)
os.environ["NUMBA_CACHE_DIR"] = sys.argv[1]  # as the CLI does, after some kernels are imported
numba.njit(lambda x: x + 1)(1)  # numba's compiler reloads its config from the changed environment
assert "localizers.icp.nn_kernel" not in sys.modules
import localizers.icp.nn_kernel as late  # a module imported later
late.kabsch_sums.py_func  # (compiled on first call; its cache folder was fixed at decoration)
print(first.name, late.kabsch_sums._cache._cache_path)
"""


def test_the_project_kernels_cache_in_a_folder_named_by_their_sources(tmp_path):
    """The kernels cache under ``kernels-<digest>``, also those of a module imported after the
    environment's ``NUMBA_CACHE_DIR`` changed and numba reloaded its config (it then resets
    ``CACHE_DIR`` to the bare variable: a folder shared by every version of the sources)."""
    from ragnnarok.numba_cache import kernel_digest

    env = {k: v for k, v in __import__("os").environ.items() if k != "NUMBA_CACHE_DIR"}
    env["XDG_CACHE_HOME"] = str(tmp_path / "xdg")
    out = subprocess.run([sys.executable, "-c", LATE_IMPORT, str(tmp_path / "late")], capture_output=True,
                         text=True, check=True, env=env, cwd=Path(__file__).resolve().parent.parent).stdout.split()
    assert out[0] == f"kernels-{kernel_digest()}"
    assert Path(out[1]).is_relative_to(tmp_path / "late" / f"kernels-{kernel_digest()}"), out


def test_an_unusable_cache_folder_still_serves_no_stale_callee(tmp_path):
    """The cache's base under a regular file (mkdir fails), and read-only (mkdir passes, writing
    fails): each run compiles into its own temporary folder and says so, and after an edit to the
    callee the caller gives the new value, never numba's ``__pycache__`` copy of the old one."""
    import os
    import stat

    blocker = tmp_path / "a_file"
    blocker.write_text("")
    readonly = tmp_path / "ro"
    readonly.mkdir()
    for base in (blocker / "cache", readonly):
        root = tmp_path / f"src_{base.name}"
        root.mkdir()
        _write(root, 1)
        if base == readonly:
            (readonly / f"kernels-{_digest(root)}").mkdir()
            readonly.chmod(stat.S_IRUSR | stat.S_IXUSR)
            (readonly / f"kernels-{_digest(root)}").chmod(stat.S_IRUSR | stat.S_IXUSR)
        if base == readonly and os.access(readonly / f"kernels-{_digest(root)}", os.W_OK):
            continue  # root ignores the mode bits; the regular-file case still runs
        for value in (1, 1, 22):
            _write(root, value)
            proc = subprocess.run([sys.executable, "-c", RUN, str(root), str(base)], capture_output=True,
                                  text=True, check=True)
            assert int(proc.stdout.split()[0]) == 1000 + value, proc
            assert "numba cache folder" in proc.stderr and "unusable" in proc.stderr, proc.stderr
        assert not list((root / "kpkg").rglob("*.nbi")), "numba fell back to the source tree's __pycache__"


def _digest(root: Path) -> str:
    from ragnnarok.numba_cache import kernel_digest

    return kernel_digest((root / "kpkg",))
