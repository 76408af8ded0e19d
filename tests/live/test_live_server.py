"""The live server through a real WebSocket: token, allow-list, echoes, calibration, TLS, drops."""

from __future__ import annotations

import logging
import socket
import ssl
import threading
import time
import urllib.error
import urllib.request
from pathlib import Path

import numpy as np
import orjson
import pytest
from live_support import DEADLINE_S, wait_until

from labkit.channels import AR_CALIBRATION, AR_RENDERED, AR_SCENE, TF, validate_message
from labkit.live.proxy import LiveServerError
from labkit.live.publisher import Publisher
from labkit.live.server import LiveServer
from labkit.live.tls import TlsFiles, study_certificate
from labkit.live.transport import parse_address


@pytest.fixture
def live():
    server = LiveServer(port=0).start()
    yield server
    server.stop()


def _status(url: str, context: ssl.SSLContext | None = None) -> int:
    try:
        with urllib.request.urlopen(url, timeout=DEADLINE_S, context=context) as response:
            return response.status
    except urllib.error.HTTPError as error:
        return error.code


def test_missing_or_wrong_token_is_refused_and_logged(live, foxglove_client, caplog) -> None:
    from websockets.exceptions import InvalidStatus

    caplog.set_level(logging.WARNING, logger="labkit.live")
    base = live.ws_url.split("?")[0]
    for url in (base, base + "?token=wrong"):
        with pytest.raises(InvalidStatus, match="401"):
            foxglove_client(url)
    assert _status(live.page_url.split("?")[0]) == 401
    assert _status(live.page_url) == 200
    assert _status(live.page_url.split("?")[0].rstrip("/") + "/assets/labkit-ar.js") == 200
    refusals = [r.getMessage() for r in caplog.records if "refused" in r.getMessage()]
    assert any("missing token" in m and "WebSocket" in m for m in refusals)
    assert any("wrong token" in m for m in refusals)
    assert any("page /" in m for m in refusals)
    assert live.status().refused == 3


def test_a_client_without_the_foxglove_subprotocol_is_refused(live) -> None:
    from websockets.exceptions import InvalidStatus
    from websockets.sync.client import connect

    with pytest.raises(InvalidStatus, match="400"):
        connect(live.ws_url, subprotocols=["chat"], open_timeout=5)


def test_lichtblick_subprotocol_is_accepted_too(live, foxglove_client) -> None:
    client = foxglove_client(live.ws_url, subprotocol="foxglove.websocket.v1")
    client.pump_until(lambda: AR_SCENE in client.channels, "the advertisement")
    assert client.channels[AR_SCENE]["schemaName"] == "foxglove.SceneUpdate"


def test_channels_carry_the_recorded_schemas_and_payloads(live, foxglove_client) -> None:
    from labkit.channels import schema_bytes

    client = foxglove_client(live.ws_url)
    client.subscribe(AR_SCENE)
    assert client.channels[AR_SCENE]["encoding"] == "json"
    assert client.channels[AR_SCENE]["schema"] == schema_bytes("foxglove.SceneUpdate").decode()
    wait_until(lambda: live.subscribers(AR_SCENE), "the subscription")
    frame = {"deletions": [], "entities": [{"id": "goal/a", "spheres": [], "metadata": []}]}
    live.offer(AR_SCENE, 123_456_789, frame)
    client.pump_until(lambda: client.on(AR_SCENE), "the frame")
    assert client.on(AR_SCENE) == [(123_456_789, frame)]


def test_clients_may_publish_only_rendered_and_calibration(live, foxglove_client, caplog) -> None:
    caplog.set_level(logging.WARNING, logger="labkit.live")
    client = foxglove_client(live.ws_url)
    client.pump(0.5)
    client.advertise(1, "/robot/state")
    client.advertise(2, AR_RENDERED)
    client.ws.send(orjson.dumps({"op": "setParameters", "parameters": []}).decode())
    time.sleep(0.3)
    client.publish(1, {"log_time_ns": "5", "entities": 1})  # on the refused channel
    client.publish(2, {"log_time_ns": "7", "entities": 3})
    # Messages of one client reach the server in order: once the allowed one is in, the
    # refused ones before it were blocked (and logged), not late.
    wait_until(lambda: live.rendered, "the echo on the allowed channel")
    assert sum(live.rendered.values()) == 1
    blocked = [r.getMessage() for r in caplog.records if "blocked" in r.getMessage()]
    assert any("'/robot/state'" in m for m in blocked)
    assert any("setParameters" in m for m in blocked)
    assert any("binary" in m for m in blocked)
    assert live.status().headset_connected


