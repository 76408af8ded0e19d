"""What every command shares: the console and the mapping of errors to exit codes."""

from __future__ import annotations

import contextlib
import functools
import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import ParamSpec, TypeVar

import typer
from rich.console import Console

from labkit.errors import LabkitError

__all__ = [
    "EXIT_ERROR",
    "EXIT_INTERRUPTED",
    "EXIT_STOPPED",
    "PIPE_WIDTH",
    "console",
    "err_console",
    "handle_errors",
    "interrupted",
    "protocol_file",
]

#: Exit status of a command stopped by a :class:`~labkit.errors.LabkitError`.
EXIT_ERROR = 2
#: Exit status of ``session run`` stopped by another command (``participant withdraw`` or
#: ``exclude``): not an error, and not Ctrl-C's 130.
EXIT_STOPPED = 3
#: Exit status of a command interrupted by Ctrl-C (128 + SIGINT, as shells report it).
EXIT_INTERRUPTED = 130

#: Exit status of a long command stopped by Ctrl-C (SIGINT): 128 + 2, as a shell reports it.
EXIT_INTERRUPTED = 130
#: Exit status of a long command stopped by SIGTERM (``kill``, systemd, a batch system's time
#: limit): 128 + 15, as a shell reports it.
EXIT_TERMINATED = 143


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where Ctrl-C's ``KeyboardInterrupt`` would be (:func:`sigterm_stops`)."""


@contextlib.contextmanager
def sigterm_stops() -> Iterator[None]:
    """While inside, SIGTERM stops the command as Ctrl-C does (it raises :class:`Terminated`,
    a ``KeyboardInterrupt``), so a long run stopped by ``kill``, systemd or a batch system
    stops its workers, keeps what it finished and says so, instead of dying mid-write. A run
    started in the background of a script (``nohup labkit fit-model ... &``) ignores SIGINT,
    so SIGTERM is how it is stopped. Outside the main thread it does nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def stop(signum: int, frame: object) -> None:
        raise Terminated

    previous = signal.signal(signal.SIGTERM, stop)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


#: The width of output that goes to a file or a pipe, unless ``COLUMNS`` says otherwise: wide
#: enough that no table cell is cut and no line is wrapped (as git and kubectl print to a pipe),
#: so a log or a ``grep`` sees each value and each message whole.
PIPE_WIDTH = 1000


def _console(*, stderr: bool) -> Console:
    """A terminal's console at the terminal's width; a pipe's at :data:`PIPE_WIDTH`, unwrapped."""
    stream = sys.stderr if stderr else sys.stdout
    piped = not stream.isatty() and "COLUMNS" not in os.environ
    return Console(stderr=stderr, width=PIPE_WIDTH if piped else None, soft_wrap=piped)


console = _console(stderr=False)
err_console = _console(stderr=True)

P = ParamSpec("P")
R = TypeVar("R")


def handle_errors(func: Callable[P, R]) -> Callable[P, R]:
    """Turn a :class:`LabkitError` raised by ``func`` into its message and exit status 2."""

    @functools.wraps(func)
    def wrapper(*args: P.args, **kwargs: P.kwargs) -> R:
        try:
            return func(*args, **kwargs)
        except LabkitError as error:
            # soft_wrap: a message is one line, whatever the terminal width (scripts grep it).
            err_console.print(
                f"[bold red]error:[/] {error}", markup=True, highlight=False, soft_wrap=True
            )
            raise typer.Exit(EXIT_ERROR) from None

    return wrapper


def interrupted(message: str, stop: BaseException | None = None) -> typer.Exit:
    """After Ctrl-C or SIGTERM (``stop``, a :class:`Terminated`): ``message`` as one line on
    stderr; raise the returned exit (status 130, or 143 after SIGTERM)."""
    err_console.print(f"interrupted: {message}", markup=False, highlight=False, soft_wrap=True)
    return typer.Exit(EXIT_TERMINATED if isinstance(stop, Terminated) else EXIT_INTERRUPTED)


def protocol_file(name: str) -> Path:
    """A protocol argument: a file (a name with a suffix, or an existing path) or a bundled id."""
    from labkit.protocol.model import bundled_protocol

    path = Path(name)
    return path if path.suffix or path.exists() else bundled_protocol(name)
