"""The compiled tick on the hard cases: the definitions' results, the same errors.

:class:`~labkit.autonomy.SharedAutonomy` (whose tick is :mod:`labkit.autonomy.kernel`'s) runs
in lock step with a plain-Python transcription of the equations (``plain_tick``) through the
cases where the belief update takes its other branch (a command outside the speed ball, a
rationality so large that the exponential would overflow, a goal whose belief underflows to 0
and then recovers), a goal at the state and one goal; bad input must raise a clear error and
leave the state as it was. Each case of the shift's rule (its 700 cap, its 1e-250 floor, the
speed ball) is one where skipping the rule gives NaN or a visibly wrong belief, so the rule's
constants are pinned here.
"""

from __future__ import annotations

import numpy as np
import pytest
from plain_tick import PlainAutonomy

from labkit.autonomy import NonFiniteError, ShapeError, SharedAutonomy

GOALS = np.array([[0.6, 0.0, 0.5], [0.6, 0.0, 0.2], [0.2, 0.3, 0.3]])
PROMPTS = np.array([[[0, 0.1, 0], [0, -0.1, 0]], [[0, 0, 0.1], [0, 0, -0.1]]])
S = np.array([0.55, 0.0, 0.35])
PARAMS = dict(
    alpha=0.4,
    beta=0.1,
    horizon=1.0,
    max_speed=0.1,
    deadband=0.01,
    sigma=0.002,
    prompts=PROMPTS,
    refractory_s=0.5,
)


def _pair(goals=GOALS, **overrides):
    params = {**PARAMS, **overrides}
    return PlainAutonomy(goals, **params), SharedAutonomy(goals, **params)


