"""The Forgetting reset as the original script did it (``forgetting: {at_s, toward, weight}``).

The original study's Forgetting script did not send the belief back to the prior: it moved
3/7 of it onto the front-bottom place, :math:`b' = (1 - w)\\, b + w\\, e_{front\\_bottom}`
(in 39 of the 40 logged trials; at 24.0 s in 30 of them: ``python -m
labkit.design.calibrate_original``). Here the real trial loop runs ``mullen2021-original``'s
Forgetting hands off, so after the scripted belief (the two back places) only the reset, at
its time, moves the belief; the bundled ``mullen2021`` keeps its reset to the prior.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from labkit.bench.dry_run import dry_run
from labkit.design.calibrate_original import forgetting_confusion, logged_trials
from labkit.protocol.model import bundled_protocol, load_protocol, validate_protocol

REPO = Path(__file__).resolve().parents[2]
USERS = REPO.parent / "shared" / "datasets" / "mullen2021" / "users"
ORIGINAL = load_protocol(bundled_protocol("mullen2021-original"))
FORGETTING = ORIGINAL.task("forgetting")


def test_the_reset_mixes_the_belief_toward_the_named_goal_in_the_trial_loop() -> None:
    forgetting = FORGETTING.forgetting
    assert forgetting is not None and forgetting.toward is not None
    assert FORGETTING.goals[forgetting.toward].id == "front_bottom"
    assert forgetting.at_s is not None and forgetting.at_s < 30.0
    run = dry_run(
        ORIGINAL,
        FORGETTING,
        ORIGINAL.condition("gui"),
        lambda t, s, g: np.zeros_like(s),
        sample_every=1,
        time_limit_s=30.0,
    )
    jumps = np.flatnonzero(np.abs(np.diff(run.beliefs, axis=0)).max(axis=1) > 1e-9) + 1
    assert len(jumps) == 2, jumps  # the scripted belief, then the reset; no input between
    _, reset = jumps
    before = run.beliefs[reset - 1]
    np.testing.assert_allclose(before, [0.0, 0.0, 0.5, 0.5])
    w = forgetting.weight
    np.testing.assert_allclose(run.beliefs[reset], [0.0, w, 0.5 * (1 - w), 0.5 * (1 - w)])
    np.testing.assert_allclose(run.beliefs[-1], run.beliefs[reset])  # hands off: it holds


def test_the_bundled_study_still_resets_to_the_prior() -> None:
    bundled = load_protocol(bundled_protocol("mullen2021")).task("forgetting")
    assert bundled.forgetting is not None and bundled.forgetting.toward is None
    belief = np.array([0.1, 0.2, 0.3, 0.4])
    np.testing.assert_allclose(
        bundled.forgetting.reset_belief(belief, bundled.prior), bundled.prior
    )


@pytest.mark.skipif(not USERS.is_dir(), reason="the original study's logs are not here")
def test_the_protocols_confusion_is_the_logged_one() -> None:
    measured = forgetting_confusion(
        list(logged_trials(USERS, participants=["user9", "user10"], tasks=["forgetting"]))
    )
    assert measured is not None and measured.share == 1.0
    forgetting = FORGETTING.forgetting
    assert forgetting is not None and measured.goal == forgetting.toward
    assert abs(float(np.median(measured.weights)) - forgetting.weight) < 1e-3
    assert np.allclose(measured.weights, forgetting.weight, atol=0.01)
    assert forgetting.at_s is not None and np.median(measured.times_s) - forgetting.at_s < 0.2


#: The protocol's text of Forgetting's confusion, which each case below replaces.
EDITED = "forgetting: {at_s: 24.0, toward: front_bottom, weight: 0.429}"


@pytest.mark.parametrize(
    ("new", "expected"),
    [
        ("forgetting: {at_s: 24.0, toward: middle, weight: 0.4}", "names no goal"),
        ("forgetting: {at_s: 24.0, toward: front_bottom}", "weight"),
        ("forgetting: {at_s: 24.0, toward: front_bottom, weight: 1.5}", "<= 1"),
    ],
)
def test_a_bad_confusion_is_one_clear_problem(
    edited_original: Callable[[str, str], Path], new: str, expected: str
) -> None:
    problems = validate_protocol(edited_original(EDITED, new))
    assert len(problems) == 1, problems
    text = str(problems[0])
    assert "forgetting" in text and expected in text and "\n" not in text
