"""A person's session as the participant sees it (issue 25, done-when): the experimenter types in
a real pseudo-terminal (pexpect), the participant's window is on a private X server (Xvfb) and
the participant's hands are xdotool's key presses and clicks.

At every step the test waits for the screen process's own report of what it shows
(``LABKIT_SCREEN_REPORT``: one JSON line per state, with a screenshot): please wait, get ready
(with the task's instruction card and, before practice, every key binding), the game, "the robot
has stopped" after Esc, "trial done", the questionnaire item by item on the participant's screen
(keys, a click, a correction, prefer not to answer, a typed comment), a break, and "thank you".
The screen is capped at 10 frames a second (``LABKIT_SCREEN_FPS_CAP``): the game's time must
still be the trial's wall time, and the trial must be flagged (degraded, a ``low_frame_rate``
fault, a warning in ``labkit audit``).
"""

from __future__ import annotations

import json
import shutil
import sys
import time
from pathlib import Path

import orjson
import pytest
import yaml
from mcap.reader import make_reader

from labkit.channels import DISTRACTOR_SCORE, TRIAL_EVENTS
from labkit.protocol.model import bundled_protocol
from labkit.record.audit import audit_study
from labkit.record.models import TrialState
from labkit.record.study_folder import open_study

pexpect = pytest.importorskip("pexpect")

START = "Type start and press Enter"
INSTRUCTION = "Teach the robot the back shelf, bottom."


def _protocol(tmp_path: Path) -> Path:
    """demo-quick with one task (with an instruction card), a two-item questionnaire, a
    deadline rule no stall of a loaded machine trips and time limits no test step reaches."""
    data = yaml.safe_load(bundled_protocol("demo-quick").read_text("utf-8"))
    data.setdefault("timing", {})["deadline"] = {"max_late": 100000, "hard_limit_ms": 10000}
    data["tasks"] = [t for t in data["tasks"] if t["id"] == "sorting"]
    for task in data["tasks"]:
        task["end"]["time_limit_s"] = 120
        task["instruction"] = {"text": INSTRUCTION, "image": "shelf.png"}
    data["familiarisation"]["max_s_per_condition"] = 120
    scale = data["questionnaire"]["scales"][0]
    scale["items"] = scale["items"][:2]
    scale["items"][1]["prefer_not_to_answer"] = True
    data["questionnaire"]["scales"] = [scale]
    data["distractor"]["min_fps"] = 30
    path = tmp_path / "screen-walk.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), "utf-8")
    return path


def _shelf_image(path: Path) -> None:
    """A small PNG of two shelves and the goal (a surface needs no display)."""
    import pygame

    image = pygame.Surface((240, 120))
    image.fill((60, 60, 70))
    pygame.draw.rect(image, (200, 160, 60), (20, 70, 200, 12))  # the bottom shelf
    pygame.draw.rect(image, (200, 160, 60), (20, 20, 200, 12))
    pygame.draw.circle(image, (70, 200, 90), (180, 55), 12)  # the goal
    pygame.image.save(image, str(path))


class Screen:
    """The screen process's reports, read as they arrive."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.seen = 0  # reports already consumed

    def states(self) -> list[dict]:
        path = self.folder / "states.jsonl"
        if not path.exists():
            return []
        lines = path.read_text("utf-8").splitlines()
        return [json.loads(line) for line in lines if line.endswith("}")]

    def wait(self, predicate, what: str, timeout_s: float = 90.0) -> dict:
        """The first new state after the ones consumed that ``predicate`` accepts."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            states = self.states()
            for index in range(self.seen, len(states)):
                if states[index]["new"] and predicate(states[index]):
                    self.seen = index + 1
                    return states[index]
            time.sleep(0.05)
        shown = [(s["phase"], s.get("title"), s.get("item")) for s in self.states() if s["new"]]
        raise AssertionError(f"the screen never showed {what}; it showed {shown}")

    def phase(self, phase: str, **fields) -> dict:
        return self.wait(
            lambda s: s["phase"] == phase and all(s.get(k) == v for k, v in fields.items()),
            f"{phase} {fields or ''}",
        )


def _window(x_display) -> str:
    return x_display.wait_for_window("labkit distractor")


