"""Hostile frames into the real AVR image under simavr (issue 27, item 10).

The native fuzzer (``firmware/fuzz``) drives the firmware's core on the host; this drives the
AVR image itself, as flashed, through its emulated UART on a pty: its interrupt-fed ring, its
line buffer, its parser, its watchdog. A bounded, seeded campaign (a few tens of kilobytes)
of random bytes, overlong lines, frames with bad checksums, and frames with good checksums but
bad versions, sequence numbers, commands or arguments. Then: the device never drove a motor or
the squeeze (the trace of every output, in simulated time), never reset, answered only
well-formed frames, and still answers a PING and plays a valid PLAY (so the trace could show
a motor turning on: the "never" above is not vacuous).

Under ``CI=true`` this runs (a missing toolchain fails); elsewhere it skips with the reason.
"""

from __future__ import annotations

import os
import random
import threading
import time
import tty
from pathlib import Path

import pytest
from wristband_rig import Emulator, emulator_fixture

from labkit.devices.wristband_wire import FrameError, decode, encode

pytestmark = [pytest.mark.external, pytest.mark.timeout(240)]

OUTPUTS = ("m0", "m1", "m2", "m3", "m4", "m5", "tighten", "loosen")


@pytest.fixture
def emulator(tmp_path: Path):
    yield from emulator_fixture(tmp_path)


class _Port:
    """The emulator's pty opened raw, its output collected into lines by a thread."""

    def __init__(self, path: str) -> None:
        self.fd = os.open(path, os.O_RDWR | os.O_NOCTTY)
        tty.setraw(self.fd)
        self.lines: list[bytes] = []
        self._buffer = b""
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._read, daemon=True)
        self._thread.start()

    def _read(self) -> None:
        import select

        while not self._stop.is_set():
            ready, _, _ = select.select([self.fd], [], [], 0.05)
            if not ready:
                continue
            try:
                data = os.read(self.fd, 4096)
            except OSError:
                return
            self._buffer += data
            *done, self._buffer = self._buffer.split(b"\n")
            self.lines.extend(done)

    def write(self, data: bytes) -> None:
        view = memoryview(data)
        while view:
            view = view[os.write(self.fd, view[:256]) :]

    def write_paced(self, data: bytes, chunk: int = 32, pause_s: float = 0.015) -> None:
        """``data`` at about 2 kB/s of wall time, below the emulated UART's line rate (115200
        baud at half speed: 5.8 kB/s), as a real serial link delivers it. On a loaded machine
        the emulated CPU may take bytes slower than that; they wait in the pty, and a write
        blocks when it is full, as on a real port."""
        for k in range(0, len(data), chunk):
            self.write(data[k : k + chunk])
            time.sleep(pause_s)

    def wait_for(self, predicate, timeout_s: float = 120.0) -> bytes:  # type: ignore[no-untyped-def]
        deadline = time.monotonic() + timeout_s
        seen = 0
        while time.monotonic() < deadline:
            lines = self.lines
            for line in lines[seen:]:
                if predicate(line):
                    return line
            seen = len(lines)
            time.sleep(0.01)
        raise AssertionError(f"no such line from the device in {timeout_s} s: {self.lines[-10:]}")

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2)
        os.close(self.fd)


def _bad_crc(line: bytes, rng: random.Random) -> bytes:
    """``line`` (an encoded frame) with its checksum changed to another valid-looking one."""
    body, _, crc = line.rstrip(b"\n").rpartition(b"*")
    other = crc
    while other == crc:
        other = f"{rng.randrange(0x10000):04X}".encode()
    return body + b"*" + other + b"\n"


def _with_crc(body: str) -> bytes:
    """A line with a correct checksum over ``body`` (whatever ``body`` says)."""
    import binascii

    raw = body.encode("latin-1")
    return raw + f"*{binascii.crc_hqx(raw, 0xFFFF):04X}\n".encode()


