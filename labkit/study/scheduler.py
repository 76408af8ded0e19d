"""The fixed-rate tick scheduler of the control loop, and the deadline monitor that guards it.

:class:`FixedRateScheduler` hands out ticks on a grid ``t0 + k·period`` of the session clock:

* Under a :class:`~labkit.clock.VirtualClock` each tick advances the clock by exactly one period
  and returns at once, so a simulated trial runs as fast as the CPU allows and its log times are
  exact multiples of the period (lateness is 0 by construction).
* Under a :class:`~labkit.clock.WallClock` each tick sleeps, then spins, to its deadline, and
  records its lateness (start time − deadline, ns) in a compact array.

**Skip-ahead policy.** After a stall that lasted longer than one period, the scheduler does not
fire the missed ticks back to back to "catch up" (a burst of commands computed from stale
inputs, with a robot that has already moved): the late tick runs once, and the next deadline is
the first grid point after the current time. The ticks skipped are counted
(:attr:`FixedRateScheduler.skipped`); the grid is never shifted, so scheduled times stay
``t0 + k·period`` and a replay shows the gap where it happened.

**Deadline rule** (:class:`DeadlineMonitor`). A tick is *late* when its lateness exceeds
``margin_ns`` (default 2 ms, i.e. two periods at 1 kHz). The loop has *failed its deadlines*,
and the robot must stop, when either

1. more than ``max_late`` ticks (default 10) were late within the last ``window_ns`` of session
   time (default 1 s) — stalls that persist; or
2. one tick is later than ``hard_limit_ns`` (default 50 ms) — a stall so long that the robot
   has gone uncommanded for 50 periods.

Isolated stalls of a few milliseconds (this shared 2-core machine shows single stalls of
7–19 ms for a plain sleep-and-spin loop) pass rule 1 and stay below rule 2, so they never stop a
trial; a loop that stalls again and again does. Under the robot the backend's own watchdog
remains the last line of defence (it zeroes the velocity when commands stop arriving).

Examples
--------
>>> from labkit.clock import VirtualClock
>>> clock = VirtualClock()
>>> sched = FixedRateScheduler(clock, rate_hz=1000)
>>> sched.start()
>>> [sched.wait() - clock.anchor_utc_ns for _ in range(3)]
[0, 1000000, 2000000]
>>> sched.ticks, sched.lateness_stats()["max_ns"]
(3, 0)
"""

from __future__ import annotations

from array import array
from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from labkit.clock import Clock, VirtualClock
from labkit.errors import StudyError

if TYPE_CHECKING:
    from labkit.protocol.model import Timing

__all__ = [
    "DeadlineMonitor",
    "DeadlineRule",
    "FixedRateScheduler",
    "LatenessStats",
    "SchedulerError",
    "lateness_summary",
]


class SchedulerError(StudyError, ValueError):
    """A scheduler or deadline rule with impossible parameters, or used out of order."""


@dataclass(frozen=True, slots=True)
class DeadlineRule:
    """When late ticks stop the robot (see the module docstring for the rule).

    Attributes
    ----------
    margin_ns : int
        A tick later than this is *late*, nanoseconds.
    max_late : int
        More than this many late ticks within ``window_ns`` trips the monitor.
    window_ns : int
        Length of the sliding window, nanoseconds of session time.
    hard_limit_ns : int
        One tick later than this trips the monitor at once, nanoseconds.
    """

    margin_ns: int = 2_000_000
    max_late: int = 10
    window_ns: int = 1_000_000_000
    hard_limit_ns: int = 50_000_000

    @classmethod
    def from_timing(cls, timing: Timing) -> DeadlineRule:
        """The rule of a protocol's ``timing.deadline`` (:class:`labkit.protocol.model.Timing`)."""
        return cls(
            margin_ns=round(timing.margin_ms * 1e6),
            max_late=int(timing.max_late),
            window_ns=round(timing.window_ms * 1e6),
            hard_limit_ns=round(timing.hard_limit_ms * 1e6),
        )

    def first_trip(
        self, lateness_ns: Iterable[int] | NDArray[np.int64], period_ns: int
    ) -> tuple[int | None, str]:
        """Replay per-tick lateness (tick k at ``k·period_ns``) through this rule: the tick at
        which it would have stopped the robot (``None``: never) and why."""
        monitor = DeadlineMonitor(self)
        for k, late in enumerate(lateness_ns):
            if monitor.observe(k * period_ns, int(late)):
                return k, monitor.reason
        return None, ""

    def __post_init__(self) -> None:
        if self.margin_ns <= 0 or self.window_ns <= 0 or self.max_late < 0:
            raise SchedulerError(
                f"deadline rule needs margin_ns > 0, window_ns > 0, max_late >= 0; got {self}"
            )
        if self.hard_limit_ns < self.margin_ns:
            raise SchedulerError(
                f"hard_limit_ns ({self.hard_limit_ns}) must be >= margin_ns ({self.margin_ns})"
            )


