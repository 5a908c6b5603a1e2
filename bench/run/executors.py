"""Executors: where tasks run. Local processes (default) or a Ray cluster.

Both take a picklable function and a list of tasks and yield ``(index, result, error)`` as
tasks finish, in completion order; ``error`` is the text of an exception that escaped the
function (a crashed worker, say), else None. The runner turns such errors into failed cells.
"""

from __future__ import annotations

import contextlib
import os
from concurrent.futures import ProcessPoolExecutor, as_completed
from enum import Enum
from typing import Any, Callable, Iterator, Protocol, Sequence


class ExecutorUnavailable(ConnectionError):
    """The executor's cluster cannot be reached or started."""


class ExecutorKind(str, Enum):
    LOCAL = "local"
    RAY = "ray"


class Executor(Protocol):
    name: str

    def map_unordered(self, fn: Callable[[Any], Any], tasks: Sequence[Any]) -> Iterator[tuple[int, Any, str | None]]: ...


@contextlib.contextmanager
def sigterm_as_interrupt() -> Iterator[None]:
    """Inside the block, SIGTERM raises KeyboardInterrupt in the main thread, so ``finally``
    blocks (stopping a pool, removing a staging folder) run as on Ctrl-C; the previous handler
    is restored on the way out. Outside the main thread signals are left alone."""
    import signal
    import threading

    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def on_term(signum, frame):
        raise KeyboardInterrupt(f"signal {signum}")

    old = signal.signal(signal.SIGTERM, on_term)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)


def _die_with_parent(parent: int) -> None:
    """Worker initializer: the kernel kills this worker when its parent dies (Linux
    ``PR_SET_PDEATHSIG``), so a killed run leaves no orphan behind; elsewhere a no-op."""
    import ctypes
    import signal
    import sys

    if sys.platform.startswith("linux"):
        try:
            ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, int(signal.SIGKILL))  # PR_SET_PDEATHSIG
        except OSError:  # pragma: no cover
            pass
    if os.getppid() != parent:  # the parent died before the line above took effect
        os._exit(1)
    # workers are forked after the parent installed its SIGTERM handler; inheriting it would turn
    # the parent's terminate() into a KeyboardInterrupt that the pool reports as a task error, and
    # the worker would go on with the next queued task while the parent waits for it. SIGTERM
    # kills a worker; Ctrl-C (sent to the whole process group) is the parent's to handle.
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    one_thread_per_worker()


def one_thread_per_worker() -> None:
    """Limit the native thread pools of this process (OpenBLAS, OpenMP, MKL) to one thread: the
    executor runs one worker per core, and a BLAS pool per worker oversubscribes the cores (on the
    paper matrix numpy's OpenBLAS thread took a third of each worker's CPU time, spinning while
    the other worker ran). Numbers stay the same to rounding; the run gets faster."""
    from threadpoolctl import threadpool_limits

    threadpool_limits(1)


class LocalExecutor:
    """A process pool over this machine's cores; ``workers=1`` runs in this process (debugging).

    Workers die with the process that started them (even on ``kill -9``), and SIGTERM / Ctrl-C
    cancel the queued tasks and stop the workers before the command exits. When a worker dies
    (killed, out of memory), the pool is rebuilt: the tasks that were in flight are rerun one at a
    time, each alone in a fresh pool, so the task that kills its worker is found and reported
    failed with the signal, and every other task runs as if nothing had happened."""

    name = "local"

    def __init__(self, workers: int | None = None) -> None:
        if workers is not None and workers < 1:
            raise ValueError(f"workers must be at least 1, got {workers}")
        self.workers = workers or os.cpu_count() or 1

    def map_unordered(self, fn, tasks):
        if not tasks:
            return
        if self.workers == 1:  # in this process, with one native thread as every pool worker has
            from threadpoolctl import threadpool_limits

            with threadpool_limits(1):
                for i, t in enumerate(tasks):
                    try:
                        yield i, fn(t), None
                    except Exception as e:  # noqa: BLE001  (reported as failed cells)
                        yield i, None, f"{type(e).__name__}: {e}"
            return
        todo = list(range(len(tasks)))
        suspects: list[int] = []  # tasks in flight when a worker died: rerun one at a time
        while todo or suspects:
            if suspects:  # one suspect alone in a fresh pool of one: a second death is its own
                i = suspects.pop(0)
                got = list(self._pool_run(fn, tasks, [i], 1))
                for j, res, err, died in got:
                    if died is not None:
                        yield j, None, f"its worker died, and again when it ran alone ({died[0]})"
                    else:
                        yield j, res, err
                continue
            for i, res, err, died in self._pool_run(fn, tasks, todo, min(self.workers, len(todo))):
                if died is None:
                    todo.remove(i)
                    yield i, res, err
                else:  # the pool broke: every task in flight is a suspect; the queued ones run again
                    suspects = [j for j in died[1] if j in todo]
                    todo = [j for j in todo if j not in suspects]
                    break

    def _pool_run(self, fn, tasks, order: list[int], workers: int):
        """Run ``tasks[i]`` for ``i`` in ``order`` on a fresh pool of ``workers``, at most ``workers`` in
        flight. Yields ``(i, result, error, None)``; when a worker dies, yields one
        ``(i, None, None, (why, the tasks then in flight))`` and stops."""
        from concurrent.futures import FIRST_COMPLETED, wait
        from concurrent.futures.process import BrokenProcessPool

        ex = ProcessPoolExecutor(workers, initializer=_die_with_parent, initargs=(os.getpid(),))
        queue = list(order)
        running: dict[Any, int] = {}
        with sigterm_as_interrupt():  # SIGTERM unwinds through the finally below, which stops the pool
            try:
                procs: dict[int, Any] = {}  # every worker this pool started (its exit code tells how it died)
                while queue or running:
                    while queue and len(running) < workers:
                        i = queue.pop(0)
                        running[ex.submit(fn, tasks[i])] = i
                        procs.update(getattr(ex, "_processes", None) or {})
                    done, _ = wait(running, return_when=FIRST_COMPLETED)
                    procs.update(getattr(ex, "_processes", None) or {})
                    for f in done:
                        i = running.pop(f)
                        try:
                            yield i, f.result(), None, None
                        except BrokenProcessPool:
                            yield i, None, None, (_death_of(list(procs.values())), [i, *running.values()])
                            return
                        except Exception as e:  # noqa: BLE001
                            yield i, None, f"{type(e).__name__}: {e}", None
            finally:
                for p in list(getattr(ex, "_processes", {}).values()):
                    if p.is_alive():
                        p.terminate()
                ex.shutdown(wait=True, cancel_futures=True)


