"""Hostile clients of the live server (issue 27): each attack through a real WebSocket or HTTP
connection, a real trial recorder whose file is read back, and a well-behaved client that must
be served all along."""

from __future__ import annotations

import json
import logging
import socket
import threading
import time
from pathlib import Path

import orjson
import pytest
from live_support import DEADLINE_S, wait_until
from mcap.reader import make_reader

from labkit.channels import (
    AR_CALIBRATION,
    AR_RENDERED,
    CRITICALITY,
    DEVICE_STATUS,
    TRIAL_EVENTS,
    validate_message,
)
from labkit.live.publisher import Publisher
from labkit.live.server import LiveServer
from labkit.record.recorder import TrialRecorder

META = {
    "study": "hostile",
    "participant": "P01",
    "session": 1,
    "condition": "ar",
    "task": "placing",
    "trial": 1,
    "protocol_sha256": "0" * 64,
    "seed": 0,
}
ROBOT = [[0.3, -0.3, 0.2], [0.6, 0.2, 0.2], [0.4, 0.0, 0.7], [0.5, 0.3, 0.5]]


@pytest.fixture
def live():
    server = LiveServer(port=0).start()
    yield server
    server.stop()


def _read(path: Path) -> list[tuple[str, int, dict]]:
    with open(path, "rb") as f:
        return [
            (c.topic, m.log_time, orjson.loads(m.data))
            for _, c, m in make_reader(f, validate_crcs=True).iter_messages(log_time_order=False)
        ]


class _Loop:
    """A control loop's stand-in: writes one criticality message a millisecond through the
    live tap until stopped, as a trial does (the file must keep every one)."""

    def __init__(self, sink) -> None:
        self.sink, self.ticks, self._stop = sink, 0, threading.Event()
        self.thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        while not self._stop.is_set():
            self.sink.write(
                CRITICALITY,
                time.time_ns(),
                {"tick": self.ticks, "C": 0.0, "sigma": 0.1, "critical": False},
            )
            self.ticks += 1
            time.sleep(0.001)

    def __enter__(self) -> _Loop:
        self.thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self.thread.join()


def _served(viewer, live: LiveServer, topic: str = TRIAL_EVENTS) -> None:
    """The well-behaved viewer still gets what is published now."""
    marker = {"event": "note", "detail": f"still served {time.monotonic_ns()}"}
    live.offer(topic, time.time_ns(), marker)
    viewer.pump_until(lambda: marker in [m for _, m in viewer.on(topic)], "the viewer's message")


# -- 1. a client's numbers beyond 64 bits -----------------------------------------------------

HOSTILE_ECHOES = (
    {"log_time_ns": 1e20, "entities": 1},
    {"log_time_ns": 2**64 - 1, "entities": 1},
    {"log_time_ns": str(2**63), "entities": 1},
    {"log_time_ns": "-5", "entities": 1},
    {"log_time_ns": "9" * 5000, "entities": 1},
    {"log_time_ns": "100", "entities": 10**30},
    {"log_time_ns": "100", "entities": True},
    {"log_time_ns": "100", "entities": 1, "client_time_ms": 1e308},
    [1, 2, 3],
)


