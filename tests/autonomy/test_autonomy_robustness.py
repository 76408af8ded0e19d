"""Extreme but legal inputs give finite results; illegal ones raise errors saying what is wrong."""

from __future__ import annotations

import numpy as np
import pytest

from labkit.autonomy import (
    BeliefError,
    NonFiniteError,
    ParameterError,
    ShapeError,
    SharedAutonomy,
    assistive_action,
    blend,
    criticality,
    information_gain,
    optimal_actions,
    q_values,
    select_prompt,
    update_belief,
)
from labkit.errors import AutonomyError, LabkitError

GOALS = np.array([[0.6, 0.0, 0.5], [0.6, 0.0, 0.2], [0.0, 0.5, 0.35]])
S = np.array([0.55, 0.0, 0.35])
PROMPTS = np.array([[[0, 0, 0.1], [0, 0, -0.1]], [[0, 0.1, 0], [0, -0.1, 0]]])
KW = dict(horizon=1.0, max_speed=0.1)


def all_outputs(b, s, a_h, goals, prompts, beta):
    """Every function's output on one input, for the finiteness checks."""
    return [
        q_values(s, a_h, goals, horizon=1.0),
        optimal_actions(s, goals, **KW),
        assistive_action(b, s, goals, **KW),
        update_belief(b, s, a_h, goals, beta=beta, **KW),
        np.array(criticality(b, s, goals, **KW)),
        information_gain(b, s, goals, prompts, beta=beta, horizon=1.0),
    ]


@pytest.mark.parametrize("beta", [1e6, 1e7])
@pytest.mark.parametrize("a_h", [[0.0, 0.0, -0.1], [0.0, 0.0, 0.1], [3.0, -2.0, 5.0]])
def test_huge_beta_times_delta_q_keeps_a_distribution(beta, a_h):
    # |beta dQ| reaches 1e6 and more, in both signs ([3, -2, 5] lies far outside the ball,
    # where Q(a_h) - Q(a_g) can be positive).
    post = update_belief([0.2, 0.3, 0.5], S, a_h, GOALS, beta=beta, **KW)
    assert np.isfinite(post).all() and post.sum() == pytest.approx(1.0) and post.max() > 0
    for out in all_outputs(post, S, np.array(a_h), GOALS, PROMPTS, beta):
        assert np.isfinite(out).all()
    gain = information_gain(post, S, GOALS, PROMPTS, beta=beta, horizon=1.0)
    assert ((gain >= 0) & (gain <= 1)).all()


def test_huge_beta_picks_the_goal_the_command_points_at():
    post = update_belief([1 / 3] * 3, S, [0.0, 0.0, -0.1], GOALS, beta=1e6, **KW)
    np.testing.assert_allclose(post, [0.0, 1.0, 0.0], atol=1e-12)


def test_a_goal_at_the_state():
    goals = np.vstack([GOALS, S])
    b = np.full(4, 0.25)
    np.testing.assert_array_equal(optimal_actions(S, goals, **KW)[3], 0.0)
    for a_h in (np.zeros(3), np.array([0.0, 0.0, 0.1])):
        for out in all_outputs(b, S, a_h, goals, PROMPTS, 0.1):
            assert np.isfinite(out).all()
    # all goals at the state: no preferred direction, no motion, nothing critical
    same = np.tile(S, (3, 1))
    np.testing.assert_array_equal(assistive_action([1 / 3] * 3, S, same, **KW), 0.0)
    assert criticality([1 / 3] * 3, S, same, **KW) == 0.0


def test_a_zero_command_still_updates_toward_nearer_goals():
    # the Laplace approximation penalises standing still more for distant goals
    post = update_belief([0.5, 0.5, 0.0], S, np.zeros(3), GOALS, beta=10.0, **KW)
    assert np.isfinite(post).all() and post[2] == 0.0
    np.testing.assert_allclose(post[:2], [0.5, 0.5])  # both shelves are equally far


def test_a_single_goal():
    goal = GOALS[:1]
    assert update_belief([1.0], S, [0.0, 0.1, 0.0], goal, beta=1e6, **KW).tolist() == [1.0]
    assert criticality([1.0], S, goal, **KW) == 0.0
    np.testing.assert_array_equal(
        information_gain([1.0], S, goal, PROMPTS, beta=1.0, horizon=1.0), 0
    )
    assert select_prompt([1.0], S, goal, PROMPTS, beta=1.0, horizon=1.0) == 0
    autonomy = SharedAutonomy(
        goal,
        alpha=0.4,
        beta=0.1,
        deadband=0.0,
        sigma=-np.inf,
        prompts=PROMPTS,
        refractory_s=0.0,
        **KW,
    )
    tick = autonomy.step(0.0, S, np.array([0.0, 0.1, 0.0]))
    assert tick.belief.tolist() == [1.0] and tick.prompt == 0


def test_a_belief_with_zeros_never_becomes_all_zero():
    # the only goal left is the one the command points away from, with a huge beta
    post = update_belief([0.0, 1.0, 0.0], S, [0.0, 0.0, 0.1], GOALS, beta=1e6, **KW)
    assert post.tolist() == [0.0, 1.0, 0.0]