def test_render_echo_is_stamped_on_the_session_clock_and_recorded(live, foxglove_client) -> None:
    written: list[tuple[str, int, dict]] = []
    session_now = [2_000_000_000_000]
    live.begin_trial(lambda topic, t, p: written.append((topic, t, p)), lambda: session_now[0])
    client = foxglove_client(live.ws_url)
    client.pump(0.3)
    client.advertise(9, AR_RENDERED)
    time.sleep(0.2)
    client.publish(
        9,
        {"log_time_ns": str(session_now[0] - 40_000_000), "entities": 8, "client_time_ms": 1234.5},
    )
    wait_until(lambda: written, "the recorded echo")
    live.end_trial()
    [(topic, t, message)] = written
    assert topic == AR_RENDERED and t == session_now[0] == message["received_ns"]
    assert message["round_trip_ns"] == 40_000_000 and message["entities"] == 8
    validate_message(AR_RENDERED, message)


def _rotation(seed: int) -> np.ndarray:
    q, r = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    q = q @ np.diag(np.sign(np.diag(r)))
    return q * np.linalg.det(q)


def test_calibration_is_fitted_recorded_stored_and_published(
    tmp_path: Path, foxglove_client
) -> None:
    store = tmp_path / "calibration.json"
    robot = np.array([[0.3, -0.3, 0.2], [0.6, 0.2, 0.2], [0.4, 0.0, 0.7], [0.5, 0.3, 0.5]])
    R, t = _rotation(3), np.array([0.2, 1.1, -0.8])
    headset = robot @ R.T + t
    written: list[tuple[str, int, dict]] = []
    with LiveServer(port=0, calibration_file=store) as live:
        live.begin_trial(lambda topic, tt, p: written.append((topic, tt, p)), time.time_ns)
        viewer = foxglove_client(live.ws_url)
        viewer.subscribe(AR_CALIBRATION, TF)
        headset_page = foxglove_client(live.ws_url)
        headset_page.pump(0.3)
        headset_page.advertise(4, AR_CALIBRATION)
        time.sleep(0.2)
        headset_page.publish(
            4, {"robot_points": robot.tolist(), "headset_points": headset.tolist()}
        )
        viewer.pump_until(
            lambda: viewer.on(AR_CALIBRATION) and viewer.on(TF), "the calibration and its /tf"
        )
        assert live.status().calibrated
    topics = [w[0] for w in written]
    assert topics == [AR_CALIBRATION, TF]
    verdict, tf = written[0][2], written[1][2]
    validate_message(AR_CALIBRATION, verdict)
    validate_message(TF, tf)
    assert verdict["accepted"] and verdict["rms_residual_m"] < 1e-9
    assert (tf["parent_frame_id"], tf["child_frame_id"]) == ("headset", "robot_base")
    np.testing.assert_allclose([tf["translation"][k] for k in "xyz"], t, atol=1e-9)
    assert viewer.on(AR_CALIBRATION)[-1][1]["accepted"]
    # Stored with the session: a new server for the same session starts calibrated, and
    # records the calibration at the start of every trial.
    assert orjson.loads(store.read_bytes())["accepted"]
    again: list[str] = []
    with LiveServer(port=0, calibration_file=store) as live:
        assert live.status().calibrated
        live.begin_trial(lambda topic, tt, p: again.append(topic), time.time_ns)
    assert again == [AR_CALIBRATION, TF]


def test_calibration_with_a_large_residual_is_refused(live, foxglove_client, caplog) -> None:
    caplog.set_level(logging.WARNING, logger="labkit.live")
    robot = [[0, 0, 0], [0.5, 0, 0], [0, 0.5, 0], [0, 0, 0.5]]
    headset = [[0, 0, 0], [0.5, 0, 0], [0, 0.5, 0], [0, 0, 0.62]]  # one point 12 cm off
    verdict = live.on_calibration(
        "test", orjson.dumps({"robot_points": robot, "headset_points": headset})
    )
    assert not verdict["accepted"] and "calibration refused: RMS residual" in verdict["reason"]
    assert not live.status().calibrated
    validate_message(AR_CALIBRATION, verdict)
    assert any("calibration refused" in r.getMessage() for r in caplog.records)
    bad = live.on_calibration("test", b'{"robot_points": 3}')
    assert not bad["accepted"] and "malformed" in bad["reason"]


def test_port_busy_is_one_clear_line() -> None:
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        with pytest.raises(LiveServerError) as info:
            LiveServer(port=port).start()
    message = str(info.value)
    assert f"127.0.0.1:{port}" in message and "choose another port" in message
    assert "\n" not in message


def test_off_loopback_needs_a_certificate(tmp_path: Path) -> None:
    with pytest.raises(LiveServerError, match=r"TLS certificate missing: serving on 0\.0\.0\.0"):
        LiveServer("0.0.0.0", 0).start()
    missing = TlsFiles(tmp_path / "nope.pem", tmp_path / "nope.key")
    with pytest.raises(LiveServerError, match=r"TLS certificate missing: .*nope.pem"):
        LiveServer("0.0.0.0", 0, tls=missing).start()
    garbage = tmp_path / "bad.pem"
    garbage.write_text("not a certificate")
    with pytest.raises(LiveServerError, match="do not load"):
        LiveServer("127.0.0.1", 0, tls=TlsFiles(garbage, garbage)).start()


