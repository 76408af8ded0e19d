"""The original study's GUI alert as protocol data (``feedback.gui_alert: prompt``).

``teleop_task1-3.py`` set a Tk label to "Critical State Z!" (the most informative axis) on every
loop whose cost was over the task's threshold and cleared it below, with no trigger flag: the
alert stayed up for as long as the state was critical, whether or not the wristband had given
that prompt. Here a real :class:`~labkit.autonomy.SharedAutonomy` of the original protocol's
Sorting task (each prompt once) drives the GUI channel, recorded and schema-checked.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from labkit.autonomy import SharedAutonomy
from labkit.channels import GUI_STATE, validate_message
from labkit.clock import VirtualClock
from labkit.devices.views import GuiView
from labkit.feedback import FeedbackContext, FeedbackStack
from labkit.protocol.model import bundled_protocol, load_protocol

MS = 1_000_000
ORIGINAL = load_protocol(bundled_protocol("mullen2021-original"))
SORTING = ORIGINAL.task("sorting")


def _run(
    gui_alert: str, belief_at: list[tuple[float, list[float]]], seconds: float
) -> tuple[list[dict], list[GuiView], list[int]]:
    """The GUI channel over ``seconds`` at 1 kHz with the robot held in front of the shelves;
    the belief set to each ``(time, belief)`` from that time on. Recorded payloads, the views
    the screen got and the ticks the autonomy gave a prompt on."""
    clock = VirtualClock()
    written: list[dict] = []

    def write(topic: str, log_time_ns: int, payload: dict) -> None:
        validate_message(topic, payload)
        if topic == GUI_STATE:
            written.append(payload)

    screen: list[GuiView] = []
    sa = SharedAutonomy(
        SORTING.goals_at(0.0, SORTING.start_state),
        prompts=SORTING.prompt_array,
        prior=SORTING.prior,
        prompt_sigma=SORTING.prompt_sigmas(ORIGINAL.autonomy.sigma),
        rotation=SORTING.rotation_mask,
        **ORIGINAL.autonomy.shared_autonomy_kwargs(),
    )
    feedback = dataclasses.replace(ORIGINAL.feedback, gui_alert=gui_alert)
    ctx = FeedbackContext.for_task(
        SORTING,
        feedback,
        write=write,
        clock=clock,
        targets=lambda: sa.goals,
        start_ns=clock.now_ns(),
        screen=screen.append,
        alert_prompt=sa.alert_prompt,
    )
    stack = FeedbackStack.from_ids(("gui",))
    stack.start(ctx)
    s = np.array([0.45, -0.6, 0.45])  # in front of the back column, between its shelves
    prompted = []
    changes = list(belief_at)
    for i in range(int(seconds * 1000)):
        if changes and i / 1000 >= changes[0][0]:
            sa.reset(prior=changes.pop(0)[1])
        tick = sa.step(i / 1000, s, np.zeros(3))
        if tick.prompt is not None:
            prompted.append(i)
        stack.on_tick(i, tick, s, clock.now_ns())
        clock.advance(MS)
    stack.stop()
    return written, screen, prompted


def test_the_original_alert_names_the_prompt_for_as_long_as_the_state_stays_critical() -> None:
    # Split between the back top and back bottom shelves: up-down is the prompt, given once
    # (prompt_once) at the first tick; the alert names it at every update for 3 s, then the
    # belief is certain, the state is not critical and the alert is gone.
    split, certain = [0.0, 0.0, 0.5, 0.5], [0.0, 0.0, 0.0, 1.0]
    written, screen, prompted = _run("prompt", [(0.0, split), (3.0, certain)], 4.0)
    assert prompted == [0]
    up = [p for p in written if p["alert"]]
    assert len(up) == 30  # 10 Hz for 3 s
    assert {p["alert_text"] for p in up} == {"Critical state: up down!"}
    assert {v.alert_prompt for v in screen if v.alert} == {"up_down"}
    after = written[30:]
    assert after and not any(p["alert"] for p in after)
    assert all(v.alert_prompt is None for v in screen[30:])


def test_labkit_s_own_alert_says_its_fixed_text_and_names_no_prompt() -> None:
    written, screen, _ = _run("critical", [(0.0, [0.0, 0.0, 0.5, 0.5])], 1.0)
    assert len(written) == 10 and all(p["alert"] for p in written)
    assert {p["alert_text"] for p in written} == {GuiView((), np.zeros(0)).alert_text}
    assert all(v.alert_prompt is None for v in screen)


def test_a_bad_gui_alert_is_one_clear_problem() -> None:
    from labkit.protocol.schema import check_protocol_text

    text = bundled_protocol("mullen2021-original").read_text()
    assert "  gui_alert: prompt\n" in text
    _, problems = check_protocol_text(text.replace("gui_alert: prompt", "gui_alert: axis"), "x")
    assert len(problems) == 1 and "gui_alert" in str(problems[0])
