"""labkit's real SerialWristband against the real AVR image, emulated by simavr on a real pty.

Every motor observation is in the emulator's simulated time (CPU cycles at 16 MHz, from the
harness's trace), never the wall clock. Under ``CI=true`` these run (a missing toolchain fails);
elsewhere they skip with the reason.
"""

from __future__ import annotations

import contextlib
import os
import select
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from wristband_rig import (
    FIRMWARE,
    Emulator,
    emulator_fixture,
    ended,
    kinds,
    require_firmware_builds,
    wait_events,
)

from labkit.clock import WallClock
from labkit.devices.wristband_patterns import PatternTable
from labkit.devices.wristband_serial import SerialWristband

pytestmark = [pytest.mark.external, pytest.mark.timeout(120)]

TABLE = PatternTable.load()


@pytest.fixture
def emulator(tmp_path: Path):
    yield from emulator_fixture(tmp_path)


@pytest.fixture
def band(emulator: Emulator):
    # Generous timeouts: simavr on a loaded machine stalls now and then (what is tested
    # here is the protocol and the timelines in simulated time, not the link's latency).
    with SerialWristband(
        str(emulator.link), clock=WallClock(), ack_timeout_s=3.0, silence_s=10.0
    ) as band:
        yield band


def check_timeline(trace, name: str, squeeze_ms: int, pattern_ms: int, *, tol_ms: float = 1.0):
    """Every on-interval of every output within ``tol_ms`` of the table (simulated ms)."""
    expected = TABLE.timeline(name, squeeze_ms=squeeze_ms, pattern_ms=pattern_ms)
    first = min((iv[0] for v in expected.intervals.values() for iv in v), default=None)
    if first is None:
        assert all(not v for v in trace.on.values()), trace.on
        return
    offset = trace.first_edge() - first
    for output, spans in expected.intervals.items():
        seen = trace.on[output]
        assert len(seen) == len(spans), (name, output, seen, spans)
        for (a, b), (x, y) in zip(spans, seen, strict=True):
            assert abs(x - offset - a) <= tol_ms, (name, output, "on", a, x - offset)
            assert abs(y - offset - b) <= tol_ms, (name, output, "off", b, y - offset)


@pytest.mark.slow
def test_hello_reports_the_avr_image(band: SerialWristband):
    assert band.info is not None
    assert band.info.target == "avr"
    assert band.info.protocol == 1 and band.info.motors == 6
    assert band.info.table_matches, "the image was built from another patterns.json"
    assert band.connected


@pytest.mark.parametrize(
    "name,squeeze_ms,pattern_ms",
    [
        ("up_down", 1000, 0),
        ("left_right", 1000, 0),
        ("circular", 1000, 0),
        ("up_down", 1000, 2000),  # the protocol's haptic: {squeeze_s: 1.0, pattern_s: 2.0}
        ("squeeze", 300, 200),
        ("all_on", 0, 300),
        ("test", 200, 0),
        ("off", 0, 0),
    ],
)
@pytest.mark.slow
def test_each_pattern_ack_then_done_and_its_timeline(emulator, band, name, squeeze_ms, pattern_ms):
    time.sleep(0.05)
    start_ms = emulator.trace().end_ms
    cid = band.play_pattern(name, power=9, squeeze_ms=squeeze_ms, pattern_ms=pattern_ms)
    events = wait_events(band, ended(cid))
    assert kinds(events, cid) == ["ack", "finished"], events
    ack = next(e for e in events if e.command_id == cid)
    assert ack.latency_ns is not None and ack.latency_ns > 0  # how short: bench wristband's
    check_timeline(emulator.trace().after(start_ms), name, squeeze_ms, pattern_ms)


def test_duty_is_power_over_nine_in_the_compare_registers(emulator, band):
    cid = band.play_pattern("all_on", power=3, squeeze_ms=0, pattern_ms=100)
    wait_events(band, ended(cid))
    values = emulator.trace().values
    # timer 0/2: 8-bit TOP 255; timer 1: TOP 15999 (duty 333 per mille)
    assert max(v for _, v in values["m0"]) == round(333 * 255 / 1000)
    assert max(v for _, v in values["m2"]) == round(333 * 15999 / 1000)
    assert max(v for _, v in values["m5"]) == round(333 * 255 / 1000)


