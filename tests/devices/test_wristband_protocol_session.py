"""The wristband's protocol session on its own: bytes in, bytes out, time as an argument.

No port, no thread, no clock: each test feeds :class:`WristbandSession` the device's frames at
chosen times and checks the frames it sends, the events it reports and the faults it logs. The
last tests put it face to face with :class:`~labkit.devices.wristband_twin.WireTwin` (the
firmware's behaviour in Python), bytes passed by hand, in simulated milliseconds.
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from labkit.devices.wristband import WristbandError
from labkit.devices.wristband_patterns import PatternTable
from labkit.devices.wristband_session import WristbandSession, WristbandVersionError
from labkit.devices.wristband_twin import WireTwin
from labkit.devices.wristband_wire import Frame, decode, encode

TABLE = PatternTable.load()
MS = 1_000_000


def hello(
    seq: int,
    *,
    proto: int = 1,
    table: str = TABLE.crc_hex,
    motors: str = "6",
    **fields: str,
) -> bytes:
    values = {
        "fw": "1.2.3",
        "proto": str(proto),
        "motors": motors,
        "caps": "pwm,squeeze,stop",
        "hb": "1000",
        "table": table,
        "target": "avr",
        **fields,
    }
    return encode(seq, "HELLO", *(f"{k}={v}" for k, v in values.items() if v != "<absent>"))


def sent(session: WristbandSession) -> list[Frame]:
    return [decode(line) for line in session.take_output().splitlines()]


def summary(session: WristbandSession) -> list[tuple[str, int, str]]:
    return [(e.kind, e.command_id, e.detail) for e in session.take_events()]


def make(**options: float) -> WristbandSession:
    return WristbandSession(TABLE, port="/dev/band", baud=115200, **options)


def ready(t_ms: int = 0, **options: float) -> WristbandSession:
    """A session past its handshake at ``t_ms`` (HELLO at t_ms, its reply 1 ms later)."""
    session = make(**options)
    session.open(t_ms * MS)
    (frame,) = sent(session)
    session.receive(hello(frame.seq), (t_ms + 1) * MS)
    session.take_events()
    session.take_frames()
    return session


# -- the handshake --------------------------------------------------------------------------
def test_hello_then_its_reply_makes_the_session_ready():
    session = make()
    assert not session.ready and session.next_deadline_ns() == 2**63 - 1
    session.open(10 * MS)
    (frame,) = sent(session)
    assert (frame.seq, frame.command, frame.args) == (1, "HELLO", ())
    assert session.handshaking and not session.up
    assert session.next_deadline_ns() == 10 * MS + 2000 * MS  # connect_timeout_s
    session.receive(hello(1), 14 * MS)
    assert session.ready and session.up and not session.handshaking
    assert session.info is not None
    assert (session.info.firmware, session.info.target, session.info.motors) == ("1.2.3", "avr", 6)
    assert session.info.capabilities == ("pwm", "squeeze", "stop")
    assert session.info.table_matches
    assert summary(session) == [
        ("status", -1, "connected: /dev/band: firmware 1.2.3 (avr), protocol 1, 6 motors")
    ]
    frames = session.take_frames()
    assert [(t, f["direction"], f.get("command")) for t, f in frames] == [
        (10 * MS, "tx", "HELLO"),
        (14 * MS, "rx", "HELLO"),
    ]


def test_the_handshake_ignores_boot_stale_replies_and_torn_lines():
    session = make()
    session.open(0)
    sent(session)
    # The device's BOOT, the tail of a line from before the port opened, a reply to an older
    # seq: recorded, acted on by nobody, no fault.
    session.receive(
        b"5 PONG 12*ABCD\n" + encode(0, "BOOT", "fw=1.2.3", "proto=1") + encode(7, "ACK"), 1 * MS
    )
    assert session.handshaking and summary(session) == []
    records = [f for _, f in session.take_frames()]
    assert [(f["direction"], f["ok"], f.get("command"), f.get("error")) for f in records] == [
        ("tx", True, "HELLO", None),
        ("rx", False, None, "CRC"),
        ("rx", True, "BOOT", None),
        ("rx", True, "ACK", None),
    ]
    session.receive(hello(1), 2 * MS)
    assert session.ready and [k for k, _, _ in summary(session)] == ["status"]
    session.receive(b"garbage\n", 3 * MS)  # once ready, a bad line is a fault
    ((kind, cid, detail),) = summary(session)
    assert (kind, cid) == ("fault", -1)
    assert detail.startswith("bad_frame: wristband frame 'garbage': no '*XXXX' checksum")


def test_commands_wait_for_the_handshake_then_go_in_order():
    session = make()
    session.open(0)
    sent(session)
    session.send_raw(b"\n", 1 * MS)
    session.play(0, "test", 9, 200, 0, queued_ns=1 * MS, now_ns=1 * MS)
    session.stop(2 * MS)
    assert session.take_output() == b"" and session.pending == 2
    session.receive(hello(1), 5 * MS)
    out = session.take_output()
    assert out.startswith(b"\n")
    assert [(f.command, f.args) for f in map(decode, out[1:].splitlines())] == [
        ("PLAY", ("test", "9", "200", "0")),
        ("STOP", ()),
    ]
    assert session.queue_delay_ns == 4 * MS and session.pending == 1


def test_no_reply_to_hello_within_the_timeout():
    session = make(connect_timeout_s=0.3)
    session.open(0)
    session.tick(299 * MS)
    with pytest.raises(
        WristbandError,
        match=r"no HELLO reply from /dev/band within 0\.3 s at "
        r"115200 baud",
    ):
        session.tick(300 * MS)


def test_another_protocol_version_is_refused():
    session = make()
    session.open(0)
    with pytest.raises(WristbandVersionError, match=r"version 2 .*needs version 1"):
        session.receive(hello(1, proto=2), 1 * MS)
    assert summary(session) == []  # the first connect: its caller hears of it
    other = make()
    other.open(0)
    with pytest.raises(WristbandVersionError, match=r"refused protocol version 1 \(ERR VERSION"):
        other.receive(encode(1, "ERR", "VERSION"), 1 * MS)
    third = make()
    third.open(0)
    with pytest.raises(WristbandError, match="malformed HELLO reply"):
        third.receive(hello(1, motors="six"), 1 * MS)


@pytest.mark.parametrize(
    "field,value",
    [
        ("motors", "99999999999999999999"),
        ("motors", "0"),
        ("motors", "-6"),
        ("hb", "-5"),
        ("hb", "0"),
        ("hb", "200"),  # shorter than labkit's 250 ms heartbeat: the fail-safe would trip
        ("hb", "99999999999999999999"),
        ("table", "ZZZZ"),
        ("table", "12345"),
        ("fw", "latest"),
        ("fw", "1.0.0;rm"),
        ("target", "AVR!"),
        ("caps", "pwm,SQUEEZE"),
        ("target", "<absent>"),
    ],
)
def test_every_hello_field_is_bounded_and_named_when_wrong(field: str, value: str):
    session = make()
    session.open(0)
    with pytest.raises(WristbandError, match="malformed HELLO reply") as info:
        session.receive(hello(1, **{field: value}), 1 * MS)
    message = str(info.value)
    assert f" {field}=" in message and "expected" in message and "\n" not in message
    assert not session.up and session.info is None


def test_a_malformed_hello_after_a_reset_is_a_fault():
    session = ready()
    session.receive(encode(0, "BOOT", "fw=1.2.3", "proto=1"), 10 * MS)
    (frame,) = sent(session)
    summary(session)
    with pytest.raises(WristbandError, match="hb="):
        session.receive(hello(frame.seq, hb="-5"), 11 * MS)
    ((kind, _, detail),) = summary(session)
    assert kind == "fault" and detail.startswith("bad_hello: ")


def test_a_refusal_after_a_reset_is_a_fault_too():
    session = ready()
    session.receive(encode(0, "BOOT", "fw=2.0.0", "proto=2"), 10 * MS)
    (frame,) = sent(session)
    assert frame.command == "HELLO"
    summary(session)
    with pytest.raises(WristbandVersionError):
        session.receive(hello(frame.seq, proto=2), 11 * MS)
    assert [k for k, _, _ in summary(session)] == ["fault"]


def test_another_pattern_table_is_a_warning_not_a_refusal():
    session = make()
    session.open(0)
    session.receive(hello(1, table="0000"), 1 * MS)
    assert session.ready and session.info is not None and not session.info.table_matches
    events = summary(session)
    assert events[0][:2] == ("fault", -1) and events[0][2].startswith("table_mismatch: ")
    assert f"pattern table 0000 differs from labkit's {TABLE.crc_hex}" in events[0][2]
    assert events[1][0] == "status"


# -- commands and their answers -------------------------------------------------------------
def test_ack_done_and_preemption_with_latencies():
    session = ready()
    session.play(0, "up_down", 7, 100, 300, queued_ns=8 * MS, now_ns=10 * MS)
    (play,) = sent(session)
    assert (play.command, play.args) == ("PLAY", ("up_down", "7", "100", "300"))
    assert session.pending == 1 and session.queue_delay_ns == 2 * MS
    session.receive(encode(play.seq, "ACK"), 25 * MS)
    assert session.pending == 0
    session.play(1, "left_right", 7, 100, 300, queued_ns=30 * MS, now_ns=30 * MS)
    (second,) = sent(session)
    session.receive(encode(play.seq, "PRE", second.seq) + encode(second.seq, "ACK"), 40 * MS)
    session.receive(encode(second.seq, "DONE"), 600 * MS)
    events = session.take_events()
    assert [(e.kind, e.command_id, e.latency_ns, e.t_ns) for e in events] == [
        ("ack", 0, 15 * MS, 25 * MS),
        ("preempted", 0, None, 40 * MS),
        ("ack", 1, 10 * MS, 40 * MS),
        ("finished", 1, None, 600 * MS),
    ]
    assert events[1].detail == str(second.seq)
    # Replies to nothing the session sent change nothing.
    session.receive(encode(999, "DONE") + encode(998, "ACK"), 601 * MS)
    assert summary(session) == []


def test_a_command_without_ack_times_out():
    session = ready(silence_s=100.0)
    session.play(4, "test", 9, 0, 0, queued_ns=10 * MS, now_ns=10 * MS)
    (play,) = sent(session)
    assert session.next_deadline_ns() == 10 * MS + 250 * MS  # the heartbeat comes first
    session.tick(260 * MS)
    sent(session)  # a PING
    assert session.next_deadline_ns() == 10 * MS + 500 * MS
    session.tick(510 * MS)
    assert summary(session) == []
    session.tick(511 * MS)
    assert summary(session) == [("timeout", 4, f"no ACK for seq {play.seq}")]
    assert session.pending == 0
    session.receive(encode(play.seq, "ACK"), 512 * MS)  # too late: forgotten
    assert summary(session) == []


def test_refusals_and_failsafes_fail_their_command_and_log_a_fault():
    session = ready()
    session.play(0, "test", 9, 0, 0, queued_ns=0, now_ns=10 * MS)
    session.play(1, "all_on", 9, 0, 5000, queued_ns=0, now_ns=10 * MS)
    first, second = sent(session)
    session.receive(encode(first.seq, "ERR", "ARG"), 20 * MS)
    session.receive(encode(second.seq, "ACK") + encode(second.seq, "SAFE", "oversize"), 30 * MS)
    session.receive(encode(0, "SAFE", "silence"), 40 * MS)  # cut nothing: a fault alone
    assert summary(session) == [
        ("failed", 0, "ERR ARG"),
        ("fault", -1, f"device_err_arg: the device refused seq {first.seq}: ARG"),
        ("ack", 1, ""),
        ("failed", 1, "fail-safe: oversize"),
        ("fault", -1, "failsafe_oversize: the device's fail-safe turned every motor off"),
        ("fault", -1, "failsafe_silence: the device's fail-safe turned every motor off"),
    ]


def test_raw_bytes_are_written_as_they_are_and_recorded_line_by_line():
    session = ready()
    session.send_raw(b"1 999 PING*0000\n" + encode(5, "PING"), 10 * MS)
    assert session.take_output() == b"1 999 PING*0000\n" + encode(5, "PING")
    records = [f for _, f in session.take_frames()]
    assert [(f["direction"], f["ok"], f.get("error"), f.get("seq")) for f in records] == [
        ("tx", False, "CRC", None),
        ("tx", True, None, 5),
    ]


# -- time: the heartbeat, silence -----------------------------------------------------------
def test_heartbeat_ping_after_quiet_and_its_round_trip():
    session = ready(heartbeat_s=0.2)
    # The HELLO went out at 0 ms: the first PING is due 200 ms later, not before.
    assert session.next_deadline_ns() == 200 * MS
    session.tick(199 * MS)
    assert session.take_output() == b""
    session.tick(200 * MS)
    (ping,) = sent(session)
    assert ping.command == "PING" and session.latency_ns is None
    session.receive(encode(ping.seq, "PONG", 1234), 213 * MS)
    assert session.latency_ns == 13 * MS
    session.play(0, "off", 0, 0, 0, queued_ns=300 * MS, now_ns=300 * MS)
    sent(session)
    session.tick(499 * MS)  # any frame sent restarts the heartbeat's count
    assert session.take_output() == b""
    session.tick(500 * MS)
    assert [f.command for f in sent(session)] == ["PING"]


def test_a_silent_device_loses_the_link():
    session = ready(silence_s=3.0)
    session.receive(encode(2, "PONG", 1), 1000 * MS)
    session.tick(4000 * MS)
    with pytest.raises(WristbandError, match=r"no reply from /dev/band for 3\.0 s"):
        session.tick(4001 * MS)


def test_heartbeat_must_beat_the_firmwares_silence_timeout():
    with pytest.raises(WristbandError, match=r"heartbeat_s must be in \(0, 1\.0\) s"):
        make(heartbeat_s=1.0)


def test_sequence_numbers_wrap_to_one_after_65535():
    session = ready(silence_s=1e6)  # HELLO was seq 1
    seqs = []
    for i in range(1, 65537):  # a PING each heartbeat
        session.tick(i * 250 * MS)
        out = session.take_output()
        if i <= 2 or i >= 65534:
            seqs.append(decode(out).seq)
    assert seqs == [2, 3, 65535, 1, 2]
    assert len(session.take_frames()) == 65536


# -- resets and lost links ------------------------------------------------------------------
def test_a_device_reset_fails_what_played_and_shakes_hands_again():
    session = ready()
    session.play(0, "all_on", 9, 0, 5000, queued_ns=0, now_ns=10 * MS)
    (play,) = sent(session)
    session.receive(encode(play.seq, "ACK"), 20 * MS)
    summary(session)
    session.receive(encode(0, "BOOT", "fw=1.2.3", "proto=1"), 100 * MS)
    assert session.up and session.handshaking and session.reconnects == 1
    assert summary(session) == [
        ("failed", 0, "device reset"),
        ("fault", -1, "device_reset: /dev/band restarted (fw=1.2.3 proto=1)"),
    ]
    (again,) = sent(session)
    assert again.command == "HELLO"
    session.play(1, "test", 9, 0, 0, queued_ns=101 * MS, now_ns=101 * MS)  # held meanwhile
    assert session.take_output() == b""
    session.receive(hello(again.seq), 102 * MS)
    assert [f.command for f in sent(session)] == ["PLAY"]
    assert [k for k, _, d in summary(session)] == ["status"]


def test_a_lost_link_fails_everything_and_a_new_port_reconnects():
    session = ready()
    session.play(0, "all_on", 9, 0, 5000, queued_ns=0, now_ns=10 * MS)
    session.link_lost("SerialException: gone", 20 * MS)
    assert not session.up and not session.ready and session.reconnects == 1
    assert summary(session) == [
        ("failed", 0, "link lost"),
        ("fault", -1, "link_lost: /dev/band: SerialException: gone"),
        ("status", -1, "reconnecting: /dev/band"),
    ]
    assert session.take_output() == b""  # what was never written is forgotten
    session.play(1, "test", 9, 0, 0, queued_ns=30 * MS, now_ns=30 * MS)
    session.stop(30 * MS)
    session.tick(10_000 * MS)  # closed: no deadline, no heartbeat
    assert summary(session) == [("failed", 1, "link down")] and session.take_output() == b""
    session.open(40 * MS)
    (frame,) = sent(session)
    session.link_lost("handshake failed", 41 * MS)  # never up again: nothing more to report
    assert summary(session) == [] and session.reconnects == 1
    session.open(50 * MS)
    (frame,) = sent(session)
    session.receive(hello(frame.seq), 51 * MS)
    assert summary(session) == [
        ("status", -1, "reconnected: /dev/band: firmware 1.2.3 (avr), protocol 1, 6 motors")
    ]


# -- against the firmware's behaviour (the Python twin), bytes passed by hand ---------------
def converse(session: WristbandSession, twin: WireTwin, start_ms: int, end_ms: int) -> None:
    """Both ends, one millisecond at a time: what each sends arrives at the other next ms."""
    to_twin, to_host = b"", b""
    for t in range(start_ms, end_ms):
        twin_out = b"".join(twin.feed(to_twin, t) + twin.tick(t))
        session.receive(to_host, t * MS)
        session.tick(t * MS)
        to_twin, to_host = session.take_output(), twin_out


def test_a_whole_conversation_with_the_twin_in_simulated_time():
    twin = WireTwin(now_ms=0)
    session = make()
    session.open(0)
    converse(session, twin, 0, 10)
    assert session.ready and session.info is not None and session.info.target == "twin"
    session.play(0, "test", 9, 200, 0, queued_ns=10 * MS, now_ns=10 * MS)
    converse(session, twin, 10, 3000)
    events = session.take_events()
    kinds = [(e.kind, e.command_id) for e in events]
    assert ("ack", 0) in kinds and ("finished", 0) in kinds
    assert all(e.kind in ("status", "ack", "finished") for e in events), events
    assert twin.safe_events == []  # the heartbeat kept the fail-safe away for 3 s
    assert session.latency_ns == 2 * MS  # one ms each way
    assert twin.played[0][1:5] == ("test", 9, 200, 0)


def test_a_host_that_stops_ticking_trips_the_twins_failsafe():
    twin = WireTwin(now_ms=0)
    session = make()
    session.open(0)
    converse(session, twin, 0, 10)
    session.play(0, "all_on", 9, 0, 20000, queued_ns=10 * MS, now_ns=10 * MS)
    converse(session, twin, 10, 20)
    out = b"".join(twin.tick(1500))  # the host froze: no PING for 1.5 s
    session.receive(out, 1500 * MS)
    assert [(e.kind, e.command_id, e.detail) for e in session.take_events() if e.command_id == 0][
        -1
    ] == ("failed", 0, "fail-safe: silence")


@settings(max_examples=200, deadline=None)
@given(st.lists(st.binary(max_size=150), max_size=8))
def test_any_bytes_from_a_ready_device_are_recorded_never_raised(chunks: list[bytes]):
    session = ready()
    for i, chunk in enumerate(chunks):
        session.receive(chunk, (10 + i) * MS)
    # Nothing valid can come of random bytes (the CRC): each complete line of at most 112
    # bytes is recorded as a bad frame and counted as a fault: the first reported at once,
    # the rest within the interval (1 s) as one more report with their count. The session
    # stays ready.
    session.tick((10 + len(chunks)) * MS + 1_000 * MS)  # the interval has ended
    records = [record for t, record in session.take_frames() if record["direction"] == "rx"]
    faults = session.take_events()
    assert all(not r["ok"] and "error" in r for r in records)
    assert sum(e.count for e in faults) == len(records)
    assert len(faults) == min(len(records), 2)
    assert all(e.kind == "fault" and e.detail.startswith("bad_frame: ") for e in faults)
    assert session.ready
