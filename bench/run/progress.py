"""Progress that reads well in a terminal and in a log file.

In a terminal (stderr is a TTY) this is a tqdm bar. Elsewhere (a log file, CI, ``nohup``)
bars would fill the log with carriage returns, so a :class:`LogProgress` writes one plain
line when it starts, one every ``every_s`` seconds (a heartbeat: also while no item finishes, as
during a long reference map or the report), and one at the end: ``cells: 120/1246 (10%), 2.0 min
elapsed, about 18 min left``.
"""

from __future__ import annotations

import sys
import threading
import time
from typing import Any


class LogProgress:
    """A tqdm-like counter that prints periodic one-line updates (``update``, ``close``)."""

    def __init__(self, total: int, desc: str, initial: int = 0, every_s: float = 30.0, stream: Any = None) -> None:
        self.total, self.desc, self.n = total, desc, initial
        self.every_s = every_s
        self.stream = stream or sys.stderr
        self.t0 = self.last = time.monotonic()
        self.start_n = initial
        self.closed = False
        self._lock = threading.Lock()
        self._stop = threading.Event()
        print(self._line(), file=self.stream, flush=True)  # a stage's start shows in the log
        self._beat = threading.Thread(target=self._heartbeat, name=f"progress-{desc}", daemon=True)
        self._beat.start()

    def _heartbeat(self) -> None:
        """A line every ``every_s`` seconds since the last one, until :meth:`close`."""
        while not self._stop.wait(max(0.05, self.every_s - (time.monotonic() - self.last))):
            with self._lock:
                if time.monotonic() - self.last >= self.every_s and not self.closed:
                    self.last = time.monotonic()
                    print(self._line(), file=self.stream, flush=True)

    def _line(self) -> str:
        el = time.monotonic() - self.t0
        pct = f" ({self.n / self.total:.0%})" if self.total else ""
        done = self.n - self.start_n
        eta = ""
        if 0 < done and self.n < self.total:
            eta = f", about {el / done * (self.total - self.n) / 60:.1f} min left"
        return f"{self.desc}: {self.n}/{self.total}{pct}, {el / 60:.1f} min elapsed{eta}"

    def update(self, k: int = 1) -> None:
        with self._lock:
            self.n += k
            now = time.monotonic()
            if now - self.last >= self.every_s:
                self.last = now
                print(self._line(), file=self.stream, flush=True)

    def close(self) -> None:
        with self._lock:
            if self.closed:
                return
            self.closed = True
            print(self._line(), file=self.stream, flush=True)
        self._stop.set()

    def __enter__(self) -> "LogProgress":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


class _Null:
    def update(self, k: int = 1) -> None:
        pass

    def close(self) -> None:
        pass

    def __enter__(self) -> "_Null":
        return self

    def __exit__(self, *exc: Any) -> None:
        pass


def progress(total: int, desc: str, enabled: bool = True, initial: int = 0, position: int = 0, leave: bool = True):
    """A bar in a terminal, periodic lines in a log, nothing when disabled."""
    if not enabled:
        return _Null()
    if sys.stderr.isatty():
        from tqdm import tqdm

        return tqdm(total=total, initial=initial, desc=desc, position=position, leave=leave)
    return LogProgress(total, desc, initial) if leave else _Null()
