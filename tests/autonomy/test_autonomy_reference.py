"""labkit.autonomy against a plain-Python transcription of the equations (loops, math module).

The reference below is written from the table in ARCHITECTURE.md, not from the library: no
numpy, no closed forms beyond the table's own (eq. 2's clip), so that an algebraic shortcut in
the library that changed a result would show up here.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from labkit.autonomy import (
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

# --- the reference: lists of floats, straight from the equations ---------------------------


def ref_clip(v, m):
    norm = math.sqrt(sum(x * x for x in v))
    return list(v) if norm <= m else [x * m / norm for x in v]


def ref_q(s, a, g, horizon):
    """Q_g(s, a) = -|T(s, a) - g|^2 with T(s, a) = s + horizon * a."""
    return -sum((si + horizon * ai - gi) ** 2 for si, ai, gi in zip(s, a, g, strict=True))


def ref_a_g(s, g, horizon, max_speed):
    return ref_clip([(gi - si) / horizon for si, gi in zip(s, g, strict=True)], max_speed)


def ref_a_r(b, s, goals, horizon, max_speed):
    mean = [sum(b[j] * goals[j][i] for j in range(len(goals))) for i in range(len(s))]
    return ref_clip([(mi - si) / horizon for mi, si in zip(mean, s, strict=True)], max_speed)


def ref_update(b, s, a_h, goals, beta, horizon, max_speed):
    logs = []
    for bj, g in zip(b, goals, strict=True):
        if bj == 0.0:
            logs.append(-math.inf)
            continue
        a_g = ref_a_g(s, g, horizon, max_speed)
        logs.append(math.log(bj) + beta * (ref_q(s, a_h, g, horizon) - ref_q(s, a_g, g, horizon)))
    top = max(logs)
    weights = [math.exp(x - top) for x in logs]
    total = sum(weights)
    return [w / total for w in weights]


def ref_criticality(b, s, goals, horizon, max_speed):
    a_r = ref_a_r(b, s, goals, horizon, max_speed)
    value = sum(
        bj * (ref_q(s, ref_a_g(s, g, horizon, max_speed), g, horizon) - ref_q(s, a_r, g, horizon))
        for bj, g in zip(b, goals, strict=True)
    )
    return max(value, 0.0)


def ref_response(s, pair, g, beta, horizon):
    """P(a | u, s, g) for the two actions of a prompt (eq. 8)."""
    z = [beta * ref_q(s, a, g, horizon) for a in pair]
    top = max(z)
    e = [math.exp(x - top) for x in z]
    return [x / sum(e) for x in e]


def ref_information_gain(b, s, goals, prompts, beta, horizon):
    """Eq. 7 with the corrected denominator sum_g' b(g') P(a | u, s, g'), in bits."""
    gains = []
    for pair in prompts:
        p = [ref_response(s, pair, g, beta, horizon) for g in goals]  # p[g][i]
        marginal = [sum(b[j] * p[j][i] for j in range(len(goals))) for i in range(2)]
        gain = 0.0
        for i in range(2):
            for j in range(len(goals)):
                if b[j] * p[j][i] > 0.0:
                    gain += b[j] * p[j][i] * math.log2(p[j][i] / marginal[i])
        gains.append(gain)
    return gains


# --- random cases ------------------------------------------------------------------------


def random_case(rng, g=None, d=None):
    g = g or int(rng.integers(1, 9))
    d = d or int(rng.integers(1, 7))
    horizon = float(rng.uniform(0.05, 2.0))
    max_speed = float(rng.uniform(0.02, 0.5))
    goals = rng.uniform(-1.0, 1.0, size=(g, d))
    s = rng.uniform(-1.0, 1.0, size=d)
    if rng.random() < 0.2:  # sometimes a goal within reach
        goals[0] = s + rng.normal(size=d) * 0.3 * horizon * max_speed
    b = rng.dirichlet(np.ones(g))
    if g > 1 and rng.random() < 0.3:
        b[int(rng.integers(g))] = 0.0
        b /= b.sum()
    direction = rng.normal(size=d)
    a_h = direction / np.linalg.norm(direction) * max_speed * rng.uniform(0.0, 1.0)
    prompts = rng.normal(size=(int(rng.integers(1, 4)), 2, d)) * max_speed
    beta = float(rng.choice([0.0, 0.1, 1.0, 30.0]))
    return dict(goals=goals, s=s, b=b, a_h=a_h, prompts=prompts, beta=beta, h=horizon, v=max_speed)


CASES = [random_case(np.random.default_rng(seed)) for seed in range(150)]


@pytest.mark.parametrize("c", CASES[:40])
def test_q_values_and_optimal_actions_match_the_reference(c):
    goals, s, h, v = c["goals"], c["s"], c["h"], c["v"]
    actions = np.vstack([c["a_h"], c["prompts"].reshape(-1, s.size)])
    expected = [[ref_q(s, a, g, h) for g in goals] for a in actions]
    np.testing.assert_allclose(q_values(s, actions, goals, horizon=h), expected, atol=1e-12)
    np.testing.assert_allclose(q_values(s, actions[0], goals, horizon=h), expected[0], atol=1e-12)
    expected_a_g = [ref_a_g(s, g, h, v) for g in goals]
    np.testing.assert_allclose(
        optimal_actions(s, goals, horizon=h, max_speed=v), expected_a_g, atol=1e-12
    )


@pytest.mark.parametrize("c", CASES)
def test_every_function_matches_the_reference(c):
    goals, s, b, a_h, prompts = c["goals"], c["s"], c["b"], c["a_h"], c["prompts"]
    beta, h, v = c["beta"], c["h"], c["v"]
    np.testing.assert_allclose(
        assistive_action(b, s, goals, horizon=h, max_speed=v),
        ref_a_r(b, s, goals, h, v),
        atol=1e-12,
    )
    np.testing.assert_allclose(
        update_belief(b, s, a_h, goals, beta=beta, horizon=h, max_speed=v),
        ref_update(b, s, a_h, goals, beta, h, v),
        rtol=1e-9,
        atol=1e-12,
    )
    assert criticality(b, s, goals, horizon=h, max_speed=v) == pytest.approx(
        ref_criticality(b, s, goals, h, v), rel=1e-9, abs=1e-12
    )
    expected_gain = ref_information_gain(b, s, goals, prompts, beta, h)
    gain = information_gain(b, s, goals, prompts, beta=beta, horizon=h)
    np.testing.assert_allclose(gain, expected_gain, rtol=1e-6, atol=1e-12)
    best = select_prompt(b, s, goals, prompts, beta=beta, horizon=h)
    assert expected_gain[best] >= max(expected_gain) - 1e-12


def test_blend_matches_eq_1():
    a_h, a_r = [0.1, -0.2, 0.05], [0.0, 0.3, 0.1]
    expected = [(1 - 0.4) * x + 0.4 * y for x, y in zip(a_h, a_r, strict=True)]
    np.testing.assert_allclose(blend(a_h, a_r, alpha=0.4), expected, atol=1e-15)
    np.testing.assert_array_equal(blend(a_h, a_r, alpha=0.0), a_h)


def ref_tick(state, t, s, a_h, goals, p):
    """One tick in the order of ARCHITECTURE.md, on the reference functions."""
    if math.sqrt(sum(x * x for x in a_h)) > p["deadband"]:
        state["b"] = ref_update(state["b"], s, a_h, goals, p["beta"], p["horizon"], p["max_speed"])
    b = state["b"]
    a_r = ref_a_r(b, s, goals, p["horizon"], p["max_speed"])
    a = [(1 - p["alpha"]) * x + p["alpha"] * y for x, y in zip(a_h, a_r, strict=True)]
    crit = ref_criticality(b, s, goals, p["horizon"], p["max_speed"])
    prompt = None
    if crit > p["sigma"] and t - state["last"] >= p["refractory_s"]:
        gains = ref_information_gain(b, s, goals, p["prompts"], p["beta"], p["horizon"])
        prompt = gains.index(max(gains))
        state["last"] = t
    return b, a_r, a, crit, prompt


def test_shared_autonomy_runs_the_reference_tick_in_order():
    rng = np.random.default_rng(7)
    goals = rng.uniform(-0.5, 0.5, size=(5, 3))
    up_down = [[0, 0, 0.1], [0, 0, -0.1]]
    left_right = [[0, 0.1, 0], [0, -0.1, 0]]
    params = dict(
        alpha=0.4,
        beta=2.0,
        horizon=0.5,
        max_speed=0.1,
        deadband=0.02,
        sigma=0.002,
        prompts=np.array([up_down, left_right]),
        refractory_s=0.05,
    )
    autonomy = SharedAutonomy(goals, **params)
    state = {"b": [0.2] * 5, "last": -math.inf}
    s = np.zeros(3)
    prompts_seen = 0
    for i in range(300):
        t = i * 0.01
        a_h = rng.normal(size=3) * 0.04  # some inside the deadband, some outside
        a_h = a_h * min(1.0, 0.1 / np.linalg.norm(a_h))
        tick = autonomy.step(t, s, a_h)
        b, a_r, a, crit, prompt = ref_tick(state, t, s, a_h, goals, params)
        np.testing.assert_allclose(tick.belief, b, rtol=1e-8, atol=1e-12)
        np.testing.assert_allclose(tick.a_r, a_r, atol=1e-12)
        np.testing.assert_allclose(tick.a, a, atol=1e-12)
        assert tick.criticality == pytest.approx(crit, rel=1e-8, abs=1e-13)
        assert tick.prompt == prompt
        prompts_seen += prompt is not None
        s = s + tick.a * 0.01
    assert 0 < prompts_seen < 300  # the case exercises both branches