def test_the_study_certificate_serves_https_and_wss(tmp_path: Path, foxglove_client) -> None:
    files = study_certificate(tmp_path / "live-tls", "127.0.0.1")
    assert oct(files.key.stat().st_mode & 0o777) == "0o600"
    assert study_certificate(tmp_path / "live-tls", "127.0.0.1") == files  # made once
    trust = ssl.create_default_context(cafile=str(files.cert))
    with LiveServer("127.0.0.1", 0, tls=files) as live:
        assert live.ws_url.startswith("wss://") and live.page_url.startswith("https://")
        assert _status(live.page_url, trust) == 200
        client = foxglove_client(live.ws_url, ssl=trust)
        client.pump_until(lambda: AR_SCENE in client.channels, "the advertisement over wss")
        assert AR_SCENE in client.channels


def test_a_stalled_client_drops_its_frames_and_delays_no_one(live, foxglove_client) -> None:
    # The stalled client: a real WebSocket that subscribes and then never reads again.
    stalled = foxglove_client(live.ws_url)
    stalled.subscribe(AR_SCENE)
    healthy = foxglove_client(live.ws_url)
    healthy.subscribe(AR_SCENE)
    wait_until(lambda: live.subscribers(AR_SCENE) >= 2, "both subscriptions")
    padding = "x" * 60_000  # big frames fill the stalled client's socket buffers quickly
    frames = 120
    received: list = []
    done = threading.Event()

    def read() -> None:
        while not done.is_set():
            healthy.pump(0.1)
        received.extend(healthy.on(AR_SCENE))

    reader = threading.Thread(target=read)
    reader.start()
    try:
        # Frames go out until the stalled client's buffers are full and its frames are being
        # dropped (how many that takes depends on the machine's socket buffers and on how many
        # frames the publisher coalesced). offer() only stores a reference, so this loop runs
        # on while the stalled socket is full; had it waited for it, the loop would end only at
        # the deadline. What offer() costs is measured by `labkit bench live`.
        last, deadline = 0, time.monotonic() + DEADLINE_S
        while last < frames or not live.status().dropped:
            assert time.monotonic() < deadline, "no frame was dropped for the stalled client"
            last += 1
            live.offer(AR_SCENE, last, {"deletions": [], "entities": [], "pad": padding})
            time.sleep(1 / 60)
        # The healthy client gets the newest frame, in order after the others it got (how
        # many of them it keeps depends on how fast it reads: a slow reader's oldest are
        # dropped too).
        wait_until(
            lambda: any(t == last for t, _ in healthy.on(AR_SCENE)),
            "the newest frame at the healthy client",
        )
    finally:
        done.set()
        reader.join()
    times = [t for t, _ in received]
    assert times == sorted(times) and times[-1] == last
    assert len(set(times)) == len(times)


def test_publisher_paces_each_topic_by_its_policy() -> None:
    sent: list[tuple[str, int]] = []
    now = [10**12]  # the publisher's clock, ns: moved by the test alone
    pub = Publisher(
        lambda topic, t, data: sent.append((topic, t)),
        {"/event": ("every", 0), "/scene": ("latest", 0), "/tick": ("sampled", 1.0)},
        clock_ns=lambda: now[0],
    )
    for t in range(5):
        pub.offer("/event", t, {})
        pub.offer("/scene", t, {})
        pub.offer("/tick", t, {})
    pub.flush()
    now[0] += 999_999_999
    pub.offer("/tick", 9, {})  # within 1 s of the last: waits for its next slot
    pub.flush()
    assert sent == [("/event", t) for t in range(5)] + [("/scene", 4), ("/tick", 4)]
    now[0] += 1
    pub.flush()  # its slot has come
    assert sent[-1] == ("/tick", 9)
    with pytest.raises(ValueError, match="pacing"):
        Publisher(lambda *a: None, {"/x": ("sometimes", 0)})


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("0", ("127.0.0.1", 0)),
        ("9001", ("127.0.0.1", 9001)),
        ("0.0.0.0:8765", ("0.0.0.0", 8765)),
        ("[::1]:0", ("::1", 0)),
    ],
)
def test_parse_address(text: str, expected: tuple[str, int]) -> None:
    assert parse_address(text) == expected


@pytest.mark.parametrize("text", ["", "host:", ":80", "70000", "a:b"])
def test_parse_address_rejects_bad_input(text: str) -> None:
    with pytest.raises(LiveServerError, match=r"\[HOST:\]PORT"):
        parse_address(text)
