"""A withdrawal or an exclusion reaches the participant's running session: real processes.

Observed (issue 12): ``participant withdraw`` while the participant's trial ran, and the
session carried on through the remaining trials and questionnaires and exited 0. Here a
person's session runs as an experimenter runs it: ``labkit session run`` in a real
pseudo-terminal, the keyboard fallback in the distractor window on a private X server (Xvfb),
the wall clock. While a trial runs (the participant holding an arrow key, so the robot is
moving), ``labkit participant withdraw`` (or ``exclude``) runs as a separate process, as the
experimenter's colleague would run it from another terminal. Then:

* the session process ends by itself (bounded at 180 s here only so a hang fails the test; the
  latency is measured and printed, not asserted), with a calm message and its own exit status,
  3 (issue 25: it printed ``error: ...`` and exited 2, a usage error's code);
* the running trial is ``aborted`` in the ledger with ``end_reason`` ``withdrawn`` (or
  ``excluded``), its file closed and in the ledger;
* the trial's recording ends there: no robot state, joystick or autonomy message after its
  end event (only the distractor window's last frames and its final score), and
  the robot commands the participant was giving are in it up to that moment;
* nothing more was recorded: every later trial is still planned, no questionnaire answer, no
  other recording.

Issue 11's "stop while answering": the withdrawal arrives while the session waits at a
questionnaire item (one item already answered); the session ends with no traceback, and
nothing of the half-answered questionnaire is stored.
"""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys
import time
from datetime import datetime
from pathlib import Path

import orjson
import pytest
from mcap.reader import make_reader

from labkit.channels import (
    ASSISTANCE,
    DISTRACTOR_FRAME,
    DISTRACTOR_SCORE,
    ROBOT_STATE,
    TRIAL_EVENTS,
)
from labkit.record.models import TrialState
from labkit.record.study_folder import open_study

pexpect = pytest.importorskip("pexpect")

pytestmark = pytest.mark.slow  # a person's session on the wall clock, in a real terminal

#: A liveness bound, so that a session that never stops fails the test (not a speed target).
LIVENESS_S = 180.0
RUNNING = r"Trial (\d+) of \d+ running"


def _mark(study: Path, verb: str, reason: str, env: dict[str, str]) -> subprocess.Popen:
    """``labkit participant withdraw|exclude`` as a separate process (another terminal)."""
    return subprocess.Popen(
        [
            sys.executable,
            "-m",
            "labkit",
            "participant",
            verb,
            str(study),
            "P01",
            "--reason",
            reason,
        ],
        env=env,
        text=True,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )


def _requested_utc_ns(study: Path) -> int:
    """When the stop was requested: the stop file the command wrote (it stays after)."""
    data = json.loads((study / "locks" / "p01.stop").read_text())
    return int(datetime.fromisoformat(data["requested_utc"]).timestamp() * 1e9)


def _wait_for_eof(child, marker: subprocess.Popen) -> float:
    """Wait (at most LIVENESS_S) for the session to end; the UTC time it was seen ending.

    A colleague's command that failed would leave the session running to its deadline: that
    fails at once, with the command's own message, not as a pexpect timeout."""
    deadline = time.monotonic() + LIVENESS_S
    while child.expect([pexpect.EOF, pexpect.TIMEOUT], timeout=1.0) == 1:
        if marker.poll() not in (None, 0):
            pytest.fail(f"the stop command exited {marker.returncode}: {marker.communicate()}")
        if time.monotonic() > deadline:
            state = "still running" if marker.poll() is None else "done"
            pytest.fail(
                f"the session did not end within {LIVENESS_S:.0f} s of the stop command "
                f"(the command is {state}); its terminal last said {child.before[-300:]!r}"
            )
    seen = time.time()
    child.close()
    return seen


def _messages(path: Path) -> list[tuple[str, int, dict]]:
    with path.open("rb") as f:
        return [
            (c.topic, m.log_time, orjson.loads(m.data))
            for _, c, m in make_reader(f).iter_messages()
        ]


