"""The headset's echo of each frame it drew: stamped on the session clock, round trip kept.

The page sends, after drawing an AR frame, ``{log_time_ns, entities, client_time_ms}`` on
``/ar/rendered``: the frame's own log time (the headset's clock is not the PC's, so the round
trip is measured on the PC's alone), how many entities it showed and its own clock for
reference. :func:`parse_echo` turns that into the recorded ``/ar/rendered`` message, stamped
with the receipt time; :class:`RenderEchoes` keeps the counts and round trips the status line
and ``labkit bench live`` show.

Examples
--------
>>> echo = parse_echo("ws-1", b'{"log_time_ns": "100", "entities": 3}', received_ns=150)
>>> echo["round_trip_ns"], echo["entities"], echo["client_time_ms"]
(50, 3, None)
>>> echoes = RenderEchoes(); echoes.add(echo); echoes.frames, echoes.last_round_trip_ms
(1, 5e-05)
>>> parse_echo("ws-1", b"{}", received_ns=150) is None
True
"""

from __future__ import annotations

import collections
import logging
from typing import TypedDict

import orjson

__all__ = ["RenderEcho", "RenderEchoes", "parse_echo"]

_log = logging.getLogger("labkit.live")


class RenderEcho(TypedDict):
    """The ``/ar/rendered`` message as recorded (schema ``labkit.ARRendered``)."""

    frame_log_time_ns: int
    received_ns: int
    round_trip_ns: int
    entities: int
    client: str
    client_time_ms: float | None


def parse_echo(client: str, data: bytes, received_ns: int) -> RenderEcho | None:
    """The recorded message for ``client``'s echo ``data`` received at ``received_ns``; None
    (and one warning) for a malformed one, which a misbehaving page must not turn into an
    exception on the SDK's thread."""
    try:
        echo = orjson.loads(data)
        frame = int(echo["log_time_ns"])
        entities = int(echo.get("entities", 0))
        client_ms = echo.get("client_time_ms")
        client_ms = float(client_ms) if client_ms is not None else None
    except (orjson.JSONDecodeError, KeyError, TypeError, ValueError):
        _log.warning("live: ignored a malformed /ar/rendered message from %s: %.80r", client, data)
        return None
    return {
        "frame_log_time_ns": frame,
        "received_ns": received_ns,
        "round_trip_ns": received_ns - frame,
        "entities": entities,
        "client": client,
        "client_time_ms": client_ms,
    }


class RenderEchoes:
    """Echo counts per client and the round trips publish → render → echo."""

    def __init__(self, keep: int = 100_000) -> None:
        #: Round trips, nanoseconds (most recent last; the last ``keep``).
        self.round_trips_ns: collections.deque[int] = collections.deque(maxlen=keep)
        #: Echoes received, per client.
        self.per_client: collections.Counter[str] = collections.Counter()

    def add(self, echo: RenderEcho) -> None:
        self.per_client[echo["client"]] += 1
        self.round_trips_ns.append(echo["round_trip_ns"])

    @property
    def frames(self) -> int:
        """Echoes received from every client."""
        return sum(self.per_client.values())

    @property
    def last_round_trip_ms(self) -> float | None:
        return self.round_trips_ns[-1] / 1e6 if self.round_trips_ns else None
