"""The need-driven participant's trigger rules, latencies and spread (labkit.sim.need_driven)."""

from __future__ import annotations

import dataclasses
import itertools
import math
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from labkit.bench.dry_run import dry_run
from labkit.devices.joystick_mapping import JoystickMapping
from labkit.devices.views import GuiView, HapticCue
from labkit.errors import SimError
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.sim import SimulatedParticipant, need_driven
from labkit.sim.need_driven import (
    ANSWER_WINDOW_S,
    LONGEST_BOUT_S,
    NeedDrivenParticipant,
    truncated_angle,
)
from labkit.sim.params import NEED_DRIVEN, ParticipantParams
from labkit.study.participant import ParticipantView

ORIGINAL = load_protocol(bundled_protocol("mullen2021-original"))
SORTING = ORIGINAL.task("sorting")
TRUE = SORTING.true_goal_index
GOALS = SORTING.goals_at(0.0, SORTING.start_state)
DT = 0.01  # the views' tick (s); the participant decides every ~0.1 s

# Round values, so the times below can be checked by hand.
PARAMS = {
    "decision_interval_s": 0.1,
    "first_input_s": 2.0,
    "bout_s": 0.8,
    "bout_log_sd": 0.0,
    "gap_s": 1.5,
    "wrong_way_deg": 33.0,
    "wrong_way_reaction_s": 0.7,
    "low_belief_threshold": 0.45,
    "prompt_latency_s": 3.0,
    "direction_noise_rad": 0.0,
    "gui_reading_delay_s": 0.5,
    "wristband_reliance": 0.0,  # the rules below without it; its own tests set it
    # A stop or a wrong heading is acted on after exactly 0.7 s (hazard 0: the patience);
    # their own tests set the hazards.
    "stall_hazard_hz": 0.0,
    "stall_hazard_wristband_hz": 0.0,
    "stall_patience_s": 0.7,
    "wrong_way_hazard_hz": 0.0,
    # A prompt answered once, with a bout_s bout (the parameters' absence); their test sets them.
    "answer_bout_s": math.nan,
    "answer_repeat": math.nan,
    "answer_gap_s": math.nan,
    # The AR overlay read at low_belief_threshold (the parameter's absence); its test sets it.
    "ar_belief_threshold": math.nan,
    # A low bar on the GUI acted on at once (its own test sets the hazard).
    "low_bar_hazard_hz": 1e3,
    # No glances from the game (their own test sets the rate).
    "glance_rate_hz": 0.0,
}
SLACK = 0.1 * 1.3 + DT  # a decision is at most one (jittered) interval late, on a tick


def participant(
    condition: str = "haptic", *, index: int = 0, seed: int = 3, **params: float
) -> NeedDrivenParticipant:
    """Participant ``index`` of ``seed``, with :data:`PARAMS` and ``params``, begun on Sorting."""
    sim = SimulatedParticipant.from_protocol(ORIGINAL, index, seed)
    assert isinstance(sim, NeedDrivenParticipant)
    sim.params = dataclasses.replace(sim.params, **{**PARAMS, **params})
    sim.begin_trial(SORTING, ORIGINAL.condition(condition))
    return sim


def heading(angle_deg: float, speed: float = 0.02) -> Callable[[float], np.ndarray]:
    """The robot moving from the start at ``speed`` m/s, ``angle_deg`` off the true goal's way
    (turned in the plane of the way and z)."""
    start = SORTING.start_state
    way = GOALS[TRUE] - start
    u = way / np.linalg.norm(way)
    side = np.array([0.0, 0.0, 1.0]) - u[2] * u
    side /= np.linalg.norm(side)
    a = math.radians(angle_deg)
    direction = math.cos(a) * u + math.sin(a) * side
    return lambda t: start + direction * speed * t


def run(
    sim: NeedDrivenParticipant,
    seconds: float,
    state_at: Callable[[float], np.ndarray],
    **view: object,
) -> list[tuple[float, bool]]:
    """Feed the participant a view every tick; (time, stick deflected) at each decision."""
    out = []
    for k in range(round(seconds / DT)):
        t = k * DT
        if t >= sim.next_decision_s:
            fields = {name: (v(t) if callable(v) else v) for name, v in view.items()}
            action = sim.act(t, ParticipantView(state_at(t), GOALS, **fields))  # type: ignore[arg-type]
            out.append((t, any(action.joystick.axes)))
    return out


def first_input(decisions: list[tuple[float, bool]]) -> float:
    return next(t for t, deflected in decisions if deflected)


def test_a_stalled_robot_moves_it_but_not_before_the_first_input_latency() -> None:
    sim = participant()
    decisions = run(sim, 4.0, lambda t: SORTING.start_state)  # the robot does not move
    assert not any(deflected for t, deflected in decisions if t < PARAMS["first_input_s"])
    assert sim.bouts[0].reason == "stalled"
    assert PARAMS["first_input_s"] <= first_input(decisions) <= PARAMS["first_input_s"] + SLACK


def test_the_wrong_way_rule_fires_past_its_threshold_after_its_wait() -> None:
    on_course = participant()
    run(on_course, 6.0, heading(20.0))  # 20° off: within the 33° it lets pass
    assert on_course.bouts == []
    astray = participant(first_input_s=0.0)
    decisions = run(astray, 6.0, heading(50.0))
    assert [b.reason for b in astray.bouts][:1] == ["wrong_way"]
    # It judges the heading after half its window (0.25 s) of watching, then waits (hazard
    # 0: the 0.7 s patience).
    onset = first_input(decisions)
    assert 0.25 + PARAMS["stall_patience_s"] <= onset <= 0.25 + 0.7 + 2 * SLACK