@pytest.mark.slow
def test_preemption_releases_the_squeeze_first(emulator, band):
    # The longest squeeze the firmware allows (1500 ms), so that the second pattern still finds
    # it tightening when this shared machine stalls the test between the two (800 ms was seen
    # to run out under load).
    first = band.play_pattern("up_down", power=9, squeeze_ms=1500, pattern_ms=0)
    wait_events(band, lambda ev: "ack" in kinds(ev, first))
    time.sleep(0.3)
    second = band.play_pattern("left_right", power=9, squeeze_ms=400, pattern_ms=500)
    events = wait_events(band, ended(second))
    assert kinds(events, first) == ["preempted"]
    assert kinds(events, second) == ["ack", "finished"]
    trace = emulator.trace()
    (t1_on, t1_off), (t2_on, t2_off) = trace.on["tighten"]
    (l1_on, l1_off), (l2_on, l2_off) = trace.on["loosen"]
    # Pre-empted while tightening: released first, for as long as it had tightened, and only
    # then does the new pattern tighten; never both H-bridge inputs. "As long" within 2 ms: the
    # firmware counts whole milliseconds, and the pre-empting frame's handling (~0.5 ms on the
    # 16 MHz AVR) falls between a millisecond tick and the output change.
    assert abs(l1_on - t1_off) <= 0.01
    assert abs((l1_off - l1_on) - (t1_off - t1_on)) <= 2.0
    assert l1_off <= t2_on + 0.01 and t2_on - l1_off <= 1.0
    assert abs((t2_off - t2_on) - 400) <= 1.0
    assert abs((l2_off - l2_on) - 400) <= 1.0
    for m in ("m0", "m1", "m2", "m3", "m4", "m5"):
        assert all(not (l1_on <= a < l1_off) for a, _ in trace.on[m]), "a motor ran in release"


def test_bad_checksum_is_refused_and_the_device_carries_on(band):
    band.send_raw(b"1 999 PING*0000\n")
    faults = wait_events(band, lambda ev: any(e.kind == "fault" for e in ev))
    assert any(e.detail.startswith("device_err_crc") for e in faults)
    frames = [payload for _, payload in band.take_frames()]
    assert any(f["direction"] == "tx" and not f["ok"] and f["error"] == "CRC" for f in frames)
    assert any(
        f["direction"] == "rx" and f.get("command") == "ERR" and f["args"] == ["CRC"]
        for f in frames
    )
    cid = band.play_pattern("test", squeeze_ms=100)
    assert kinds(wait_events(band, ended(cid)), cid) == ["ack", "finished"]


def test_oversized_line_trips_the_failsafe(emulator, band):
    cid = band.play_pattern("all_on", power=9, squeeze_ms=0, pattern_ms=5000)
    wait_events(band, lambda ev: "ack" in kinds(ev, cid))
    time.sleep(0.2)
    band.send_raw(b"A" * 100 + b"\n")
    events = wait_events(band, ended(cid))
    failed = [e for e in events if e.command_id == cid and e.kind == "failed"]
    assert failed and failed[0].detail == "fail-safe: oversize"
    assert any(e.kind == "fault" and e.detail.startswith("failsafe_oversize") for e in events)
    trace = emulator.trace()
    ((on, off),) = trace.on["m0"]
    assert off - on < 1000  # cut long before its 5 s
    assert all(
        spans and spans[-1][1] <= off + 1.0
        for spans in (trace.on[m] for m in ("m0", "m1", "m2", "m3", "m4", "m5"))
    )
    assert trace.all_off_at(off + 1.0)
    cid = band.play_pattern("test", squeeze_ms=0)  # it reads on
    assert kinds(wait_events(band, ended(cid)), cid) == ["ack", "finished"]


HOST = textwrap.dedent("""
    import sys, time
    from labkit.devices.wristband_serial import SerialWristband
    # The host's own silence limit far beyond the test's waits: on a busy machine the
    # emulator's simulated second lags the wall clock, and the driver, resumed, would see its
    # 3 s of silence before the device's fail-safe line (a link lost, not the device's word).
    band = SerialWristband(sys.argv[1], silence_s=600)
    band.connect()
    cid = band.play_pattern("all_on", power=9, squeeze_ms=0, pattern_ms=20000)
    while True:
        for e in band.poll():
            print(e.kind, e.command_id, e.detail, flush=True)
        time.sleep(0.01)
""")


@pytest.mark.slow
def test_silent_host_turns_every_motor_off_in_simulated_time(emulator):
    # A real frozen host: the driver's process is stopped with SIGSTOP, so nothing is sent.
    host = subprocess.Popen(
        [sys.executable, "-c", HOST, str(emulator.link)], stdout=subprocess.PIPE, text=True
    )
    try:
        assert host.stdout is not None
        line = ""
        while not line.startswith("ack 0"):
            line = host.stdout.readline()
            assert line, "the host process ended"
        time.sleep(0.5)
        host.send_signal(signal.SIGSTOP)
        # Wait in simulated time (the emulator may run slower than the wall clock here).
        deadline = time.monotonic() + 60
        trace = emulator.trace()
        while trace.on["m0"][-1][1] == float("inf"):
            assert time.monotonic() < deadline, "the fail-safe never turned the motors off"
            time.sleep(0.2)
            trace = emulator.trace()
        host.send_signal(signal.SIGCONT)
        lines = []
        while not any(x.startswith("failed 0") for x in lines):
            ready, _, _ = select.select([host.stdout], [], [], 30)
            assert ready, f"the driver reported no failure after the fail-safe: {lines}"
            lines.append(host.stdout.readline())
        assert "failed 0 fail-safe: silence\n" in lines
    finally:
        host.kill()
        host.wait()
    ((_, off),) = trace.on["m0"]
    last_rx = max(t for t in trace.rx_eol if t < off)
    # The fail-safe fires once the host has been silent for more than 1000 ms (simulated):
    # the firmware counts whole milliseconds, so 1001-1002 ms after the last frame arrived
    # (plus the frame's own transmission time: its end is seen a few bytes early).
    assert 1000.0 <= off - last_rx <= 1005.0, off - last_rx
    for m in ("m0", "m1", "m2", "m3", "m4", "m5", "tighten", "loosen"):
        assert all(b <= off + 1.0 for _, b in trace.on[m]), m
    assert trace.all_off_at(off + 1.0) and trace.all_off_at(trace.end_ms)


