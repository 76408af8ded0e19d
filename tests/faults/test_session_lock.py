"""Two sessions for one participant (issue 11): a per-participant OS lock, and stopping it.

The issue started a second ``session run`` while the first ran: the second aborted the first's
running trial and recovered it, the first went on writing and then failed. Here the second is
refused naming the holder; a SIGKILLed holder leaves no stuck lock; and another command can
stop the running session through :func:`labkit.record.session_lock.request_stop`.
"""

from __future__ import annotations

import json
import os
import signal
import threading
import time
from pathlib import Path

import pytest
from faultkit import assert_one_line_error, labkit, labkit_popen, new_quick_study

from labkit.record.session_lock import (
    SessionLock,
    SessionLockedError,
    SessionStoppedError,
    request_stop,
    session_holder,
)
from labkit.record.study_folder import open_study
from labkit.sim import SimulatedParticipant
from labkit.study.session import QuietUI, SessionOptions, run_session

pytestmark = pytest.mark.slow  # sessions in subprocesses, on the wall clock

WALL_SIM = ("--participant", "sim", "--clock", "wall", "--yes", "--no-realtime", "--accept-timing")


def _wait_for(predicate, timeout_s: float = 180.0, what: str = "condition"):
    # A hang guard: under three suites at once a wall-clock session's first trial once took
    # over 60 s to start (interpreter, the devices, the 3 s timing check, the trial).
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    raise AssertionError(f"timed out waiting for {what}")


def _running_trial(study: Path, code: str):
    with open_study(study) as ledger:
        return next((t for t in ledger.trials(code) if t.state.value == "running"), None)


@pytest.fixture()
def enrolled(tmp_path: Path) -> Path:
    return new_quick_study(tmp_path, enrolled=("P01",))


def test_second_session_is_refused_and_the_first_can_be_stopped(enrolled: Path):
    first = labkit_popen("session", "run", enrolled, "P01", *WALL_SIM)
    try:
        trial = _wait_for(lambda: _running_trial(enrolled, "P01"), what="a running trial")
        holder = session_holder(enrolled, "p01")
        assert holder is not None and holder.pid == first.pid

        second = labkit("session", "run", enrolled, "P01", *WALL_SIM)
        line = assert_one_line_error(second, "already has a session running", f"pid {first.pid}")
        assert holder.host in line
        # Refused before the devices and this PC's timing check, not seconds after them.
        assert "Measuring this PC's control loop" not in second.stdout, second.stdout
        assert first.poll() is None
        with open_study(enrolled) as ledger:  # the second aborted and recovered nothing
            assert not any(
                (t.abort_reason or "").startswith("interrupted") for t in ledger.trials("P01")
            )

        # Ask while a trial runs: the refused second command took seconds, and on a loaded
        # machine the first trial may have ended meanwhile.
        _wait_for(lambda: _running_trial(enrolled, "P01"), what="a running trial")
        asked = time.monotonic()
        # A generous deadline, so that a hang fails and a loaded machine does not; how long
        # it took is printed, not asserted.
        outcome = request_stop(enrolled, "P01", "participant withdrew", wait_s=180.0)
        print(f"session stopped {time.monotonic() - asked:.3f} s after request_stop")
        assert outcome.stopped and outcome.holder is not None and outcome.holder.pid == first.pid
        out, err = first.communicate(timeout=30)
    finally:
        if first.poll() is None:
            first.kill()
            first.wait()
    # Stopped by another command: its own exit status (not 2, a usage error), a calm message.
    assert first.returncode == 3 and "Traceback" not in out + err
    assert "was stopped: participant withdrew" in out and "error:" not in err
    with open_study(enrolled) as ledger:
        # Whichever trial ran at that moment (under a loaded machine's wall clock, earlier
        # attempts may have ended as deadline_missed and been rerun).
        stopped = [
            t
            for t in ledger.trials("P01")
            if t.abort_reason == "session stopped: participant withdrew"
        ]
        # The trial running when the stop came is cut, with the reason; if that trial ended
        # in the milliseconds between the check above and the request, none is (the stop came
        # between trials), and nothing else may differ.
        assert len(stopped) <= 1, [t.id for t in stopped]
        if stopped:
            assert stopped[0].id >= trial.id
            assert stopped[0].sha256  # its file was closed properly and is in the ledger
        assert not any(t.state.value == "running" for t in ledger.trials("P01"))
    assert session_holder(enrolled, "P01") is None
    assert request_stop(enrolled, "P01", "again") == (None, True)


def test_a_killed_session_leaves_no_stuck_lock(enrolled: Path):
    first = labkit_popen("session", "run", enrolled, "P01", *WALL_SIM)
    killed = _wait_for(lambda: _running_trial(enrolled, "P01"), what="a running trial")
    os.kill(first.pid, signal.SIGKILL)
    first.wait(timeout=30)
    assert session_holder(enrolled, "P01") is None
    # The lock file still names the dead holder; the next session takes the lock anyway and
    # resumes (it recovers the killed trial).
    assert json.loads((enrolled / "locks" / "p01.lock").read_text())["pid"] == first.pid
    second = labkit_popen("session", "run", enrolled, "P01", *WALL_SIM)
    try:
        _wait_for(
            lambda: (h := session_holder(enrolled, "P01")) and h.pid == second.pid,
            what="the second session's lock",
        )
        # A trial of the second session: the killed one stays `running` until it recovers it,
        # and a stop requested before a trial runs aborts none.
        _wait_for(
            lambda: (t := _running_trial(enrolled, "P01")) and t.id != killed.id,
            what="the resumed trial",
        )
        assert request_stop(enrolled, "P01", "test over", wait_s=180.0).stopped
        second.communicate(timeout=30)
    finally:
        if second.poll() is None:
            second.kill()
            second.wait()
    with open_study(enrolled) as ledger:
        reasons = [t.abort_reason for t in ledger.trials("P01") if t.state.value == "aborted"]
    assert any(r.startswith("interrupted: the session process ended") for r in reasons), reasons
    assert "session stopped: test over" in reasons


class _BlockedAtConfirmation(QuietUI):
    """A UI whose experimenter does not answer the 'start the trial?' question for 2 min."""

    def __init__(self) -> None:
        super().__init__()
        self.asked = threading.Event()
        self.answered = False

    def confirm_trial(self, trial, *, practice):
        self.asked.set()
        time.sleep(120)
        self.answered = True
        return True


def test_a_session_waiting_for_a_person_is_interrupted(enrolled: Path):
    options = SessionOptions(
        participant="sim", simulated=SimulatedParticipant.from_protocol, yes=False
    )
    ui = _BlockedAtConfirmation()

    def stop_once_asked() -> None:  # the stop arrives while the session waits for the person
        if ui.asked.wait(120):
            request_stop(enrolled, "P01", "excluded by the PI")

    threading.Thread(target=stop_once_asked, daemon=True).start()
    with pytest.raises(SessionStoppedError, match="excluded by the PI"):
        run_session(enrolled, "P01", options, ui)
    assert not ui.answered  # the stop ended the wait; the person's answer never came
    with open_study(enrolled) as ledger:
        assert all(t.state.value == "planned" for t in ledger.trials("P01"))


def test_lock_in_one_process_refuses_another_handle(enrolled: Path):
    with SessionLock(enrolled, "P01"), pytest.raises(SessionLockedError, match="pid"):
        SessionLock(enrolled, "P01").acquire()
    assert session_holder(enrolled, "P01") is None
