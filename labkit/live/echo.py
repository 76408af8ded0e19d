"""The headset's echo of each frame it drew: stamped on the session clock, round trip kept.

The page sends, after drawing an AR frame, ``{log_time_ns, entities, client_time_ms}`` on
``/ar/rendered``: the frame's own log time (the headset's clock is not the PC's, so the round
trip is measured on the PC's alone), how many entities it showed and its own clock for
reference. :func:`parse_echo` checks each field's type and range
(:mod:`labkit.live.client_input`: a 64-bit time, a plausible entity count, a finite clock) and
the result against the channel's schema, and turns it into the recorded ``/ar/rendered``
message, stamped with the receipt time; :class:`RenderEchoes` keeps the counts and round
trips the status line and ``labkit bench live`` show.

Examples
--------
>>> echo = parse_echo("ws-1", b'{"log_time_ns": "100", "entities": 3}', received_ns=150)
>>> echo["round_trip_ns"], echo["entities"], echo["client_time_ms"]
(50, 3, None)
>>> echoes = RenderEchoes(); echoes.add(echo); echoes.frames, echoes.last_round_trip_ms
(1, 5e-05)
>>> parse_echo("ws-1", b'{"log_time_ns": 1e20, "entities": 1}', received_ns=150)
Traceback (most recent call last):
...
labkit.live.client_input.ClientInputError: log_time_ns must be an integer ...
"""

from __future__ import annotations

import collections
from collections.abc import Mapping
from typing import TypedDict

import orjson

from labkit.channels import AR_RENDERED, MessageValidationError, validate_message
from labkit.live.client_input import INT64_MAX, ClientInputError, integer_field, number_field

__all__ = ["MAX_ENTITIES", "RenderEcho", "RenderEchoes", "parse_echo"]

#: More entities than any scene labkit draws (a few goals, the effector, their labels) by far.
MAX_ENTITIES = 100_000
#: The page's own clock (``performance.now()``, ms since it loaded): anything beyond ±1e15 ms
#: (31,000 years) is not a clock.
_MAX_CLIENT_MS = 1e15


class RenderEcho(TypedDict):
    """The ``/ar/rendered`` message as recorded (schema ``labkit.ARRendered``)."""

    frame_log_time_ns: int
    received_ns: int
    round_trip_ns: int
    entities: int
    client: str
    client_time_ms: float | None


def parse_echo(client: str, data: bytes, received_ns: int) -> RenderEcho:
    """The recorded message for ``client``'s echo ``data`` received at ``received_ns``.

    Raises
    ------
    ClientInputError
        One line naming the field that is missing, of the wrong type or out of range (or the
        message that is not a JSON object), so a misbehaving page can neither raise on the
        SDK's thread nor hand the recorder a number it cannot write.
    """
    try:
        echo = orjson.loads(data)
    except orjson.JSONDecodeError:
        raise ClientInputError(f"not JSON: {bytes(data)!r:.60}") from None
    if not isinstance(echo, Mapping):
        raise ClientInputError(f"expected a JSON object; got {bytes(data)!r:.60}")
    frame = integer_field(echo, "log_time_ns", 0, INT64_MAX)
    entities = integer_field({"entities": 0, **echo}, "entities", 0, MAX_ENTITIES)
    client_ms = number_field(echo, "client_time_ms", -_MAX_CLIENT_MS, _MAX_CLIENT_MS, optional=True)
    message: RenderEcho = {
        "frame_log_time_ns": frame,
        "received_ns": received_ns,
        "round_trip_ns": received_ns - frame,
        "entities": entities,
        "client": client,
        "client_time_ms": client_ms,
    }
    try:
        validate_message(AR_RENDERED, message)
    except MessageValidationError as error:
        raise ClientInputError(str(error)) from None
    return message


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
