"""Progress of a long command's counted work (participants, trials, simulated studies).

On a terminal it is a rich progress bar. In a log file (``> run.log``, a batch job, CI) a bar
draws nothing until the end, so there it is a plain line at most every ``interval_s`` and at
the end: ``simulated participants: 40/240 (17 %), 9 min 12 s elapsed, about 46 min left``.
The time left is the work still to do at the pace since the first update (``done_0`` at
``t_0``: a resumed run's work found done, or a first batch's):
:math:`t_{left} = (total - done) \\cdot (t - t_0) / (done - done_0)`.
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Iterator
from typing import Any, Protocol

from rich.console import Console

__all__ = ["ProgressUpdate", "counted_progress"]


class ProgressUpdate(Protocol):
    """``update(done, total=None)``: ``done`` units of ``total`` (None: unchanged)."""

    def __call__(self, done: int, total: int | None = None) -> None: ...


def _duration(seconds: float) -> str:
    """``42 s``, ``9 min 12 s``, ``2 h 05 min``."""
    s = round(seconds)
    if s < 60:
        return f"{s} s"
    if s < 3600:
        return f"{s // 60} min {s % 60:02d} s"
    return f"{s // 3600} h {s % 3600 // 60:02d} min"


@contextlib.contextmanager
def counted_progress(
    console: Console,
    description: str,
    *,
    total: int | None = None,
    eta: bool = True,
    interval_s: float = 30.0,
) -> Iterator[ProgressUpdate]:
    """Yield ``update(done, total)``; shows a bar on a terminal, lines in a log."""
    if console.is_terminal:
        from rich.progress import (
            BarColumn,
            MofNCompleteColumn,
            Progress,
            TimeElapsedColumn,
            TimeRemainingColumn,
        )

        columns: list[Any] = [
            "[bold]{task.description}",
            BarColumn(),
            MofNCompleteColumn(),
            TimeElapsedColumn(),
        ]
        if eta:
            columns += ["ETA", TimeRemainingColumn()]
        with Progress(*columns, console=console) as bar:
            job = bar.add_task(description, total=total)

            def update(done: int, total: int | None = None) -> None:
                if total is None:
                    bar.update(job, completed=done)
                else:
                    bar.update(job, completed=done, total=total)

            yield update
        return

    yield _LogLines(console, description, total, eta, interval_s).update


class _LogLines:
    """The plain-line form of :func:`counted_progress`."""

    def __init__(
        self, console: Console, description: str, total: int | None, eta: bool, interval_s: float
    ) -> None:
        self.console, self.description, self.total = console, description, total
        self.eta, self.interval_s = eta, interval_s
        self.started = time.monotonic()
        self.shown_at = -interval_s
        self.finished = False
        self.first: int | None = None  # the count at the first update (a resumed run's start)
        self.first_at = 0.0  # ... and when it came

    def update(self, done: int, total: int | None = None) -> None:
        """Print a line when ``interval_s`` has passed since the last, and once at the end."""
        if total is not None:
            self.total = total
        elapsed = time.monotonic() - self.started
        if self.first is None:
            self.first, self.first_at = done, elapsed
        complete = bool(self.total) and done >= (self.total or 0)
        if self.finished or (elapsed - self.shown_at < self.interval_s and not complete):
            return
        self.shown_at, self.finished = elapsed, complete
        # soft_wrap: one line per update in the log, however narrow the console thinks it is
        self.console.print(self.line(done, elapsed), markup=False, highlight=False, soft_wrap=True)

    def line(self, done: int, elapsed: float) -> str:
        """``description: done/total (p %), elapsed, about … left``.

        The time left is estimated from the pace since the first update only (a resumed run
        found some done already), and the percentage is rounded down (99 % until the end).
        """
        total = self.total
        text = f"{self.description}: {done}" + (
            f"/{total} ({100 * done // total} %)" if total else ""
        )
        text += f", {_duration(elapsed)} elapsed"
        here = done - (self.first or 0)
        if self.eta and total and here > 0 and done < total:
            rate = here / max(elapsed - self.first_at, 1e-9)
            text += f", about {_duration((total - done) / rate)} left"
        return text