@pytest.mark.parametrize(("verb", "status"), [("withdraw", "withdrawn"), ("exclude", "excluded")])
def test_a_withdrawal_stops_the_running_trial_and_the_session(
    enrolled_study,
    person_session,
    x_display,
    lenient_protocol: Path,
    tmp_path: Path,
    verb: str,
    status: str,
) -> None:
    study = enrolled_study("P01", protocol=lenient_protocol)
    report = tmp_path / "screen"
    child, env = person_session(study, screen_report=report)
    try:
        child.expect("Type start")
        child.sendline("start")
        child.expect(RUNNING)
        window = x_display.wait_for_window("labkit distractor")
        # The participant steers: the right arrow held down in the window.
        x_display.xdotool("windowfocus", "--sync", window)
        x_display.xdotool("keydown", "Right")
        time.sleep(1.5)
        typed_utc_ns = time.time_ns()  # the colleague presses Enter on the command
        marker = _mark(study, verb, "asked to stop", env)
        ended_utc = _wait_for_eof(child, marker)
        out, err = marker.communicate(timeout=30)
    finally:
        x_display.xdotool("keyup", "Right")
        child.close(force=True)
    session_text = child.before or ""
    requested = _requested_utc_ns(study)

    # The colleague's command says what happened; the session's terminal says it too.
    assert marker.returncode == 0, err
    assert f"P01 marked {status}" in out and "was stopped: its trial is aborted" in out
    assert child.exitstatus == 3 and "Traceback" not in session_text
    assert "error:" not in session_text
    assert f"was stopped: participant {status}: asked to stop" in session_text
    assert re.search(
        rf"The robot is stopped; trial \d+ of \d+ \(\w+ in \w+\) is kept as\s+"
        rf"aborted\s+\({status}\)",
        session_text,
    ), session_text

    with open_study(study) as ledger:
        trials = ledger.trials("P01")
        participant = ledger.participant("P01")
        answers = [a for s in ledger.sessions("P01") for a in ledger.answers(s.id)]
    assert participant.status.value == status
    # The participant's window ended on "the robot has stopped", never on "trial done: the
    # next trial is being prepared" (what it showed before the fix, as its game stopped).
    shown = [json.loads(line) for line in (report / "states.jsonl").read_text().splitlines()]
    cards = [(s["phase"], s.get("title")) for s in shown if s["new"]]
    assert cards[-1] == ("stopped", "The robot has stopped"), cards
    stopped_trials = [t for t in trials if t.end_reason == status]
    assert len(stopped_trials) == 1, [(t.id, t.state, t.end_reason, t.abort_reason) for t in trials]
    [stopped] = stopped_trials
    assert stopped.state is TrialState.ABORTED and stopped.sha256
    assert stopped.abort_reason == f"session stopped: participant {status}: asked to stop"
    # Nothing more: the other trials were never started, no questionnaire, no other file.
    others = [t for t in trials if t.id != stopped.id]
    assert all(
        t.state is TrialState.PLANNED or t.end_reason == "deadline_missed" for t in others
    ), [(t.id, t.state, t.end_reason) for t in others]
    assert not any(t.state is TrialState.RUNNING for t in trials)
    assert answers == []
    recorded = {p.name for p in (study / "recordings").glob("*.mcap")}
    assert recorded == {Path(t.mcap_path).name for t in trials if t.mcap_path}

    messages = _messages(study / stopped.mcap_path)
    events = [(t, m) for topic, t, m in messages if topic == TRIAL_EVENTS]
    end_ns, end = events[-1]
    assert f"participant {status}: asked to stop" in end["detail"]
    # The file says how the trial ended as the ledger does: aborted, withdrawn/excluded.
    assert end["event"] == "abort" and end["data"]["end_reason"] == status
    # The file ends with the trial: one robot state per tick, nothing of the robot, the
    # joystick or the autonomy after the end event. Only the distractor window (its own
    # process, stamped when it flipped) adds the frame it was drawing and its final score.
    after = [(topic, (t - end_ns) / 1e6) for topic, t, _ in messages if t > end_ns]
    assert {topic for topic, _ in after} <= {DISTRACTOR_FRAME, DISTRACTOR_SCORE}, after
    scores = [m for topic, _, m in messages if topic == DISTRACTOR_SCORE]
    assert scores and scores[-1]["final"] is True  # the window was stopped with the trial
    states = [m for topic, _, m in messages if topic == ROBOT_STATE]
    assert len(states) == end["data"]["ticks"]
    # The participant was steering until the stop (the robot moving). That the request ended
    # the trial, not the task, is the end reason above. Its time is not compared with the
    # request's: the end event has the time of the tick in which the loop saw the stop (that
    # tick's start), and on a loaded machine the request was once written while that tick was
    # descheduled, 0.53 s after its start.
    commands = [m["a"] for topic, _, m in messages if topic == ASSISTANCE]
    assert any(abs(c) > 1e-6 for c in commands[-1])
    assert math.dist(states[0]["position_m"], states[-1]["position_m"]) > 0.005
    trial_latency = (end_ns - requested) / 1e9
    exit_latency = ended_utc - requested / 1e9
    print(
        f"{verb}: the trial ended {trial_latency:.3f} s and the session process "
        f"{exit_latency:.3f} s after the stop request; the trial ended "
        f"{(end_ns - typed_utc_ns) / 1e9:.3f} s after the command was started"
    )


