"""Faults counted and rate-limited: one report per fault kind and interval, with its count.

A device can raise the same fault thousands of times a second (a wristband sending malformed
frames at line rate: about 1,600 a second at 115200 baud). Each one reported on its own floods
the trial file, the ledger and the memory of whoever queues them. :class:`FaultLimiter` reports
the first fault of a kind at once, counts the next ones of that kind for ``interval_ns``, and
then reports them as one, with their count and the latest detail; a kind quiet for a whole
interval starts afresh. So a flood of ``n`` faults of one kind over ``T`` seconds is at most
``1 + T / interval`` reports, and together their counts are ``n``.

No clock, no thread: times are arguments (``now_ns``), as in
:class:`~labkit.devices.wristband_session.WristbandSession`.

Examples
--------
>>> limiter = FaultLimiter(interval_ns=1_000_000_000)
>>> limiter.add("bad_frame", "crc", 0).text()
'crc'
>>> [limiter.add("bad_frame", f"crc {i}", i * 1_000) for i in range(1, 4)]
[None, None, None]
>>> [(r.code, r.count, r.text()) for r in limiter.due(1_000_000_000)]
[('bad_frame', 3, '3 times in 1 s; latest: crc 3')]
>>> limiter.due(2_000_000_000), limiter.pending
([], 0)
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["OTHER_FAULTS", "FaultLimiter", "FaultReport"]

#: The kind that faults of a new kind are counted under once ``max_kinds`` kinds are open.
OTHER_FAULTS = "other_faults"


@dataclass(frozen=True, slots=True)
class FaultReport:
    """One report: ``count`` faults of kind ``code`` (1: reported as it happened).

    Attributes
    ----------
    code : str
        The fault's kind.
    detail : str
        The (latest) fault's detail.
    count : int
        How many faults this report stands for.
    t_ns : int
        When it was reported, nanoseconds.
    span_ns : int
        For a count above 1: the time the faults were counted over, nanoseconds.
    """

    code: str
    detail: str
    count: int
    t_ns: int
    span_ns: int = 0

    def text(self) -> str:
        """The detail, or for several: ``"N times in S s; latest: <detail>"``."""
        if self.count == 1:
            return self.detail
        return f"{self.count} times in {self.span_ns / 1e9:g} s; latest: {self.detail}"


@dataclass(slots=True)
class _Window:
    """Faults of one kind held back since ``start_ns``, until ``end_ns``."""

    start_ns: int
    end_ns: int
    count: int = 0
    latest: str = ""


class FaultLimiter:
    """At most one report per fault kind and interval, the rest counted into it.

    Parameters
    ----------
    interval_ns : int
        The interval, nanoseconds (> 0).
    max_kinds : int
        Kinds counted at once; faults of further kinds are counted as :data:`OTHER_FAULTS`
        (so that a device inventing kinds cannot grow this either).
    """

    def __init__(self, interval_ns: int, *, max_kinds: int = 32) -> None:
        if interval_ns <= 0 or max_kinds < 1:
            raise ValueError(
                f"FaultLimiter needs interval_ns > 0 and max_kinds >= 1; got {interval_ns}, "
                f"{max_kinds}"
            )
        self.interval_ns = interval_ns
        self.max_kinds = max_kinds
        self._windows: dict[str, _Window] = {}

    @property
    def pending(self) -> int:
        """Faults counted and not yet reported."""
        return sum(w.count for w in self._windows.values())

    def next_due_ns(self) -> int | None:
        """When :meth:`due` next has a report to make (None: nothing held back)."""
        ends = [w.end_ns for w in self._windows.values() if w.count]
        return min(ends) if ends else None

    def add(self, code: str, detail: str, now_ns: int) -> FaultReport | None:
        """A fault now: its report if it is the first of its kind in the interval, else None
        (it is counted, and reported by :meth:`due` when the interval ends)."""
        if code not in self._windows and len(self._windows) >= self.max_kinds:
            code, detail = OTHER_FAULTS, f"{code}: {detail}"
        window = self._windows.get(code)
        if window is not None and now_ns < window.end_ns:
            window.count += 1
            window.latest = detail
            return None
        self._windows[code] = _Window(now_ns, now_ns + self.interval_ns)
        if window is not None and window.count:  # its interval ended before due() was asked
            return FaultReport(code, detail, window.count + 1, now_ns, now_ns - window.start_ns)
        return FaultReport(code, detail, 1, now_ns)

    def due(self, now_ns: int, *, everything: bool = False) -> list[FaultReport]:
        """The counts whose interval has ended (``everything``: all of them, now).

        A kind with faults counted is reported and its next interval starts now; a kind that
        had none is forgotten (its next fault is reported at once).
        """
        reports = []
        for code, window in list(self._windows.items()):
            if not (everything or now_ns >= window.end_ns):
                continue
            if window.count:
                reports.append(
                    FaultReport(code, window.latest, window.count, now_ns, now_ns - window.start_ns)
                )
            if window.count and not everything:
                self._windows[code] = _Window(now_ns, now_ns + self.interval_ns)
            else:
                del self._windows[code]
        return reports
