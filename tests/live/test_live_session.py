"""A wall-clock session with ``--live``: the scene and the experimenter's channels go out live,
the headset page renders them in Chromium and its echoes land in the trial's file."""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import orjson
import pytest
from live_support import DEADLINE_S, FoxgloveClient
from mcap.reader import make_reader
from typer.testing import CliRunner

from labkit.cli import app
from labkit.protocol.model import bundled_protocol

pytestmark = [pytest.mark.external, pytest.mark.slow]

EXPERIMENTER = (
    "/autonomy/belief",
    "/autonomy/criticality",
    "/autonomy/prompt",
    "/joystick",
    "/robot/state",
    "/distractor/score",
)


@pytest.fixture
def study(tmp_path: Path) -> Path:
    folder = tmp_path / "study"
    runner = CliRunner()
    made = runner.invoke(
        app, ["study", "init", str(folder), "--protocol", str(bundled_protocol("demo-quick"))]
    )
    assert made.exit_code == 0, made.output
    added = runner.invoke(app, ["participant", "add", str(folder), "P01", "--consent"])
    assert added.exit_code == 0, added.output
    return folder


def _page_url(proc: subprocess.Popen, lines: list[str]) -> str:
    deadline = time.monotonic() + DEADLINE_S
    while time.monotonic() < deadline:
        line = proc.stdout.readline()
        if not line:
            break
        lines.append(line)
        if line.startswith("Live: headset page "):
            return line.split("Live: headset page ", 1)[1].strip()
    raise AssertionError("no page URL printed:\n" + "".join(lines))


def test_a_live_session_is_seen_by_foxglove_clients_and_the_headset_page(study, new_page) -> None:
    env = dict(os.environ, COLUMNS="200", SDL_VIDEODRIVER="dummy", SDL_AUDIODRIVER="dummy")
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "labkit",
            "session",
            "run",
            str(study),
            "P01",
            "--participant",
            "sim",
            "--clock",
            "wall",
            "--yes",
            "--no-familiarisation",
            "--accept-timing",
            "--live",
            "127.0.0.1:0",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    lines: list[str] = []
    try:
        page_url = _page_url(proc, lines)
        ws_url = page_url.replace("http://", "ws://").replace("/?token=", "/ws?token=")
        viewer = FoxgloveClient(ws_url)
        viewer.subscribe("/ar/scene", "/tf", *EXPERIMENTER)

        def watch() -> None:  # the experimenter's view, read until the server closes it
            from websockets.exceptions import ConnectionClosed

            with contextlib.suppress(ConnectionClosed):
                while proc.poll() is None:
                    viewer.pump(0.2)

        watcher = threading.Thread(target=watch)
        watcher.start()
        page = new_page()
        page.goto(page_url)
        page.wait_for_function("window.labkitAR && window.labkitAR.connected")
        # At least one AR frame drawn (how many depends on the machine: `labkit bench live`).
        page.wait_for_function("window.labkitAR.framesRendered > 0")
        watcher.join(timeout=10 * DEADLINE_S)
        out, err = proc.communicate(timeout=3 * DEADLINE_S)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 0, "".join(lines) + out + err
    seen = {topic for topic, _, _ in viewer.messages}
    assert {"/ar/scene", "/tf", *EXPERIMENTER} - {"/autonomy/prompt"} <= seen, seen
    # What was shown is what was recorded: every live scene frame is in a trial file, byte for
    # byte, under its log_time; and each AR trial holds the page's echoes and the /tf frames.
    recorded: dict[int, bytes] = {}
    rendered = 0
    for path in sorted((study / "recordings").glob("*_ar_haptic_*.mcap")):
        with path.open("rb") as handle:
            for _, channel, message in make_reader(handle).iter_messages():
                if channel.topic == "/ar/scene":
                    recorded[message.log_time] = message.data
                elif channel.topic == "/ar/rendered":
                    echo = orjson.loads(message.data)
                    assert echo["round_trip_ns"] > 0
                    rendered += 1
    live_frames = [(t, data) for topic, t, data in viewer.messages if topic == "/ar/scene"]
    assert live_frames and all(recorded[t] == data for t, data in live_frames)
    assert rendered > 0
    # The audit finds every channel it requires of an AR trial (/tf with messages; the echoes
    # and calibration, event-driven, declared). Gaps in /control/tick on this loaded shared
    # machine are the loop's business, and are not what this test is about.
    from labkit.record.audit import audit_study

    codes = audit_study(study).codes() - {"gap"}
    assert not codes, codes


def test_live_needs_the_wall_clock(study) -> None:
    result = CliRunner().invoke(
        app, ["session", "run", str(study), "P01", "--participant", "sim", "--yes", "--live", "0"]
    )
    assert result.exit_code == 2
    assert "--live needs a wall-clock session" in result.output


def test_a_hostile_client_with_the_token_loses_no_trial(study) -> None:
    """Issue 27, item 1: a client holding the token sends echoes beyond 64 bits through a
    whole session; the session records every trial, the refusals are in the files."""
    env = dict(os.environ, COLUMNS="200", SDL_VIDEODRIVER="dummy", SDL_AUDIODRIVER="dummy")
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "labkit",
            "session",
            "run",
            str(study),
            "P01",
            "--participant",
            "sim",
            "--clock",
            "wall",
            "--yes",
            "--no-familiarisation",
            "--accept-timing",
            "--live",
            "127.0.0.1:0",
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    lines: list[str] = []
    sent = 0
    try:
        page_url = _page_url(proc, lines)
        ws_url = page_url.replace("http://", "ws://").replace("/?token=", "/ws?token=")
        attacker = FoxgloveClient(ws_url)
        attacker.pump(0.3)
        attacker.advertise(7, "/ar/rendered")
        from websockets.exceptions import ConnectionClosed

        with contextlib.suppress(ConnectionClosed):
            while proc.poll() is None:
                for value in ("1e20", str(2**64 - 1), str(10**30)):
                    attacker.ws.send(
                        b"\x01"
                        + (7).to_bytes(4, "little")
                        + f'{{"log_time_ns": {value}, "entities": 1}}'.encode()
                    )
                    sent += 1
                attacker.pump(0.05)
        out, err = proc.communicate(timeout=3 * DEADLINE_S)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 0, "".join(lines) + out + err
    assert sent > 0
    assert "Traceback" not in err, err[:3000]
    # The refusals are summarised (a line a second at most per client), not one per message.
    refused_lines = [line for line in err.splitlines() if "refused /ar/rendered" in line]
    assert 0 < len(refused_lines) < sent, (len(refused_lines), sent)
    from labkit.record.audit import audit_study

    codes = audit_study(study).codes() - {"gap"}
    assert not codes, codes
    faults = 0
    for path in sorted((study / "recordings").glob("*.mcap")):
        with path.open("rb") as handle:
            read = [(c.topic, m.data) for _, c, m in make_reader(handle).iter_messages()]
        topics = {topic for topic, _ in read}
        assert {"/robot/state", "/trial/events"} <= topics, path.name
        assert "/ar/rendered" not in topics  # no hostile echo reached a file
        statuses = [orjson.loads(data) for topic, data in read if topic == "/device/status"]
        faults += sum(s["device"] == "live" for s in statuses)
    assert faults > 0
