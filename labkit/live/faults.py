"""What the live server refused from its clients: counted always, reported at a bounded rate.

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
from collections.abc import Callable
from typing import Any

__all__ = ["ClientFaults", "device_status"]

#: The fault code of a refused client message on ``/device/status``.
REFUSED_CODE = "refused_client_message"


class ClientFaults:
    """Refusals per (client, kind): counted; a report line when one is due.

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
        self._interval_ns = interval_ns
        self._clock_ns = clock_ns
        #: Refusals per (client, kind), since the server started.
        self.counts: collections.Counter[tuple[str, str]] = collections.Counter()
        self._unreported: collections.Counter[tuple[str, str]] = collections.Counter()
        self._reported_ns: dict[tuple[str, str], int] = {}

    def note(self, client: str, kind: str, detail: str) -> str | None:
        """Count one refusal; the line to report now, or None when one was reported lately."""
        key = (client, kind)
        self.counts[key] += 1
        self._unreported[key] += 1
        now = self._clock_ns()
        last = self._reported_ns.get(key)
        if last is not None and now - last < self._interval_ns:
            return None
        self._reported_ns[key] = now
        since = self._unreported.pop(key)
        line = f"refused {kind} from {client}: {detail}"
        if since > 1:
            line += f" ({since} refused since the last report, {self.counts[key]} in all)"
        return line

    @property
    def total(self) -> int:
        """Refusals from every client, of every kind."""
        return sum(self.counts.values())


def device_status(line: str) -> dict[str, Any]:
    """The ``/device/status`` message (``labkit.DeviceStatus``) recording a refusal ``line``."""
    return {
        "device": "live",
        "status": "degraded",
        "faults": [{"code": REFUSED_CODE, "severity": "warning", "detail": line}],
    }
