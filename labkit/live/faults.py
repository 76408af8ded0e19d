"""What the live server refused (or failed at): counted always, reported at a bounded rate.

A client may send the same bad message a thousand times a second. Each one is counted, but a
report — a warning line on the terminal and a ``/device/status`` fault in the running trial's
file — goes out for the first of each client and kind, then at most once per ``interval_ns``
with how many came since. So a flood costs the terminal and the file a line a second, and the
record still says what happened and how often.

Examples
--------
>>> now = [0]
>>> faults = ClientFaults(interval_ns=1_000, clock_ns=lambda: now[0])
>>> faults.note("ws-1", "/ar/rendered", "log_time_ns must be in [0, 9]; got 10")
'refused /ar/rendered from ws-1: log_time_ns must be in [0, 9]; got 10'
>>> faults.note("ws-1", "/ar/rendered", "again") is None
True
>>> now[0] = 1_000
>>> faults.note("ws-1", "/ar/rendered", "and again")
'refused /ar/rendered from ws-1: and again (2 refused since the last report, 3 in all)'
>>> faults.total
3
"""

from __future__ import annotations

import collections
import time
from collections.abc import Callable, Hashable
from typing import Any

__all__ = ["ClientFaults", "Throttle", "device_status"]

#: The fault code of a refused client message on ``/device/status``.
REFUSED_CODE = "refused_client_message"


class Throttle:
    """Counts per key, and whether a report is due: the first, then one per ``interval_ns``.

    Parameters
    ----------
    interval_ns : int
        At most one report per key in this interval, nanoseconds (after the first).
    clock_ns : callable
        Monotonic clock, nanoseconds.
    """

    def __init__(
        self, interval_ns: int = 1_000_000_000, clock_ns: Callable[[], int] = time.monotonic_ns
    ) -> None:
        self._interval_ns = interval_ns
        self._clock_ns = clock_ns
        #: Occurrences per key, in all.
        self.counts: collections.Counter[Hashable] = collections.Counter()
        self._unreported: collections.Counter[Hashable] = collections.Counter()
        self._reported_ns: dict[Hashable, int] = {}

    def due(self, key: Hashable) -> int | None:
        """Count one occurrence of ``key``; how many since the last report when one is due
        now, else None."""
        self.counts[key] += 1
        self._unreported[key] += 1
        now = self._clock_ns()
        last = self._reported_ns.get(key)
        if last is not None and now - last < self._interval_ns:
            return None
        self._reported_ns[key] = now
        return self._unreported.pop(key)


class ClientFaults:
    """Refusals per (client, kind): counted; a report line when one is due (:class:`Throttle`).

    Parameters
    ----------
    interval_ns : int
        At most one report per client and kind in this interval, nanoseconds (after the first).
    clock_ns : callable
        Monotonic clock, nanoseconds.
    """

    def __init__(
        self, interval_ns: int = 1_000_000_000, clock_ns: Callable[[], int] = time.monotonic_ns
    ) -> None:
        self._throttle = Throttle(interval_ns, clock_ns)

    def note(self, client: str, kind: str, detail: str) -> str | None:
        """Count one refusal; the line to report now, or None when one was reported lately."""
        key = (client, kind)
        since = self._throttle.due(key)
        if since is None:
            return None
        line = f"refused {kind} from {client}: {detail}"
        if since > 1:
            total = self._throttle.counts[key]
            line += f" ({since} refused since the last report, {total} in all)"
        return line

    @property
    def total(self) -> int:
        """Refusals from every client, of every kind."""
        return sum(self._throttle.counts.values())


def device_status(line: str) -> dict[str, Any]:
    """The ``/device/status`` message (``labkit.DeviceStatus``) recording a refusal ``line``."""
    return {
        "device": "live",
        "status": "degraded",
        "faults": [{"code": REFUSED_CODE, "severity": "warning", "detail": line}],
    }
