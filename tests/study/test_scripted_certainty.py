"""A task's scripted certainty (``scripted_certainty: {after_effort_s}``) in the real trial loop.

The original study's ``sorting_certain`` set the belief to certainty on the true goal once
the participant had given 3 s of input (protocols/CALIBRATION.md). Here the trial loop runs
that task of ``mullen2021-original`` (10 Hz) with scripted input toward the *wrong* goal;
the task's belief learns nothing from input (``beta: 0``, as the original script's), so
nothing but the script can make it certain of the true one.
"""

from __future__ import annotations

import numpy as np

from labkit.bench.dry_run import dry_run
from labkit.protocol.model import bundled_protocol, load_protocol

ORIGINAL = load_protocol(bundled_protocol("mullen2021-original"))
TASK = ORIGINAL.task("sorting_certain")
GUI = ORIGINAL.condition("gui")
AFTER_S = 3.0
WRONG = TASK.goal_ids.index("front_top")


def toward_wrong_goal(t_s: float, s: np.ndarray, goals: np.ndarray) -> np.ndarray:
    """Full deflection toward the front-top place, every tick."""
    way = goals[WRONG] - s
    return ORIGINAL.autonomy.max_speed * way / np.linalg.norm(way)


def test_the_protocol_states_the_scripted_certainty_as_data() -> None:
    assert TASK.scripted_certainty is not None
    assert TASK.scripted_certainty.after_effort_s == AFTER_S
    assert ORIGINAL.task("sorting").scripted_certainty is None


def test_the_belief_becomes_certain_after_the_effort_and_stays() -> None:
    # (past 7.4 s, where the scripted belief would have been set had it not been certain)
    run = dry_run(ORIGINAL, TASK, GUI, toward_wrong_goal, sample_every=1, time_limit_s=8.0)
    true = TASK.true_goal_index
    taught_ticks = round(AFTER_S * ORIGINAL.control_rate_hz)  # input on every tick from t = 0
    before = run.beliefs[:taught_ticks]
    np.testing.assert_array_equal(before, 0.25)  # the input toward the wrong goal taught nothing
    # ... until 3 s of it: then certain of the true goal, and it stays so.
    np.testing.assert_array_equal(run.beliefs[taught_ticks:, true], 1.0)
    np.testing.assert_array_equal(run.final_belief, np.eye(len(TASK.goals))[true])


def test_without_input_no_effort_accrues_and_nothing_is_scripted() -> None:
    run = dry_run(
        ORIGINAL, TASK, GUI, lambda t, s, g: np.zeros_like(s), sample_every=1, time_limit_s=8.0
    )
    assert run.interaction_time_s == 0.0
    # No certainty: only task 3's scripted belief (the two back places at 7.4 s) moves it.
    assert TASK.scripted_belief is not None
    before = run.times_s < TASK.scripted_belief.at_s
    np.testing.assert_allclose(run.beliefs[before, TASK.true_goal_index], 0.25)
    np.testing.assert_allclose(run.beliefs[~before, TASK.true_goal_index], 0.5)
