"""SerialWristband against labkit's wire-level twin on a real pty; the twin against the protocol.

The same driver runs against the emulated AVR image in test_wristband_emulated.py; here the far
end is :class:`~labkit.devices.wristband_twin.PtyTwin`, so these run without a toolchain.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

import pytest
from wristband_rig import ended, kinds, wait_events

from labkit.clock import WallClock
from labkit.devices.wristband_serial import (
    SerialWristband,
    WristbandVersionError,
    parse_port_spec,
)
from labkit.devices.wristband_twin import PtyTwin, WireTwin
from labkit.devices.wristband_wire import decode, encode
from labkit.errors import DeviceError

pytestmark = pytest.mark.timeout(60)


@pytest.fixture
def twin(tmp_path: Path):
    with PtyTwin(link=tmp_path / "band") as twin:
        yield twin


def test_hello_and_frames_recorded(twin: PtyTwin):
    with SerialWristband(twin.path, clock=WallClock()) as band:
        assert band.info is not None and band.info.target == "twin"
        assert band.info.table_matches and band.info.protocol == 1
        frames = [payload for _, payload in band.take_frames()]
    # The twin's BOOT may arrive after the port opened; the driver records it and ignores it.
    commands = [(f["direction"], f["command"]) for f in frames if f["command"] != "BOOT"]
    assert commands[:2] == [("tx", "HELLO"), ("rx", "HELLO")]
    assert all(f["ok"] and decode(f["line"].encode()).line == f["line"] for f in frames)


def test_ack_then_done_and_preemption(twin: PtyTwin):
    with SerialWristband(twin.path, squeeze_s=0.05, pattern_s=0.2, power=5) as band:
        a = band.play_pattern("up_down")
        wait_events(band, lambda ev: "ack" in kinds(ev, a))
        b = band.play_pattern("left_right")
        events = wait_events(band, ended(b))
        assert kinds(events, a) == ["preempted"]
        assert kinds(events, b) == ["ack", "finished"]
        assert events[[e.command_id for e in events].index(b)].latency_ns > 0
    assert twin.twin is not None
    assert [p[1:5] for p in twin.twin.played] == [
        ("up_down", 5, 50, 200),
        ("left_right", 5, 50, 200),
    ]


def test_heartbeat_keeps_the_failsafe_away(twin: PtyTwin):
    with SerialWristband(twin.path, heartbeat_s=0.2) as band:
        pings, deadline = [], time.monotonic() + 60  # 8 heartbeats, however slow the machine
        while len(pings) < 8:
            assert time.monotonic() < deadline, pings
            time.sleep(0.1)
            pings += [f for _, f in band.take_frames() if f.get("command") == "PING"]
        assert band.latency_ns is not None
    assert twin.twin is not None and twin.twin.safe_events == []


def test_incompatible_version_is_refused_with_one_line(tmp_path: Path):
    with PtyTwin(protocol=2) as twin:
        band = SerialWristband(twin.path)
        with pytest.raises(WristbandVersionError) as info:
            band.connect()
    message = str(info.value)
    assert "version 2" in message and "needs version 1" in message and "\n" not in message
    assert not band.connected


def test_absent_port_is_one_clear_line(tmp_path: Path):
    with pytest.raises(DeviceError, match=r"cannot open the wristband port .*absent") as info:
        SerialWristband(str(tmp_path / "absent")).connect()
    assert "\n" not in str(info.value)


def test_a_port_that_never_answers(tmp_path: Path):
    master, slave = os.openpty()
    try:
        band = SerialWristband(os.ttyname(slave), connect_timeout_s=0.3)
        with pytest.raises(DeviceError, match=r"no HELLO reply .* within 0\.3 s"):
            band.connect()
    finally:
        os.close(master)
        os.close(slave)


def test_bad_settings_and_commands_are_refused_before_sending(twin: PtyTwin):
    with pytest.raises(DeviceError, match=r"squeeze must be 0\.\.1500 ms"):
        SerialWristband(twin.path, squeeze_s=2.0)
    with pytest.raises(DeviceError, match=r"power must be 0\.\.9"):
        SerialWristband(twin.path, power=12)
    band = SerialWristband(twin.path)
    with pytest.raises(DeviceError, match="not connected"):
        band.play_pattern("test")
    with pytest.raises(DeviceError, match="expected PORT or PORT@BAUD"):
        parse_port_spec("/dev/ttyUSB0@fast")
    assert parse_port_spec("/dev/ttyUSB0@57600") == ("/dev/ttyUSB0", 57600)


def test_device_vanishes_and_the_driver_reconnects(tmp_path: Path):
    link = tmp_path / "band"
    twin = PtyTwin(link=link).start()
    band = SerialWristband(str(link), reconnect_max_s=0.3)
    band.connect()
    try:
        cid = band.play_pattern("all_on", squeeze_ms=0, pattern_ms=5000)
        wait_events(band, lambda ev: "ack" in kinds(ev, cid))
        twin.stop()
        events = wait_events(band, lambda ev: any(e.detail.startswith("link_lost") for e in ev))
        assert kinds(events, cid)[-1] == "failed"
        assert not band.connected
        lost = band.play_pattern("test")  # while down: fails at once, never waits for the link
        wait_events(band, lambda ev: kinds(ev, lost) == ["failed"])
        twin = PtyTwin(link=link).start()
        wait_events(
            band,
            lambda ev: any(e.kind == "status" and e.detail.startswith("reconnected") for e in ev),
        )
        cid = band.play_pattern("test", squeeze_ms=0)
        assert kinds(wait_events(band, ended(cid)), cid) == ["ack", "finished"]
        assert band.reconnects == 1
    finally:
        band.close()
        twin.stop()


def test_device_reset_is_seen_as_boot_and_recovered(twin: PtyTwin):
    with SerialWristband(twin.path) as band:
        cid = band.play_pattern("all_on", squeeze_ms=0, pattern_ms=5000)
        wait_events(band, lambda ev: "ack" in kinds(ev, cid))
        twin.reboot()  # its state is lost and it says BOOT, as the firmware after a reset
        events = wait_events(
            band,
            lambda ev: any(e.kind == "status" and e.detail.startswith("reconnected") for e in ev),
        )
        assert kinds(events, cid) == ["failed"]
        assert any(e.detail.startswith("device_reset") for e in events)


# -- the twin on its own, in simulated milliseconds -------------------------------------------
def _commands(lines: list[bytes]) -> list[str]:
    return [" ".join((decode(x).command, *decode(x).args)) for x in lines]


def test_twin_refuses_bad_frames_and_trips_on_a_burst():
    twin = WireTwin(now_ms=0)
    twin.tick(0)
    out = twin.feed(b"1 1 PING*0000\n", 1) + twin.feed(b"junk\n", 2)
    assert _commands(out) == ["ERR CRC", "ERR CRC"]
    out = twin.feed(encode(3, "FLY"), 3)
    assert _commands(out) == ["ERR UNKNOWN", "SAFE burst"]
    assert _commands(twin.feed(encode(4, "HELLO", version=2), 4)) == ["ERR VERSION"]


def test_twin_failsafes_on_oversize_and_silence():
    twin = WireTwin(now_ms=0)
    twin.feed(encode(1, "PLAY", "all_on", 9, 0, 10000), 0)
    out = twin.feed(b"A" * 80 + b"\n", 10)
    assert _commands(out) == ["ERR OVERSIZE", "SAFE oversize"]
    twin.feed(encode(2, "PLAY", "all_on", 9, 0, 10000), 20)
    assert twin.tick(1020) == []
    assert _commands(twin.tick(1021)) == ["SAFE silence"]
    assert twin.tick(5000) == []
    assert twin.safe_events == ["oversize", "silence"]


def test_wristband_ping_refuses_a_hello_with_fields_out_of_bounds():
    from typer.testing import CliRunner

    from labkit.cli import app

    hostile = {"motors": "99999999999999999999", "hb": "-5", "table": "ZZZZ"}
    # fw=1.0.0 (the AVR image's): the whole reply then fits a device line (112 bytes).
    with PtyTwin(hello={**hostile, "fw": "1.0.0"}) as twin:
        result = CliRunner().invoke(app, ["wristband", "ping", twin.path])
    assert result.exit_code == 2, result.output
    assert "malformed HELLO reply: motors='99999999999999999999'" in result.output
    assert "Traceback" not in result.output
    # Each field on its own is refused too, and named.
    for field, value in hostile.items():
        with PtyTwin(hello={field: value, "fw": "1.0.0"}) as twin:
            result = CliRunner().invoke(app, ["wristband", "ping", twin.path])
        assert result.exit_code == 2 and f"{field}={value!r}" in result.output, result.output