def test_a_low_ar_belief_moves_it_in_ar_and_a_high_one_does_not() -> None:
    low = np.full(4, 0.8 / 3)
    low[TRUE] = 0.2
    high = np.full(4, 0.1 / 3)
    high[TRUE] = 0.9
    seen_low = participant("ar", first_input_s=0.0)
    decisions = run(seen_low, 3.0, heading(0.0), ar_belief=low)
    assert [b.reason for b in seen_low.bouts][:1] == ["ar_belief"]
    assert first_input(decisions) >= PARAMS["wrong_way_reaction_s"]
    seen_high = participant("ar", first_input_s=0.0)
    run(seen_high, 3.0, heading(0.0), ar_belief=high)
    assert seen_high.bouts == []
    # Haptic alone shows no belief (the loop gives ar_belief None): nothing to see, no bout.
    unseen = participant("haptic", first_input_s=0.0)
    run(unseen, 3.0, heading(0.0))
    assert unseen.bouts == []


def test_the_ar_overlay_is_read_at_its_own_threshold_where_one_is_given() -> None:
    # Sorting's scripted split, 0.5 on each back place: under an AR threshold of 0.55 a need
    # (the people's change point of their bout-start rate, 0.25-0.80), above 0.45 none; the
    # protocol without the parameter reads the overlay at low_belief_threshold.
    split = np.array([0.0, 0.0, 0.5, 0.5])
    below = participant("ar", first_input_s=0.0, ar_belief_threshold=0.55)
    decisions = run(below, 3.0, heading(0.0), ar_belief=split)
    assert [b.reason for b in below.bouts][:1] == ["ar_belief"]
    assert first_input(decisions) >= PARAMS["wrong_way_reaction_s"]
    for params in (
        {"ar_belief_threshold": 0.45},
        {"ar_belief_threshold": 0.45, "low_belief_threshold": 0.55},
        {},  # low_belief_threshold 0.45
    ):
        above = participant("ar", first_input_s=0.0, **params)
        run(above, 3.0, heading(0.0), ar_belief=split)
        assert above.bouts == [], params
    read_low = participant("ar", first_input_s=0.0, low_belief_threshold=0.55)
    run(read_low, 3.0, heading(0.0), ar_belief=split)
    assert [b.reason for b in read_low.bouts][:1] == ["ar_belief"]


def test_the_gui_moves_it_on_its_alert_after_its_reading_delay_and_on_a_low_bar() -> None:
    names = tuple(g.name for g in SORTING.goals)
    low = np.full(4, 0.25)
    high = np.full(4, 0.1 / 3)
    high[TRUE] = 0.9
    for view, fires in (
        (GuiView(names, low), "low_bar"),
        (GuiView(names, high), None),
        (GuiView(names, high, alert=True), "gui"),
        (GuiView(names, low, alert=True), "gui"),  # the alert, not the bar, is read
    ):
        sim = participant("gui", first_input_s=0.0)
        decisions = run(sim, 3.0, heading(0.0), gui=view)
        assert [b.reason for b in sim.bouts][:1] == ([fires] if fires else [])
        if fires == "gui":
            assert first_input(decisions) >= PARAMS["gui_reading_delay_s"]


def test_a_low_bar_moves_it_at_its_hazard_not_after_every_gap() -> None:
    # Hands off under a low bar (no alert) it acts with probability 1 - exp(-lambda dt) at
    # each decision: by 2 s from the onset, at lambda = 0.5/s, in 1 - exp(-1) = 63 % of the
    # trials (a latency rule: in every one, at the reading delay).
    names = tuple(g.name for g in SORTING.goals)
    low = GuiView(names, np.full(4, 0.25))
    trials, acted = 300, 0
    for k in range(trials):
        sim = participant("gui", index=k, seed=9, first_input_s=0.0, low_bar_hazard_hz=0.5)
        run(sim, 2.0, heading(0.0), gui=low)
        acted += any(b.reason == "low_bar" for b in sim.bouts)
    # Binomial, +-4 SD of 300 about 0.632 (a decision up to one interval late: a little less).
    assert 0.52 * trials <= acted <= 0.74 * trials, acted
    # At a zero hazard it never acts on the bar, however long it stays low.
    idle = participant("gui", first_input_s=0.0, low_bar_hazard_hz=0.0)
    run(idle, 10.0, heading(0.0), gui=low)
    assert idle.bouts == []
    # A decision made while a gate holds the bout back (the first-input latency, the gap)
    # starts it when the gate opens: at a high hazard, bouts at 2.0 s, then one bout and one
    # gap apart (0.8 + 1.5 s), as the old rule's after every gap.
    eager = participant("gui", first_input_s=2.0, low_bar_hazard_hz=1e3)
    run(eager, 7.5, heading(0.0), gui=low)
    starts = [b.start_s for b in eager.bouts]
    assert {b.reason for b in eager.bouts} == {"low_bar"} and len(starts) == 3
    assert PARAMS["first_input_s"] <= starts[0] <= PARAMS["first_input_s"] + SLACK
    for a, b in itertools.pairwise(starts):
        assert 0.8 + PARAMS["gap_s"] <= b - a <= 0.8 + PARAMS["gap_s"] + 2 * SLACK


def _alert_bouts(monkeypatch: pytest.MonkeyPatch, follow: float) -> list[str]:
    """The reasons of the bouts a participant starts under Sorting's named GUI alert."""
    monkeypatch.setattr(need_driven, "GUI_ALERT_FOLLOW", follow)
    names = tuple(g.name for g in SORTING.goals)
    alert = GuiView(names, np.array([0.0, 0.0, 0.5, 0.5]), alert=True, alert_prompt="up_down")
    sim = participant("gui", first_input_s=30.0, gui_alert_latency_s=1.2)
    run(sim, 20.0, heading(0.0), gui=alert)
    return [b.reason for b in sim.bouts]


