"""A task's scripted belief (``scripted_belief: {at_s, belief}``) in the real trial loop.

The original study's task 3 script set the belief to the two back shelf places, without any
input, a few seconds into the trial (protocols/CALIBRATION.md, "The original protocol's
physics"). Here the trial loop runs ``mullen2021-original``'s Sorting (10 Hz) with no input,
so nothing but the script can move the belief; and the protocol checker refuses a scripted
belief that is not a distribution over the task's goals, or that would never be set.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from labkit.bench.dry_run import dry_run
from labkit.protocol.model import bundled_protocol, load_protocol, validate_protocol

ORIGINAL = load_protocol(bundled_protocol("mullen2021-original"))
SORTING = ORIGINAL.task("sorting")
BACK = [0.0, 0.0, 0.5, 0.5]


def test_the_protocol_states_task_3s_scripted_belief_as_data() -> None:
    for task_id in ("sorting", "sorting_certain", "forgetting"):
        scripted = ORIGINAL.task(task_id).scripted_belief
        assert scripted is not None and list(scripted.belief) == BACK
        assert 4.0 <= scripted.at_s <= 13.0  # within the script's 5-13 s (logged 4.1-12.8 s)
    assert ORIGINAL.task("placing").scripted_belief is None


def _hands_off(task):
    """Ten seconds of ``task`` in the GUI condition with no input, every tick sampled."""
    return dry_run(
        ORIGINAL,
        task,
        ORIGINAL.condition("gui"),
        lambda t, s, g: np.zeros_like(s),
        sample_every=1,
        time_limit_s=10.0,
    )


def test_the_belief_is_set_at_its_time_without_input_and_then_learns_from_there() -> None:
    at_s = SORTING.scripted_belief.at_s if SORTING.scripted_belief else np.nan
    run = _hands_off(SORTING)
    before, after = run.times_s < at_s - 1e-9, run.times_s >= at_s
    assert before.sum() > 50 and after.sum() > 20
    np.testing.assert_allclose(run.beliefs[before], 0.25)  # no input: nothing learned
    np.testing.assert_array_equal(run.beliefs[after], np.tile(BACK, (int(after.sum()), 1)))
    # The same task without it keeps the prior throughout.
    task = ORIGINAL.task("avoiding")
    plain = _hands_off(task)
    np.testing.assert_allclose(plain.beliefs, np.tile(task.prior, (len(plain.beliefs), 1)))


#: The protocol's text of the first scripted belief, which each case below replaces.
EDITED = "scripted_belief: {at_s: 7.4, belief: [0, 0, 0.5, 0.5]}"


@pytest.mark.parametrize(
    ("new", "expected"),
    [
        ("scripted_belief: {at_s: 7.4, belief: [0, 0.5, 0.5]}", "4 entries (one per goal)"),
        ("scripted_belief: {at_s: 7.4, belief: [0, 0, 0.5, 0.6]}", "entries summing to 1"),
        ("scripted_belief: {at_s: 130, belief: [0, 0, 0.5, 0.5]}", "a time < the time limit"),
        ("scripted_belief: {at_s: 7.4}", "belief"),
    ],
)
def test_a_bad_scripted_belief_is_one_clear_problem(
    edited_original: Callable[[str, str], Path], new: str, expected: str
) -> None:
    problems = validate_protocol(edited_original(EDITED, new))
    assert len(problems) == 1, problems
    text = str(problems[0])
    assert "scripted_belief" in text and expected in text and "\n" not in text