def test_a_goal_that_underflowed_can_recover_in_shared_autonomy():
    # the stored log-belief stays finite where the belief rounds to 0
    autonomy = SharedAutonomy(
        GOALS[:2],
        alpha=0.4,
        beta=100.0,
        deadband=0.0,
        sigma=np.inf,
        prompts=PROMPTS,
        refractory_s=0.0,
        **KW,
    )
    for i in range(300):
        tick = autonomy.step(i * 1e-3, S, np.array([0.0, 0.0, -0.1]))
    assert tick.belief[0] == 0.0
    for i in range(300, 900):
        tick = autonomy.step(i * 1e-3, S, np.array([0.0, 0.0, 0.1]))
    assert tick.belief[0] > 0.99


# --- errors ------------------------------------------------------------------------------

B = [1 / 3] * 3
A = [0.0, 0.0, 0.1]
CALLS = {
    "q_values": lambda s=S, a=A, goals=GOALS: q_values(s, a, goals, horizon=1.0),
    "optimal_actions": lambda s=S, goals=GOALS: optimal_actions(s, goals, **KW),
    "assistive_action": lambda b=B, s=S, goals=GOALS: assistive_action(b, s, goals, **KW),
    "update_belief": lambda b=B, s=S, a=A, goals=GOALS: update_belief(
        b, s, a, goals, beta=0.1, **KW
    ),
    "criticality": lambda b=B, s=S, goals=GOALS: criticality(b, s, goals, **KW),
    "information_gain": lambda b=B, s=S, goals=GOALS, prompts=PROMPTS: information_gain(
        b, s, goals, prompts, beta=0.1, horizon=1.0
    ),
    "select_prompt": lambda b=B, s=S, goals=GOALS, prompts=PROMPTS: select_prompt(
        b, s, goals, prompts, beta=0.1, horizon=1.0
    ),
}
BAD_SHAPES = [
    ("s", "s", np.zeros(2), (2,)),
    ("s", "s", np.zeros((1, 3)), (1, 3)),
    ("goals", "goals", np.zeros(3), (3,)),
    ("goals", "goals", np.zeros((0, 3)), (0, 3)),
    ("b", "belief", [0.5, 0.5], (2,)),
    ("a", "a_h", [0.0, 0.1], (2,)),
    ("prompts", "prompts", np.zeros((2, 3, 3)), (2, 3, 3)),
    ("prompts", "prompts", np.zeros((0, 2, 3)), (0, 2, 3)),
]


@pytest.mark.parametrize(
    ("name", "param", "argument", "value", "shape"),
    [
        (name, *bad)
        for name, call in sorted(CALLS.items())
        for bad in BAD_SHAPES
        if bad[0] in call.__code__.co_varnames
    ],
)
def test_a_wrong_shape_names_the_argument_and_both_shapes(name, param, argument, value, shape):
    call = CALLS[name]
    if name == "q_values" and param == "a":
        argument = "actions"
        if np.ndim(value) == 1:
            value = [0.0, 0.1]
    with pytest.raises(ShapeError) as info:
        call(**{param: value})
    assert isinstance(info.value, AutonomyError) and isinstance(info.value, LabkitError)
    message = str(info.value)
    assert message.startswith(f"{argument}:"), message
    assert "expected shape (" in message and f"got {shape}" in message
    assert info.value.argument == argument and info.value.actual == shape


@pytest.mark.parametrize("name", ["optimal_actions", "criticality", "information_gain"])
def test_the_goals_fix_the_dimension_of_the_state(name):
    with pytest.raises(ShapeError, match=r"^s: expected shape \(D,\) = \(2,\), got \(3,\)"):
        CALLS[name](goals=np.zeros((4, 2)))


@pytest.mark.parametrize("name", sorted(CALLS))
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_a_non_finite_input_names_the_argument(name, bad):
    s = S.copy()
    s[1] = bad
    with pytest.raises(NonFiniteError, match=r"^s: expected finite numbers"):
        CALLS[name](s=s)
    goals = GOALS.copy()
    goals[2, 0] = bad
    with pytest.raises(NonFiniteError, match=r"^goals: "):
        CALLS[name](goals=goals)


@pytest.mark.parametrize(
    ("belief", "problem"),
    [([0.5, 0.6, 0.0], "sums to"), ([1.5, -0.5, 0.0], "negative"), ([0.0, 0.0, 0.0], "sums to")],
)
def test_a_belief_that_is_no_distribution_is_refused(belief, problem):
    with pytest.raises(BeliefError, match=problem):
        criticality(belief, S, GOALS, **KW)


@pytest.mark.parametrize(
    ("kwargs", "argument"),
    [
        (dict(horizon=0.0, max_speed=0.1), "horizon"),
        (dict(horizon=1.0, max_speed=-0.1), "max_speed"),
        (dict(horizon=np.inf, max_speed=0.1), "horizon"),
        (dict(horizon=1.0, max_speed="fast"), "max_speed"),
    ],
)
def test_out_of_range_parameters_are_refused(kwargs, argument):
    with pytest.raises(ParameterError, match=rf"^{argument}: expected a "):
        assistive_action(B, S, GOALS, **kwargs)


def test_negative_beta_and_alpha_out_of_range_are_refused():
    with pytest.raises(ParameterError, match=r"^beta: "):
        update_belief(B, S, A, GOALS, beta=-1.0, **KW)
    with pytest.raises(ParameterError, match=r"^alpha: expected a number in"):
        blend(A, A, alpha=1.5)