class DeadlineMonitor:
    """Counts late ticks in a sliding window and says when the loop has failed its deadlines.

    The cost on a tick that is on time is one comparison; only late ticks touch the window.

    Examples
    --------
    >>> mon = DeadlineMonitor(DeadlineRule(margin_ns=2_000_000, max_late=2, window_ns=10**9))
    >>> [mon.observe(t * 1_000_000, late) for t, late in [(0, 0), (1, 19_000_000), (2, 0)]]
    [False, False, False]
    >>> mon.observe(3_000_000, 3_000_000), mon.observe(4_000_000, 3_000_000)
    (False, True)
    >>> mon.reason
    '3 ticks later than 2.0 ms within 1000 ms (rule: at most 2)'
    """

    __slots__ = ("_late_at", "late_ticks", "reason", "rule", "tripped")

    def __init__(self, rule: DeadlineRule | None = None) -> None:
        self.rule = rule or DeadlineRule()
        self._late_at: deque[int] = deque()
        #: Late ticks seen so far (all of the trial).
        self.late_ticks = 0
        #: ``True`` once the rule has been broken; stays ``True``.
        self.tripped = False
        #: Why it tripped, for the trial event and the device fault; ``""`` until then.
        self.reason = ""

    def observe(self, t_ns: int, lateness_ns: int) -> bool:
        """Record one tick's lateness at session time ``t_ns``; ``True`` when the rule trips."""
        rule = self.rule
        if lateness_ns <= rule.margin_ns:
            return False
        self.late_ticks += 1
        if lateness_ns > rule.hard_limit_ns:
            self._trip(
                f"one tick {lateness_ns / 1e6:.1f} ms late "
                f"(hard limit {rule.hard_limit_ns / 1e6:.1f} ms)"
            )
            return True
        window = self._late_at
        window.append(t_ns)
        while window and window[0] <= t_ns - rule.window_ns:
            window.popleft()
        if len(window) > rule.max_late:
            self._trip(
                f"{len(window)} ticks later than {rule.margin_ns / 1e6:.1f} ms within "
                f"{rule.window_ns / 1e6:.0f} ms (rule: at most {rule.max_late})"
            )
            return True
        return False

    def _trip(self, reason: str) -> None:
        if not self.tripped:
            self.tripped = True
            self.reason = reason


@dataclass(frozen=True, slots=True)
class LatenessStats:
    """Tick lateness percentiles, nanoseconds (see :func:`lateness_summary`)."""

    ticks: int
    p50_ns: int
    p99_ns: int
    p999_ns: int
    max_ns: int
    over_5ms: int
    skipped: int = 0

    def as_dict(self) -> dict[str, int]:
        """Plain ints, JSON-ready."""
        return {
            "ticks": self.ticks,
            "p50_ns": self.p50_ns,
            "p99_ns": self.p99_ns,
            "p999_ns": self.p999_ns,
            "max_ns": self.max_ns,
            "over_5ms": self.over_5ms,
            "skipped": self.skipped,
        }


def lateness_summary(
    lateness_ns: NDArray[np.int64] | array[int], *, skipped: int = 0
) -> LatenessStats:
    """p50 / p99 / p99.9 / max of tick lateness and the count of ticks later than 5 ms.

    Parameters
    ----------
    lateness_ns : array of int
        Lateness of each tick, nanoseconds.
    skipped : int
        Grid ticks skipped after stalls (reported alongside).

    Examples
    --------
    >>> s = lateness_summary(np.array([0, 1_000, 2_000, 6_000_000]))
    >>> s.max_ns, s.over_5ms, s.p50_ns
    (6000000, 1, 1500)
    """
    values = np.asarray(lateness_ns, dtype=np.int64)
    if values.size == 0:
        return LatenessStats(0, 0, 0, 0, 0, 0, skipped)
    p50, p99, p999 = np.percentile(values, [50.0, 99.0, 99.9])
    return LatenessStats(
        ticks=int(values.size),
        p50_ns=round(float(p50)),
        p99_ns=round(float(p99)),
        p999_ns=round(float(p999)),
        max_ns=int(values.max()),
        over_5ms=int(np.count_nonzero(values > 5_000_000)),
        skipped=skipped,
    )


