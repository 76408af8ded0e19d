"""``labkit live replay``: a recorded trial served at its recorded pace, one ready line."""

from __future__ import annotations

import shutil
import ssl
import subprocess
import sys
import threading
import time
import urllib.parse
from pathlib import Path

import orjson
import pytest
from live_support import DEADLINE_S
from mcap.reader import make_reader

from labkit.channels import AR_SCENE, TRIAL_EVENTS
from labkit.live.replay import replay_trial
from labkit.live.server import LiveServer
from labkit.protocol.model import bundled_protocol
from labkit.record.paths import live_files
from labkit.record.study_folder import create_study


def _recorded(path: Path, topic: str) -> list[tuple[int, bytes]]:
    with path.open("rb") as handle:
        return [
            (m.log_time, m.data)
            for _, c, m in make_reader(handle).iter_messages(topics=[topic], log_time_order=True)
        ]


@pytest.fixture
def replay_cli(phases_trial):
    """``labkit live replay`` running on the phases trial; yields (process, ready line)."""
    procs = []

    def start(*extra: str) -> tuple[subprocess.Popen, dict]:
        proc = subprocess.Popen(
            [sys.executable, "-m", "labkit", "live", "replay", str(phases_trial[0]), *extra],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        procs.append(proc)
        line = proc.stdout.readline()
        assert line, proc.stderr.read()
        return proc, orjson.loads(line)

    yield start
    for proc in procs:
        proc.terminate()
        proc.wait(timeout=DEADLINE_S)


def test_replay_prints_one_ready_line_and_serves_the_recorded_frames(
    replay_cli, phases_trial, foxglove_client
) -> None:
    _proc, ready = replay_cli("--loop")
    assert set(ready) == {"ws", "page", "token"}
    assert ready["ws"].startswith("ws://127.0.0.1:") and f"token={ready['token']}" in ready["ws"]
    assert ready["page"].startswith("http://127.0.0.1:") and ready["token"] in ready["page"]
    # Started before the subscription: every frame the client gets was sent after it.
    start = time.monotonic()
    client = foxglove_client(ready["ws"])
    client.subscribe(AR_SCENE, TRIAL_EVENTS)
    client.pump_until(lambda: len(client.on(AR_SCENE)) >= 45, "45 replayed frames")
    elapsed = time.monotonic() - start
    got = [(t, d) for topic, t, d in client.messages if topic == AR_SCENE]
    recorded = dict(_recorded(phases_trial[0], AR_SCENE))
    # Byte for byte what the file holds, with its log_time; never faster than the recorded
    # pace (30 Hz) — a busy machine can only make a replay slower.
    assert all(recorded[t] == data for t, data in got)
    times = [t for t, _ in got]  # up to where the loop started over
    upto = next((i for i in range(1, len(times)) if times[i] < times[i - 1]), len(times))
    span_s = (times[upto - 1] - times[0]) / 1e9
    assert span_s <= elapsed


def test_replay_loops_when_asked(phases_trial) -> None:
    sent: list[int] = []
    stop = threading.Event()

    def on_ready(live) -> None:
        original = live.log

        def counting(topic: str, t: int, data: bytes) -> None:
            sent.append(t)
            original(topic, t, data)
            if len(sent) > 1.5 * total:
                stop.set()

        live.log = counting

    total = sum(1 for _ in _recorded(phases_trial[0], AR_SCENE)) * 2 + 2  # scene, tf, events
    replay_trial(phases_trial[0], loop=True, stop=stop, speed=20.0, on_ready=on_ready)
    assert len(sent) > total  # it started over


@pytest.mark.parametrize(
    ("content", "expected"),
    [
        (None, "does not exist"),
        (b"not an mcap file", "labkit recover"),
    ],
)
def test_replay_of_a_bad_file_is_one_clear_line(tmp_path: Path, content, expected) -> None:
    path = tmp_path / "trial.mcap"
    if content is not None:
        path.write_bytes(content)
    result = subprocess.run(
        [sys.executable, "-m", "labkit", "live", "replay", str(path)],
        capture_output=True,
        text=True,
        timeout=DEADLINE_S,
    )
    assert result.returncode == 2
    assert expected in result.stderr and "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert result.stdout == ""


def test_replay_help() -> None:
    result = subprocess.run(
        [sys.executable, "-m", "labkit", "live", "replay", "--help"],
        capture_output=True,
        text=True,
        timeout=DEADLINE_S,
    )
    assert result.returncode == 0 and "recorded pace" in result.stdout


def _served_certificate(url: str) -> str:
    """The PEM certificate the server at ``url`` presents (reached over loopback)."""
    port = urllib.parse.urlsplit(url).port
    assert port is not None, url
    return ssl.get_server_certificate(("127.0.0.1", port), timeout=DEADLINE_S)


def _pem(text: str) -> bytes:
    return ssl.PEM_cert_to_DER_cert(text)


def test_replay_and_a_session_serve_the_same_study_certificate(
    tmp_path: Path, phases_trial
) -> None:
    # The headset trusts one certificate per study: a replay off loopback of one of the
    # study's trials must present the certificate its sessions present (<study>/live/tls/),
    # not make a second one.
    study = tmp_path / "study1"
    create_study(study, bundled_protocol("demo-quick")).close()
    trial = study / "recordings" / "P01_t1.mcap"
    shutil.copy(phases_trial[0], trial)
    proc = subprocess.Popen(
        [sys.executable, "-m", "labkit", "live", "replay", str(trial), "--host", "0.0.0.0"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        line = proc.stdout.readline() if proc.stdout else ""
        assert line, proc.stderr.read() if proc.stderr else ""
        ready = orjson.loads(line)
        assert ready["page"].startswith("https://")
        by_replay = _served_certificate(ready["page"])
    finally:
        proc.terminate()
        proc.wait(timeout=DEADLINE_S)
    files = live_files(study)
    made = (files.tls / "cert.pem").read_bytes()
    assert _pem(by_replay) == _pem(made.decode())
    with LiveServer.for_study(study, "0.0.0.0", 0) as live:
        assert live.page_url.startswith("https://")
        by_session = _served_certificate(live.page_url)
    assert _pem(by_session) == _pem(by_replay)
    assert (files.tls / "cert.pem").read_bytes() == made  # not made again
    assert sorted(p.name for p in files.folder.iterdir()) == ["tls"]
    assert not (study / "live-tls").exists()


def test_a_replay_outside_a_study_off_loopback_asks_for_a_certificate(
    tmp_path: Path, phases_trial
) -> None:
    loose = tmp_path / "loose" / "trial.mcap"
    loose.parent.mkdir()
    shutil.copy(phases_trial[0], loose)
    result = subprocess.run(
        [sys.executable, "-m", "labkit", "live", "replay", str(loose), "--host", "0.0.0.0"],
        capture_output=True,
        text=True,
        timeout=DEADLINE_S,
    )
    assert result.returncode == 2, result.stderr
    assert "TLS certificate missing" in result.stderr and "<study>/live/tls/" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert not any(p.name.endswith("tls") for p in tmp_path.rglob("*"))