@pytest.mark.slow
def test_device_reset_mid_session_the_driver_reconnects(emulator, band):
    cid = band.play_pattern("up_down", power=9, squeeze_ms=500, pattern_ms=0)
    wait_events(band, lambda ev: "ack" in kinds(ev, cid))
    emulator.reset()
    events = wait_events(
        band, lambda ev: any(e.kind == "status" and e.detail.startswith("reconnected") for e in ev)
    )
    assert kinds(events, cid)[-1] == "failed"
    assert any(e.kind == "fault" and e.detail.startswith("device_reset") for e in events)
    trace = emulator.trace()
    assert trace.resets and trace.all_off_at(trace.resets[0] + 0.01)
    cid = band.play_pattern("test", squeeze_ms=100)
    assert kinds(wait_events(band, ended(cid)), cid) == ["ack", "finished"]
    assert band.reconnects == 1


@pytest.mark.slow
def test_device_vanishes_and_comes_back_at_the_same_path(emulator, band):
    emulator.stop()
    wait_events(
        band, lambda ev: any(e.kind == "fault" and e.detail.startswith("link_lost") for e in ev)
    )
    assert not band.connected
    emulator.start()  # a new pty, linked at the same path (as rfcomm keeps /dev/rfcomm0)
    wait_events(
        band, lambda ev: any(e.kind == "status" and e.detail.startswith("reconnected") for e in ev)
    )
    assert band.connected
    cid = band.play_pattern("test", squeeze_ms=0)
    assert kinds(wait_events(band, ended(cid)), cid) == ["ack", "finished"]


#: The link simavr's own uart_pty_connect() makes, one for the whole machine.
GLOBAL_LINK = Path("/tmp/simavr-uart0")


def _link_state(path: Path) -> tuple[int, int, str] | None:
    """``(inode, mtime ns, target)`` of the symbolic link ``path``, or None when there is none."""
    try:
        stat = path.lstat()
        return stat.st_ino, stat.st_mtime_ns, os.readlink(path)
    except OSError:
        return None


def test_two_emulators_at_once_each_print_their_own_pty_first(tmp_path: Path):
    # `make -s -C firmware emulate`, twice at once, stdout and stderr on one pipe as in a
    # terminal: each prints its pty's path before simavr's lines, the two ptys differ, each
    # links only the path it was given, and neither takes over simavr's machine-global
    # /tmp/simavr-uart0 (which the second would have pointed to its own pty).
    require_firmware_builds()
    procs: list[subprocess.Popen[bytes]] = []
    links = [tmp_path / f"band{i}" for i in range(2)]
    before = _link_state(GLOBAL_LINK)
    try:
        for link in links:
            procs.append(
                subprocess.Popen(
                    ["make", "-s", "-C", str(FIRMWARE), "emulate", f"EMU_ARGS=-s 0.5 -l {link}"],
                    stdout=subprocess.PIPE,
                    stderr=subprocess.STDOUT,
                    start_new_session=True,  # make and the emulator it execs: one group
                )
            )
        firsts = []
        for proc in procs:
            assert proc.stdout is not None
            firsts.append(proc.stdout.readline().decode().strip())
        assert all(first.startswith("/dev/pts/") for first in firsts), firsts
        assert firsts[0] != firsts[1]
        for proc in procs:
            assert proc.stdout is not None
            rest = proc.stdout.readline().decode()
            assert rest.startswith("Loaded "), rest  # simavr's own lines follow the path
        assert [os.readlink(link) for link in links] == firsts
        for link in links:
            with SerialWristband(
                str(link), clock=WallClock(), ack_timeout_s=3.0, silence_s=10.0
            ) as band:
                assert band.info is not None and band.info.target == "avr"
        # A link left by another program (pty numbers are reused) may stay as it was; a link
        # made since to one of these ptys can only be theirs.
        after = _link_state(GLOBAL_LINK)
        assert after == before or after is None or after[2] not in firsts, (before, after)
    finally:
        for proc in procs:
            with contextlib.suppress(ProcessLookupError):
                os.killpg(proc.pid, signal.SIGTERM)
            proc.wait(timeout=60)
    assert not any(link.is_symlink() for link in links)  # each removed its own on exit
