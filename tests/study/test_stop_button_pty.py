"""The stop button as a participant presses it: Esc in the real distractor window.

Observed: pressing the stop button (Esc on the keyboard fallback) ended the trial as
``complete``, offered no retry, and exported it as a normal trial. Here a person's session runs
in a real pseudo-terminal with its window on a private X server (Xvfb); Esc is a real key event
(XTEST, through xdotool) into that window. The trial must end ``aborted`` with
``end_reason='stop_button'``, the robot stopped, and the rerun offered at once.
"""

from __future__ import annotations

import time

import orjson
import pytest
from mcap.reader import make_reader

from labkit.channels import ROBOT_STATE, TRIAL_EVENTS
from labkit.record.models import TrialState
from labkit.record.study_folder import open_study

pexpect = pytest.importorskip("pexpect")


@pytest.mark.slow
def test_esc_in_the_window_aborts_the_trial_and_offers_the_retry(
    enrolled_study, x_display, person_session, lenient_protocol
):
    study = enrolled_study("P01", protocol=lenient_protocol)
    child, _ = person_session(study)
    try:
        child.expect("Type start")
        child.sendline("start")
        child.expect(r"Trial 1 of 4 running")
        window = x_display.wait_for_window("labkit distractor")
        time.sleep(1.0)  # well into the trial, as a participant would press it
        x_display.press(window, "Escape")  # one tap, as a person taps it
        child.expect(r"aborted: stop_button")
        child.expect("The robot is stopped")
        child.expect("Type retry")  # the experimenter chooses: nothing starts by itself
        child.sendline("end")
        child.expect("remaining trials stay planned")
        child.expect(pexpect.EOF)
    finally:
        child.close(force=True)

    with open_study(study) as ledger:
        trials = ledger.trials("P01")
        first = trials[0]
        assert first.state is TrialState.ABORTED and first.end_reason == "stop_button"
        [rerun] = [t for t in trials if t.retry_of_id == first.id]
        assert rerun.state is TrialState.PLANNED and rerun.attempt == 2
        path = study / first.mcap_path
    with open(path, "rb") as f:
        messages = [(c.topic, orjson.loads(m.data)) for _, c, m in make_reader(f).iter_messages()]
    events = [m for t, m in messages if t == TRIAL_EVENTS]
    assert events[-1]["event"] == "abort" and events[-1]["data"]["end_reason"] == "stop_button"
    # The press ended it (not the time limit, which a loaded machine could reach first with
    # the 9.5 s of demo-quick: here it is 120 s), and nothing moved the robot after it.
    assert events[-1]["data"]["ticks"] > 0
    states = [m for t, m in messages if t == ROBOT_STATE]
    assert len(states) == events[-1]["data"]["ticks"]
