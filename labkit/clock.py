"""Session clocks: one time base per session, in integer nanoseconds.

Every stream of a session (control ticks, devices, the distractor, the experimenter's notes) is
stamped by one clock, so streams from different threads and processes line up. ``now_ns()`` is
nanoseconds since the Unix epoch (UTC):

* :class:`WallClock` reads the monotonic clock and anchors it to UTC once, at construction, so
  it never jumps when the system clock is adjusted during a session.
* :class:`VirtualClock` starts at a fixed epoch and only moves when the control loop advances
  it, so a seeded simulated run reproduces its log times exactly and runs as fast as it can.
"""

from __future__ import annotations

import time
from datetime import UTC, datetime
from typing import Protocol, runtime_checkable

__all__ = ["VIRTUAL_EPOCH_NS", "Clock", "VirtualClock", "WallClock", "utc_iso"]

#: The anchor of every virtual clock: 2021-01-01T00:00:00Z, in nanoseconds since the Unix epoch.
VIRTUAL_EPOCH_NS = 1_609_459_200_000_000_000


def utc_iso(ns: int | float | None) -> str | None:
    """Nanoseconds since the Unix epoch as ISO 8601 UTC to the second (what people read);
    ``None`` (or NaN) stays ``None``.

    >>> utc_iso(VIRTUAL_EPOCH_NS), utc_iso(None)
    ('2021-01-01T00:00:00Z', None)
    """

    if ns is None or ns != ns:  # None or NaN
        return None
    return datetime.fromtimestamp(int(ns) / 1e9, UTC).strftime("%Y-%m-%dT%H:%M:%SZ")


@runtime_checkable
class Clock(Protocol):
    """What the recorder and the control loop need from a clock."""

    #: UTC time of the session's start, nanoseconds since the Unix epoch.
    anchor_utc_ns: int
    #: ``True`` for a clock that only moves when told to (simulated runs).
    virtual: bool

    def now_ns(self) -> int:
        """Current session time, nanoseconds since the Unix epoch (UTC-anchored)."""
        ...

    def sleep_until(self, t_ns: int) -> None:
        """Return at (or, for a wall clock, as soon as possible after) session time ``t_ns``."""
        ...


class WallClock:
    """Monotonic time anchored to UTC at construction.

    Examples
    --------
    >>> clock = WallClock()
    >>> a = clock.now_ns(); b = clock.now_ns()
    >>> b >= a >= clock.anchor_utc_ns
    True
    """

    virtual = False

    def __init__(self) -> None:
        self.anchor_utc_ns = time.time_ns()
        self._anchor_mono_ns = time.monotonic_ns()

    def now_ns(self) -> int:
        return self.anchor_utc_ns + (time.monotonic_ns() - self._anchor_mono_ns)

    def sleep_until(self, t_ns: int) -> None:
        """Sleep coarsely, then spin for the last 200 µs (sleep alone overshoots by ~60 µs)."""
        spin_ns = 200_000
        while True:
            remaining = t_ns - self.now_ns()
            if remaining <= 0:
                return
            if remaining > spin_ns:
                time.sleep((remaining - spin_ns) / 1e9)


class VirtualClock:
    """A clock that moves only when advanced; anchored to :data:`VIRTUAL_EPOCH_NS`.

    Examples
    --------
    >>> clock = VirtualClock()
    >>> clock.sleep_until(clock.now_ns() + 1_000_000)
    >>> clock.now_ns() - clock.anchor_utc_ns
    1000000
    """

    virtual = True

    def __init__(self, epoch_ns: int = VIRTUAL_EPOCH_NS) -> None:
        self.anchor_utc_ns = epoch_ns
        self._now_ns = epoch_ns

    def now_ns(self) -> int:
        return self._now_ns

    def advance(self, dt_ns: int) -> None:
        """Move the clock forward by ``dt_ns`` nanoseconds (never backward)."""
        if dt_ns < 0:
            raise ValueError(f"a clock only moves forward; got dt_ns={dt_ns}")
        self._now_ns += dt_ns

    def sleep_until(self, t_ns: int) -> None:
        self._now_ns = max(self._now_ns, t_ns)
