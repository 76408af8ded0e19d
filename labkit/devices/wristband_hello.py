"""What a wristband says about itself in its ``HELLO`` reply, read and checked field by field.

The reply is ``HELLO fw=<x.y.z> proto=<n> motors=<n> caps=<list> hb=<ms> table=<crc>
target=<name>`` (``firmware/PROTOCOL.md``). :func:`parse_hello` accepts it only when every field
is present and inside its bounds; otherwise it raises :class:`HelloError`, one line naming the
field, what was expected and what came. A device that answers ``motors=99999999999999999999``
or ``hb=-5`` is not a wristband labkit can drive, whatever else it says.

The protocol version (``proto=``) is not checked here: another version is a refusal of its own
(:class:`~labkit.devices.wristband_session.WristbandVersionError`, with what to flash).

Examples
--------
>>> info = parse_hello({"fw": "1.0.0", "proto": "1", "motors": "6", "caps": "pwm,stop",
...                     "hb": "1000", "table": "AB12", "target": "avr"},
...                    table_crc="AB12", heartbeat_ms=250, port="/dev/rfcomm0")
>>> info.motors, info.capabilities, info.table_matches
(6, ('pwm', 'stop'), True)
>>> try:
...     parse_hello({"fw": "1.0.0", "proto": "1", "motors": "6", "caps": "pwm", "hb": "-5",
...                  "table": "AB12", "target": "avr"}, table_crc="AB12", heartbeat_ms=250,
...                 port="/dev/rfcomm0")
... except HelloError as error:
...     print(str(error)[:56])
/dev/rfcomm0: malformed HELLO reply: hb='-5', expected t
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from labkit.devices.wristband import WristbandError

__all__ = ["MAX_HEARTBEAT_MS", "MAX_MOTORS", "DeviceInfo", "HelloError", "parse_hello"]

#: The most vibrotactors a device may announce.
MAX_MOTORS = 64
#: The longest fail-safe timeout a device may announce, ms.
MAX_HEARTBEAT_MS = 60_000

_VERSION = re.compile(r"\d{1,4}\.\d{1,4}\.\d{1,4}(?:[-+][0-9A-Za-z.]{1,16})?")
_WORD = re.compile(r"[a-z0-9_]{1,16}")
_NUMBER = re.compile(r"\d{1,6}")
_CRC = re.compile(r"[0-9A-F]{4}")
_FIELDS = ("fw", "proto", "motors", "caps", "hb", "table", "target")


class HelloError(WristbandError):
    """The device's HELLO reply lacks a field or has one out of its bounds."""


@dataclass(frozen=True, slots=True)
class DeviceInfo:
    """What the device said in HELLO.

    Attributes
    ----------
    firmware : str
        Firmware version (``fw=``).
    protocol : int
        Wire protocol version (``proto=``).
    motors : int
        Vibrotactors, 1 to :data:`MAX_MOTORS`.
    capabilities : tuple of str
        ``caps=`` (``pwm``, ``squeeze``, ``stop``).
    heartbeat_timeout_ms : int
        The device's fail-safe timeout for host silence, ms (above the host's heartbeat, at
        most :data:`MAX_HEARTBEAT_MS`).
    table_crc : str
        CRC-16 of the pattern table the image was built from (four upper-case hex digits).
    target : str
        ``avr``, ``esp32``, ``native``, ``twin``.
    table_matches : bool
        Whether ``table_crc`` equals labkit's own copy's.
    """

    firmware: str
    protocol: int
    motors: int
    capabilities: tuple[str, ...]
    heartbeat_timeout_ms: int
    table_crc: str
    target: str
    table_matches: bool

    def as_dict(self) -> dict[str, object]:
        return {
            "firmware": self.firmware,
            "protocol": self.protocol,
            "motors": self.motors,
            "capabilities": list(self.capabilities),
            "heartbeat_timeout_ms": self.heartbeat_timeout_ms,
            "table_crc": self.table_crc,
            "target": self.target,
            "table_matches": self.table_matches,
        }


def parse_hello(
    fields: dict[str, str], *, table_crc: str, heartbeat_ms: int, port: str
) -> DeviceInfo:
    """The :class:`DeviceInfo` of a HELLO reply's ``key=value`` fields, every one checked.

    Parameters
    ----------
    fields : dict
        The reply's ``key=value`` arguments.
    table_crc : str
        labkit's pattern table's CRC (``table_matches`` compares with it).
    heartbeat_ms : int
        The host's heartbeat period, ms: the device's ``hb`` must be longer, or its fail-safe
        trips between two PINGs.
    port : str
        Where the device is, for the message.

    Raises
    ------
    HelloError
        A field is missing or out of bounds (the message names it).
    """

    def bad(name: str, expected: str) -> HelloError:
        found = fields.get(name)
        shown = "missing" if found is None else f"{found[:40]!r}"
        return HelloError(
            f"{port}: malformed HELLO reply: {name}={shown}, expected {expected}; is it labkit's "
            "firmware (flash it with make -C firmware avr) on the right port?"
        )

    for name in _FIELDS:
        if name not in fields:
            raise bad(name, "the field (HELLO fw= proto= motors= caps= hb= table= target=)")
    firmware = fields["fw"]
    if not _VERSION.fullmatch(firmware):
        raise bad("fw", "a version x.y.z")
    motors = _bounded(fields["motors"], 1, MAX_MOTORS)
    if motors is None:
        raise bad("motors", f"the number of vibrotactors, an integer 1 to {MAX_MOTORS}")
    hb = _bounded(fields["hb"], heartbeat_ms + 1, MAX_HEARTBEAT_MS)
    if hb is None:
        raise bad(
            "hb",
            f"the fail-safe timeout in ms, an integer above labkit's heartbeat ({heartbeat_ms} "
            f"ms) and at most {MAX_HEARTBEAT_MS}",
        )
    caps = tuple(c for c in fields["caps"].split(",") if c)
    if len(caps) > 16 or not all(_WORD.fullmatch(c) for c in caps):
        raise bad("caps", "a comma-separated list of lower-case names (pwm,squeeze,stop)")
    table = fields["table"]
    if not _CRC.fullmatch(table):
        raise bad("table", "the pattern table's CRC-16, four upper-case hex digits")
    target = fields["target"]
    if not _WORD.fullmatch(target):
        raise bad("target", "a lower-case name (avr, esp32, native, twin)")
    return DeviceInfo(
        firmware=firmware,
        protocol=int(fields["proto"]),
        motors=motors,
        capabilities=caps,
        heartbeat_timeout_ms=hb,
        table_crc=table,
        target=target,
        table_matches=table == table_crc,
    )


def _bounded(text: str, low: int, high: int) -> int | None:
    """``text`` as a decimal integer in ``[low, high]``, else None (never a huge int)."""
    if not _NUMBER.fullmatch(text):
        return None
    value = int(text)
    return value if low <= value <= high else None
