"""``labkit session run`` driven as an experimenter would: through a real pseudo-terminal.

The participant is a person (``--participant human``) on the keyboard fallback in a real
distractor window on a private X server (Xvfb), on the wall clock. The test starts trials
(the word ``start``; a bare Enter is refused), adds a note at a prompt, ends trials with the
experimenter's key, answers the questionnaire (invalid answers first, and one correction of the
previous answer), SIGKILLs the session in the middle of a trial, resumes it with the same
command, and then checks the ledger and the files.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from labkit.cli import app
from labkit.record.models import TrialState
from labkit.record.study_folder import open_study

pexpect = pytest.importorskip("pexpect")

START = "Type start and press Enter"
RUNNING = r"Trial \d+ of \d+ running"
ANSWER = r"1 \(strongly disagree\)"
COMMENT = "Any comment on"
FINISHED = r"Session of P01 complete"
ENDED = r"Trial \d+ of \d+ (done|aborted)"
RETRY = "Type retry"


def _labkit(study: Path, env: dict[str, str]):
    command = [
        sys.executable,
        "-m",
        "labkit",
        "session",
        "run",
        str(study),
        "P01",
        "--joystick",
        "keyboard",
        "--no-familiarisation",
        "--accept-timing",
        # This machine has no headset or wristband: their twins, allowed and recorded.
        "--allow-simulated",
        "ar,haptic",
    ]
    return pexpect.spawn(
        command[0], command[1:], env=env, encoding="utf-8", timeout=90, dimensions=(60, 200)
    )


def _drive(
    child, *, kill_in_trial: int | None = None, answers: list[str] | None = None, log: list[str]
) -> str:
    """Answer the session's prompts until it ends; SIGKILL it in its ``kill_in_trial``-th trial.

    Returns ``"killed"`` or ``"finished"``.
    """
    trials_started = 0
    answers = list(answers or [])
    while True:
        index = child.expect([START, RUNNING, ANSWER, COMMENT, FINISHED, RETRY, pexpect.EOF])
        log.append(child.before + (child.after if isinstance(child.after, str) else ""))
        if index == 0:
            child.sendline("start")
        elif index == 1:
            trials_started += 1
            if kill_in_trial == trials_started:
                time.sleep(0.6)  # let the trial record something
                os.kill(child.pid, signal.SIGKILL)
                child.expect(pexpect.EOF)
                return "killed"
            # A trial may end by itself (a deadline miss on a busy machine aborts it, and it
            # runs again); otherwise the experimenter's key ends it.
            if child.expect([ENDED, pexpect.TIMEOUT], timeout=0.6) == 1:
                child.sendline("")
                child.expect(ENDED)
        elif index == 2:
            answer = answers.pop(0) if answers else "5"
            child.sendline(answer)
            if answer == "b":  # the previous item is asked again, with what it was
                child.expect(r"item 2 of \d+")
                child.expect(r"correcting: the answer given was 2")
        elif index == 3:
            child.sendline("clear enough")
        elif index == 4:
            child.expect(pexpect.EOF)
            return "finished"
        elif index == 5:  # a deadline miss on a busy machine aborted a trial: run it again
            child.sendline("retry")
        else:
            raise AssertionError("the session ended unexpectedly:\n" + "".join(log[-5:]))


@pytest.mark.slow
def test_interactive_session_with_sigkill_and_resume(
    enrolled_study, x_display, terminal_questionnaire
):
    study = enrolled_study("P01", protocol=terminal_questionnaire)
    runner = CliRunner()
    env = x_display.env()
    env.update(TERM="dumb", COLUMNS="200")
    log: list[str] = []

    # First run: a note at the first prompt, one trial ended by the experimenter, then a
    # SIGKILL in the middle of the second trial.
    child = _labkit(study, env)
    child.expect(r"Next: trial 1 of 4 \(sorting\)")
    child.expect("automatically: nothing to do")
    child.expect(START)
    child.sendline("")  # Enter alone ends a running trial; it never starts one
    child.expect("Enter alone does not start a trial")
    child.expect(START)
    child.sendline("x")  # not a valid reply: explained, asked again
    child.expect("Expected start")
    child.expect(START)
    child.sendline("n participant asked about the wristband")
    child.expect("Noted")
    assert _drive(child, kill_in_trial=2, log=log) == "killed"

    with open_study(study) as ledger:
        trials = ledger.trials("P01")
        running = [t for t in trials if t.state is TrialState.RUNNING]
        assert len(running) == 1, [(t.id, t.state) for t in trials]
        killed = running[0]
        killed_file = study / killed.mcap_path
        assert killed_file.is_file()
        killed_bytes = killed_file.read_bytes()

    # Second run: the same command resumes; the questionnaire gets invalid answers first.
    child = _labkit(study, env)
    child.expect("Resuming session")
    child.expect("was interrupted")
    # The first item: three invalid answers, then 4; the second: 2, then at the third item
    # b goes back and corrects the second to 6.
    invalid_then_valid = ["9", "four", "0", "4", "2", "b", "6"]
    assert _drive(child, answers=invalid_then_valid, log=log) == "finished"
    text = "".join(log)
    assert text.count("expected a whole number from 1 to 7") >= 3

    with open_study(study) as ledger:
        trials = ledger.trials("P01")
        by_id = {t.id: t for t in trials}
        aborted = by_id[killed.id]
        assert aborted.state is TrialState.ABORTED
        assert "interrupted" in aborted.abort_reason
        rerun = [t for t in trials if t.retry_of_id == killed.id]
        assert len(rerun) == 1 and rerun[0].attempt == killed.attempt + 1
        # Every planned slot ended complete (reruns after deadline misses are allowed).
        slots = {(t.block_id, t.position) for t in trials}
        for slot in slots:
            states = [t.state for t in trials if (t.block_id, t.position) == slot]
            assert TrialState.COMPLETE in states
        sessions = ledger.sessions("P01")
        assert len(sessions) == 1 and sessions[0].ended_utc_ns is not None
        responses = ledger.answers(sessions[0].id)
        questionnaire_items = 0
        for response, answers in responses:
            assert all(1 <= v <= 7 for v in answers.values())
            assert response.comment == "clear enough"
            questionnaire_items = len(answers)
        assert len(responses) == 2 and questionnaire_items > 0
        first = list(responses[0][1].values())
        assert first[0] == 4  # the first valid answer after three invalid
        assert first[1] == 6  # the second item's answer as corrected, not the 2 first given
        notes = [n.text for n in ledger.notes()]
        assert "[P01] participant asked about the wristband" in notes

    # The killed trial's file is untouched, and its recovered copy sits beside it.
    assert killed_file.read_bytes() == killed_bytes
    recovered = killed_file.with_name(killed_file.name + ".recovered.mcap")
    assert recovered.is_file()
    # Nothing recorded was overwritten: one file per attempt.
    files = sorted(
        p.name
        for p in (study / "recordings").glob("*.mcap")
        if not p.name.endswith(".recovered.mcap")
    )
    assert len(files) == len([t for t in trials if t.mcap_path])

    status = runner.invoke(app, ["session", "status", str(study), "--json"])
    data = json.loads(status.output)
    states = [t["state"] for t in data["participants"][0]["trials"]]
    assert states.count("aborted") >= 1 and "running" not in states