def _click_box(x_display, state: dict, answer) -> None:
    left, top, w, h = next(rect for value, rect in state["boxes"] if value == answer)
    window = _window(x_display)
    x_display.xdotool("windowfocus", "--sync", window)
    x_display.xdotool(
        "mousemove", "--window", window, str(left + w // 2), str(top + h // 2), "click", "1"
    )


@pytest.mark.slow
def test_a_persons_session_on_the_participants_screen(
    enrolled_study, x_display, tmp_path: Path, artifacts_dir: Path
) -> None:
    study = enrolled_study("P01", protocol=_protocol(tmp_path))
    _shelf_image(study / "shelf.png")
    report = tmp_path / "screen"
    env = x_display.env()
    env.update(
        TERM="dumb",
        COLUMNS="200",
        LABKIT_SCREEN_FPS_CAP="10",
        LABKIT_SCREEN_REPORT=str(report),
    )
    child = pexpect.spawn(
        sys.executable,
        [
            "-m",
            "labkit",
            "session",
            "run",
            str(study),
            "P01",
            "--joystick",
            "keyboard",
            "--accept-timing",
            # This machine has no headset or wristband: their twins, allowed and recorded.
            "--allow-simulated",
            "ar,haptic",
        ],
        env=env,
        encoding="utf-8",
        timeout=90,
        dimensions=(60, 200),
    )
    screen = Screen(report)
    timed_trial_s = 3.0
    try:
        # The check before the session draws the screen at the protocol's rate: capped at 10
        # frames a second it is too slow, and only --accept-timing lets the session start.
        child.expect("screen frame rate")
        child.expect("accepted with --accept-timing")
        screen.phase("running")
        screen.phase("waiting")
        for block in range(2):
            # The practice: its card names every key; Esc in the window stops the robot.
            ready = screen.phase("get_ready", title="Practice")
            assert INSTRUCTION in ready["lines"]
            assert ready["image"].endswith("shelf.png")
            keys = [keys for keys, _ in ready["bindings"]]
            assert {"Space", "Esc"} <= set(keys) and any("Shift" in k for k in keys)
            child.expect(START)
            child.sendline("start")
            child.expect(r"Practice running")
            screen.phase("running")
            if block == 0:
                time.sleep(0.5)
                x_display.press(_window(x_display), "Escape")
                child.expect(r"aborted: stop_button")
                stopped = screen.phase("stopped")
                assert stopped["title"] == "The robot has stopped"
                child.expect("Type retry")
                child.sendline("retry")
                screen.phase("get_ready", title="Practice")
                child.expect(START)
                child.sendline("start")
                child.expect(r"Practice running")
                screen.phase("running")
            child.sendline("")  # the experimenter ends it
            child.expect(r"Practice (done|complete)")
            screen.phase("between")
            # The trial: its card has the instruction, not the key table.
            ready = screen.phase("get_ready", title=f"Trial {block + 1} of 2")
            assert INSTRUCTION in ready["lines"] and ready["bindings"] == []
            child.expect(START)
            child.sendline("start")
            child.expect(r"Trial \d of 2 running")
            started = screen.phase("running")
            if block == 0:
                time.sleep(timed_trial_s)  # 3 s of play at 10 frames a second
                # The simulated robot is drawn on the participant's screen as they play.
                playing = [
                    s
                    for s in screen.states()
                    if s["phase"] == "running" and s["trial"] == started["trial"]
                ]
                assert any(s.get("robot_view") for s in playing), playing
            child.sendline("")
            child.expect(r"Trial \d of 2 done")
            between = screen.phase("between")
            if block == 0:
                assert between["trial"] == started["trial"]
            # The questionnaire, on the participant's screen: 4 with a key; then at item 2
            # Backspace goes back, item 1 is corrected with a click on 6, and item 2 is
            # declined (0); a typed comment.
            first = screen.phase("questionnaire", item=1)
            assert first["of"] == 2
            # The experimenter's terminal says where the questionnaire went.
            child.expect(r"participant's screen: \S+, item 1 of 2: shown; the participant answers")
            x_display.press(_window(x_display), "4")
            child.expect(r"participant's screen: \S+, item 1 of 2: answered 4")
            if block == 0:
                screen.phase("questionnaire", item=2)
                x_display.press(_window(x_display), "BackSpace")
                child.expect("item 2 of 2: went back")
                again = screen.phase("questionnaire", item=1)
                _click_box(x_display, again, 6)
                child.expect("item 1 of 2: answered 6")
            screen.phase("questionnaire", item=2)
            x_display.press(_window(x_display), "0")
            child.expect("item 2 of 2: prefer not to answer")
            comment = screen.wait(lambda s: "comment" in s, "the comment box")
            assert comment["phase"] == "questionnaire"
            x_display.xdotool("type", "--delay", "50", "ok")
            x_display.press(_window(x_display), "Return")
            child.expect("comment: left a comment")
            screen.phase("break" if block == 0 else "done")
        child.expect(r"Session of P01 complete")
        child.expect(pexpect.EOF)
    finally:
        child.close(force=True)
        kept = artifacts_dir / "participant_screen"
        shutil.rmtree(kept, ignore_errors=True)
        if report.exists():
            shutil.copytree(report, kept)

    with open_study(study) as ledger:
        trials = ledger.trials("P01")
        [session] = ledger.sessions("P01")
        answers = [a for _, a in ledger.answers(session.id)]
        comments = [r.comment for r, _ in ledger.answers(session.id)]
        timed = next(t for t in trials if not t.practice and t.state is TrialState.COMPLETE)
        fps = ledger.metrics(timed.id)["distractor_frame_rate_hz"]
        faults = [f for f in ledger.faults() if f.trial_id == timed.id]
        assert timed.degraded
        assert [f.code for f in faults if f.device == "distractor"] == ["low_frame_rate"]
    assert fps is not None and 0 < fps < 30  # capped at 10
    assert len(answers) == 2 and comments == ["ok", "ok"]
    first_items = list(answers[0].values())
    assert first_items == [6, None]  # corrected to 6 with a click; the second declined
    # What the screen showed before the trial is in its start event.
    with open(study / timed.mcap_path, "rb") as f:
        messages = [
            (c.topic, m.log_time, orjson.loads(m.data))
            for _, c, m in make_reader(f).iter_messages()
        ]
    events = {p["event"]: (ns, p) for t, ns, p in messages if t == TRIAL_EVENTS}
    shown = events["start"][1]["data"]["screen"]
    assert shown["phase"] == "get_ready" and INSTRUCTION in shown["lines"]
    assert len(shown["image_sha256"]) == 64
    # Game time is wall time at 10 frames a second (not a sixth of it, as at 1/60 s a frame).
    span_s = (events["end"][0] - events["start"][0]) / 1e9
    final = [p for t, _, p in messages if t == DISTRACTOR_SCORE and p.get("final")][-1]
    game_s = final["elapsed_ns"] / 1e9
    assert span_s >= timed_trial_s
    assert abs(game_s - span_s) < 0.1 * span_s + 0.3, (game_s, span_s)
    assert final["frame_rate_hz"] == pytest.approx(fps)
    slow = [p for t in audit_study(study).trials for p in t.problems if p.code == "distractor_slow"]
    assert slow and all(p.severity == "warning" for p in slow)
