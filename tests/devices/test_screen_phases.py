"""The participant's screen between trials (issue 25, items 4-6): a card per phase, never a stale
frame, questionnaire answers from clicks and keys, and the screen's own state reports.

The screen process runs under SDL's dummy driver; its events are real pygame events posted in
its own queue (the person-facing test in tests/study drives a real X display instead).
"""

from __future__ import annotations

import json
import signal
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pygame
import pytest

from labkit.devices.distractor import DistractorConfig, ScreenProcess, ScreenSpec
from labkit.devices.distractor.card_view import BACK
from labkit.devices.distractor.cards import PhaseCard, ScreenQuestion, key_bindings
from labkit.devices.distractor.process import REPORT_ENV
from labkit.devices.views import GuiView
from labkit.errors import DeviceError
from labkit.protocol.instruments.nasa_tlx import NASA_TLX
from labkit.protocol.model import bundled_protocol, load_protocol

CONFIG = DistractorConfig(size_px=(640, 360), radius_px=20.0)


@pytest.fixture
def screen(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[ScreenProcess]:
    monkeypatch.setenv(REPORT_ENV, str(tmp_path / "report"))  # the spawned child inherits it
    spec = ScreenSpec(seed=3, gui_channel=True, config=CONFIG, video_driver="dummy")
    with ScreenProcess(spec) as process:
        yield process


def _states(folder: Path) -> list[dict[str, object]]:
    path = folder / "states.jsonl"
    if not path.exists():
        return []
    return [json.loads(line) for line in path.read_text("utf-8").splitlines()]


def _wait_for(folder: Path, predicate, timeout_s: float = 60.0) -> dict[str, object]:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        for state in _states(folder):
            if predicate(state):
                return state
        time.sleep(0.02)
    raise AssertionError(f"no such state reported; got {_states(folder)}")


def _key(screen: ScreenProcess, digit: str) -> None:
    screen.inject_event("KEYDOWN", key=getattr(pygame, f"K_{digit}"), mod=0, unicode=digit)


def test_every_phase_has_its_card_and_nothing_stale_follows_a_trial(
    screen: ScreenProcess, tmp_path: Path
) -> None:
    report = tmp_path / "report"
    _wait_for(report, lambda s: s["phase"] == "waiting")  # before anything: "please wait"
    ready = PhaseCard.of("get_ready", title="Trial 1 of 4", lines=["Put it on the back shelf"])
    screen.show_card(ready)
    _wait_for(report, lambda s: s.get("title") == "Trial 1 of 4")
    screen.start_trial("P01", 1)
    screen.show_gui(GuiView(("a", "b"), np.array([0.5, 0.5]), alert=True))
    _wait_for(report, lambda s: s["phase"] == "running" and s["trial"] == 1)
    final = screen.stop()
    assert final.final
    # The stop alone replaces the last frame (and its red alert) with "trial done".
    between = _wait_for(report, lambda s: s["phase"] == "between")
    screen.show_card(PhaseCard.of("stopped"))
    stopped = _wait_for(report, lambda s: s["phase"] == "stopped")
    assert stopped["title"] == "The robot has stopped"
    for phase in ("break", "done"):
        screen.show_card(PhaseCard.of(phase))
        _wait_for(report, lambda s, phase=phase: s["phase"] == phase)
    phases = [s["phase"] for s in _states(report) if s["new"]]
    assert phases == ["waiting", "get_ready", "running", "between", "stopped", "break", "done"]
    for state in _states(report):
        if state["new"] and state["phase"] != "running":  # the game is shot a second in
            assert (report / str(state["screenshot"])).stat().st_size > 0
    assert between["trial"] == 1 and int(str(between["play_ns"])) > 0


def test_the_questionnaire_is_answered_on_the_screen_with_keys_clicks_and_corrections(
    screen: ScreenProcess, tmp_path: Path
) -> None:
    def item(k: int, previous: str | None = None) -> ScreenQuestion:
        return ScreenQuestion(
            "GUI", f"Item {k}", (k, 3), 7, ("Strongly disagree", "Strongly agree"), True, previous
        )

    report = tmp_path / "report"
    answers: list[object] = []

    def ask(question: ScreenQuestion) -> None:
        answers.append(screen.ask(question))

    # 4 on the number row for item 1.
    thread = threading.Thread(target=ask, args=(item(1),))
    thread.start()
    _wait_for(report, lambda s: s.get("item") == 1)
    _key(screen, "4")
    thread.join(60)
    # Backspace at item 2 goes back; 0 declines (the item allows it).
    for key, expected in (("BACKSPACE", BACK), ("0", None)):
        thread = threading.Thread(target=ask, args=(item(2),))
        thread.start()
        _wait_for(report, lambda s: s.get("item") == 2)
        if key == "BACKSPACE":
            screen.inject_event("KEYDOWN", key=pygame.K_BACKSPACE, mod=0, unicode="\b")
        else:
            _key(screen, key)
        thread.join(60)
        assert answers[-1] == expected
    # A click on the box of 6, where the screen reports it drew it.
    thread = threading.Thread(target=ask, args=(item(3, previous="2"),))
    thread.start()
    shown = _wait_for(report, lambda s: s.get("item") == 3)
    (left, top, w, h) = next(rect for value, rect in shown["boxes"] if value == 6)
    screen.inject_event("MOUSEBUTTONDOWN", pos=(left + w // 2, top + h // 2), button=1)
    thread.join(60)
    assert answers == [4, BACK, None, 6]
    comment: list[str | None] = []
    thread = threading.Thread(
        target=lambda: comment.append(screen.ask_comment("Any comment?", "GUI"))
    )
    thread.start()
    _wait_for(report, lambda s: s.get("comment") == "Any comment?")
    for ch in "ok!":
        screen.inject_event("TEXTINPUT", text=ch)
    screen.inject_event("KEYDOWN", key=pygame.K_RETURN, mod=0, unicode="\r")
    thread.join(60)
    assert comment == ["ok!"]


def test_an_instrument_item_is_shown_with_its_own_range_steps_and_anchors(
    screen: ScreenProcess, tmp_path: Path
) -> None:
    # NASA-TLX's performance subscale: 0 (Perfect) to 100 (Failure) in 21 steps of 5.
    [performance] = [s for s in NASA_TLX.scales if s.id == "nasa_tlx_performance"]
    item = performance.items[0]
    assert item.response is not None
    question = ScreenQuestion(
        "GUI",
        item.text,
        (4, 6),
        len(item.response.values),
        item.response.anchors,
        low=item.response.low,
        step=item.response.step,
    )
    report = tmp_path / "report"
    answers: list[object] = []
    thread = threading.Thread(target=lambda: answers.append(screen.ask(question)))
    thread.start()
    shown = _wait_for(report, lambda s: s.get("item") == 4)
    numbers = [value for value, _ in shown["boxes"] if isinstance(value, int)]
    assert numbers == list(range(0, 101, 5))  # the 21 boxes, then "previous question"
    assert shown["anchors"] == ["Perfect", "Failure"]
    # A number key is no answer on a 0-100 rating (4 is not one of its values) ...
    _key(screen, "4")
    # ... a click on the box of 35 is.
    (left, top, w, h) = next(rect for value, rect in shown["boxes"] if value == 35)
    screen.inject_event("MOUSEBUTTONDOWN", pos=(left + w // 2, top + h // 2), button=1)
    thread.join(60)
    assert answers == [35]


def test_key_bindings_name_every_control_the_protocol_uses() -> None:
    protocol = load_protocol(bundled_protocol("mullen2021"))
    rows = key_bindings(protocol.joystick, keyboard=True)
    keys = " ".join(k for k, _ in rows)
    for word in ("Up or W", "Left or A", "Shift + Up or W", "Space", "Esc"):
        assert word in keys, keys
    assert all(action != "not used by this protocol" for _, action in rows)
    assert rows[-1] == ("Esc", "stop button: stops the robot and ends the trial (aborted)")
    pad = key_bindings(protocol.joystick, keyboard=False)
    assert [a for _, a in pad] == [a for _, a in rows]  # the same controls, by their pad names
    assert pad[-1][0] != "Esc"


def test_an_unknown_phase_is_refused_in_words() -> None:
    with pytest.raises(DeviceError, match="unknown screen phase 'dancing'; expected one of"):
        PhaseCard.of("dancing")


def test_a_question_on_the_screen_is_interrupted_as_a_terminal_prompt_is(
    screen: ScreenProcess, tmp_path: Path
) -> None:
    # A withdrawal interrupts a person's question with SIGINT on the main thread (see
    # labkit.study.stop_requests): the wait for the screen's answer must end with it too.
    # A session takes SIGINT back when it starts (StopRequests), because a process started in
    # the background inherits it ignored; so does this test: a CI job's pytest ran with SIGINT
    # ignored, and the interrupt never came.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        _interrupt_a_question(screen, tmp_path)
    finally:
        signal.signal(signal.SIGINT, previous)


def _interrupt_a_question(screen: ScreenProcess, tmp_path: Path) -> None:
    report = tmp_path / "report"
    main = threading.get_ident()

    failures: list[BaseException] = []

    def interrupt_once_shown() -> None:
        try:
            _wait_for(report, lambda s: s.get("item") == 1, timeout_s=120.0)
        except BaseException as error:  # reported by the test below
            failures.append(error)
        # Interrupt whether or not the question was seen, so a failure ends the wait for the
        # answer (which has no deadline: a participant may think) instead of hanging the test.
        signal.pthread_kill(main, signal.SIGINT)

    interrupter = threading.Thread(target=interrupt_once_shown)
    interrupter.start()
    question = ScreenQuestion("GUI", "Item 1", (1, 2), 7, ("low", "high"))
    with pytest.raises(KeyboardInterrupt):
        screen.ask(question)
    interrupter.join(60)
    assert not failures, f"the screen never reported the question: {failures}"
    assert screen.alive  # the window stays, for the next card
