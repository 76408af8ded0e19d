"""A task's start delay (``start_delay_s: {min, max}``) in the real trial loop.

The original study's scripts slept a random 1-5 s before the robot moved: in its logs the
robot first moved 1.4-5.4 s after a trial's first row (median 3.4 s) in every task
(protocols/CALIBRATION.md, "The original protocol's physics"). Here the trial loop runs
``mullen2021-original``'s Sorting with no input: the robot stands still until the drawn delay,
then the assistance moves it; the delay is drawn per trial from its seed within the range; and
the protocol checker refuses a range that is empty or outlasts the trial.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from labkit.bench.dry_run import dry_run
from labkit.channels import TRIAL_EVENTS
from labkit.protocol.model import bundled_protocol, load_protocol, validate_protocol

ORIGINAL = load_protocol(bundled_protocol("mullen2021-original"))
SORTING = ORIGINAL.task("sorting")


def test_every_original_task_states_the_scripts_start_delay() -> None:
    for task in ORIGINAL.tasks:
        assert task.start_delay is not None, task.id
        assert (task.start_delay.min_s, task.start_delay.max_s) == (1.0, 5.0)
    mullen = load_protocol(bundled_protocol("mullen2021"))
    assert all(task.start_delay is None for task in mullen.tasks)


def _hands_off(seed: int):  # type: ignore[no-untyped-def]
    """Eight seconds of Sorting in the GUI condition with no input, every tick sampled."""
    return dry_run(
        ORIGINAL,
        SORTING,
        ORIGINAL.condition("gui"),
        lambda t, s, g: np.zeros_like(s),
        sample_every=1,
        seed=seed,
        time_limit_s=8.0,
    )


def _delay(run) -> float:  # type: ignore[no-untyped-def]
    start = next(p for _, p in run.messages[TRIAL_EVENTS] if p["event"] == "start")
    return float(start["data"]["start_delay_s"])


def test_the_robot_stands_still_until_its_drawn_delay_then_moves() -> None:
    delays = []
    for seed in range(6):
        run = _hands_off(seed)
        delay = _delay(run)
        delays.append(delay)
        assert 1.0 <= delay <= 5.0
        moved = np.linalg.norm(run.states - SORTING.start_state, axis=1) > 1e-9
        held = run.times_s < delay - 1e-9
        assert held.sum() >= 10 and not moved[held].any()  # held still, whatever a_r is
        # From the first tick after it the assistance moves the robot (0.4 x 0.05 m/s).
        first = int(np.flatnonzero(~held)[0])
        assert moved[first + 1 :].all()
    assert len({round(d, 6) for d in delays}) == len(delays)  # drawn per trial
    assert _delay(_hands_off(3)) == delays[3]  # from the trial's seed


#: The protocol's text of the start delay, which each case below replaces.
EDITED = "start_delay_s: &start_delay {min: 1.0, max: 5.0}"


@pytest.mark.parametrize(
    ("new", "expected"),
    [
        ("start_delay_s: &start_delay {min: 5.0, max: 1.0}", "swap min and max"),
        ("start_delay_s: &start_delay {min: 1.0, max: 150}", "a time < the time limit"),
        ("start_delay_s: &start_delay {min: 1.0}", "max"),
    ],
)
def test_a_bad_start_delay_is_one_clear_problem(
    edited_original: Callable[[str, str], Path], new: str, expected: str
) -> None:
    problems = validate_protocol(edited_original(EDITED, new))
    # The anchor is shared by the five tasks: the first task's problem, once (the alias
    # carries the same mapping to the others, each reported at its own task).
    assert problems, new
    assert all("start_delay_s" in p.key_path for p in problems), problems
    assert any(expected in p.message or expected in p.expected for p in problems), problems