def test_a_withdrawal_while_answering_the_questionnaire_stores_nothing_half_done(
    enrolled_study, person_session, terminal_questionnaire
) -> None:
    study = enrolled_study("P01", protocol=terminal_questionnaire)
    child, env = person_session(study)
    try:
        # The first condition's trials, each ended by the experimenter (or rerun if a busy
        # machine's deadline rule aborted one), up to its questionnaire.
        while True:
            index = child.expect(["Type start", RUNNING, "Type retry", r"item 1 of (\d+)"])
            if index == 0:
                child.sendline("start")
            elif index == 1:
                if (
                    child.expect([r"Trial \d+ of \d+ (done|aborted)", pexpect.TIMEOUT], timeout=0.8)
                    == 1
                ):
                    child.sendline("")
                    child.expect(r"Trial \d+ of \d+ (done|aborted)")
            elif index == 2:
                child.sendline("retry")
            else:
                break
        child.expect(r"strongly agree")
        child.sendline("5")
        child.expect(r"item 2 of \d+")
        child.expect(r"strongly agree")
        time.sleep(0.3)  # the experimenter is reading item 2 out
        marker = _mark(study, "withdraw", "does not want to go on", env)
        ended_utc = _wait_for_eof(child, marker)
        out, _ = marker.communicate(timeout=30)
    finally:
        child.close(force=True)
    session_text = child.before or ""
    requested = _requested_utc_ns(study)
    print(
        f"withdraw at a questionnaire item: the session process ended "
        f"{ended_utc - requested / 1e9:.3f} s after the stop request"
    )

    assert marker.returncode == 0 and "was stopped" in out
    assert child.exitstatus == 3 and "No trial was running" in session_text
    assert "Traceback" not in session_text and "KeyboardInterrupt" not in session_text
    assert "was stopped: participant withdrawn: does not want to go on" in session_text
    with open_study(study) as ledger:
        trials = ledger.trials("P01")
        sessions = ledger.sessions("P01")
        answers = [a for s in sessions for a in ledger.answers(s.id)]
        status = ledger.participant("P01").status.value
    assert status == "withdrawn"
    # The half-answered questionnaire is not stored, not even its first item.
    assert answers == []
    # No trial was running: none is marked withdrawn; the first condition's trials are
    # complete and the second's were never started; the session stays open (not ended).
    assert not any(t.end_reason == "withdrawn" for t in trials)
    first_block = {t.block_id for t in trials if t.state is TrialState.COMPLETE}
    assert len(first_block) == 1
    later = [t for t in trials if t.block_id not in first_block]
    assert later and all(t.state is TrialState.PLANNED for t in later)
    assert all(s.ended_utc_ns is None for s in sessions)
