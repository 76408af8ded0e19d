"""A wristband that floods the host with malformed frames after a good HELLO (issue 27, item 6).

Faults are counted and rate-limited (one report per kind and interval, with its count), every
queue the device fills is bounded, and a session beside such a device completes with a bounded
number of fault rows in its ledger. The device is labkit's wire twin on a real pty, flooding
as fast as the pty takes it (faster than the ~1,600 lines/s a real one manages at 115200 baud).
No assertion here is on elapsed time: each bound is on counts, relative to the faults' own
session-clock stamps where an interval is involved.
"""

from __future__ import annotations

import contextlib
import time
from pathlib import Path

import pytest
from test_wristband_link_down import _cleared, _options, _study
from wristband_rig import FloodingTwin

from labkit.devices.wristband_patterns import PatternTable
from labkit.devices.wristband_serial import EVENT_QUEUE_MAX, FRAME_QUEUE_MAX, SerialWristband
from labkit.devices.wristband_session import WristbandSession
from labkit.devices.wristband_wire import encode
from labkit.record.models import TrialState
from labkit.record.study_folder import open_study
from labkit.study.session import run_session
from labkit.study.session_ui import AbortChoice, QuietUI

TABLE = PatternTable.load()
MS = 1_000_000

pytestmark = pytest.mark.timeout(300)


def _ready_session() -> WristbandSession:
    session = WristbandSession(TABLE, port="/dev/band")
    session.open(0)
    session.take_output()
    session.receive(
        encode(
            1,
            "HELLO",
            "fw=1.0.0",
            "proto=1",
            "motors=6",
            "caps=pwm,squeeze,stop",
            "hb=1000",
            f"table={TABLE.crc_hex}",
            "target=avr",
        ),
        1 * MS,
    )
    session.take_events()
    return session


def test_a_flood_of_bad_frames_is_counted_one_report_per_kind_and_second():
    session = _ready_session()
    # 10 s at line rate: about 1,600 malformed lines a second (1 or 2 a millisecond, and a
    # line that is no frame at all every 5th), and device ERRs among them, some with codes the
    # protocol does not have (each would otherwise be a fault kind of its own).
    lines = 0
    for ms in range(2, 10_002):
        now = ms * MS
        chunk = b"1 0 ACK*0000\n" * (1 + ms % 2) + (b"" if ms % 5 else b"\x00junk\n")
        lines += chunk.count(b"\n")
        if ms % 1000 == 500:
            session.receive(encode(3, "ERR", "CRC"), now)
        if ms % 1000 == 700:
            session.receive(encode(0, "ERR", f"INVENTED{ms}"), now)
        session.receive(chunk, now)
        session.tick(now)  # the heartbeat PINGs go out; any line received keeps the link
        session.take_output()
    session.tick(11_100 * MS)
    faults = [e for e in session.take_events() if e.kind == "fault"]
    by_code: dict[str, list] = {}
    for event in faults:
        by_code.setdefault(event.detail.partition(":")[0], []).append(event)
    assert set(by_code) == {"bad_frame", "device_err_crc", "device_err_other"}, set(by_code)
    # Every bad line counted, none reported on its own after the first of its second.
    assert sum(e.count for e in by_code["bad_frame"]) == lines
    assert sum(e.count for e in by_code["device_err_crc"]) == 10
    assert sum(e.count for e in by_code["device_err_other"]) == 10
    # One report per kind and interval (1 s): over the flood's 10 s, at most 1 + 10 each.
    for code, events in by_code.items():
        span_s = (events[-1].t_ns - events[0].t_ns) / 1e9
        assert len(events) <= 2 + span_s, (code, len(events), span_s)
    assert by_code["bad_frame"][0].count == 1  # the first, at once
    assert any("times in 1 s; latest:" in e.detail for e in by_code["bad_frame"])
    assert session.ready


