"""The simulated participant's mechanisms (not the study's outcome)."""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np
import pytest

from labkit.bench.dry_run import dry_run
from labkit.devices.inputs import JoystickDevice, PointerDevice
from labkit.devices.joystick_mapping import JoystickMapping, ModeSwitch
from labkit.devices.views import GuiView, HapticCue
from labkit.errors import SimError
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.sim import SimulatedParticipant
from labkit.study.participant import ParticipantView

MULLEN = load_protocol(bundled_protocol("mullen2021"))
DEMO = load_protocol(bundled_protocol("demo-quick"))
SORTING = MULLEN.task("sorting")
TRUE = SORTING.true_goal_index
DT = 0.001


def participant(index: int = 0, seed: int = 3, **params: float) -> SimulatedParticipant:
    sim = SimulatedParticipant.from_protocol(MULLEN, index, seed)
    if params:
        sim.params = dataclasses.replace(sim.params, **params)
    return sim


def belief(true_mass: float) -> np.ndarray:
    b = np.full(len(SORTING.goals), (1.0 - true_mass) / (len(SORTING.goals) - 1))
    b[TRUE] = true_mass
    return b


def moving_state(t: float) -> np.ndarray:
    """A robot heading for the true goal at 0.05 m/s (it never arrives within a test)."""
    start = SORTING.start_state
    way = SORTING.final_target() - start
    return start + way / np.linalg.norm(way) * min(0.05 * t, 0.5)


def run(sim: SimulatedParticipant, seconds: float, view_at, t0: float = 0.0):
    """Call act at 1 kHz from t0; return (times, actions) at each decision."""
    out = []
    for k in range(round(t0 / DT), round((t0 + seconds) / DT)):
        t = k * DT
        if t >= sim.next_decision_s:
            out.append((t, sim.act(t, view_at(t))))
    return out


def mapping(task=SORTING) -> JoystickMapping:
    return JoystickMapping.from_protocol(MULLEN.joystick, task.state, MULLEN.autonomy.max_speed)


def test_parameters_vary_between_participants_and_respect_bounds() -> None:
    a, b = participant(0).params, participant(1).params
    assert a != b
    for name, spread in MULLEN.simulated_participant.items():
        assert spread.min <= getattr(a, name) <= spread.max


def test_sim_devices_implement_the_input_interfaces_and_report_the_last_action() -> None:
    sim = participant()
    assert isinstance(sim.joystick, JoystickDevice)
    assert isinstance(sim.pointer, PointerDevice)
    sim.begin_trial(SORTING, MULLEN.condition("haptic"))
    action = sim.act(0.0, ParticipantView(SORTING.start_state, SORTING.goals_at(0, None)))
    assert sim.joystick.read() is action.joystick
    assert sim.pointer.position() == action.pointer


def test_between_decisions_act_returns_the_held_action_without_looking() -> None:
    sim = participant()
    sim.begin_trial(SORTING, MULLEN.condition("ar"))
    first = sim.act(
        0.0,
        ParticipantView(SORTING.start_state, SORTING.goals_at(0, None), ar_belief=SORTING.prior),
    )
    assert 0.0 < sim.next_decision_s <= 0.15 * 1.3
    assert sim.act(sim.next_decision_s / 2, None) is first  # type: ignore[arg-type]


def test_it_answers_a_haptic_prompt_in_the_prompted_direction() -> None:
    sim = participant()
    sim.begin_trial(SORTING, MULLEN.condition("haptic"))
    goals = SORTING.goals_at(0.0, None)
    up_down = SORTING.prompt("up_down")
    cue = HapticCue("up_down", up_down.responses, onset_s=0.3, duration_s=3.0)
    m, switch = mapping(), ModeSwitch(mapping())

    def view(t: float) -> ParticipantView:
        return ParticipantView(SORTING.start_state, goals, haptic=cue if t >= 0.3 else None)

    decisions = run(sim, 2.0, view)
    answering = [(t, a) for t, a in decisions if a.activity == "answer"]
    assert answering, "it never answered the prompt"
    t_first = answering[0][0]
    assert t_first >= 0.3 + sim.params.reaction_time_s - 1e-9
    for _, action in answering:
        assert action.looking_at_robot
        a_h = m.map(action.joystick, switch.update(action.joystick))
        # The true goal (back bottom) is below the start: it answers "down".
        np.testing.assert_allclose(a_h, up_down.responses[1], atol=1e-12)
    assert sim.experience().prompts == 1