def _lockstep(pair, commands, s=S, dt=1e-3):
    """Step both through ``commands`` (moving along the blend); the oracle's last tick."""
    reference, compiled = pair
    for i, a_h in enumerate(commands):
        ours, theirs = compiled.step(i * dt, s, a_h), reference.step(i * dt, s, a_h)
        assert (ours.critical, ours.prompt, ours.updated) == (
            theirs.critical,
            theirs.prompt,
            theirs.updated,
        ), i
        np.testing.assert_allclose(ours.belief, theirs.belief, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(ours.a, theirs.a, rtol=0, atol=1e-12)
        np.testing.assert_allclose(ours.a_r, theirs.a_r, rtol=0, atol=1e-12)
        assert ours.criticality == pytest.approx(theirs.criticality, rel=1e-9, abs=1e-12)
        if theirs.information_gain is None:
            assert ours.information_gain is None
        else:
            np.testing.assert_allclose(
                ours.information_gain, theirs.information_gain, rtol=0, atol=1e-9
            )
        # The logarithm is the state carried to the next tick (-inf where a goal is ruled out).
        np.testing.assert_allclose(
            compiled._log_belief, reference._log_belief, rtol=1e-9, atol=1e-9
        )
        s = s + theirs.a * dt
    return theirs


def test_a_command_outside_the_speed_ball_takes_the_shifted_update():
    down = np.array([0.0, 0.0, -0.5])  # five times v_max: the shift by the maximum
    tick = _lockstep(_pair(), [down] * 300)
    assert tick.belief[1] > 0.9


def test_far_outside_the_speed_ball_the_unshifted_exponential_would_overflow():
    # beta Delta^2 |a_h|^2 = 500 <= 700, but 2 beta Delta (g - s).a_h = 1200: only the speed
    # ball's part of the rule shifts this update (unshifted: exp overflows, the belief is NaN).
    far = np.array([[12.0, 0.0, 0.0], [-12.0, 0.0, 0.0], [0.0, 12.0, 0.0]])
    tick = _lockstep(_pair(goals=far, beta=5.0), [np.array([10.0, 0.0, 0.0])], s=np.zeros(3))
    assert np.isfinite(tick.belief).all() and tick.belief[0] == pytest.approx(1.0)


def test_inside_a_wide_speed_ball_a_large_exponent_is_shifted():
    # v_max = 100 m/s: a_h of 30 m/s is inside the ball, but beta Delta^2 |a_h|^2 = 900 > 700
    # (unshifted: exp(800) overflows).
    far = np.array([[20.0, 0.0, 0.0], [-20.0, 0.0, 0.0], [0.0, 20.0, 0.0]])
    tick = _lockstep(
        _pair(goals=far, beta=1.0, max_speed=100.0), [np.array([30.0, 0.0, 0.0])], s=np.zeros(3)
    )
    assert np.isfinite(tick.belief).all() and tick.belief[0] == pytest.approx(1.0)


def test_a_sum_in_the_denormals_is_shifted_before_normalising():
    # Every goal 4-4.4 m away costs beta * regret of 740-820 nats: the largest term,
    # exp(-740), is a denormal of two digits (the sum below 1e-250), so normalising without
    # the shift would give 1 and exact zeros. The command is perpendicular to every offset.
    far = np.array([[4.0, 0.0, 0.0], [0.0, 4.2, 0.0], [-4.4, 0.0, 0.0]])
    pair = _pair(goals=far, beta=935.0, deadband=0.0)
    tick = _lockstep(pair, [np.array([0.0, 0.0, 1e-9])], s=np.zeros(3))
    regret = 0.1 * (2 * np.array([4.0, 4.2, 4.4]) - 0.1)
    exact = np.exp(-935.0 * (regret - regret.min()))
    np.testing.assert_allclose(tick.belief, exact / exact.sum(), rtol=1e-9)
    assert tick.belief[2] > 0.0


def test_goals_in_a_line_clamp_the_criticality_at_zero():
    # Goals on one ray from the state, all beyond reach: each regret R (2 r - R) is linear in r,
    # so the Jensen gap is 0 up to rounding, often -1e-17.
    rng = np.random.default_rng(4)
    clamped = 0
    for _ in range(200):
        direction = rng.normal(size=3)
        direction /= np.linalg.norm(direction)
        goals = S + np.outer(rng.uniform(0.2, 0.9, size=3), direction)  # all beyond reach
        for autonomy in _pair(goals=goals):
            tick = autonomy.step(0.0, S, rng.normal(size=3) * 0.05)
            assert tick.criticality >= 0.0
            clamped += tick.criticality == 0.0
    assert clamped > 0


@pytest.mark.parametrize("beta", [1e3, 1e6])
def test_a_huge_rationality_keeps_a_distribution(beta):
    tick = _lockstep(_pair(beta=beta), [np.array([0.0, 0.0, 0.1])] * 50)
    assert tick.belief.sum() == pytest.approx(1.0) and np.isfinite(tick.belief).all()


def test_a_goal_that_underflowed_recovers_alike():
    pair = _pair(beta=100.0, deadband=0.0, sigma=np.inf)
    down, up = np.array([0.0, 0.0, -0.1]), np.array([0.0, 0.0, 0.1])
    tick = _lockstep(pair, [down] * 300)
    assert tick.belief[0] == 0.0 and pair[1].belief[0] == 0.0
    tick = _lockstep(pair, [up] * 600)
    assert tick.belief[0] > 0.99


def test_a_goal_at_the_state_and_a_single_goal():
    at_goal = GOALS.copy()
    at_goal[2] = S
    _lockstep(_pair(goals=at_goal), [np.array([0.01, 0.02, -0.03])] * 200)
    tick = _lockstep(_pair(goals=GOALS[:1]), [np.array([0.05, 0.0, 0.0])] * 50)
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
    tick = _lockstep(pair, [np.array([0.05, 0.0, 0.05])] * 2000)
    assert tick.belief.max() > 0.5  # it learned again, after the reset, from the moved goals


@pytest.mark.parametrize(("argument", "bad"), [("s", np.nan), ("a_h", np.inf), ("t", np.nan)])
def test_a_non_finite_input_raises_a_clear_error_and_changes_nothing(argument, bad):
    for autonomy in _pair()[1:]:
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


def test_a_wrong_shape_is_refused():
    for autonomy in _pair()[1:]:
        with pytest.raises(ShapeError, match=r"^a_h: expected shape \(D,\) = \(3,\), got \(2,\)"):
            autonomy.step(0.0, S, np.zeros(2))


def test_without_a_writable_cache_folder_the_kernel_compiles_uncached(monkeypatch):
    # numba refuses cache=True where neither the install nor the home folder is writable.
    import numba

    import labkit.autonomy.kernel as compiled

    real = numba.njit

    def picky(**options):
        if options.get("cache"):
            raise RuntimeError("cannot cache function 'f': no locator available for file 'x'")
        return real(**options)

    monkeypatch.setattr(numba, "njit", picky)  # the kernel imports it on first use

    def double(x):
        return 2.0 * x

    kernel = compiled.compiled(double)
    assert kernel(1.5) == 3.0  # compiled all the same
    assert type(kernel.dispatcher._cache).__name__ == "NullCache"  # numba keeps no cache for it
