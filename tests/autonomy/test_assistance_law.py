"""The two assistance laws: where a robot left alone comes to rest under a split belief.

Eq. 2 (``mean_goal``) clips the belief's mean offset, so with the belief split the robot left
alone comes to rest at the mean goal. The original study's code (``per_goal``) averaged each
goal's own action clipped at ``v_max``; far goals then pull with at most ``b(g) v_max`` each,
so the robot comes to rest within ``Δ v_max (1 − b*) / b*`` of the goal holding ``b*``.
Both are run here as a robot would run them (the state integrated under ``a_r`` alone, as in
a trial with the hands off) through :class:`~labkit.autonomy.SharedAutonomy`.
"""

from __future__ import annotations

import numpy as np
import pytest

from labkit.autonomy import ParameterError, SharedAutonomy, assistive_action

# Mullen et al.'s shelf: four places, the true one (back bottom) last; the protocol's speeds.
SHELF = np.array(
    [[0.45, -0.485, 0.65], [0.45, -0.485, 0.222], [0.45, -0.65, 0.65], [0.45, -0.65, 0.222]]
)
START = np.array([0.307, 0.001, 0.478])
HORIZON, MAX_SPEED = 1.0, 0.05
BELIEF = np.array([0.05, 0.05, 0.1, 0.8])  # most of it on the true goal


def _rest_distance(assistance: str, seconds: float = 120.0, rate_hz: float = 100.0) -> float:
    """Distance (m) from the true goal after ``seconds`` of the robot's own assistance."""
    sa = SharedAutonomy(
        SHELF,
        alpha=1.0,
        beta=0.0,
        horizon=HORIZON,
        max_speed=MAX_SPEED,
        deadband=0.0,
        sigma=np.inf,
        prompts=np.zeros((1, 2, 3)),
        refractory_s=1.0,
        prior=BELIEF,
        assistance=assistance,
    )
    s, dt = START.copy(), 1.0 / rate_hz
    for k in range(int(seconds * rate_hz)):
        s = s + sa.step(k * dt, s, np.zeros(3)).a * dt
    return float(np.linalg.norm(s - SHELF[3]))


def test_per_goal_assistance_comes_to_rest_within_its_bound_of_the_likeliest_goal() -> None:
    bound = HORIZON * MAX_SPEED * (1 - BELIEF[3]) / BELIEF[3]  # 1.25 cm
    assert _rest_distance("per_goal") <= bound


def test_eq2s_assistance_comes_to_rest_at_the_mean_goal() -> None:
    mean_goal = BELIEF @ SHELF
    expected = float(np.linalg.norm(mean_goal - SHELF[3]))  # 10.4 cm short
    assert _rest_distance("mean_goal") == pytest.approx(expected, abs=1e-3)
    assert expected > 0.03  # outside the original's 3 cm tolerance: the trial never ends


def test_the_laws_agree_when_the_belief_is_certain() -> None:
    certain = np.array([0.0, 0.0, 0.0, 1.0])
    for s in (START, SHELF[3] + [0.0, 0.0, 0.02]):
        a = assistive_action(
            certain, s, SHELF, horizon=HORIZON, max_speed=MAX_SPEED, assistance="per_goal"
        )
        b = assistive_action(certain, s, SHELF, horizon=HORIZON, max_speed=MAX_SPEED)
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-15)


def test_per_goal_assistance_is_each_goals_clipped_action_averaged() -> None:
    a = assistive_action(
        BELIEF, START, SHELF, horizon=HORIZON, max_speed=MAX_SPEED, assistance="per_goal"
    )
    offsets = SHELF - START
    clipped = offsets * np.minimum(1.0, MAX_SPEED / np.linalg.norm(offsets, axis=1))[:, None]
    np.testing.assert_allclose(a, BELIEF @ clipped, rtol=1e-12, atol=1e-15)


def test_an_unknown_law_is_refused_with_the_known_ones() -> None:
    with pytest.raises(ParameterError, match=r"assistance: expected 'mean_goal' or 'per_goal'"):
        assistive_action(BELIEF, START, SHELF, horizon=1.0, max_speed=0.05, assistance="sum")