def test_it_answers_left_right_toward_its_goal() -> None:
    sim = participant()
    sim.begin_trial(SORTING, MULLEN.condition("haptic"))
    left_right = SORTING.prompt("left_right")
    cue = HapticCue("left_right", left_right.responses, onset_s=0.0, duration_s=3.0)
    decisions = run(
        sim,
        1.5,
        lambda t: ParticipantView(SORTING.start_state, SORTING.goals_at(0, None), haptic=cue),
    )
    answers = [a for _, a in decisions if a.activity == "answer"]
    a_h = mapping().map(answers[-1].joystick)
    np.testing.assert_allclose(a_h, left_right.responses[1], atol=1e-12)  # the goal is at -y


def test_with_ar_it_stops_teaching_once_it_sees_a_high_belief() -> None:
    sim = participant(glance_rate_hz=0.0)
    sim.begin_trial(SORTING, MULLEN.condition("ar"))
    m = mapping()
    high_from = 2.0

    def view(t: float) -> ParticipantView:
        return ParticipantView(
            moving_state(t),
            SORTING.goals_at(t, None),
            ar_belief=belief(0.99 if t >= high_from else 0.3),
        )

    decisions = run(sim, 4.0, view)
    before = [a for t, a in decisions if t < high_from]
    assert all(a.activity == "teach" and a.looking_at_robot for a in before)
    assert any(np.linalg.norm(m.map(a.joystick)) > 0.05 for a in before)
    stop = next(t for t, a in decisions if a.activity == "distractor")
    assert high_from <= stop <= high_from + 1.3 * sim.params.decision_interval_s + 1e-9
    after = [a for t, a in decisions if t >= stop]
    assert all(not any(a.joystick.axes) and not a.looking_at_robot for a in after)


def test_without_ar_it_teaches_for_its_own_guess_then_leaves() -> None:
    sim = participant(teach_guess_s=2.0)
    sim.begin_trial(SORTING, MULLEN.condition("haptic"))
    decisions = run(sim, 3.0, lambda t: ParticipantView(moving_state(t), SORTING.goals_at(t, None)))
    stop = next(t for t, a in decisions if a.activity != "teach")
    assert 2.0 <= stop <= 2.0 + 0.2


def test_bounded_effort_it_stops_teaching_though_the_overlay_looks_unsure() -> None:
    # The AR overlay never shows a confident robot: unbounded, it teaches all along; with an
    # effort of 2 s it stops after 2 s of teaching and leaves the rest to the robot.
    def teaching_s(**params: float) -> tuple[float, list]:
        sim = participant(glance_rate_hz=0.5, **params)
        sim.begin_trial(SORTING, MULLEN.condition("ar"))
        decisions = run(
            sim,
            20.0,
            lambda t: ParticipantView(
                SORTING.start_state, SORTING.goals_at(t, None), ar_belief=belief(0.3)
            ),
        )
        return sim.experience().teaching_s, decisions

    unbounded, _ = teaching_s()
    bounded, decisions = teaching_s(teach_effort_s=2.0)
    assert unbounded > 19.0
    assert 2.0 <= bounded <= 2.0 + 0.2
    # Afterwards it still glances at the unsure overlay, but no longer steps in.
    later = [a for t, a in decisions if t > 3.0]
    assert any(a.activity == "glance" for a in later)
    assert all(a.activity in ("glance", "distractor") and not any(a.joystick.axes) for a in later)


def test_bounded_effort_still_answers_prompts_which_do_not_use_it_up() -> None:
    # A prompt at 0.5 s interrupts its teaching; answering it (prompt_answer_s) does not count
    # against the effort, so afterwards it teaches on (the overlay is unsure) until its own
    # teaching reaches teach_effort_s. Were answering counted, nothing would be left for it.
    sim = participant(
        teach_effort_s=1.5, prompt_answer_s=1.5, reaction_time_s=0.4, glance_rate_hz=0.0
    )
    sim.begin_trial(SORTING, MULLEN.condition("ar_haptic"))
    up_down = SORTING.prompt("up_down")
    cue = HapticCue("up_down", up_down.responses, onset_s=0.5, duration_s=3.0)
    decisions = run(
        sim,
        10.0,
        lambda t: ParticipantView(
            SORTING.start_state,
            SORTING.goals_at(t, None),
            ar_belief=belief(0.3),
            haptic=cue if t >= 0.5 else None,
        ),
    )
    answering = [t for t, a in decisions if a.activity == "answer"]
    assert answering and all(any(a.joystick.axes) for t, a in decisions if t in answering)
    taught_after = [t for t, a in decisions if a.activity == "teach" and t > answering[-1]]
    assert taught_after, "it did not teach on after the answer"
    teach_s = sum(
        b - t for (t, a), (b, _) in itertools.pairwise(decisions) if a.activity == "teach"
    )
    assert 1.5 <= teach_s <= 1.5 + 0.2
    assert not any(a.activity == "teach" for t, a in decisions if t > taught_after[-1] + 0.2)