def test_a_bout_under_a_named_alert_follows_it_at_the_people_s_share(monkeypatch) -> None:
    # People pushed the named prompt's axis on 67 % of the bouts they began under it; the
    # others are bouts of their own (the need gui's: the separating axis).
    assert set(_alert_bouts(monkeypatch, 0.0)) == {"gui"}
    assert set(_alert_bouts(monkeypatch, 1.0)) == {"gui_alert"}
    assert set(_alert_bouts(monkeypatch, 0.67)) == {"gui", "gui_alert"}


def test_a_gui_alert_naming_a_prompt_is_answered_along_it_and_again_while_it_stays_up(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    # The original GUI's alert ("Critical State Z!", feedback.gui_alert: prompt) stays up while
    # the state is critical. It is a request: answered gui_alert_latency_s after its onset
    # without waiting for the first-input latency, pushing the named prompt's response toward
    # the goal (−z: the true goal lies below), and answered again each time the gap has passed
    # (here every time: GUI_ALERT_FOLLOW 1, its share is the test above's).
    monkeypatch.setattr(need_driven, "GUI_ALERT_FOLLOW", 1.0)
    names = tuple(g.name for g in SORTING.goals)
    belief = np.array([0.0, 0.0, 0.5, 0.5])
    alert = GuiView(names, belief, alert=True, alert_text="up down", alert_prompt="up_down")
    mapping = JoystickMapping.from_protocol(
        ORIGINAL.joystick, SORTING.state, ORIGINAL.autonomy.max_speed
    )
    sim = participant("gui", first_input_s=30.0, gui_alert_latency_s=1.2)
    pushes = []
    for k in range(round(9.0 / DT)):
        t = k * DT
        if t >= sim.next_decision_s:
            # the robot held still: nothing takes an answer over, nothing holds it either
            view = ParticipantView(
                SORTING.start_state, GOALS, gui=alert if t >= 1.0 else GuiView(names, belief)
            )
            action = sim.act(t, view)
            if any(action.joystick.axes):
                pushes.append((t, mapping.map(action.joystick)))
    reasons = [b.reason for b in sim.bouts]
    assert reasons and set(reasons) == {"gui_alert"}
    assert 1.0 + 1.2 <= pushes[0][0] <= 1.0 + 1.2 + 2 * SLACK  # long before first_input_s
    for _, velocity in pushes:
        assert velocity[2] < 0 and abs(velocity[0]) < 1e-9 and abs(velocity[1]) < 1e-9
    # answered again while it stays up: bout, gap (1.5 s), bout ... (0.8 s bouts)
    starts = [b.start_s for b in sim.bouts]
    assert len(starts) >= 3
    assert all(b - a >= 0.8 + PARAMS["gap_s"] - DT for a, b in itertools.pairwise(starts))
    # the same view without a named prompt (labkit's fixed alert) waits for the first input
    plain = participant("gui", first_input_s=30.0, gui_alert_latency_s=1.2)
    run(plain, 9.0, heading(0.0), gui=GuiView(names, belief, alert=True))
    assert plain.bouts == []


def test_a_prompt_is_answered_after_its_latency_toward_the_goal_even_before_first_input() -> None:
    # up_down's responses are +z and −z; the true goal (back bottom) lies below the start.
    responses = np.asarray(SORTING.prompt("up_down").responses, dtype=float)
    cue = HapticCue("up_down", responses, onset_s=1.0, duration_s=3.5)
    sim = participant(first_input_s=30.0)
    decisions = run(sim, 4.5, heading(0.0), haptic=lambda t: cue if t >= 1.0 else None)
    # felt at its first decision after the onset, answered prompt_latency_s later
    assert 1.0 + PARAMS["prompt_latency_s"] <= first_input(decisions) <= 1.0 + 3.0 + 2 * SLACK
    assert [b.reason for b in sim.bouts] == ["prompt"]
    assert sim.activity == "answer"  # the 0.8 s bout is still on at 4.5 s
    mapping = JoystickMapping.from_protocol(
        ORIGINAL.joystick, SORTING.state, ORIGINAL.autonomy.max_speed
    )
    velocity = mapping.map(sim.last_action.joystick)
    assert velocity[2] < 0 and abs(velocity[0]) < 1e-9 and abs(velocity[1]) < 1e-9
    assert np.linalg.norm(velocity) == pytest.approx(ORIGINAL.autonomy.max_speed, rel=0.02)


def test_a_prompt_is_answered_with_its_own_bout_length_and_followed_up_at_its_repeat() -> None:
    # People answered a prompt with a longer bout than their own (first answer: participant
    # medians 1.1-2.7 s; their own bouts 0.5-2.1 s) and then often pushed again, 1.56 bouts a
    # prompt in Haptic (answer_bout_s, answer_repeat: labkit.design.calibrate_participant).
    responses = np.asarray(SORTING.prompt("up_down").responses, dtype=float)
    cue = HapticCue("up_down", responses, onset_s=1.0, duration_s=3.5)

    def answered(**params: float) -> NeedDrivenParticipant:
        sim = participant(first_input_s=30.0, **params)
        still = lambda t: SORTING.start_state  # noqa: E731  (nothing takes an answer over)
        run(sim, 12.0, still, haptic=lambda t: cue if t >= 1.0 else None)
        return sim

    once = answered(answer_bout_s=2.0, answer_repeat=0.0)
    assert [b.reason for b in once.bouts] == ["prompt"]
    assert once.bouts[0].length_s == pytest.approx(2.0)  # not bout_s's 0.8 (bout_log_sd 0)
    again = answered(answer_bout_s=2.0, answer_repeat=1.0)
    reasons = [b.reason for b in again.bouts]
    assert reasons[:2] == ["prompt", "prompt_again"], reasons
    first, second = again.bouts[:2]
    # the follow-up: bout_s long, the gap after the answer ended, before the first-input latency
    assert second.length_s == pytest.approx(PARAMS["bout_s"])
    gap = second.start_s - (first.start_s + first.length_s)
    assert PARAMS["gap_s"] <= gap <= PARAMS["gap_s"] + 2 * SLACK
    # Follow-ups start within the prompt's answer window (8 s from its onset), where
    # answer_repeat is measured; past it the prompt is not answered again, however sure the
    # repeat (a prompt's answer pushed on long after the belief had moved: Forgetting's reset).
    # The answer 4-6 s, a follow-up 7.5-8.3 s; the next would start at 9.8 s, past 9 s.
    starts = [b.start_s for b in again.bouts]
    assert starts[-1] < cue.onset_s + ANSWER_WINDOW_S, starts
    assert len(starts) == 2, starts
    # With answer_gap_s (people's gaps inside an answer window, 0.30-1.26 s, were shorter
    # than their gap_s) the follow-ups come that soon, and more of them fit in the window.
    quick = answered(answer_bout_s=2.0, answer_repeat=1.0, answer_gap_s=0.3)
    first, second = quick.bouts[:2]
    assert 0.3 <= second.start_s - (first.start_s + first.length_s) <= 0.3 + 2 * SLACK
    assert len(quick.bouts) > len(again.bouts)
    # without the parameters a prompt is answered once, with a bout_s bout (as before)
    plain = answered()
    assert [b.reason for b in plain.bouts] == ["prompt"]
    assert plain.bouts[0].length_s == pytest.approx(PARAMS["bout_s"])


def test_an_answer_is_held_until_the_robot_takes_over_it() -> None:
    # In sorting_certain (no learning from input; certainty after 3 s of effort) people held
    # their answer until the robot was certain (all 30 trials; the bout ended a median 0.63 s
    # after), where the robot's speed toward the goal, steady before, rose by a fifth
    # (logged rows with input: 0.58 to 0.70 of the push's speed).
    responses = np.asarray(SORTING.prompt("up_down").responses, dtype=float)
    cue = HapticCue("up_down", responses, onset_s=1.0, duration_s=3.5)
    way = GOALS[TRUE] - SORTING.start_state
    u = way / np.linalg.norm(way)

    def speeding_up_at(t_up: float, factor: float = 1.5) -> Callable[[float], np.ndarray]:
        def state(t: float) -> np.ndarray:
            d = 0.02 * min(t, t_up) + 0.02 * factor * max(t - t_up, 0.0)
            return SORTING.start_state + u * d

        return state

    def last_input(state_at: Callable[[float], np.ndarray]) -> float:
        sim = participant(first_input_s=30.0, gap_s=30.0)  # no bout of its own after it
        decisions = run(sim, 16.0, state_at, haptic=lambda t: cue if t >= 1.0 else None)
        assert [b.reason for b in sim.bouts] == ["prompt"]
        return max(t for t, deflected in decisions if deflected)

    answered = 1.0 + PARAMS["prompt_latency_s"]  # then 0.8 s drawn (bout_s)
    # taken over before the drawn length ran out: it ends at its length
    assert last_input(speeding_up_at(4.6)) == pytest.approx(answered + 0.8, abs=2 * SLACK)
    # the robot carries the push but does not join it: held until it does, then a reaction
    reaction = PARAMS["wrong_way_reaction_s"]
    end = last_input(speeding_up_at(7.0))
    assert 7.0 + reaction <= end <= 7.0 + reaction + 3 * SLACK, end
    # slowing down (the push is not carried either): let go at once
    assert last_input(speeding_up_at(5.0, factor=0.5)) <= 5.0 + reaction + 3 * SLACK
    # never past the longest logged bout
    end = last_input(speeding_up_at(math.inf))
    assert answered + LONGEST_BOUT_S - SLACK <= end <= answered + LONGEST_BOUT_S + SLACK, end


def test_with_the_overlay_an_answer_ends_once_it_shows_the_robot_has_the_goal() -> None:
    # With AR and the wristband people taught least (3.78 s a trial against Haptic's 4.62):
    # their answers ended a median 1.25 s after the logged belief put the true goal on top
    # at 0.5 or more (IQR 0.95-1.65 s; without the overlay 1.59 s, 0.74-2.86 s).
    responses = np.asarray(SORTING.prompt("up_down").responses, dtype=float)
    cue = HapticCue("up_down", responses, onset_s=1.0, duration_s=3.5)
    still = lambda t: SORTING.start_state  # noqa: E731  (nothing takes an answer over)
    others = [g for g in range(len(GOALS)) if g != TRUE]

    def shows(t_up: float, top: float, runner_up: float) -> Callable[[float], np.ndarray]:
        def belief(t: float) -> np.ndarray:
            b = np.full(len(GOALS), 0.25)
            if t >= t_up:
                b = np.full(len(GOALS), (1.0 - top - runner_up) / (len(GOALS) - 2))
                b[TRUE], b[others[0]] = top, runner_up
            return b

        return belief

    def last_input(belief: Callable[[float], np.ndarray]) -> float:
        sim = participant("ar_haptic", first_input_s=30.0, gap_s=30.0, answer_bout_s=3.0)
        decisions = run(
            sim, 10.0, still, haptic=lambda t: cue if t >= 1.0 else None, ar_belief=belief
        )
        assert [b.reason for b in sim.bouts] == ["prompt"]
        return max(t for t, deflected in decisions if deflected)

    drawn_end = 1.0 + PARAMS["prompt_latency_s"] + 3.0
    reaction = PARAMS["wrong_way_reaction_s"]
    # on top at 0.6 from 5 s (the threshold 0.45): let go a reaction time later
    end = last_input(shows(5.0, 0.6, 0.2))
    assert 5.0 + reaction <= end <= 5.0 + reaction + 2 * SLACK, end
    # a tie at the top, or on top below the threshold, is not the robot having it
    assert last_input(shows(5.0, 0.45, 0.45)) == pytest.approx(drawn_end, abs=2 * SLACK)
    assert last_input(shows(5.0, 0.40, 0.30)) == pytest.approx(drawn_end, abs=2 * SLACK)


def test_a_bout_pushes_one_axis_or_the_way_turned_by_its_angle() -> None:
    mapping = JoystickMapping.from_protocol(
        ORIGINAL.joystick, SORTING.state, ORIGINAL.autonomy.max_speed
    )
    way = GOALS[TRUE] - SORTING.start_state  # mostly −y (toward the back), then −z, +x

    def pushed(**params: float) -> np.ndarray:
        sim = participant(first_input_s=0.0, **params)
        run(sim, 1.6, lambda t: SORTING.start_state)  # stalled: a bout from ~0.95 s
        assert sim.activity == "teach"
        return mapping.map(sim.last_action.joystick)

    one = pushed(single_axis_fraction=1.0)
    assert np.count_nonzero(np.abs(one) > 1e-9) == 1 and one[1] < 0
    straight = pushed(single_axis_fraction=0.0, direction_noise_rad=0.0)
    cos = straight @ way / (np.linalg.norm(straight) * np.linalg.norm(way))
    assert cos == pytest.approx(1.0, abs=1e-6)
    turned = pushed(single_axis_fraction=0.0, direction_noise_rad=1.0)
    cos = turned @ way / (np.linalg.norm(turned) * np.linalg.norm(way))
    assert 0.0 < cos < 1.0 - 1e-6  # off the way, but never away from it


def test_a_bout_where_the_belief_is_shown_pushes_the_axis_that_tells_the_goals_apart() -> None:
    # The AR overlay shows the robot split between the back top and back bottom shelves: the
    # single-axis bout pushes down (z), what separates them, not toward the back (y), the
    # way's largest axis that a bout without a shown belief pushes (the test above).
    mapping = JoystickMapping.from_protocol(
        ORIGINAL.joystick, SORTING.state, ORIGINAL.autonomy.max_speed
    )
    split = np.array([0.0, 0.0, 0.5, 0.5])  # back top, back bottom (the true goal)
    sim = participant("ar", first_input_s=0.0, single_axis_fraction=1.0)
    run(sim, 1.6, lambda t: SORTING.start_state, ar_belief=split)  # stalled: a bout
    assert sim.activity == "teach" and sim.bouts[0].reason in ("stalled", "ar_belief")
    pushed = mapping.map(sim.last_action.joystick)
    assert pushed[2] < 0 and abs(pushed[0]) < 1e-9 and abs(pushed[1]) < 1e-9
    # split front/back on the bottom shelf instead: toward the back (−y)
    other = participant("ar", first_input_s=0.0, single_axis_fraction=1.0)
    run(other, 1.6, lambda t: SORTING.start_state, ar_belief=np.array([0.0, 0.5, 0.0, 0.5]))
    pushed = mapping.map(other.last_action.joystick)
    assert pushed[1] < 0 and abs(pushed[0]) < 1e-9 and abs(pushed[2]) < 1e-9


def test_bouts_last_their_length_and_the_next_waits_for_the_gap() -> None:
    sim = participant(first_input_s=0.0)
    decisions = run(sim, 8.0, lambda t: SORTING.start_state)  # stalled throughout
    starts = [b.start_s for b in sim.bouts]
    assert len(starts) >= 2
    # each bout 0.8 s (bout_log_sd 0), then at least the 1.5 s gap
    for a, b in itertools.pairwise(starts):
        assert b - a >= PARAMS["bout_s"] + PARAMS["gap_s"]
        assert b - a <= PARAMS["bout_s"] + PARAMS["gap_s"] + 2 * SLACK
    held = [t for t, deflected in decisions if deflected and starts[0] <= t < starts[1]]
    assert max(held) - min(held) <= PARAMS["bout_s"] + SLACK


def test_no_bout_lasts_longer_than_the_longest_logged_bout() -> None:
    # The lognormal's tail alone gave bouts of 20 s and more, which drove a trial's belief in
    # the true goal to 0.002 (protocols/CALIBRATION.md, "Placing with the wristband, and the
    # longest bout"); no one in the logs pushed longer than 8.25 s. A median of 3 s and a log
    # SD of 2 draw a third of the bouts beyond it.
    sim = participant(first_input_s=0.0, bout_s=3.0, bout_log_sd=2.0, gap_s=0.5)
    decisions = run(sim, 90.0, lambda t: SORTING.start_state)  # stalled throughout
    lengths = [b.length_s for b in sim.bouts]
    assert len(lengths) >= 6, lengths
    assert max(lengths) == LONGEST_BOUT_S, lengths  # some drawn longer, each let go at it
    assert min(lengths) < LONGEST_BOUT_S, lengths  # the shorter ones as drawn
    # and the stick is held no longer than that
    for bout, after in itertools.pairwise([*sim.bouts, None]):
        end = after.start_s if after is not None else math.inf
        held = [t for t, deflected in decisions if deflected and bout.start_s <= t < end]
        assert max(held) - min(held) <= LONGEST_BOUT_S + SLACK


def test_with_the_wristband_a_wrong_heading_is_let_pass_but_a_stopped_robot_has_its_wait() -> None:
    relying = participant("haptic", first_input_s=0.0, wristband_reliance=1.0)
    run(relying, 6.0, heading(50.0))
    assert relying.bouts == []  # it waits for the wristband to ask
    stalled = participant("haptic", first_input_s=0.0, wristband_reliance=1.0)
    run(stalled, 4.0, lambda t: SORTING.start_state)
    assert [b.reason for b in stalled.bouts][:1] == ["stalled"]  # no prompt would move it
    # Without the wristband reliance has nothing to wait for: the same heading moves it.
    unprompted = participant("ar", first_input_s=0.0, wristband_reliance=1.0)
    run(unprompted, 6.0, heading(50.0))
    assert [b.reason for b in unprompted.bouts][:1] == ["wrong_way"]


def test_a_wrong_heading_is_acted_on_at_its_hazard_not_whenever_it_lasts_a_reaction_time() -> None:
    # People let most wrong-way episodes pass (acted on in 5-22 %; 0.6 s long on average):
    # the robot heads 50° off for 1.5 s, then on course. At a hazard of 0.25/s a participant
    # acts on about 1 - exp(-0.25 x 1.5) = 31 % of such episodes (a little more or less as
    # the 0.5 s heading window shifts its ends); a fixed 0.7 s reaction acts on every one.
    start, astray, on_course = SORTING.start_state, heading(50.0), heading(0.0)

    def episode(t: float) -> np.ndarray:
        return start + (astray(min(t, 1.5)) - start) + (on_course(max(t - 1.5, 0.0)) - start)

    trials, acted = 300, 0
    for k in range(trials):
        rates = {"wrong_way_hazard_hz": 0.25, "stall_patience_s": 30.0}
        sim = participant("gui", index=k, seed=5, first_input_s=0.0, **rates)
        run(sim, 4.0, episode)
        acted += any(b.reason == "wrong_way" for b in sim.bouts)
    # 1 - exp(-0.25 L) for L in 1.0-2.0 s: 22-39 %; binomial ±4 SD of 300 about those: 15-47 %.
    assert 0.15 * trials <= acted <= 0.47 * trials, acted


def test_the_wrong_way_wait_is_drawn_with_its_hazard_in_every_condition() -> None:
    # With the wristband reliance decides first (drawn once per episode); the wait of an
    # episode it does not let pass has the same hazard as without the wristband.
    rates = {"wrong_way_hazard_hz": 0.5, "stall_patience_s": 30.0}
    expected = (1.0 - math.exp(-0.5 * 30.0)) / 0.5
    for condition in ("gui", "ar", "haptic", "ar_haptic"):
        sim = participant(condition, **rates)
        waits = np.array([sim.episode_wait("wrong_way") for _ in range(4000)])
        assert waits.mean() == pytest.approx(expected, abs=5.0 / 0.5 / math.sqrt(4000))
        assert waits.max() <= 30.0


def test_a_stop_is_acted_on_after_a_wait_drawn_with_the_conditions_hazard() -> None:
    # W = min(E, T), E ~ Exp(lambda): its mean is (1 - exp(-lambda T)) / lambda. With the
    # wristband lambda = 0.1/s, without it 1/s; T = 30 s.
    rates = {"stall_hazard_hz": 1.0, "stall_hazard_wristband_hz": 0.1, "stall_patience_s": 30.0}
    for condition, rate in (("gui", 1.0), ("ar", 1.0), ("haptic", 0.1), ("ar_haptic", 0.1)):
        sim = participant(condition, **rates)
        waits = np.array([sim.episode_wait() for _ in range(4000)])
        expected = (1.0 - math.exp(-rate * 30.0)) / rate
        # The capped exponential's SD is at most 1/lambda: the mean of 4000 within 5 SE.
        assert waits.mean() == pytest.approx(expected, abs=5.0 / rate / math.sqrt(4000))
        assert waits.max() <= 30.0


def test_a_stop_no_prompt_ends_is_acted_on_at_the_patience_however_low_the_hazard() -> None:
    # No trial deadlocks: with a zero hazard (the person would wait for a prompt forever) a
    # stop that no prompt ends is acted on at the patience, and not before.
    sim = participant("haptic", first_input_s=0.0, stall_patience_s=6.0)
    decisions = run(sim, 9.0, lambda t: SORTING.start_state)
    assert [b.reason for b in sim.bouts][:1] == ["stalled"]
    assert 0.25 + 6.0 <= first_input(decisions) <= 0.25 + 6.0 + 2 * SLACK
    # The condition picks the hazard: without the wristband a high one moves it at once.
    quick = participant("gui", first_input_s=0.0, stall_hazard_hz=1e3, stall_patience_s=6.0)
    assert first_input(run(quick, 3.0, lambda t: SORTING.start_state)) <= 0.25 + 2 * SLACK


def test_reliance_lets_that_share_of_need_episodes_pass_drawn_once_per_episode() -> None:
    # The AR overlay shows a low belief throughout (one episode), or low, high from 2 s to
    # 4 s, then low again (two episodes). Each episode moves it with probability 1 - r = 0.3,
    # drawn once: 0.3 of the trials with one episode have a bout, 1 - 0.7² = 0.51 with two.
    # Were it drawn at every decision (~50 in 5 s), nearly every trial would have one.
    low = np.full(4, 0.8 / 3)
    low[TRUE] = 0.2
    high = np.full(4, 0.1 / 3)
    high[TRUE] = 0.9

    def twice(t: float) -> np.ndarray:
        return high if 2.0 <= t < 4.0 else low

    trials = 200
    acted = {}
    for name, shown in (("once", low), ("twice", twice)):
        acted[name] = 0
        for k in range(trials):
            sim = participant(
                "ar_haptic", index=k, seed=7, first_input_s=0.0, wristband_reliance=0.7
            )
            run(sim, 6.0, heading(0.0), ar_belief=shown)
            acted[name] += bool(sim.bouts)
    # Binomial, ±4 SD: 60 ± 26 of 200 with one episode, 102 ± 28 with two.
    assert 34 <= acted["once"] <= 86, acted
    assert 74 <= acted["twice"] <= 130, acted
    assert acted["twice"] > acted["once"], acted


def _glancing_share(condition: str, **params: float) -> tuple[float, bool]:
    """The share of decisions it spends hands off with its eyes on the robot, over 60
    participants' 12 s of a robot heading straight for the goal under a confident overlay
    (no need: no bout), and whether the game's cursor stayed put through every glance."""
    high = np.full(4, 0.1 / 3)
    high[TRUE] = 0.9
    looking = decisions = 0
    still = True
    for k in range(60):
        sim = participant(condition, index=k, seed=5, first_input_s=99.0, **params)
        pointer = None  # the cursor at the last decision
        for step in range(round(12.0 / DT)):
            t = step * DT
            if t < sim.next_decision_s:
                continue
            view = ParticipantView(
                heading(0.0)(t), GOALS, ar_belief=high, distractor_target=(0.9, 0.1)
            )
            action = sim.act(t, view)
            assert not any(action.joystick.axes) and not sim.bouts
            decisions += 1
            if action.looking_at_robot:
                looking += 1
                still &= pointer is None or action.pointer == pointer
            pointer = action.pointer
    return looking / decisions, still


def test_it_glances_at_the_robot_from_the_game_less_with_the_wristband_by_its_reliance() -> None:
    # Glances of 1.2 s at 0.2/s, each drawn from the end of the last: a share of
    # 0.24 / (1 + 0.24) = 0.19 of the time; with the wristband at reliance 0.75, 0.05/s and
    # 0.06 / 1.06 = 0.057 (0.193 and 0.057 in 12 s from a trial's start). Over 60 × 12 s
    # (about 110 glances without the wristband, 35 with it) the share is within about 3 SD of
    # it; a glance leaves the game's cursor where it was.
    glances = {"glance_rate_hz": 0.2, "glance_duration_s": 1.2, "wristband_reliance": 0.75}
    without, still = _glancing_share("ar", **glances)
    assert abs(without - 0.193) < 0.06 and still, without
    with_wristband, still = _glancing_share("ar_haptic", **glances)
    assert abs(with_wristband - 0.057) < 0.035 and still, with_wristband
    assert with_wristband < without / 2
    assert _glancing_share("ar", **{**glances, "glance_rate_hz": 0.0})[0] == 0.0


def test_the_spread_is_seeded_and_the_old_model_keeps_its_protocols() -> None:
    a = SimulatedParticipant.from_protocol(ORIGINAL, 4, seed=11)
    b = SimulatedParticipant.from_protocol(ORIGINAL, 4, seed=11)
    c = SimulatedParticipant.from_protocol(ORIGINAL, 5, seed=11)
    assert isinstance(a, NeedDrivenParticipant) and a.params == b.params
    assert a.params != c.params
    for name in NEED_DRIVEN:
        spread = ORIGINAL.simulated_participant[name]
        assert spread.min <= getattr(a.params, name) <= spread.max
    mullen = load_protocol(bundled_protocol("mullen2021"))
    old = SimulatedParticipant.from_protocol(mullen, 4, seed=11)
    assert type(old) is SimulatedParticipant and not old.params.need_driven


def test_some_but_not_all_need_driven_parameters_are_refused() -> None:
    spread = dict(ORIGINAL.simulated_participant)
    del spread["gap_s"]
    with pytest.raises(SimError, match=r"lacks \['gap_s'\]"):
        ParticipantParams.draw(spread, np.random.default_rng(0))


def test_the_direction_angle_stays_below_a_right_angle() -> None:
    rng = np.random.default_rng(5)
    angles = np.array([truncated_angle(rng, 2.0) for _ in range(2000)])
    assert angles.max() < math.pi / 2 and angles.min() >= 0.0
    narrow = np.array([truncated_angle(rng, 0.1) for _ in range(2000)])
    assert np.sqrt(np.mean(narrow**2)) == pytest.approx(0.1, rel=0.1)


@pytest.mark.slow
def test_two_original_study_participants_reach_the_goal_and_gui_ar_never_prompt() -> None:
    trials, reached, prompted = 0, 0, 0
    for index in range(2):
        sim = SimulatedParticipant.from_protocol(ORIGINAL, index, 21)
        for condition in ORIGINAL.conditions:
            for task in ORIGINAL.tasks:
                result = dry_run(ORIGINAL, task, condition, sim, seed=index)
                trials += 1
                reached += result.reached_goal
                assert result.trial is not None
                delivered = result.trial.metrics["prompt_count"]  # (result.prompts: decided)
                if condition.id in ("gui", "ar"):
                    assert delivered == 0, (condition.id, task.id, delivered)
                else:
                    prompted += delivered
    assert reached >= 0.95 * trials, f"{reached} of {trials} trials reached the goal"
    assert prompted > 0  # the haptic conditions do deliver prompts


FIT = Path(__file__).resolve().parents[2] / "docs" / "design" / "mullen2021-fit" / "params.yaml"


def _fitted_original():  # -> Protocol
    """mullen2021-original with the committed fit's participant spreads."""
    from labkit.sim.params_file import load_sim_params

    spread, _ = load_sim_params(FIT)
    merged = {**ORIGINAL.simulated_participant, **spread}
    return dataclasses.replace(ORIGINAL, simulated_participant=merged)


def test_the_committed_fit_is_of_the_committed_original_protocol() -> None:
    import yaml

    fit = yaml.safe_load(FIT.read_text("utf-8"))
    assert fit["protocol"] == "mullen2021-original"
    assert fit["fit"]["protocol_sha256"] == ORIGINAL.sha256, (
        "protocols/mullen2021-original.yaml changed since docs/design/mullen2021-fit was "
        "fitted: rerun labkit fit-model (docs/guide/designer.md, 'Fitting the participant "
        "model') and commit its params.yaml, fit.md and fit.png"
    )


@pytest.mark.slow
@pytest.mark.parametrize("source", ["protocol", "fit"])
def test_a_few_simulated_participants_teach_like_the_logged_people_at_a_loose_tolerance(
    source: str,
) -> None:
    # The cheap validation of issue 26: two simulated participants (40 trials) against the
    # original study's 200 logged trials, profiled by one function (labkit.bench.
    # teaching_profile), per condition within a factor of 2 on interaction time and teaching
    # efficiency, and relying on the wristband as the people did (fewer bouts on their own
    # initiative with it than without: the logs 0.19 times as many). Once with the protocol's
    # own values (measured on the logs), once with the committed fit's.
    from labkit.bench.teaching_profile import condition_profile, logged_tape, simulated_tapes
    from labkit.design.calibrate_original import logged_trials

    users = Path(__file__).resolve().parents[2].parent / "shared/datasets/mullen2021/users"
    if not users.is_dir():
        pytest.skip(f"the original study's data is not at {users}")
    speed = ORIGINAL.autonomy.max_speed
    people = condition_profile(logged_tape(t, speed) for t in logged_trials(users))
    protocol = ORIGINAL if source == "protocol" else _fitted_original()
    tapes = [tape for tape, _ in simulated_tapes(protocol, 2, 21)]
    model = condition_profile(tapes)
    assert len(tapes) == 40
    for c in ("gui", "haptic", "ar", "ar_haptic"):
        for measure in ("interaction_time_s", "teaching_efficiency"):
            ratio = model[c][measure] / people[c][measure]
            assert 0.5 <= ratio <= 2.0, (c, measure, model[c][measure], people[c][measure])

    def own(p: dict[str, dict[str, float]], *conditions: str) -> float:
        return sum(p[c]["self_bouts"] for c in conditions)

    logged_ratio = own(people, "haptic", "ar_haptic") / own(people, "gui", "ar")
    model_ratio = own(model, "haptic", "ar_haptic") / own(model, "gui", "ar")
    assert logged_ratio < 0.3 and model_ratio < 0.6, (logged_ratio, model_ratio)


def test_a_rotation_prompt_is_answered_by_turning_toward_the_goal_s_orientation() -> None:
    # Placing's circular prompt turns about the tool axis (rz); people answered rotation by
    # turning the way the gripper was off (pitch, in the logs), never about rz.
    circular = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.05])
    rotation = np.array([3, 4, 5])
    way = np.array([0.1, -0.2, 0.0, 0.0, 0.3, 0.0])
    turn = NeedDrivenParticipant._turn_toward_goal(circular, way, rotation)
    np.testing.assert_allclose(turn, [0.0, 0.0, 0.0, 0.0, 0.05, 0.0])
    # already at the goal's orientation: the prompt's own response
    at = np.array([0.1, -0.2, 0.0, 0.0, 0.0, 0.0])
    np.testing.assert_array_equal(
        NeedDrivenParticipant._turn_toward_goal(circular, at, rotation), circular
    )