def _death_of(procs: list[Any], wait_s: float = 5.0) -> str:
    """How a pool's worker died (``killed by SIGKILL``), as far as its exit codes tell.

    The pool's own manager thread reaps the same processes; a ``join`` that races it can come back
    with no exit code although the process is gone, so each is asked again until ``wait_s``. The
    pool stops its other workers with SIGTERM after the death; a worker that inherited a Python
    SIGTERM handler then ends with an exit code instead. So a signal other than SIGTERM is named
    first, then an exit code, then SIGTERM."""
    import signal
    import time

    deadline = time.monotonic() + wait_s
    causes: list[str] = []
    for p in procs:
        p.join(timeout=0.2)
        while p.exitcode is None and time.monotonic() < deadline:
            p.join(timeout=0.2)
        code = p.exitcode
        if code is not None and code < 0:
            try:
                causes.append(f"killed by {signal.Signals(-code).name}")
            except ValueError:
                causes.append(f"killed by signal {-code}")
        elif code not in (None, 0):
            causes.append(f"exit code {code}")
    causes.sort(key=lambda c: 2 if c == "killed by SIGTERM" else (1 if c.startswith("exit code") else 0))
    return causes[0] if causes else "a worker process died"


def _in_one_thread(fn, task):
    """A Ray task: ``fn(task)`` with one native thread (a Ray worker takes one CPU)."""
    one_thread_per_worker()
    return fn(task)


class RayExecutor:
    """Ray tasks (one CPU each). ``address``: a running cluster (``ray://host:10001`` or
    ``host:6379``), ``"auto"`` for the local cluster, or None to start a local Ray instance."""

    name = "ray"

    def __init__(self, address: str | None = None, num_cpus: int | None = None,
                 connect_timeout_s: float | None = None) -> None:
        try:
            import ray
        except ImportError as e:  # pragma: no cover  (ray is a declared dependency)
            raise RuntimeError("the Ray executor needs ray: pip install 'ray>=2.9'") from e
        self.ray = ray
        if not ray.is_initialized():
            kw: dict[str, Any] = {"address": address} if address else {"num_cpus": num_cpus}
            timeout = connect_timeout_s if connect_timeout_s is not None else float(
                os.environ.get("RAGNNAROK_RAY_CONNECT_TIMEOUT_S", "30"))
            _init_within(ray, timeout, dict(kw, include_dashboard=False, log_to_driver=False))

    def map_unordered(self, fn, tasks):
        ray = self.ray
        if not tasks:
            return
        remote = ray.remote(num_cpus=1, max_retries=0)(_in_one_thread)
        refs = {remote.remote(fn, t): i for i, t in enumerate(tasks)}
        pending = list(refs)
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for r in done:
                try:
                    yield refs[r], ray.get(r), None
                except Exception as e:  # noqa: BLE001
                    yield refs[r], None, f"{type(e).__name__}: {e}"


def _init_within(ray, timeout_s: float, kw: dict[str, Any]) -> None:
    """``ray.init(**kw)``, after checking that a cluster listens at the address: one that does not
    answer within ``timeout_s`` is one line (ray.init itself retries an unreachable address for
    minutes, or fails with an unrelated message)."""
    import socket
    import time

    address = kw.get("address")
    hostport = str(address or "").removeprefix("ray://").rpartition(":")
    if address and address != "auto" and hostport[0] and hostport[2].isdigit():
        t0, why = time.monotonic(), ""
        while True:  # a cluster that is not listening: say so, instead of ray's own retries and messages
            try:
                with socket.create_connection((hostport[0], int(hostport[2])), timeout=min(5.0, timeout_s)):
                    break
            except OSError as e:
                why = e.strerror or type(e).__name__
            if time.monotonic() - t0 >= timeout_s:
                raise ExecutorUnavailable(f"could not reach a Ray cluster at {address} within {timeout_s:g} s "
                                          f"({why.lower()})")
            time.sleep(0.5)
    try:  # in this thread: ray.init installs signal handlers, which only the main thread may do
        ray.init(**kw)
    except (ConnectionError, TimeoutError, RuntimeError, ValueError) as e:
        where = f"a Ray cluster at {address}" if address else "a local Ray instance"
        first = (str(e).strip().splitlines() or [type(e).__name__])[0]
        raise ExecutorUnavailable(f"could not start {where}: {first[:200]}") from None


def make_executor(kind: ExecutorKind | str = ExecutorKind.LOCAL, workers: int | None = None,
                  address: str | None = None) -> Executor:
    kind = ExecutorKind(kind)
    if kind == ExecutorKind.RAY:
        return RayExecutor(address, workers)
    return LocalExecutor(workers)
