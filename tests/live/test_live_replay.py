"""``labkit live replay``: a recorded trial served at its recorded pace, one ready line."""

from __future__ import annotations

import subprocess
import sys
import threading
import time
from pathlib import Path

import orjson
import pytest
from mcap.reader import make_reader

from labkit.live.replay import replay_trial
from labkit.spec.channels import AR_SCENE, TRIAL_EVENTS


def _recorded(path: Path, topic: str) -> list[tuple[int, bytes]]:
    with path.open("rb") as handle:
        return [(m.log_time, m.data) for _, c, m in make_reader(handle).iter_messages(
            topics=[topic], log_time_order=True)]


@pytest.fixture
def replay_cli(phases_trial):
    """``labkit live replay`` running on the phases trial; yields (process, ready line)."""
    procs = []

    def start(*extra: str) -> tuple[subprocess.Popen, dict]:
        proc = subprocess.Popen(
            [sys.executable, "-m", "labkit", "live", "replay", str(phases_trial[0]), *extra],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        procs.append(proc)
        line = proc.stdout.readline()
        assert line, proc.stderr.read()
        return proc, orjson.loads(line)

    yield start
    for proc in procs:
        proc.terminate()
        proc.wait(timeout=10)


def test_replay_prints_one_ready_line_and_serves_the_recorded_frames(
        replay_cli, phases_trial, foxglove_client) -> None:
    _proc, ready = replay_cli("--loop")
    assert set(ready) == {"ws", "page", "token"}
    assert ready["ws"].startswith("ws://127.0.0.1:") and f"token={ready['token']}" in ready["ws"]
    assert ready["page"].startswith("http://127.0.0.1:") and ready["token"] in ready["page"]
    client = foxglove_client(ready["ws"])
    client.subscribe(AR_SCENE, TRIAL_EVENTS)
    start = time.monotonic()
    client.pump(2.5, until=lambda: len(client.on(AR_SCENE)) >= 45)
    elapsed = time.monotonic() - start
    got = [(t, d) for topic, t, d in client.messages if topic == AR_SCENE]
    recorded = dict(_recorded(phases_trial[0], AR_SCENE))
    assert len(got) >= 45
    # Byte for byte what the file holds, with its log_time; at the recorded pace (30 Hz).
    assert all(recorded[t] == data for t, data in got)
    span_s = (got[-1][0] - got[0][0]) / 1e9
    assert span_s <= elapsed + 0.2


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


@pytest.mark.parametrize(("content", "expected"), [
    (None, "does not exist"), (b"not an mcap file", "labkit recover"),
])
def test_replay_of_a_bad_file_is_one_clear_line(tmp_path: Path, content, expected) -> None:
    path = tmp_path / "trial.mcap"
    if content is not None:
        path.write_bytes(content)
    result = subprocess.run([sys.executable, "-m", "labkit", "live", "replay", str(path)],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 2
    assert expected in result.stderr and "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert result.stdout == ""


def test_replay_help() -> None:
    result = subprocess.run([sys.executable, "-m", "labkit", "live", "replay", "--help"],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 0 and "recorded pace" in result.stdout