class FixedRateScheduler:
    """Ticks at a fixed rate on the session clock (virtual: exact; wall: sleep, spin, record).

    Parameters
    ----------
    clock : Clock
        The session clock (its ``virtual`` flag selects the behaviour).
    rate_hz : float
        Tick rate, Hz; the period is rounded to whole nanoseconds.
    rule : DeadlineRule, optional
        Deadline rule for the :attr:`monitor` (wall clock only; a virtual clock is never late).

    Notes
    -----
    Use: :meth:`start` once, then :meth:`wait` before each tick's work; it returns the tick's
    scheduled time (ns). After :meth:`wait`, :attr:`last_lateness_ns` holds that tick's lateness
    and :attr:`monitor` ``.tripped`` says whether the deadline rule has been broken.
    """

    __slots__ = (
        "_clock",
        "_lateness",
        "_next_ns",
        "_virtual",
        "last_lateness_ns",
        "monitor",
        "period_ns",
        "skipped",
        "start_ns",
        "ticks",
    )

    def __init__(self, clock: Clock, rate_hz: float, *, rule: DeadlineRule | None = None) -> None:
        if not rate_hz > 0:
            raise SchedulerError(f"rate_hz must be > 0; got {rate_hz}")
        self._clock = clock
        self._virtual = bool(clock.virtual)
        self.period_ns = round(1e9 / rate_hz)
        self.monitor = DeadlineMonitor(rule)
        self.ticks = 0
        self.skipped = 0
        self.last_lateness_ns = 0
        self.start_ns = 0
        self._next_ns = -1
        self._lateness = array("q")

    @property
    def virtual(self) -> bool:
        """``True`` under a virtual clock."""
        return self._virtual

    def start(self, start_ns: int | None = None) -> None:
        """Put the first deadline at ``start_ns`` (default: now)."""
        self.start_ns = self._clock.now_ns() if start_ns is None else int(start_ns)
        self._next_ns = self.start_ns
        self.ticks = 0
        self.skipped = 0
        self._lateness = array("q")

    def wait(self) -> int:
        """Block until the next tick is due; return its scheduled time, ns (session clock)."""
        due = self._next_ns
        if due < 0:
            raise SchedulerError("call start() before wait()")
        period = self.period_ns
        clock = self._clock
        if self._virtual:
            # The virtual clock moves only here: exactly one period per tick after the first.
            if isinstance(clock, VirtualClock):
                now = clock.now_ns()
                if due > now:
                    clock.advance(due - now)
            else:
                clock.sleep_until(due)
            self._next_ns = due + period
            self.ticks += 1
            return due
        clock.sleep_until(due)
        now = clock.now_ns()
        late = now - due
        self.last_lateness_ns = late
        self._lateness.append(late)
        self.ticks += 1
        if late >= period:
            # Skip ahead: next deadline is the first grid point strictly after now.
            missed = late // period
            self.skipped += missed
            self._next_ns = due + (missed + 1) * period
        else:
            self._next_ns = due + period
        if late > self.monitor.rule.margin_ns:
            self.monitor.observe(now, late)
        return due

    @property
    def next_due_ns(self) -> int:
        """The scheduled time of the next tick, ns (after :meth:`start`)."""
        return self._next_ns

    def skip(self, ticks: int) -> int:
        """Virtual clock only: hand out ``ticks`` ticks at once; the last one's time, ns.

        The clock and the tick count end as after as many :meth:`wait` calls (the quiet-tick
        stretch of :mod:`labkit.design.quiet_ticks` ran those ticks).
        """
        if not (self._virtual and isinstance(self._clock, VirtualClock)):
            raise SchedulerError("only a virtual clock's ticks can be skipped")
        if self._next_ns < 0:
            raise SchedulerError("call start() before skip()")
        if ticks < 1:
            raise SchedulerError(f"skip() needs at least one tick; got {ticks}")
        last = self._next_ns + (ticks - 1) * self.period_ns
        now = self._clock.now_ns()
        if last > now:
            self._clock.advance(last - now)
        self._next_ns = last + self.period_ns
        self.ticks += ticks
        return last

    @property
    def lateness_ns(self) -> NDArray[np.int64]:
        """Lateness of every tick so far, nanoseconds (empty under a virtual clock)."""
        return (
            np.frombuffer(self._lateness, dtype=np.int64)
            if self._lateness
            else np.zeros(0, dtype=np.int64)
        )

    def lateness_stats(self) -> dict[str, int]:
        """:func:`lateness_summary` of the ticks so far, as a dict (virtual clock: all zeros)."""
        if self._virtual:
            return LatenessStats(self.ticks, 0, 0, 0, 0, 0, 0).as_dict()
        return lateness_summary(self.lateness_ns, skipped=self.skipped).as_dict()