def test_a_glance_judges_the_robots_headway_in_metres_per_second() -> None:
    # mullen2021-original's robot moved on its own at about 0.018 m/s (CALIBRATION.md, the
    # original protocol's physics): heading straight for the goal at that speed is making
    # headway, a stalled robot is not.
    original = load_protocol(bundled_protocol("mullen2021-original"))
    task = original.task("sorting")
    way = task.final_target() - task.start_state
    unit = way / np.linalg.norm(way)

    def interventions(speed_mps: float) -> int:
        # the attention model's glances (the protocol's own participant is need-driven)
        drawn = SimulatedParticipant.from_protocol(original, 0, 5).params
        sim = SimulatedParticipant(original, drawn, seed=5, participant_index=0)
        sim.params = dataclasses.replace(
            sim.params,
            glance_rate_with_alerts_hz=1.0,
            teach_guess_s=1.0,
            teach_effort_s=float("inf"),
        )
        sim.begin_trial(task, original.condition("haptic"))
        run(
            sim,
            20.0,
            lambda t: ParticipantView(
                task.start_state + unit * speed_mps * t, task.goals_at(t, None)
            ),
        )
        return sim.experience().interventions

    assert interventions(0.018) == 0
    assert interventions(0.0) >= 3


def test_without_teach_effort_in_the_protocol_the_effort_is_unbounded() -> None:
    assert "teach_effort_s" not in MULLEN.simulated_participant
    assert participant().params.teach_effort_s == float("inf")
    original = load_protocol(bundled_protocol("mullen2021-original"))
    spread = original.simulated_participant["teach_effort_s"]
    value = SimulatedParticipant.from_protocol(original, 0, 3).params.teach_effort_s
    assert spread.min <= value <= spread.max


def test_it_does_not_see_the_ar_overlay_while_on_the_distractor() -> None:
    sim = participant(glance_rate_hz=0.0)  # never glances: the overlay stays unseen
    sim.begin_trial(SORTING, MULLEN.condition("ar"))

    def view(t: float) -> ParticipantView:
        # High belief at first (it stops teaching), then the robot "forgets".
        return ParticipantView(
            moving_state(t), SORTING.goals_at(t, None), ar_belief=belief(0.99 if t < 3.0 else 0.05)
        )

    decisions = run(sim, 10.0, view)
    assert [a.activity for t, a in decisions if t >= 3.0] == ["distractor"] * len(
        [1 for t, _ in decisions if t >= 3.0]
    )


def test_it_glances_without_alerts_and_glancing_costs_distractor_play() -> None:
    def glances(condition: str) -> tuple[int, list]:
        sim = participant(seed=11)
        sim.begin_trial(SORTING, MULLEN.condition(condition))

        def view(t: float) -> ParticipantView:
            return ParticipantView(
                moving_state(t),
                SORTING.goals_at(t, None),
                ar_belief=belief(0.99) if condition == "ar" else None,
                distractor_target=(0.5 + 0.3 * np.sin(t), 0.5),
            )

        decisions = run(sim, 60.0, view)
        starts = sum(
            1
            for (_, a), (_, b) in itertools.pairwise(decisions)
            if b.activity == "glance" and a.activity != "glance"
        )
        return starts, decisions

    n_ar, decisions = glances("ar")
    n_haptic, _ = glances("haptic")
    assert n_ar >= 4 and n_ar > n_haptic
    # While glancing it looks at the robot and its cursor stays put (no distractor points).
    glance = [a for _, a in decisions if a.activity == "glance"]
    assert all(a.looking_at_robot for a in glance)
    runs = [
        [a.pointer for _, a in decisions[i : i + 3]]
        for i in range(len(decisions) - 3)
        if all(a.activity == "glance" for _, a in decisions[i : i + 3])
    ]
    assert runs and all(len(set(r)) == 1 for r in runs)


