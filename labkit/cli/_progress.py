"""Progress of a long command's counted work (participants, trials, simulated studies).

On a terminal it is a rich progress bar. In a log file (``> run.log``, a batch job, CI) a bar
draws nothing until the end, so there it is a plain line every ``interval_s`` (whether or not
a unit finished in between) and one at the end:
``simulated participants: 40/240 (16 %), 9 min 12 s elapsed, about 46 min left``.

The time left is the work still to do at the pace since the first unit finished
(:class:`Pace`): the first unit carries the one-time costs (starting the worker processes,
numba compiling the kernels, reading the protocol), so until a second one is in the estimate
reads ``estimating…``. Units *found* done (kept by an earlier, interrupted run: ``update(done,
total, found=…)`` counts them among ``done``) take no time and are left out of the pace,
wherever among the others they come. With ``w = done − found`` the units worked on, and
``w_1`` at ``t_1`` when the first one finished:
:math:`t_{left} = (total - done) \\cdot (t - t_1) / (w - w_1)`.

Both forms read the time from :data:`CLOCK` (``time.monotonic``); a test swaps in a fake one.
"""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Protocol

from rich.console import Console
from rich.progress import ProgressColumn, Task
from rich.text import Text

__all__ = ["CLOCK", "Pace", "ProgressUpdate", "counted_progress", "duration"]

#: What every progress display reads the time from (seconds; a test replaces it).
CLOCK: Callable[[], float] = time.monotonic

#: The log form's default interval between lines, seconds.
LOG_INTERVAL_S = 5.0

#: What the time left reads while it cannot be estimated yet.
ESTIMATING = "estimating…"


class ProgressUpdate(Protocol):
    """``update(done, total=None, found=None)``: ``done`` units of ``total`` (None:
    unchanged), ``found`` of them found done rather than worked on (None: unchanged)."""

    def __call__(self, done: int, total: int | None = None, found: int | None = None) -> None: ...


def duration(seconds: float) -> str:
    """``42 s``, ``9 min 12 s``, ``2 h 05 min``."""
    s = round(seconds)
    if s < 60:
        return f"{s} s"
    if s < 3600:
        return f"{s // 60} min {s % 60:02d} s"
    return f"{s // 3600} h {s % 3600 // 60:02d} min"


@dataclass
class Pace:
    """The time left from the pace since the first finished unit (see the module docstring)."""

    start: int | None = None  # units worked on at the first update (0; found ones excluded)
    first: tuple[int, float] | None = None  # (worked, time) when the first unit finished
    found: int = 0  # the latest count of units found done, among ``done``

    def observe(self, done: int, now: float, found: int | None = None) -> None:
        """Take the count ``done`` (``found`` of them found done) at time ``now``."""
        if found is not None:
            self.found = found
        worked = done - self.found
        if self.start is None:
            self.start = worked
        elif self.first is None and worked > self.start:
            self.first = (worked, now)

    def left_s(self, done: int, total: int | None, now: float) -> float | None:
        """Seconds left, or ``None`` while there is no pace to go by (or nothing is left)."""
        if self.first is None or not total or done >= total:
            return None
        count, at = self.first
        worked = done - self.found
        if worked <= count or now <= at:
            return None
        return (total - done) * (now - at) / (worked - count)

    def text(self, done: int, total: int | None, now: float) -> str:
        """``about 4 min 10 s left``, or :data:`ESTIMATING`."""
        left = self.left_s(done, total, now)
        return ESTIMATING if left is None else f"about {duration(left)} left"


class _LeftColumn(ProgressColumn):
    """The bar's time left, by :class:`Pace` (``estimating…`` until it can)."""

    def __init__(self, pace: Pace) -> None:
        super().__init__()
        self.pace = pace

    def render(self, task: Task) -> Text:
        if task.finished:
            return Text("")
        done = int(task.completed)
        total = None if task.total is None else int(task.total)
        return Text(self.pace.text(done, total, CLOCK()), style="progress.remaining")


