"""The original study's logged rows replayed through labkit's autonomy, with its protocol.

``protocols/mullen2021-original.yaml`` states the original robot's physics in m/s, measured
from the logs (``python -m labkit.design.calibrate_original``, protocols/CALIBRATION.md). Here
the logged rows of Sorting (task 3, prior A) of user1 and user2 (8 trials, 3,033 rows)
go through labkit's own functions with that protocol's parameters:

* **belief**: from each row's logged belief, state and input (a_h in the authors' units times
  the importer's 0.05 m/s), one :func:`labkit.autonomy.update_belief` with Sorting's own β
  (3.65 per row, ``tasks[].beta``) and the protocol's ``belief_normaliser`` (``no_action``,
  the original code's) predicts the next row's logged belief. Measured on these 203 rows with
  input: the largest entry's error has median 0.0021 and p95 0.010 (max 0.019; with eqs.
  3-4's optimal-action normaliser 0.0035, 0.017, 0.031), against 0.0145 and 0.043 for no
  update at all. Rows the authors' script reset (the prior set, the goals it
  ruled out) are left out, as :func:`~labkit.design.calibrate_original.belief_change_rows` does.
* **assistance**: :func:`labkit.autonomy.assistive_action` with the protocol's law
  (``assistance: per_goal``: each goal's action clipped at 0.05 m/s, averaged by the belief,
  as the original code did) at each row's logged belief and state against the logged a_r, on
  the Sorting and Forgetting rows of user1 and user2 (7,242 rows; 2,464 within 20 cm of the
  true goal): the error is rounding only, ‖Δa_r‖ at most 2.1e-17 m/s. Eq. 2's law
  (``mean_goal``, which clips the belief's mean offset) misses by a median 0.0053 m/s over all
  rows and 0.032 m/s (64 % of the cap) within 20 cm of the goal, where its robot comes to rest
  at the mean goal.
* **β** refitted by least squares on these rows alone: 3.65 (correlation 0.97; with eqs. 3-4's
  normaliser 2.91, correlation 0.85).
* **the normaliser**: over Avoiding, Sorting and Forgetting the logged belief changes
  correlate 0.88 with the evidence of the protocol's normaliser and 0.63 with eqs. 3-4's.
* **β per task** (``tasks[].beta``): the value at which labkit's update of every participant's
  logged input gains, over the task's rows, the logged belief in the true goal
  (:func:`~labkit.design.calibrate_original.gain_matched_beta`), is the protocol's.

The bounds below sit a little above these measurements: a change of the protocol's physics or
of the autonomy's equations that moves the replay off the logs fails here.
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

from labkit.autonomy import assistive_action, update_belief
from labkit.design.calibrate_original import (
    BETA_TASKS,
    LoggedTrial,
    fit_beta,
    gain_matched_beta,
    logged_trials,
)
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.record.importers.mullen2021 import LOGGED_ACTION_UNIT_MPS

REPO = Path(__file__).resolve().parents[2]
USERS = REPO.parent / "shared" / "datasets" / "mullen2021" / "users"
PROTOCOL = load_protocol(bundled_protocol("mullen2021-original"))
AUTONOMY = PROTOCOL.autonomy
#: Sorting's own β (the task's, the rate the trial runs it at).
SORTING_BETA = AUTONOMY.for_task(PROTOCOL.task("sorting")).beta
USED = 0.01  # the authors' test for input, their units


def _require_external(available: bool, reason: str) -> None:
    """The root conftest's rule (skip here, fail under CI=true), loaded by path."""
    spec = importlib.util.spec_from_file_location("_root_conftest", REPO / "tests" / "conftest.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    module.require_external(available, reason)


@pytest.fixture(scope="module")
def sorting() -> list[LoggedTrial]:
    _require_external(USERS.is_dir(), f"the original study's data is not at {USERS}")
    return list(logged_trials(USERS, participants=["user1", "user2"], tasks=["sorting"]))


def test_the_protocol_beta_predicts_the_logged_belief_rows(sorting: list[LoggedTrial]) -> None:
    errors, unchanged = [], []
    for trial in sorting:
        for k in range(1, len(trial.t)):
            before, after = trial.belief[k - 1], trial.belief[k]
            if np.linalg.norm(trial.a_h[k]) <= USED:
                continue
            alive = before > 1e-12
            if not np.array_equal(alive, after > 1e-12) or alive.sum() < 2:
                continue  # the script set the belief on this row
            predicted = update_belief(
                before,
                trial.position[k],
                trial.a_h[k] * LOGGED_ACTION_UNIT_MPS,
                trial.goals[k],
                beta=SORTING_BETA,
                horizon=AUTONOMY.horizon_s,
                max_speed=AUTONOMY.max_speed,
                normaliser=AUTONOMY.belief_normaliser,
            )
            errors.append(np.abs(predicted - after).max())
            unchanged.append(np.abs(before - after).max())
    assert len(errors) > 150
    p50, p95 = np.percentile(errors, [50, 95])
    assert p50 <= 0.003 and p95 <= 0.013, (p50, p95)
    # ... and the update explains the logged change: far better than no update at all.
    assert p50 <= 0.6 * np.median(unchanged), (p50, np.median(unchanged))


@pytest.fixture(scope="module")
def sorting_and_forgetting(sorting: list[LoggedTrial]) -> list[LoggedTrial]:
    return sorting + list(
        logged_trials(USERS, participants=["user1", "user2"], tasks=["forgetting"])
    )


def _assistance_errors(
    trials: list[LoggedTrial], assistance: str
) -> tuple[list[float], list[float]]:
    """‖labkit's a_r − the logged a_r‖ (m/s) on every row, and on the rows within 20 cm."""
    errors, near = [], []
    for trial in trials:
        for k in range(len(trial.t)):
            belief = trial.belief[k]
            if abs(belief.sum() - 1.0) > 1e-6:
                continue
            a_r = assistive_action(
                belief,
                trial.position[k],
                trial.goals[k],
                horizon=AUTONOMY.horizon_s,
                max_speed=AUTONOMY.max_speed,
                assistance=assistance,
            )
            error = float(np.linalg.norm(a_r - trial.a_r[k]))
            errors.append(error)
            if np.linalg.norm(trial.position[k] - trial.goals[k, trial.true_goal]) < 0.2:
                near.append(error)
    return errors, near


def test_the_logged_assistance_is_the_protocols_law_up_to_rounding(
    sorting_and_forgetting: list[LoggedTrial],
) -> None:
    assert AUTONOMY.assistance == "per_goal"
    errors, near = _assistance_errors(sorting_and_forgetting, AUTONOMY.assistance)
    assert len(errors) > 7000 and len(near) > 2000
    # Near the goal too, where the trials end: within 1e-12 m/s (measured: 2.1e-17).
    assert max(errors) <= 1e-12, max(errors)


def test_eq2s_law_misses_the_logged_assistance_near_the_goal(
    sorting_and_forgetting: list[LoggedTrial],
) -> None:
    # What the protocol had before: its robot heads for the belief's mean goal, so within
    # 20 cm of the true goal it is off by about two thirds of the 0.05 m/s cap (0.032 median).
    _, near = _assistance_errors(sorting_and_forgetting, "mean_goal")
    assert np.median(near) >= 0.02, np.median(near)


def test_beta_refitted_on_these_rows_is_near_the_protocols(sorting: list[LoggedTrial]) -> None:
    # Sorting's own rows give 3.60 over all ten participants, 3.65 over these two (the task's
    # gain-matched 3.65). Far from it: the units moved.
    fit = fit_beta(sorting, horizon=AUTONOMY.horizon_s, max_speed=AUTONOMY.max_speed)
    assert 3.0 <= fit.beta <= 4.5, fit
    assert fit.correlation >= 0.9, fit


def test_the_original_code_s_normaliser_fits_the_logged_rows_better_than_eqs_3_4() -> None:
    # The original code measured the input against standing still (teleop_task1-3.py:
    # exp(-BETA cost(s, a_h)) / exp(-BETA cost(s, 0))); eqs. 3-4 measure it against the optimal
    # action, whose regret term charges distant goals on every row with input.
    _require_external(USERS.is_dir(), f"the original study's data is not at {USERS}")
    assert AUTONOMY.belief_normaliser == "no_action"
    trials = list(logged_trials(USERS, tasks=list(BETA_TASKS)))
    kw = dict(horizon=AUTONOMY.horizon_s, max_speed=AUTONOMY.max_speed)
    ours = fit_beta(trials, normaliser="no_action", **kw)
    eqs = fit_beta(trials, normaliser="optimal_action", **kw)
    assert ours.correlation >= 0.85 and eqs.correlation <= 0.7, (ours, eqs)
    assert AUTONOMY.beta == pytest.approx(ours.beta, rel=0.01)


@pytest.mark.parametrize("task", ["placing", "avoiding", "sorting", "forgetting"])
def test_each_task_s_beta_gains_the_belief_its_logged_input_gained(task: str) -> None:
    # With one protocol-wide β labkit's update of the logged input gained another share of
    # the logged belief in each task (0.24 in Avoiding, 0.68 in Sorting, 1.72 in Placing at
    # the 2.5 of eqs. 3-4's fit): the original code learned at another rate in each task.
    # The task's own β is measured to gain it all, with the protocol's normaliser.
    _require_external(USERS.is_dir(), f"the original study's data is not at {USERS}")
    trials = list(logged_trials(USERS, tasks=[task]))
    beta, per_row, rows = gain_matched_beta(
        trials, horizon=1.0, max_speed=0.05, normaliser=AUTONOMY.belief_normaliser
    )
    assert rows > 900 and per_row > 0.005
    stated = AUTONOMY.for_task(PROTOCOL.task(task)).beta
    assert stated == pytest.approx(beta, rel=0.01), (task, stated, beta)


def test_sorting_certain_s_belief_learned_nothing_from_input_as_its_beta_0_says() -> None:
    # teleop_task3.py's prior B updated the belief with BETA 0, so only the 3 s of effort made
    # it certain; on the 30 trials run that way (user3's AR onward) none of the 853 logged
    # rows with input before certainty moved the belief, and labkit's update with the task's
    # beta 0 predicts each exactly. The first ten trials ran an earlier script (certain after
    # 1.5 s, learning from input: all 108 of their rows moved), which the protocol does not
    # state. The prompts keep Sorting's response model (prompt_beta).
    _require_external(USERS.is_dir(), f"the original study's data is not at {USERS}")
    params = AUTONOMY.for_task(PROTOCOL.task("sorting_certain"))
    assert params.beta == 0 and params.prompt_beta == SORTING_BETA
    assert params.shared_autonomy_kwargs()["prompt_beta"] == SORTING_BETA
    earlier = {("user1", c) for c in ("gui", "haptic", "ar", "ar_haptic")}
    earlier |= {("user2", c) for c in ("gui", "haptic", "ar", "ar_haptic")}
    earlier |= {("user3", "gui"), ("user3", "haptic")}
    rows = {True: 0, False: 0}
    moved = {True: 0, False: 0}
    for trial in logged_trials(USERS, tasks=["sorting_certain"]):
        is_earlier = (trial.user, trial.condition) in earlier
        certain = np.flatnonzero(trial.belief.max(axis=1) > 0.999)
        for k in range(1, certain[0] if certain.size else len(trial.t)):
            if np.linalg.norm(trial.a_h[k]) <= USED:
                continue
            before, after = trial.belief[k - 1], trial.belief[k]
            rows[is_earlier] += 1
            moved[is_earlier] += int(np.abs(after - before).max() > 1e-9)
            if not is_earlier:
                predicted = update_belief(
                    before,
                    trial.position[k],
                    trial.a_h[k] * LOGGED_ACTION_UNIT_MPS,
                    trial.goals[k],
                    beta=params.beta,
                    horizon=params.horizon_s,
                    max_speed=params.max_speed,
                )
                np.testing.assert_allclose(predicted, after, atol=1e-12)
    assert rows[False] > 800 and moved[False] == 0, (rows, moved)
    assert rows[True] > 80 and moved[True] == rows[True], (rows, moved)
