"""Wire protocol v1 of the wristband (``firmware/PROTOCOL.md``): framing, checksums, parsing.

A frame is one ASCII line ``<version> <seq> <COMMAND>[ <arg>]...*<CRC>\\n``, CRC being the four
upper-case hex digits of CRC-16/CCITT-FALSE over every byte before the ``*``. This module is the
host's half of the firmware's ``core/wb_frame.c``; the driver, the twin and the tests share it.

Examples
--------
>>> encode(12, "PLAY", "up_down", 7, 1000, 2000)
b'1 12 PLAY up_down 7 1000 2000*9598\\n'
>>> decode(b"1 3 PING*0000")
Traceback (most recent call last):
...
labkit.devices.wristband_wire.FrameError: wristband frame '1 3 PING*0000': checksum 0000 ...
>>> f = decode(encode(3, "HELLO", "fw=1.0.0", "proto=1"))
>>> f.seq, f.command, f.fields()["proto"]
(3, 'HELLO', '1')
"""

from __future__ import annotations

import binascii
import re
from dataclasses import dataclass

from labkit.errors import DeviceError

__all__ = [
    "DEVICE_LINE_MAX",
    "ERROR_CODES",
    "HOST_LINE_MAX",
    "PROTOCOL_VERSION",
    "Frame",
    "FrameError",
    "LineSplitter",
    "crc16",
    "decode",
    "encode",
]

#: The protocol version this labkit speaks.
PROTOCOL_VERSION = 1
#: Longest line the device accepts, bytes before the ``\\n``.
HOST_LINE_MAX = 64
#: Longest line a device sends, bytes before the ``\\n`` (longer ones are discarded as bad).
DEVICE_LINE_MAX = 112

#: ``ERR`` codes and what they mean (PROTOCOL.md).
ERROR_CODES = {
    "CRC": "checksum missing or wrong",
    "SYNTAX": "not '<version> <seq> <COMMAND> ...'",
    "VERSION": "a protocol version the firmware does not speak",
    "UNKNOWN": "no such command",
    "ARG": "wrong number or value of arguments",
    "OVERSIZE": f"a line longer than {HOST_LINE_MAX} bytes",
}

_TOKEN = re.compile(r"[\x21-\x7e]+")
_COMMAND = re.compile(r"[A-Z]{1,8}")


def crc16(data: bytes) -> int:
    """CRC-16/CCITT-FALSE (polynomial 0x1021, initial 0xFFFF); ``crc16(b"123456789") == 0x29B1``."""
    return binascii.crc_hqx(data, 0xFFFF)


class FrameError(DeviceError):
    """A line that is not a valid frame; ``code`` is the firmware's name for the problem."""

    def __init__(self, line: str, code: str, detail: str) -> None:
        super().__init__(f"wristband frame {line!r}: {detail}")
        self.line = line
        self.code = code


@dataclass(frozen=True, slots=True)
class Frame:
    """A decoded frame.

    Attributes
    ----------
    version, seq : int
        Protocol version and sequence number.
    command : str
        ``HELLO``, ``ACK``, ``DONE``, ...
    args : tuple of str
        The arguments, in order.
    line : str
        The line as it was on the wire, without the ``\\n``.
    """

    version: int
    seq: int
    command: str
    args: tuple[str, ...]
    line: str

    def fields(self) -> dict[str, str]:
        """The ``key=value`` arguments as a dict (``HELLO``, ``BOOT``)."""
        return dict(a.split("=", 1) for a in self.args if "=" in a)


def encode(seq: int, command: str, *args: object, version: int = PROTOCOL_VERSION) -> bytes:
    """The frame's bytes, CRC and ``\\n`` included."""
    body = " ".join([str(version), str(seq), command, *(str(a) for a in args)]).encode("ascii")
    return body + b"*%04X\n" % crc16(body)


def decode(raw: bytes) -> Frame:
    """Check and split one line (with or without its ``\\r\\n``); :class:`FrameError` if bad."""
    line = raw.rstrip(b"\r\n").decode("ascii", errors="replace")
    body, star, crc = line.rpartition("*")
    if not star or not re.fullmatch(r"[0-9A-F]{4}", crc):
        raise FrameError(line, "CRC", "no '*XXXX' checksum at the end of the line")
    expected = crc16(body.encode("ascii", errors="replace"))
    if int(crc, 16) != expected:
        raise FrameError(
            line, "CRC", f"checksum {crc} does not match the line (expected {expected:04X})"
        )
    tokens = body.split(" ")
    if len(tokens) < 3 or not all(_TOKEN.fullmatch(t) for t in tokens):
        raise FrameError(line, "SYNTAX", "expected '<version> <seq> <COMMAND> [args]'")
    version, seq, command = tokens[:3]
    if not (
        version.isdigit() and seq.isdigit() and int(seq) <= 65535 and _COMMAND.fullmatch(command)
    ):
        raise FrameError(line, "SYNTAX", "expected '<version> <seq> <COMMAND> [args]'")
    return Frame(int(version), int(seq), command, tuple(tokens[3:]), line)


class LineSplitter:
    """Cuts a byte stream into lines, bounded: an over-long line is dropped (and counted)."""

    def __init__(self, max_len: int = DEVICE_LINE_MAX) -> None:
        self._buf = bytearray()
        self._max = max_len
        self._discarding = False
        #: Lines dropped for being longer than ``max_len``.
        self.oversized = 0

    def feed(self, data: bytes) -> list[bytes]:
        """The complete lines in ``data`` (after what was fed before), without ``\\n``."""
        out: list[bytes] = []
        start = 0
        while True:
            end = data.find(b"\n", start)
            chunk = data[start:] if end < 0 else data[start:end]
            if not self._discarding:
                self._buf += chunk
                if len(self._buf) > self._max:
                    self._discarding = True
                    self.oversized += 1
                    self._buf.clear()
            if end < 0:
                return out
            if not self._discarding and self._buf.strip(b"\r"):
                out.append(bytes(self._buf).rstrip(b"\r"))
            self._buf.clear()
            self._discarding = False
            start = end + 1
