"""The compiled kernel on the reference's hard cases: the same ticks, the same errors.

:class:`~labkit.autonomy.compiled.CompiledSharedAutonomy` runs in lock step with
:class:`~labkit.autonomy.SharedAutonomy` through the cases where the belief update takes its
other branch (a command outside the speed ball, a rationality so large that the exponential
would overflow, a goal whose belief underflows to 0 and then recovers), a goal at the state,
one goal, and bad input, which must raise the same error and leave the state as it was.
"""

from __future__ import annotations

import numpy as np
import pytest

from labkit.autonomy import NonFiniteError, ShapeError, SharedAutonomy
from labkit.autonomy.compiled import CompiledSharedAutonomy

GOALS = np.array([[0.6, 0.0, 0.5], [0.6, 0.0, 0.2], [0.2, 0.3, 0.3]])
PROMPTS = np.array([[[0, 0.1, 0], [0, -0.1, 0]], [[0, 0, 0.1], [0, 0, -0.1]]])
S = np.array([0.55, 0.0, 0.35])
PARAMS = dict(alpha=0.4, beta=0.1, horizon=1.0, max_speed=0.1, deadband=0.01, sigma=0.002,
              prompts=PROMPTS, refractory_s=0.5)


def _pair(goals=GOALS, **overrides):
    params = {**PARAMS, **overrides}
    return SharedAutonomy(goals, **params), CompiledSharedAutonomy(goals, **params)


def _lockstep(pair, commands, s=S, dt=1e-3):
    """Step both through ``commands`` (moving along the blend); the largest belief gap."""
    reference, compiled = pair
    worst = 0.0
    for i, a_h in enumerate(commands):
        ours, theirs = compiled.step(i * dt, s, a_h), reference.step(i * dt, s, a_h)
        assert (ours.critical, ours.prompt, ours.updated) == (
            theirs.critical, theirs.prompt, theirs.updated), i
        np.testing.assert_allclose(ours.belief, theirs.belief, rtol=0, atol=1e-12)
        np.testing.assert_allclose(ours.a, theirs.a, rtol=0, atol=1e-12)
        np.testing.assert_allclose(ours.a_r, theirs.a_r, rtol=0, atol=1e-12)
        assert ours.criticality == pytest.approx(theirs.criticality, rel=0, abs=1e-12)
        if theirs.information_gain is None:
            assert ours.information_gain is None
        else:
            np.testing.assert_allclose(ours.information_gain, theirs.information_gain,
                                       rtol=0, atol=1e-12)
        worst = max(worst, float(np.max(np.abs(ours.belief - theirs.belief))))
        s = s + theirs.a * dt
    return theirs, worst


def test_a_command_outside_the_speed_ball_takes_the_shifted_update():
    down = np.array([0.0, 0.0, -0.5])  # five times v_max: the shift by the maximum
    tick, _ = _lockstep(_pair(), [down] * 300)
    assert tick.belief[1] > 0.9


@pytest.mark.parametrize("beta", [1e3, 1e6])
def test_a_huge_rationality_keeps_a_distribution(beta):
    tick, _ = _lockstep(_pair(beta=beta), [np.array([0.0, 0.0, 0.1])] * 50)
    assert tick.belief.sum() == pytest.approx(1.0) and np.isfinite(tick.belief).all()


def test_a_goal_that_underflowed_recovers_alike():
    pair = _pair(beta=100.0, deadband=0.0, sigma=np.inf)
    down, up = np.array([0.0, 0.0, -0.1]), np.array([0.0, 0.0, 0.1])
    tick, _ = _lockstep(pair, [down] * 300)
    assert tick.belief[0] == 0.0 and pair[1].belief[0] == 0.0
    tick, _ = _lockstep(pair, [up] * 600)
    assert tick.belief[0] > 0.99


def test_a_goal_at_the_state_and_a_single_goal():
    at_goal = GOALS.copy()
    at_goal[2] = S
    _lockstep(_pair(goals=at_goal), [np.array([0.01, 0.02, -0.03])] * 200)
    tick, _ = _lockstep(_pair(goals=GOALS[:1]), [np.array([0.05, 0.0, 0.0])] * 50)
    assert tick.belief.tolist() == [1.0] and tick.criticality == 0.0


def test_inside_the_deadband_the_belief_is_the_state_itself():
    compiled = _pair()[1]
    before = compiled.belief
    tick = compiled.step(0.0, S, np.array([0.001, 0.0, 0.0]))
    assert not tick.updated and tick.belief is before is compiled.belief


def test_reset_and_moving_goals_alike():
    pair = _pair()
    _lockstep(pair, [np.array([0.0, 0.05, -0.05])] * 100)
    for autonomy in pair:
        autonomy.set_goals(GOALS + 0.05)
        autonomy.reset()
        assert autonomy.belief.tolist() == [1 / 3] * 3
    tick, _ = _lockstep(pair, [np.array([0.05, 0.0, 0.05])] * 2000)
    assert tick.belief.max() > 0.5  # it learned again, after the reset, from the moved goals


@pytest.mark.filterwarnings("ignore:invalid value:RuntimeWarning")  # the reference, on inf
@pytest.mark.parametrize(("argument", "bad"), [("s", np.nan), ("a_h", np.inf), ("t", np.nan)])
def test_a_non_finite_input_raises_the_same_error_and_changes_nothing(argument, bad):
    for autonomy in _pair():
        autonomy.step(0.0, S, np.array([0.0, 0.0, -0.1]))
        before = autonomy.belief.copy()
        s, a_h, t = S.copy(), np.array([0.0, 0.0, -0.1]), 1e-3
        if argument == "s":
            s[0] = bad
        elif argument == "a_h":
            a_h[2] = bad
        else:
            t = bad
        with pytest.raises(NonFiniteError, match=f"^{argument}: expected finite numbers"):
            autonomy.step(t, s, a_h)
        assert np.array_equal(autonomy.belief, before)


def test_a_wrong_shape_is_refused_alike():
    for autonomy in _pair():
        with pytest.raises(ShapeError, match=r"^a_h: expected shape \(D,\) = \(3,\), got \(2,\)"):
            autonomy.step(0.0, S, np.zeros(2))