def test_gui_alert_is_read_on_the_screen_after_the_reading_delay() -> None:
    sim = participant(teach_guess_s=1.5, glance_rate_with_alerts_hz=0.0)
    sim.begin_trial(SORTING, MULLEN.condition("gui"))
    alert_from = 5.0

    def view(t: float) -> ParticipantView:
        gui = GuiView(SORTING.goal_names, belief(0.97), alert=t >= alert_from)
        return ParticipantView(moving_state(t), SORTING.goals_at(t, None), gui=gui)

    decisions = run(sim, 8.0, view)
    acts = [(t, a.activity) for t, a in decisions]
    assert ("check" in [a for _, a in acts]) and any(
        a == "distractor" for t, a in acts if t < alert_from
    )
    back = next(t for t, a in acts if t >= alert_from and a == "teach")
    assert back >= alert_from + sim.params.gui_reading_delay_s - 1e-9
    assert sim.experience().alerts_read >= 1


def test_it_switches_joystick_mode_for_orientation() -> None:
    placing = MULLEN.task("placing")
    sim = participant()
    sim.begin_trial(placing, MULLEN.condition("haptic"))
    m = JoystickMapping.from_protocol(MULLEN.joystick, placing.state, 0.1)
    switch = ModeSwitch(m)
    goal = placing.goals_at(0.0, None)[placing.true_goal_index]
    # At the goal's position but in the other orientation: only rotation is left to do.
    s = goal.copy()
    s[3:] = placing.goals_at(0.0, None)[placing.goal_ids.index("back_bottom_side")][3:]
    rotations = []
    for t, action in run(sim, 1.0, lambda t: ParticipantView(s, placing.goals_at(t, None))):
        a_h = m.map(action.joystick, switch.update(action.joystick))
        rotations.append(np.linalg.norm(a_h[3:]) > 0 and not a_h[:3].any())
        del t
    assert switch.mode == "rotation" and sum(rotations) >= 3


def dry(seed: int):
    sim = SimulatedParticipant.from_protocol(DEMO, 0, seed)
    result = dry_run(DEMO, DEMO.task("sorting"), DEMO.condition("ar_haptic"), sim)
    return result, sim


def test_deterministic_under_a_seed() -> None:
    (a, _), (b, _), (c, _) = dry(5), dry(5), dry(6)
    assert a.activities == b.activities and a.duration_s == b.duration_s
    assert len(a.activities) == len(a.times_s) > 0
    np.testing.assert_array_equal(a.states, b.states)
    np.testing.assert_array_equal(a.beliefs, b.beliefs)
    assert a.prompts == b.prompts and a.distractor_score == b.distractor_score
    assert (a.activities, a.duration_s) != (c.activities, c.duration_s) or not np.array_equal(
        a.states, c.states
    )


def test_questionnaire_answers_in_range_and_reverse_items_reversed() -> None:
    _, sim = dry(5)
    q = DEMO.questionnaire
    answers = {item.id: sim.answer(item) for item in q.items}
    assert all(1 <= v <= 7 for v in answers.values())
    assert isinstance(sim.comment(), str)
    quiet = dataclasses.replace(sim.params, answer_noise_sd=0.0, answer_bias=0.0)
    sim.params = quiet
    for scale in q.scales:
        plain = [sim.answer(i) for i in scale.items if not i.reverse]
        reverse = [sim.answer(i) for i in scale.items if i.reverse]
        assert len(set(plain)) == 1  # without noise one scale's plain items agree
        assert all(r == 8 - plain[0] for r in reverse)


def test_answers_follow_experience_not_condition_names() -> None:
    # Same participant, two conditions: being prompted raises the "prompt" scale.
    sim = SimulatedParticipant.from_protocol(DEMO, 1, 2)
    sim.params = dataclasses.replace(sim.params, answer_noise_sd=0.0)
    item = DEMO.questionnaire.item("prompt_1")
    for cid in ("gui", "ar_haptic"):
        dry_run(DEMO, DEMO.task("sorting"), DEMO.condition(cid), sim)
    prompted = sim.experience("ar_haptic").prompts
    alerted = sim.experience("gui").alerts_read
    assert prompted > 0.5 * alerted
    assert sim.answer(item, "ar_haptic") >= sim.answer(item, "gui")


def test_answer_before_any_trial_is_a_sim_error() -> None:
    with pytest.raises(SimError, match="not run any trial"):
        participant().answer(MULLEN.questionnaire.items[0])