def test_echoes_beyond_64_bits_are_refused_recorded_and_the_trial_keeps_recording(
    tmp_path: Path, live, foxglove_client, caplog
) -> None:
    caplog.set_level(logging.WARNING, logger="labkit.live")
    path = tmp_path / "trial.mcap"
    rec = TrialRecorder(path, metadata=META, chunk_max_age_s=0.01)
    live.begin_trial(rec.write, time.time_ns)
    viewer = foxglove_client(live.ws_url)
    viewer.subscribe(TRIAL_EVENTS, DEVICE_STATUS)
    wait_until(lambda: live.subscribers(DEVICE_STATUS), "the viewer's subscription")
    headset = foxglove_client(live.ws_url)
    headset.pump(0.3)
    headset.advertise(7, AR_RENDERED)
    wait_until(lambda: live.status().headset_connected, "the headset's advertisement")
    with _Loop(live.tap(rec)) as loop:
        for echo in HOSTILE_ECHOES:  # stdlib json: it writes integers of any size
            headset.ws.send(b"\x01" + (7).to_bytes(4, "little") + json.dumps(echo).encode())
        good = {"log_time_ns": str(time.time_ns()), "entities": 4, "client_time_ms": 12.5}
        headset.publish(7, good)
        # One client's messages arrive in order: once the good echo is in, so are the rest.
        wait_until(lambda: live.rendered, "the good echo")
        wait_until(lambda: loop.ticks > 50, "the loop's messages")
        _served(viewer, live)
    viewer.pump_until(lambda: viewer.on(DEVICE_STATUS), "the fault, live")
    live.end_trial()
    summary = rec.close()  # raised RecorderFailedError (writer thread dead) before the fix
    assert live.status().refused_messages == len(HOSTILE_ECHOES)
    assert summary.dropped_counts == {}
    back = _read(path)
    ticks = [m["tick"] for topic, _, m in back if topic == CRITICALITY]
    assert sorted(ticks) == list(range(loop.ticks))  # every message the loop wrote
    [(_, _, echo)] = [m for m in back if m[0] == AR_RENDERED]
    assert echo["entities"] == 4 and echo["frame_log_time_ns"] == int(good["log_time_ns"])
    faults = [m for topic, _, m in back if topic == DEVICE_STATUS]
    assert faults, "the refusals are recorded in the trial's file"
    for fault in faults:
        validate_message(DEVICE_STATUS, fault)
        assert fault["device"] == "live"
        assert fault["faults"][0]["code"] == "refused_client_message"
    assert "log_time_ns must be an integer" in faults[0]["faults"][0]["detail"]
    # Reported once for the burst (a second later, with a count), not once per message.
    refusals = [r for r in caplog.records if "refused /ar/rendered" in r.getMessage()]
    assert 1 <= len(refusals) <= 2 and not any(r.exc_info for r in caplog.records)


def test_the_publisher_drops_and_counts_what_it_cannot_encode_and_goes_on() -> None:
    sent: list[tuple[str, int]] = []
    publisher = Publisher(lambda topic, t, data: sent.append((topic, t)), {"/e": ("every", 0.0)})
    publisher.start()
    try:
        publisher.offer("/e", 1, {"n": 2**64})
        publisher.offer("/e", 2, {"n": object()})
        publisher.offer("/e", 3, {"n": 1})
        wait_until(lambda: sent, "the encodable message")
    finally:
        publisher.stop()
    assert sent == [("/e", 3)]
    assert publisher.failed == {"/e": 2} and publisher.dropped == 2


# -- 3. calibration points no room holds ------------------------------------------------------


@pytest.mark.parametrize(
    ("headset", "expected"),
    [
        ([[1e308, 0, 0], [0, 1e308, 0], [0, 0, 1e308], [1e308, 1e308, 0]], "within ±100 m"),
        ([[-1e300, 0, 0], [0, 0, 0], [0, 1, 0], [1, 0, 0]], "within ±100 m"),
        ([[0, 0, 0]] * 10_000, "at most 64 points"),
    ],
)
def test_absurd_calibration_points_are_refused_and_every_refusal_recorded(
    tmp_path: Path, live, foxglove_client, headset, expected
) -> None:
    written: list[tuple[str, dict]] = []
    live.begin_trial(lambda topic, t, p: written.append((topic, p)), time.time_ns)
    page = foxglove_client(live.ws_url)
    page.pump(0.3)
    page.advertise(3, AR_CALIBRATION)
    time.sleep(0.2)
    robot = ROBOT if len(headset) == len(ROBOT) else [[0, 0, 0]] * len(headset)
    page.publish(3, {"robot_points": robot, "headset_points": headset})
    # Then a good calibration from the same page: served, fitted and accepted.
    page.publish(3, {"robot_points": ROBOT, "headset_points": ROBOT})
    wait_until(lambda: len(written) >= 3, "both verdicts (and the accepted one's /tf)")
    live.end_trial()
    verdicts = [p for topic, p in written if topic == AR_CALIBRATION]
    refused, accepted = verdicts
    validate_message(AR_CALIBRATION, refused)
    assert not refused["accepted"] and expected in refused["reason"]
    assert len(refused["headset_points"]) <= 64
    assert accepted["accepted"] and live.status().calibrated