def campaign(seed: int) -> list[bytes]:
    """The hostile lines, in order (about 30 KB): none is a frame the device may act on."""
    rng = random.Random(seed)
    lines: list[bytes] = []
    # Random bytes of random lengths (newlines, NULs, 8-bit bytes, CRs all included).
    for _ in range(150):
        lines.append(bytes(rng.randrange(256) for _ in range(rng.randrange(0, 90))) + b"\n")
    # Overlong lines: just over the 64-byte limit, far over it, and 4 KB without a break.
    for n in (65, 66, 100, 113, 500):
        lines.append(b"1 7 PLAY all_on 9 0 1000 " + b"A" * n + b"\n")
    lines.append(bytes(rng.randrange(0x21, 0x7F) for _ in range(4096)) + b"\n")
    # Actuating frames with a wrong checksum, lower-case checksum digits, or none at all.
    for seq in range(1, 40):
        pattern = rng.choice(["all_on", "up_down", "circular", "squeeze", "test"])
        frame = encode(seq, "PLAY", pattern, rng.randrange(10), rng.randrange(1501), 1000)
        lines.append(_bad_crc(frame, rng))
        if frame[-5:-1] != frame[-5:-1].lower():  # hex letters in its checksum
            lines.append(frame[:-5] + frame[-5:-1].lower() + b"\n")
        lines.append(frame.rpartition(b"*")[0] + b"\n")
        lines.append(frame[: rng.randrange(1, len(frame) - 1)] + b"\n")  # cut short
    # Good checksums over frames the protocol refuses: another version, seq out of range,
    # unknown or lower-case commands, arguments out of range or in the wrong number, empty
    # tokens, bytes outside 0x21-0x7E.
    refused = [
        "2 1 PLAY all_on 9 0 1000",
        "0 1 PLAY all_on 9 0 1000x",
        "1 65536 PLAY all_on 9 0 1000",
        "1 99999999999 PLAY all_on 9 0 1000",
        "1 -1 PLAY all_on 9 0 1000",
        "1 2 play all_on 9 0 1000",
        "1 2 PLAYY all_on 9 0 1000",
        "1 2 PLAY all_on 10 0 1000",
        "1 2 PLAY all_on 9 1501 1000",
        "1 2 PLAY all_on 9 0 60001",
        "1 2 PLAY all_on 9 0 99999999999999999999",
        "1 2 PLAY all_on -1 0 1000",
        "1 2 PLAY spin 9 0 1000",
        "1 2 PLAY all_on 9 0",
        "1 2 PLAY all_on 9 0 1000 1 2",
        "1 2 PLAY  all_on 9 0 1000",
        "1 2 PLAY all_on 9 0 1000 ",
        " 1 2 PLAY all_on 9 0 1000",
        "1 2 PLAY all\x01on 9 0 1000",
        "1 2 PLAY all_on\xff 9 0 1000",
        "1 2 PLAY all_on 9 0x10 1000",
        "1 2 PLAY all_on +9 0 1000",
        "1 2 STOP now",
        "1 2 HELLO again",
        "1 2",
        "1",
        "",
    ]
    for body in refused:
        lines.append(_with_crc(body))
    rng.shuffle(lines)
    return lines


def _acts(line: bytes) -> bool:
    """Whether a line is a frame a protocol-v1 device may act on (a valid PLAY or STOP)."""
    try:
        frame = decode(line.rstrip(b"\n"))
    except FrameError:
        return False
    if frame.version != 1 or frame.command not in ("PLAY", "STOP"):
        return False
    if frame.command == "STOP":
        return not frame.args
    from labkit.devices.wristband_patterns import PatternTable

    args = frame.args
    if len(args) != 4 or not all(a.isdigit() for a in args[1:]):
        return False
    try:
        PatternTable.load().check_command(args[0], *(int(a) for a in args[1:]))
    except Exception:
        return False
    return True


def test_the_campaign_holds_no_frame_the_device_may_act_on():
    lines = campaign(27)
    assert 10_000 < sum(map(len, lines)) < 60_000
    assert not any(_acts(line) for line in lines)
    assert campaign(27) == lines  # seeded: the same campaign every run


def test_a_burst_of_kilobytes_at_once_is_all_taken(emulator: Emulator):
    """An overlong line of 3 KB, a resynchronising line end and a PING, written in one go,
    faster than the UART takes them: every byte reaches the firmware, which refuses the line
    (ERR OVERSIZE) and answers the PING. simavr 1.6's own pty bridge stopped reading the pty
    after a read that overfilled its fifo while the firmware had nothing to say, and the PING
    was never answered; the harness's bridge reads in the simulation loop instead."""
    port = _Port(emulator.pty)
    try:
        port.write(encode(1, "PING"))
        port.wait_for(lambda line: line.startswith(b"1 1 PONG "))
        port.write(b"B" * 3000 + b"\n" + encode(2, "PING"))
        port.wait_for(lambda line: b" ERR OVERSIZE" in line, timeout_s=60.0)
        port.wait_for(lambda line: line.startswith(b"1 2 PONG "), timeout_s=60.0)
    finally:
        port.close()


@pytest.mark.slow
def test_hostile_frames_into_the_avr_image_never_actuate_and_it_stays_responsive(
    emulator: Emulator,
):
    port = _Port(emulator.pty)
    try:
        port.write(encode(1, "PING"))
        port.wait_for(lambda line: line.startswith(b"1 1 PONG "))
        before = emulator.trace()
        start_ms, resets, start_line = before.end_ms, len(before.resets), len(port.lines)
        port.write_paced(b"".join(campaign(27)))
        # Resynchronise (an empty line), then the liveness check: a PING is answered.
        port.write(b"\n" + encode(40_001, "PING"))
        port.wait_for(lambda line: line.startswith(b"1 40001 PONG "))
        during = emulator.trace()
        end_ms = during.end_ms
        # Never actuated: no output turned on from the first hostile byte to the PONG.
        for name in OUTPUTS:
            assert not [iv for iv in during.on[name] if iv[1] > start_ms], (name, during.on[name])
        assert len(during.resets) == resets, "the watchdog reset the device"
        said = port.lines[start_line:]
        assert not any(b" BOOT " in line for line in said), "the device restarted"
        # Everything it said was a well-formed frame, and it refused (ERR) what it was sent.
        replies = [decode(line.rstrip(b"\r")) for line in said if line.strip(b"\r")]
        errors = {f.args[0] for f in replies if f.command == "ERR"}
        assert {"CRC", "SYNTAX", "VERSION", "UNKNOWN", "ARG", "OVERSIZE"} <= errors, errors
        # And it still acts on a valid frame: the trace can show an actuation.
        port.write(encode(40_002, "PLAY", "all_on", 9, 0, 200))
        port.wait_for(lambda line: line.startswith(b"1 40002 DONE"))
        after = emulator.trace().after(end_ms)
        assert after.on["m0"], "a valid PLAY after the campaign drove no motor"
    finally:
        port.close()
