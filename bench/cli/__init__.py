"""The ``ragnnarok`` command line (typer). Commands only parse arguments, call a library
function and print its result.

Errors a person can act on (a bad matrix, unreadable data, a missing file, a bad value)
end the command with one line on stderr naming what is wrong and what is allowed, and exit
code 2 (usage: bad arguments or config) or 1 (data); ``--debug`` shows the traceback instead.
"""

from __future__ import annotations

import logging
import os
import sys
from pathlib import Path
from typing import Optional

import typer
from typer.core import TyperGroup

try:  # typer >= 0.20 vendors click as typer._click
    from typer._click.exceptions import ClickException as _ClickException
    from typer._click.exceptions import NoArgsIsHelpError as _NoArgsIsHelp
    from typer._click.exceptions import UsageError as _UsageError
except ImportError:  # pragma: no cover
    from click.exceptions import ClickException as _ClickException
    from click.exceptions import NoArgsIsHelpError as _NoArgsIsHelp
    from click.exceptions import UsageError as _UsageError

_STATE = {"debug": False}


def _one_line(e: BaseException) -> tuple[str, int]:
    """The message and exit code for an error escaping a command (see the module docstring)."""
    from bench.run.config import ConfigError
    from ragnnarok.data.errors import DataError

    from bench.run.runner import DiskFull, ResultsFolderBusy

    user = isinstance(e, (DataError, ValueError, KeyError, FileNotFoundError, NotADirectoryError, PermissionError,
                          ConnectionError, DiskFull, ResultsFolderBusy))
    if isinstance(e, OSError) and e.errno == 28 and not isinstance(e, DiskFull):  # no space left, outside a run
        where = f" writing to {e.filename}" if e.filename else ""
        return f"no space left on device{where}; free some space and rerun", 1
    if isinstance(e, OSError) and not isinstance(e, DiskFull) and e.errno is not None and e.filename:
        # the user's file system said no (read-only folder, a file where a folder belongs, ...)
        return f"{e.strerror or os.strerror(e.errno)}: {e.filename}", 1
    msg = (str(e.args[0]) if isinstance(e, KeyError) and e.args else
           e.strerror if isinstance(e, DiskFull) else (str(e).strip() or type(e).__name__))
    if not user:
        msg = f"internal error: {type(e).__name__}: {msg} (rerun with --debug for the traceback)"
    return msg, 2 if isinstance(e, ConfigError) else 1


class _Group(TyperGroup):
    """Runs a command; an error escaping it becomes one message and an exit code (no traceback
    unless ``--debug``)."""

    def invoke(self, ctx):
        try:
            return super().invoke(ctx)
        except (_ClickException, typer.Exit, typer.Abort, BrokenPipeError):
            raise  # BrokenPipeError (`ragnnarok ... | head`): click stops quietly with exit 1
        except Exception as e:  # noqa: BLE001
            if _STATE["debug"]:
                raise
            msg, code = _one_line(e)
            first, *rest = msg.splitlines() or [msg]
            typer.echo(f"error: {first}", err=True)
            for line in rest:
                typer.echo(line, err=True)
            raise typer.Exit(code) from None


app = typer.Typer(help="RaGNNarok radar localization and SLAM benchmarking suite.", no_args_is_help=True,
                  add_completion=False, pretty_exceptions_enable=False, cls=_Group)


@app.callback()
def _main(verbose: bool = typer.Option(False, "--verbose", "-v", help="Log at INFO level."),
          debug: bool = typer.Option(False, "--debug", help="Show the full traceback of an error."),
          workdir: Optional[Path] = typer.Option(None, "--workdir", help="Where shipped matrices and the commands write data, cache, "
                                                 "maps and results (default: RAGNNAROK_HOME, else work/ in a project "
                                                 "checkout, else the current folder)."),
          fixtures: Optional[Path] = typer.Option(None, "--fixtures", help="The real fixtures' folder (default: "
                                                  "RAGNNAROK_FIXTURES, else ../shared/fixtures beside the project).")) -> None:
    import os

    _STATE["debug"] = debug
    if workdir is not None:
        os.environ["RAGNNAROK_HOME"] = str(workdir.resolve())
    if fixtures is not None:
        os.environ["RAGNNAROK_FIXTURES"] = str(fixtures.resolve())
    from bench.run.config import workdir as _workdir

    # the libraries' caches stay in the working folder (ONNX Runtime writes under XDG_CACHE_HOME, else ~/.cache)
    for var, sub in (("NUMBA_CACHE_DIR", "numba"), ("MPLCONFIGDIR", "matplotlib"), ("XDG_CACHE_HOME", "xdg")):
        if not os.environ.get(var):
            os.environ[var] = str(_workdir() / "cache" / sub)
    logging.basicConfig(level=logging.INFO if verbose else logging.WARNING, format="%(levelname)s %(name)s: %(message)s")


from bench.cli import data as _data  # noqa: E402,F401  (registers the commands)
from bench.cli import models as _models  # noqa: E402,F401
from bench.cli import run as _run  # noqa: E402,F401


def main(argv: list[str] | None = None) -> None:
    """The console entry point. A usage error (a bad option value, a missing argument) is one line,
    ``error: <what is wrong and what is allowed> (see 'ragnnarok <command> --help')``, exit 2."""
    try:
        code = app(args=argv, standalone_mode=False, prog_name="ragnnarok")
    except _NoArgsIsHelp as e:  # a bare command group: its help, as before
        typer.echo(e.format_message(), err=True)
        sys.exit(2)
    except _ClickException as e:
        where = ""
        if isinstance(e, _UsageError) and e.ctx is not None:
            where = f" (see '{e.ctx.command_path} --help')"
        typer.echo(f"error: {' '.join(e.format_message().split())}{where}", err=True)
        sys.exit(e.exit_code)
    except typer.Abort:
        typer.echo("aborted", err=True)
        sys.exit(1)
    except KeyboardInterrupt:
        typer.echo("interrupted", err=True)
        sys.exit(130)
    if code == 130:  # typer turns Ctrl-C / SIGTERM (KeyboardInterrupt) into exit code 130, silently
        typer.echo("interrupted", err=True)
    sys.exit(code if isinstance(code, int) else 0)


__all__ = ["app", "main"]
