"""A person's session says the goal before each trial and refuses twins the participant cannot
perceive (issue 25, 1 and 2): real processes, a real pty, a real X display.

Observed: the experimenter's terminal said ``Next: trial 1 of 16 (placing) in condition gui``
and no screen named the goal (every trial ended ``b(true goal)=0.00``); and ``devices check``
and ``session run`` listed the simulated headset, wristband and robot as ``ready``, so in AR
conditions the participant saw only the game and the haptic prompts went nowhere. Here:

* ``devices check`` (a person, the keyboard fallback, Xvfb) marks the simulated headset and
  wristband not ready and says what the participant would miss; the simulated robot is ready
  and says the participant sees it on the screen view;
* ``session run`` without ``--allow-simulated`` is refused with that, one line, nothing stored;
* with ``--allow-simulated ar,haptic`` (the fixture's) the session runs; before every
  ``start`` the terminal names the trial's goal and where it is, the ledger records what was
  shown (a ``shown`` note on each attempt) and each allowed twin as a deviation, which
  ``session status`` counts and ``audit`` warns of.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from labkit.protocol.goal_words import goal_words
from labkit.record.study_folder import open_study
from labkit.study.enrolment import study_protocol

pexpect = pytest.importorskip("pexpect")

pytestmark = pytest.mark.slow  # a person's session on the wall clock, in a real terminal

START = "Type start"
RUNNING = r"Trial \d+ of \d+ running"
ENDED = r"Trial \d+ of \d+ (done|aborted)"


def _labkit(*args: str, env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "labkit", *args],
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_simulated_headset_and_wristband_are_refused_for_a_person(
    enrolled_study, x_display
) -> None:
    study = enrolled_study("P01")
    env = dict(x_display.env(), COLUMNS="250")
    checked = _labkit(
        "devices", "check", str(study), "--joystick", "keyboard", "--no-timing", "--json", env=env
    )
    assert checked.returncode == 2, checked.stderr
    devices = {d["device"]: d for d in json.loads(checked.stdout)["devices"]}
    headset, band, robot = devices["AR headset"], devices["wristband"], devices["robot"]
    assert not headset["ready"] and "the participant sees no overlay" in headset["detail"]
    assert "AR+Haptic" in headset["detail"] and "--allow-simulated ar" in headset["detail"]
    assert not band["ready"] and "feels no squeeze and no prompt" in band["detail"]
    assert "--allow-simulated haptic" in band["detail"]
    assert robot["ready"] and robot["simulated"]
    assert "the participant sees it on the screen view" in robot["detail"]
    assert devices["distractor screen"]["ready"]  # the refusal is the twins', not the display's

    allowed = _labkit(
        "devices", "check", str(study), "--joystick", "keyboard", "--no-timing", "--json",
        "--allow-simulated", "ar,haptic", env=env,
    )  # fmt: skip
    assert allowed.returncode == 0, allowed.stdout
    assert all(d["ready"] for d in json.loads(allowed.stdout)["devices"])

    refused = _labkit(
        "session", "run", str(study), "P01", "--joystick", "keyboard", "--accept-timing", env=env
    )
    assert refused.returncode == 2 and "Traceback" not in refused.stderr
    [line] = [ln for ln in refused.stderr.splitlines() if ln.startswith("error:")]
    assert "AR headset: simulated twin" in line and "wristband: simulated twin" in line
    with open_study(study) as ledger:
        assert ledger.sessions("P01") == [] and ledger.trials("P01") == []


def test_the_goal_is_shown_before_every_start_and_recorded(enrolled_study, person_session):
    study = enrolled_study("P01")
    with open_study(study) as ledger:
        protocol = study_protocol(ledger)
    child, env = person_session(study)
    announced: list[str] = []
    try:
        started = 0
        while started < 2:
            index = child.expect([START, "Type retry"])
            if index == 1:  # a busy machine's deadline rule aborted a trial: run it again
                child.sendline("retry")
                continue
            before = child.before
            task = before.split("Next: ")[-1].split("(")[1].split(")")[0]
            true_goal = next(
                g for g in protocol.task(task).goals if g.id == protocol.task(task).true_goal
            )
            line = next(ln for ln in before.splitlines() if "Goal to teach" in ln)
            assert true_goal.name in line, line
            assert f"Goal to teach: {goal_words(protocol.task(task))}." in line, line
            announced.append(task)
            child.sendline("start")
            child.expect(RUNNING)
            if child.expect([ENDED, pexpect.TIMEOUT], timeout=0.8) == 1:
                child.sendline("")  # the experimenter's key ends it
                child.expect(ENDED)
            started += 1
        child.sendintr()  # Ctrl-C at the next prompt: the session ends, resumable
        child.expect(pexpect.EOF, timeout=60)
    finally:
        child.close(force=True)
    assert child.exitstatus == 130

    with open_study(study) as ledger:
        notes = [n for n in ledger.notes()]
        trials = {t.id: t for t in ledger.trials("P01")}
    shown = [n for n in notes if n.kind == "shown"]
    # One record per announced attempt, on that attempt, saying what the terminal showed.
    assert len(shown) >= len(announced)
    for note in shown:
        trial = trials[note.trial_id]
        assert f"the goal {protocol.task(trial.task).true_goal!r}: " in note.text
        assert goal_words(protocol.task(trial.task)) in note.text
    deviations = [n.text for n in notes if n.kind == "deviation"]
    assert any(
        "--allow-simulated ar: the AR headset is its simulated twin" in d for d in deviations
    )
    assert any(
        "--allow-simulated haptic: the wristband is its simulated twin" in d for d in deviations
    )

    status = _labkit("session", "status", str(study), "--json", env=env)
    [p] = json.loads(status.stdout)["participants"]
    assert p["deviations"] >= 2 and p["notes"] >= 0
    audited = _labkit("audit", str(study), "--json", env=env)
    report = json.loads(audited.stdout)
    warned = [x for x in report["problems"] if x["code"] == "simulated_device"]
    assert {w["severity"] for w in warned} == {"warning"} and len(warned) == 2
    assert audited.returncode == 0  # a warning, not an error: the data is kept and marked
