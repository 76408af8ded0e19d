"""Properties of the shared-autonomy equations that must hold for every input (hypothesis)."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from labkit.autonomy import (
    assistive_action,
    criticality,
    information_gain,
    q_values,
    select_prompt,
    update_belief,
)

FAST = settings(max_examples=60, deadline=None)


@st.composite
def problems(draw, d=None):
    """A state, goals, a belief (possibly with zeros), a command in the ball and prompts."""
    g = draw(st.integers(1, 6))
    d = d or draw(st.integers(1, 4))
    coord = st.floats(-2.0, 2.0, allow_nan=False, allow_infinity=False)
    goals = np.array(
        draw(st.lists(st.lists(coord, min_size=d, max_size=d), min_size=g, max_size=g))
    )
    s = np.array(draw(st.lists(coord, min_size=d, max_size=d)))
    if draw(st.booleans()):
        goals[draw(st.integers(0, g - 1))] = s  # a goal at the state
    weights = np.array(draw(st.lists(st.floats(0.0, 1.0), min_size=g, max_size=g)))
    weights[draw(st.integers(0, g - 1))] += 0.01  # at least one positive
    belief = weights / weights.sum()
    horizon = draw(st.floats(0.05, 2.0))
    max_speed = draw(st.floats(0.01, 1.0))
    direction = np.array(draw(st.lists(st.floats(-1.0, 1.0), min_size=d, max_size=d)))
    norm = np.linalg.norm(direction)
    a_h = direction / norm * max_speed * draw(st.floats(0.0, 1.0)) if norm > 1e-9 else 0 * s
    n_prompts = draw(st.integers(1, 3))
    unit = st.floats(-1.0, 1.0)
    prompts = (
        np.array(
            draw(
                st.lists(
                    st.lists(st.lists(unit, min_size=d, max_size=d), min_size=2, max_size=2),
                    min_size=n_prompts,
                    max_size=n_prompts,
                )
            )
        )
        * max_speed
    )
    beta = draw(st.sampled_from([0.1, 1.0, 10.0, 1e3, 1e6]))
    return dict(
        goals=goals,
        s=s,
        b=belief,
        a_h=a_h,
        prompts=prompts,
        beta=beta,
        horizon=horizon,
        max_speed=max_speed,
    )


def point_mass(g, j):
    b = np.zeros(g)
    b[j] = 1.0
    return b


@FAST
@given(problems())
def test_the_belief_stays_a_distribution(p):
    post = update_belief(
        p["b"],
        p["s"],
        p["a_h"],
        p["goals"],
        beta=p["beta"],
        horizon=p["horizon"],
        max_speed=p["max_speed"],
    )
    assert np.isfinite(post).all()
    assert (post >= 0).all()
    assert abs(post.sum() - 1.0) < 1e-12
    assert post.max() > 0
    np.testing.assert_array_equal(post[p["b"] == 0], 0.0)  # a ruled-out goal stays out


@FAST
@given(problems())
def test_beta_zero_leaves_the_belief_unchanged(p):
    post = update_belief(
        p["b"],
        p["s"],
        p["a_h"],
        p["goals"],
        beta=0.0,
        horizon=p["horizon"],
        max_speed=p["max_speed"],
    )
    np.testing.assert_allclose(post, p["b"], rtol=1e-12, atol=1e-15)


@FAST
@given(problems())
def test_information_gain_is_at_most_one_bit_and_zero_for_a_point_mass(p):
    args = (p["s"], p["goals"], p["prompts"])
    gain = information_gain(p["b"], *args, beta=p["beta"], horizon=p["horizon"])
    assert gain.shape == (p["prompts"].shape[0],)
    assert ((gain >= 0) & (gain <= 1)).all()
    for j in range(p["goals"].shape[0]):
        sure = point_mass(p["goals"].shape[0], j)
        np.testing.assert_array_equal(
            information_gain(sure, *args, beta=p["beta"], horizon=p["horizon"]), 0.0
        )
        # every prompt ties at 0 bit: the lowest index wins
        assert select_prompt(sure, *args, beta=p["beta"], horizon=p["horizon"]) == 0


@FAST
@given(problems())
def test_criticality_is_non_negative_and_zero_for_a_point_mass(p):
    kw = dict(horizon=p["horizon"], max_speed=p["max_speed"])
    assert criticality(p["b"], p["s"], p["goals"], **kw) >= 0.0
    for j in range(p["goals"].shape[0]):
        sure = point_mass(p["goals"].shape[0], j)
        assert criticality(sure, p["s"], p["goals"], **kw) == 0.0


def ball_grid(d, radius, n):
    """Points of a regular grid of the cube [-radius, radius]^d that lie in the ball."""
    axis = np.linspace(-radius, radius, n)
    points = np.stack(np.meshgrid(*[axis] * d), axis=-1).reshape(-1, d)
    return points[np.einsum("ij,ij->i", points, points) <= radius * radius * (1 + 1e-12)]


@settings(max_examples=25, deadline=None)
@given(st.sampled_from([2, 3]).flatmap(lambda d: problems(d=d)))
def test_assistive_action_is_the_argmax_over_the_ball(p):
    d = p["s"].size
    v, horizon = p["max_speed"], p["horizon"]
    n = 201 if d == 2 else 41
    grid = ball_grid(d, v, n)
    a_r = assistive_action(p["b"], p["s"], p["goals"], horizon=horizon, max_speed=v)
    assert np.linalg.norm(a_r) <= v * (1 + 1e-12)
    value = p["b"] @ q_values(p["s"], a_r, p["goals"], horizon=horizon)
    values = q_values(p["s"], grid, p["goals"], horizon=horizon) @ p["b"]
    best = grid[np.argmax(values)]
    # a_r is at least as good as every grid point ...
    assert value >= values.max() - 1e-12 * (1 + abs(values.max()))
    # ... and the best grid point is near it: the objective is -horizon^2 |a - c|^2 + const, so
    # |best - a_r|^2 <= (|a_r - c| + delta)^2 - |a_r - c|^2 with delta the grid's covering radius.
    c = (p["b"] @ p["goals"] - p["s"]) / horizon
    spacing = 2 * v / (n - 1)
    delta = spacing * np.sqrt(d)
    far = np.linalg.norm(a_r - c)
    assert np.linalg.norm(best - a_r) <= np.sqrt(2 * far * delta + delta**2) + 1e-12


@settings(max_examples=30, deadline=None)
@given(
    near=st.floats(0.2, 1.0),
    further=st.floats(0.05, 1.0),
    fraction=st.floats(0.1, 0.95),
    beta=st.floats(0.01, 10.0),
)
def test_an_input_slower_than_max_speed_favours_the_nearer_goal_on_its_line(
    near, further, fraction, beta
):
    # ARCHITECTURE.md's calibration note: with the Laplace approximation a slow input is
    # penalised in proportion to each goal's distance; at full speed both goals explain it.
    direction = np.array([0.6, 0.0, 0.8])
    goals = np.array([near * direction, (near + further) * direction])
    kw = dict(beta=beta, horizon=1.0, max_speed=0.1)
    slow = update_belief([0.5, 0.5], np.zeros(3), fraction * 0.1 * direction, goals, **kw)
    assert slow[0] > 0.5
    full = update_belief([0.5, 0.5], np.zeros(3), 0.1 * direction, goals, **kw)
    np.testing.assert_allclose(full, [0.5, 0.5], atol=1e-12)
