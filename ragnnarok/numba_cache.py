"""numba's on-disk cache in a folder named by the project's compiled sources.

numba checks only the source file of a cached function when it loads the function from its cache,
not the files of the compiled functions it calls. After an edit to a callee (say
``ragnnarok/pipeline/gnn_kernel.py``), its callers (``kernels.frame_step``) would run the cached
machine code of the old callee, while the runner's cell keys, which see the edit, label the results
as the new code's. :func:`configure` points ``numba.config.CACHE_DIR`` at a folder named by a
digest of every source file of the project that holds compiled code, so an edit to any of them
starts from an empty cache (the first call compiles again, once). Each module with cached
kernels calls it before its ``@njit(cache=True)`` definitions.

The folder lies under ``$NUMBA_CACHE_DIR`` when that is set, else under the user's cache
(``$XDG_CACHE_HOME`` or ``~/.cache``) in ``ragnnarok/numba``; the CLI sets ``$NUMBA_CACHE_DIR`` to
the working folder's ``cache/numba`` unless it is set already. Where that folder cannot be created
or written, the process compiles into a private temporary folder (removed at exit) and says so in
one line: numba's own fallback, the source tree's ``__pycache__``, is the stale cache this module
exists to avoid.
"""

from __future__ import annotations

import atexit
import functools
import hashlib
import os
import re
import shutil
import sys
import tempfile
from pathlib import Path

#: The project's packages whose compiled modules name the cache folder.
ROOTS = (Path(__file__).resolve().parent, Path(__file__).resolve().parent.parent / "localizers")
_COMPILED = re.compile(rb"^\s*@(numba\.)?(njit|jit|vectorize|guvectorize|cfunc|stencil)\b", re.MULTILINE)


def kernel_digest(roots: tuple[Path, ...] = ROOTS) -> str:
    """A digest of every Python file under ``roots`` that defines compiled functions (a numba
    decorator at the start of a line): path and content."""
    h = hashlib.sha256()
    for root in roots:
        if not root.is_dir():
            continue
        for path in sorted(root.rglob("*.py")):
            data = path.read_bytes()
            if _COMPILED.search(data):
                h.update(path.relative_to(root.parent).as_posix().encode() + b"\0" + data + b"\0")
    return h.hexdigest()[:16]


def configure(roots: tuple[Path, ...] = ROOTS, base: str | None = None) -> Path:
    """Set ``numba.config.CACHE_DIR`` to ``<base>/kernels-<digest of roots' compiled sources>`` and
    return it; where that folder cannot be made or written, a private temporary folder (one warning
    line on stderr, once per folder). ``base``: default as the module docstring says, read at each
    call.

    numba fixes a function's cache folder when the function is decorated, and its compiler resets
    ``CACHE_DIR`` from the environment whenever a ``NUMBA_*`` variable has changed since it last
    looked (the CLI sets ``$NUMBA_CACHE_DIR`` after some kernels may be imported). So each module
    calls this just before its decorated definitions, and every call sets the folder again."""
    import numba

    if base is None:
        base = os.environ.get("NUMBA_CACHE_DIR") or str(
            Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "ragnnarok" / "numba")
    folder = _usable_folder(roots, base)
    numba.config.CACHE_DIR = str(folder)
    return folder


@functools.lru_cache(maxsize=None)
def _usable_folder(roots: tuple[Path, ...], base: str) -> Path:
    """``<base>/kernels-<digest>``, made and probed for writing once per process; a private
    temporary folder (removed at exit) where that fails."""
    folder = Path(base) / f"kernels-{kernel_digest(roots)}"
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = tempfile.NamedTemporaryFile(dir=folder, prefix=".probe-")  # mkdir passes on a read-only folder
        probe.close()
    except OSError as e:
        private = Path(tempfile.mkdtemp(prefix="ragnnarok-numba-"))
        atexit.register(shutil.rmtree, private, True)
        print(f"ragnnarok: numba cache folder {folder} is unusable ({e.strerror or e}); compiling into "
              f"{private} for this process (set NUMBA_CACHE_DIR to a writable folder to keep compiled kernels)",
              file=sys.stderr)
        folder = private
    return folder