# -- 4. asset paths no file has -----------------------------------------------------------------


def _raw_get(port: int, target: bytes) -> bytes:
    with socket.create_connection(("127.0.0.1", port), timeout=DEADLINE_S) as s:
        s.sendall(b"GET " + target + b" HTTP/1.1\r\nHost: lab\r\nConnection: close\r\n\r\n")
        answer = b""
        while not answer.endswith(b"\n") or b"\r\n\r\n" not in answer:
            chunk = s.recv(4096)
            if not chunk:
                break
            answer += chunk
    return answer.split(b"\r\n", 1)[0]


@pytest.mark.parametrize(
    "target",
    [b"/assets/" + b"a" * 300, b"/assets/a\x00b", b"/assets/a%00b", b"/assets/" + b"x" * 5000],
)
def test_an_asset_path_no_file_has_is_404_without_a_traceback(live, caplog, target) -> None:
    caplog.set_level(logging.DEBUG, logger="labkit.live")
    assert _raw_get(live.port, target) == b"HTTP/1.1 404 Not Found"
    assert not [r for r in caplog.records if r.exc_info or r.levelno >= logging.ERROR]
    assert _raw_get(live.port, b"/assets/labkit-ar.js") == b"HTTP/1.1 200 OK"


# -- 5. an advertisement of thousands of topics -----------------------------------------------


def test_thousands_of_forbidden_topics_are_one_line_and_channels_are_capped(
    live, foxglove_client, caplog
) -> None:
    caplog.set_level(logging.WARNING, logger="labkit.live")
    viewer = foxglove_client(live.ws_url)
    viewer.subscribe(TRIAL_EVENTS)
    wait_until(lambda: live.subscribers(TRIAL_EVENTS), "the viewer's subscription")
    attacker = foxglove_client(live.ws_url)
    attacker.pump(0.3)
    forbidden = [
        {"id": k, "topic": f"/robot/cmd{k}", "encoding": "json", "schemaName": "x"}
        for k in range(10_000)
    ]
    attacker.ws.send(orjson.dumps({"op": "advertise", "channels": forbidden}).decode())
    allowed = [
        {"id": 20_000 + k, "topic": AR_RENDERED, "encoding": "json", "schemaName": "x"}
        for k in range(1_000)
    ]
    attacker.ws.send(orjson.dumps({"op": "advertise", "channels": allowed}).decode())
    attacker.advertise(99_999, AR_RENDERED)  # a message past the cap: refused, one line
    # Then an echo on the first allowed channel: once it is in, the advertisements were seen.
    attacker.publish(20_000, {"log_time_ns": "1", "entities": 1})
    wait_until(lambda: live.rendered, "the echo on a kept channel")
    _served(viewer, live)
    blocked = [r.getMessage() for r in caplog.records if "blocked" in r.getMessage()]
    # One line for the 10,000 refused topics, one for the channels over the cap (the second
    # advertisement over it, within the second, is counted, not printed again).
    assert len(blocked) == 2, blocked
    assert "10000 channels" in blocked[0] and "/robot/cmd0" in blocked[0]
    assert "984 channels over the cap of 16" in blocked[1]
    assert live.status().refused == 0


def test_a_stream_of_bad_frames_is_a_line_a_second_not_a_line_a_frame(
    live, foxglove_client, caplog
) -> None:
    caplog.set_level(logging.WARNING, logger="labkit.live")
    viewer = foxglove_client(live.ws_url)
    viewer.subscribe(TRIAL_EVENTS)
    wait_until(lambda: live.subscribers(TRIAL_EVENTS), "the viewer's subscription")
    attacker = foxglove_client(live.ws_url)
    attacker.pump(0.3)
    for k in range(2_000):  # data on a channel it never advertised
        attacker.publish(5, {"k": k})
    attacker.advertise(6, AR_RENDERED)
    attacker.publish(6, {"log_time_ns": "1", "entities": 1})
    wait_until(lambda: live.rendered, "the echo after the stream")
    _served(viewer, live)
    blocked = [r.getMessage() for r in caplog.records if "blocked binary" in r.getMessage()]
    assert 1 <= len(blocked) < 2_000 / 10, len(blocked)