def test_a_bout_s_separating_axis_may_be_a_rotation_the_stick_then_turns() -> None:
    # In every GUI and AR Placing trial the people pitched the gripper once, about 1 s, while
    # the belief still held 0.5 on the side orientations, and at most 0.08 after it: with
    # the belief uniform over Placing's eight places, what tells the true goal from the mean
    # goal most is the pitch (state component 4), more than any of the position's axes.
    placing = ORIGINAL.task("placing")
    sim = SimulatedParticipant.from_protocol(ORIGINAL, 0, 3)
    assert isinstance(sim, NeedDrivenParticipant)
    sim.begin_trial(placing, ORIGINAL.condition("ar"))
    goals = placing.goals_at(0.0, placing.start_state)
    uniform = np.full(len(goals), 1.0 / len(goals))
    view = ParticipantView(placing.start_state, goals, ar_belief=uniform)
    axis, sign = sim.separating_axis(view)
    apart = goals[placing.true_goal_index] - uniform @ goals
    assert axis == 4 == int(np.argmax(np.abs(apart))) and sign == math.copysign(1.0, apart[4])
    assert placing.state[axis] == "ry"
    # once the side places are ruled out, a position axis separates the rest
    upright = np.where(np.isclose(goals[:, 4], goals[placing.true_goal_index, 4]), 0.25, 0.0)
    axis, _ = sim.separating_axis(dataclasses.replace(view, ar_belief=upright))
    assert placing.state[axis] in ("x", "y", "z")
