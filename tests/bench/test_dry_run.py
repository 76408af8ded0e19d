"""The dry run: scripted input and the simulated participant in the study's own trial loop."""

from __future__ import annotations

import itertools
import math

import numpy as np

from labkit.bench.dry_run import dry_run
from labkit.devices.joystick_mapping import JoystickMapping
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.sim.scripted import STATE_STICK, ScriptedHands
from labkit.study.participant import ParticipantView

DEMO = load_protocol(bundled_protocol("demo-quick"))
AR_HAPTIC = DEMO.condition("ar_haptic")


def toward_true(task):
    true = task.true_goal_index

    def script(t_s: float, s: np.ndarray, goals: np.ndarray) -> np.ndarray:
        way = goals[true] - s
        d = float(np.linalg.norm(way))
        return np.zeros_like(way) if d < 1e-9 else way / d * 0.1 * min(1.0, d / 0.05)

    return script


def test_scripted_hands_hold_the_scripts_6d_input_on_the_state_stick() -> None:
    placing = DEMO.task("placing")
    seen = []
    wanted = np.array([0.03, -0.02, 0.05, 0.04, -0.01, 0.02])

    def script(t_s, s, goals):
        seen.append((t_s, s, goals))
        return wanted

    hands = ScriptedHands(script, DEMO.autonomy.max_speed)
    hands.begin_trial(placing, AR_HAPTIC)
    state = placing.start_state
    goals = placing.goals_at(0.0, state)
    action = hands.act(0.25, ParticipantView(state, goals))
    mapping = JoystickMapping.from_protocol(STATE_STICK, placing.state, DEMO.autonomy.max_speed)
    # Position and orientation at once, without a mode switch, exactly as scripted.
    np.testing.assert_allclose(mapping.map(action.joystick), wanted, atol=1e-15)
    assert seen[0][0] == 0.25 and seen[0][1] is state and seen[0][2] is goals


def test_directed_scripted_input_reaches_the_goal_in_the_trial_loop() -> None:
    placing = DEMO.task("placing")
    run = dry_run(DEMO, placing, AR_HAPTIC, toward_true(placing), sample_every=10)
    assert run.reached_goal and run.trial is not None
    assert run.trial.end_reason == "goal_reached"
    distance_m = run.trial.metrics["distance_to_goal_m"]
    assert distance_m is not None and distance_m <= placing.tolerance
    assert run.final_belief[placing.true_goal_index] > 0.9
    # The script steers on every tick until the last few millimetres: it taught all along.
    assert run.interaction_time_s > 0.9 * run.duration_s
    # The robot was driven in orientation as well (the state's rotation part moved).
    moved = np.abs(run.states[-1, 3:] - run.states[0, 3:])
    assert moved.max() > 0.05


def test_hands_off_run_keeps_decimated_samples_and_every_prompt() -> None:
    sorting = DEMO.task("sorting")
    run = dry_run(
        DEMO,
        sorting,
        AR_HAPTIC,
        lambda t, s, g: np.zeros_like(s),
        sample_every=10,
        time_limit_s=3.0,
    )
    assert run.trial is not None and run.trial.end_reason == "time_limit"
    n = math.ceil(run.trial.ticks / 10)
    assert run.times_s.shape == (n,) and run.criticality.shape == (n,)
    assert run.beliefs.shape == (n, len(sorting.goals)) and run.states.shape == (n, sorting.dim)
    np.testing.assert_allclose(np.diff(run.times_s), 0.01, atol=1e-9)
    np.testing.assert_allclose(run.states[0], sorting.start_state, atol=1e-12)
    assert run.interaction_time_s == 0.0 and run.activities == []
    # Left alone at the start it cannot tell the goals apart: it is critical and prompts,
    # once per refractory period, as many prompts as the loop itself counted.
    assert run.critical_fraction > 0.5
    times = [t for t, _ in run.prompts]
    assert times and times[0] == 0.0 and len(times) == run.trial.metrics["prompt_count"]
    refractory_s = DEMO.autonomy.refractory_s
    assert all(b - a >= refractory_s - 1e-9 for a, b in itertools.pairwise(times))