@contextlib.contextmanager
def counted_progress(
    console: Console,
    description: str,
    *,
    total: int | None = None,
    eta: bool = True,
    interval_s: float = LOG_INTERVAL_S,
    beat_s: float | None = 1.0,
) -> Iterator[ProgressUpdate]:
    """Yield ``update(done, total)``; shows a bar on a terminal, lines in a log.

    In a log, a line comes every ``interval_s`` on :data:`CLOCK` and at the end; a thread
    looks every ``beat_s`` real seconds whether an interval has passed with no unit finished
    (``None``: no thread, lines only on updates).
    """
    pace = Pace()
    if console.is_terminal:
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

        columns: list[str | ProgressColumn] = [
            "[bold]{task.description}",
            BarColumn(),
            MofNCompleteColumn(),
            TimeElapsedColumn(),
        ]
        if eta:
            columns.append(_LeftColumn(pace))
        with Progress(*columns, console=console, get_time=lambda: CLOCK()) as bar:
            job = bar.add_task(description, total=total)

            def update(done: int, total: int | None = None, found: int | None = None) -> None:
                pace.observe(done, CLOCK(), found)
                if total is None:
                    bar.update(job, completed=done)
                else:
                    bar.update(job, completed=done, total=total)

            yield update
        return

    lines = _LogLines(console, description, total, eta, interval_s, pace)
    if beat_s is None:
        yield lines.update
        return
    with lines.heartbeat(beat_s):
        yield lines.update


class _LogLines:
    """The plain-line form of :func:`counted_progress`."""

    def __init__(
        self,
        console: Console,
        description: str,
        total: int | None,
        eta: bool,
        interval_s: float,
        pace: Pace,
    ) -> None:
        self.console, self.description, self.total = console, description, total
        self.eta, self.interval_s, self.pace = eta, interval_s, pace
        self.started = CLOCK()
        self.shown_at = -interval_s
        self.finished = False
        self.done: int | None = None  # the latest count (None before the first update)
        self.lock = threading.Lock()

    def update(self, done: int, total: int | None = None, found: int | None = None) -> None:
        """Print a line when ``interval_s`` has passed since the last, and once at the end."""
        with self.lock:
            if total is not None:
                self.total = total
            self.done = done
            self.pace.observe(done, CLOCK(), found)
            self._maybe_print(at_end=bool(self.total) and done >= (self.total or 0))

    def _maybe_print(self, *, at_end: bool) -> None:
        if self.done is None or self.finished:
            return
        elapsed = CLOCK() - self.started
        if elapsed - self.shown_at < self.interval_s and not at_end:
            return
        self.shown_at, self.finished = elapsed, at_end
        # soft_wrap: one line per update in the log, however narrow the console thinks it is
        self.console.print(
            self.line(self.done, elapsed), markup=False, highlight=False, soft_wrap=True
        )

    @contextlib.contextmanager
    def heartbeat(self, beat_s: float) -> Iterator[None]:
        """A line every ``interval_s`` while the work runs, also when no unit finishes.

        A thread looks at the clock every ``beat_s`` (real time) and prints when an interval
        has passed on :data:`CLOCK` since the last line.
        """
        stop = threading.Event()

        def beat() -> None:
            while not stop.wait(beat_s):
                with self.lock:
                    self._maybe_print(at_end=False)

        thread = threading.Thread(target=beat, name="progress-lines", daemon=True)
        thread.start()
        try:
            yield
        finally:
            stop.set()
            thread.join()

    def line(self, done: int, elapsed: float) -> str:
        """``description: done/total (p %), elapsed, about … left`` (or ``estimating…``).

        The time left is the :class:`Pace`'s; the percentage is rounded down (99 % until the
        end).
        """
        total = self.total
        text = f"{self.description}: {done}" + (
            f"/{total} ({100 * done // total} %)" if total else ""
        )
        text += f", {duration(elapsed)} elapsed"
        if self.eta and total and done < total:
            text += ", " + self.pace.text(done, total, self.started + elapsed)
        return text