def test_a_flooding_device_on_a_pty_leaves_the_driver_bounded_and_working(tmp_path: Path):
    with FloodingTwin(link=tmp_path / "band") as twin:
        band = SerialWristband(str(tmp_path / "band"), silence_s=30.0, ack_timeout_s=30.0)
        with band:
            # Poll nothing while the device sends more bad lines than the driver keeps.
            deadline = time.monotonic() + 120
            while twin.sent < 2 * FRAME_QUEUE_MAX:
                assert time.monotonic() < deadline, f"the flood stalled at {twin.sent} lines"
                time.sleep(0.05)
            exchange = band._exchange
            assert len(exchange.events) <= EVENT_QUEUE_MAX
            frames = band.take_frames()
            assert len(frames) <= FRAME_QUEUE_MAX < twin.sent
            # The faults: the first at once, then (once its interval has ended) the count.
            events = band.poll()
            deadline = time.monotonic() + 60
            while not any(e.kind == "fault" and e.count > 1 for e in events):
                assert time.monotonic() < deadline, "no counted fault came"
                time.sleep(0.05)
                events += band.poll()
            bad = [e for e in events if e.kind == "fault" and e.detail.startswith("bad_frame")]
            counted = sum(e.count for e in bad)
            assert bad and counted > 10 * len(bad), (len(bad), counted)
            span_s = (bad[-1].t_ns - bad[0].t_ns) / 1e9
            assert len(bad) <= 2 + span_s
            # It still plays: a command is acknowledged through the flood.
            cid = band.play_pattern("test", squeeze_ms=0, pattern_ms=50)
            deadline = time.monotonic() + 60
            seen: list = []
            while not any(e.command_id == cid and e.kind == "ack" for e in seen):
                assert time.monotonic() < deadline, [e for e in seen if e.kind != "fault"]
                seen += band.poll()
                time.sleep(0.005)
            assert band.connected


class _AfterTheFloodBegan(QuietUI):
    """Starts the trial only once the device has sent a thousand malformed lines. An abort
    (a deadline missed on this loaded machine, say) is retried a few times, then ends the
    session (and the test fails on it)."""

    def __init__(self, twin: FloodingTwin) -> None:
        self.twin = twin
        self.aborts = 0

    def after_abort(self, trial, number):  # type: ignore[no-untyped-def]
        self.aborts += 1
        return AbortChoice("retry" if self.aborts < 5 else "end")

    def watch_trial(self, trial, loop):  # type: ignore[no-untyped-def]
        deadline = time.monotonic() + 60
        while self.twin.sent < 1000:
            assert time.monotonic() < deadline, "the device never flooded"
            time.sleep(0.01)
        return contextlib.nullcontext()


@pytest.mark.slow
def test_a_session_beside_a_flooding_wristband_completes_with_counted_fault_rows(tmp_path: Path):
    study = _study(tmp_path)
    link = tmp_path / "band"
    with FloodingTwin(link=link, rate_per_s=1600) as twin:
        options = _options(link)
        ui = _AfterTheFloodBegan(twin)
        outcome = run_session(study, "P01", options, ui, preflight=_cleared(options))
        sent = twin.sent
    with open_study(study) as ledger:
        trials = ledger.trials("P01")
        assert outcome.finished, [(t.id, t.state, t.abort_reason) for t in trials]
        (trial,) = [t for t in trials if t.state is TrialState.COMPLETE]
        rows = [f for f in ledger.faults() if f.trial_id == trial.id and f.device == "wristband"]
    assert trial.degraded
    bad = [f for f in rows if f.code == "bad_frame"]
    assert bad, [f.code for f in rows]
    # Rows carry counts ("N times in S s; latest: ..."), and there are few of them against
    # thousands of malformed lines: each counted row covers a whole interval (1 s) of the
    # limiter's own clock, but the last (flushed when the trial ends). The rows' logged times
    # are when the session polled the driver, which on a loaded machine bunches them, so the
    # rate is checked on the limiter's spans, not on the ledger's times.
    counted = [f.detail for f in bad if " times in " in (f.detail or "")]
    counts = [int(d.split(" times in ")[0]) for d in counted]
    spans = [float(d.split(" times in ")[1].split(" s;")[0]) for d in counted]
    assert counts and sum(counts) > 10 * len(bad), (len(bad), sum(counts))
    assert sum(span < 1.0 for span in spans) <= 1, spans
    assert sent > sum(counts)
