"""SharedAutonomy over a trial: order of work, deadband, refractory period, reset, moving goals.

The tick is :mod:`labkit.autonomy.kernel`'s, the one every trial and design run uses.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from labkit.autonomy import (
    NonFiniteError,
    ParameterError,
    ShapeError,
    SharedAutonomy,
    Tick,
    assistive_action,
    blend,
    criticality,
    information_gain,
    select_prompt,
    update_belief,
)
from labkit.errors import AutonomyError

# The paper's running example: the robot carries a cup toward two shelves, one above the other.
SHELVES = np.array([[0.6, 0.0, 0.5], [0.6, 0.0, 0.2]])  # top, bottom (metres)
UP_DOWN = [[0, 0, 0.1], [0, 0, -0.1]]
LEFT_RIGHT = [[0, 0.1, 0], [0, -0.1, 0]]
FORWARD_BACK = [[0.1, 0, 0], [-0.1, 0, 0]]
PROMPTS = np.array([LEFT_RIGHT, FORWARD_BACK, UP_DOWN])
PARAMS = dict(
    alpha=0.4,
    beta=0.1,
    horizon=1.0,
    max_speed=0.1,
    deadband=0.01,
    sigma=0.01,
    prompts=PROMPTS,
    refractory_s=2.0,
)


def make(goals=SHELVES, **overrides):
    return SharedAutonomy(goals, **{**PARAMS, **overrides})


def test_running_example_far_is_not_critical_near_asks_up_or_down():
    autonomy = make()
    start, front = np.array([0.0, 0.0, 0.35]), np.array([0.55, 0.0, 0.35])
    # carried toward the shelves with no input: critical only once close to them
    crit, prompts = [], []
    for i in range(56):
        s = start + (front - start) * i / 55
        tick = autonomy.step(i * 0.1, s, np.zeros(3))
        crit.append(tick.criticality)
        prompts.append(tick.prompt)
    assert not any(c > PARAMS["sigma"] for c in crit[:20])  # the first ~0.2 m
    assert crit[-1] > PARAMS["sigma"] and crit == sorted(crit)  # rises as the shelves near
    chosen = [p for p in prompts if p is not None]
    assert chosen == [2]  # up/down, once (the refractory period is longer than the rest)
    gain = information_gain([0.5, 0.5], front, SHELVES, PROMPTS, beta=0.1, horizon=1.0)
    assert gain[2] > 0 and gain[0] == 0  # left/right tells nothing about the shelf
    # the human answers "down": the belief moves to the bottom shelf and C falls back
    for i in range(3000):
        tick = autonomy.step(6.0 + i * 1e-3, front, np.array([0.0, 0.0, -0.1]))
    assert tick.belief[1] > 0.99 and not tick.critical


def test_one_tick_is_update_then_assistance_then_criticality_then_prompt():
    autonomy = make(sigma=-np.inf, refractory_s=0.0)
    rng = np.random.default_rng(3)
    kw = dict(horizon=1.0, max_speed=0.1)
    for i in range(50):
        before = autonomy.belief.copy()
        s = rng.uniform(0.0, 0.6, size=3)
        a_h = rng.normal(size=3) * 0.03
        tick = autonomy.step(i * 1e-3, s, a_h)
        if np.linalg.norm(a_h) > PARAMS["deadband"]:
            expected = update_belief(before, s, a_h, SHELVES, beta=0.1, **kw)
        else:
            expected = before
        np.testing.assert_allclose(tick.belief, expected, rtol=1e-12, atol=1e-15)
        np.testing.assert_array_equal(autonomy.belief, tick.belief)
        # a_r, a, C and the prompt all from the updated belief
        np.testing.assert_allclose(tick.a_r, assistive_action(tick.belief, s, SHELVES, **kw))
        np.testing.assert_allclose(tick.a, blend(a_h, tick.a_r, alpha=0.4))
        assert tick.criticality == pytest.approx(criticality(tick.belief, s, SHELVES, **kw))
        np.testing.assert_allclose(
            tick.information_gain,
            information_gain(tick.belief, s, SHELVES, PROMPTS, beta=0.1, horizon=1.0),
            atol=1e-14,
        )
        assert tick.prompt == select_prompt(tick.belief, s, SHELVES, PROMPTS, beta=0.1, horizon=1.0)


def test_the_deadband_gates_the_update_only():
    autonomy = make(deadband=0.05)
    s = np.array([0.55, 0.0, 0.35])
    inside = autonomy.step(0.0, s, np.array([0.0, 0.0, -0.05]))  # |a_h| = deadband: no update
    assert not inside.updated
    np.testing.assert_array_equal(inside.belief, [0.5, 0.5])
    np.testing.assert_allclose(inside.a, 0.6 * np.array([0, 0, -0.05]) + 0.4 * inside.a_r)
    outside = autonomy.step(0.001, s, np.array([0.0, 0.0, -0.0501]))
    assert outside.updated and outside.belief[1] > 0.5


def test_no_prompt_on_a_non_critical_tick():
    autonomy = make(sigma=np.inf, refractory_s=0.0)
    tick = autonomy.step(0.0, np.array([0.55, 0.0, 0.35]), np.zeros(3))
    assert tick.criticality > 0 and not tick.critical
    assert tick.prompt is None and tick.information_gain is None
    assert autonomy.last_prompt_t is None


def test_the_refractory_period_spaces_prompts():
    autonomy = make(sigma=-np.inf, refractory_s=0.5)
    s = np.array([0.55, 0.0, 0.35])
    times = np.round(np.arange(0.0, 1.6, 0.1), 10)
    prompted = [autonomy.step(t, s, np.zeros(3)).prompt is not None for t in times]
    # t - t_last >= refractory_s, inclusive: prompts at 0.0, 0.5, 1.0, 1.5
    assert [t for t, p in zip(times, prompted, strict=True) if p] == [0.0, 0.5, 1.0, 1.5]
    assert autonomy.last_prompt_t == 1.5


def test_reset_restores_the_prior_and_keeps_the_refractory_timer():
    prior = [0.7, 0.3]
    autonomy = make(sigma=-np.inf, refractory_s=1.0, prior=prior)
    s = np.array([0.55, 0.0, 0.35])
    for i in range(200):
        first = autonomy.step(i * 1e-3, s, np.array([0.0, 0.0, -0.1]))
    assert first.belief[1] > 0.5
    autonomy.reset()
    np.testing.assert_allclose(autonomy.belief, prior)
    assert autonomy.step(0.5, s, np.zeros(3)).prompt is None  # still refractory
    autonomy.reset([0.5, 0.5])
    np.testing.assert_allclose(autonomy.belief, [0.5, 0.5])
    autonomy.reset()
    np.testing.assert_allclose(autonomy.belief, prior)
    assert autonomy.step(1.0, s, np.zeros(3)).prompt is not None
    with pytest.raises(AutonomyError, match=r"^prior: "):
        autonomy.reset([0.2, 0.2])


def test_set_goals_moves_the_targets():
    autonomy = make(sigma=-np.inf, refractory_s=0.0)
    s = np.array([0.55, 0.0, 0.35])
    moved = SHELVES + np.array([0.0, 0.3, 0.0])
    autonomy.set_goals(moved)
    np.testing.assert_array_equal(autonomy.goals, moved)
    tick = autonomy.step(0.0, s, np.array([0.0, 0.1, 0.0]))
    kw = dict(horizon=1.0, max_speed=0.1)
    np.testing.assert_allclose(
        tick.belief, update_belief([0.5, 0.5], s, [0, 0.1, 0], moved, beta=0.1, **kw)
    )
    np.testing.assert_allclose(tick.a_r, assistive_action(tick.belief, s, moved, **kw))
    with pytest.raises(ShapeError, match=r"^targets: expected shape \(G, D\) = \(2, 3\)"):
        autonomy.set_goals(SHELVES[:1])
    with pytest.raises(NonFiniteError, match=r"^targets: "):
        autonomy.set_goals([[0.0, 0.0, np.nan], [0.0, 0.0, 0.0]])


def test_steps_are_deterministic():
    rng = np.random.default_rng(11)
    inputs = [(i * 1e-3, rng.uniform(0, 0.6, 3), rng.normal(size=3) * 0.05) for i in range(300)]
    runs = []
    for _ in range(2):
        autonomy = make(sigma=0.005, refractory_s=0.05)
        runs.append([autonomy.step(t, s, a) for t, s, a in inputs])
    for one, two in zip(*runs, strict=True):
        assert one.prompt == two.prompt and one.criticality == two.criticality
        np.testing.assert_array_equal(one.belief, two.belief)
        np.testing.assert_array_equal(one.a, two.a)
    assert any(tick.prompt is not None for tick in runs[0])


def test_a_tick_is_immutable_and_its_belief_read_only():
    autonomy = make()
    tick = autonomy.step(0.0, np.array([0.55, 0.0, 0.35]), np.array([0.0, 0.0, -0.1]))
    assert isinstance(tick, Tick)
    with pytest.raises(dataclasses.FrozenInstanceError):
        tick.prompt = 1  # type: ignore[misc]
    with pytest.raises(ValueError, match="read-only"):
        tick.belief[0] = 1.0
    with pytest.raises(ValueError, match="read-only"):
        autonomy.belief[0] = 1.0


# step checks its results, not its inputs, for speed: numpy may warn about an inf on the way.
@pytest.mark.filterwarnings("ignore:invalid value encountered:RuntimeWarning")
def test_step_refuses_bad_input_and_keeps_its_state():
    autonomy = make()
    s = np.array([0.55, 0.0, 0.35])
    autonomy.step(0.0, s, np.array([0.0, 0.0, -0.1]))
    before = autonomy.belief.copy()
    with pytest.raises(ShapeError, match=r"^s: expected shape \(D,\) = \(3,\), got \(2,\)"):
        autonomy.step(0.1, s[:2], np.zeros(3))
    with pytest.raises(ShapeError, match=r"^a_h: "):
        autonomy.step(0.1, s, np.zeros(4))
    for bad_s, bad_a, name in [
        ([np.nan, 0, 0], [0, 0, -0.1], "s"),
        ([np.inf, 0, 0], [0, 0, -0.1], "s"),
        (s, [0, np.nan, 0], "a_h"),
        (s, [0, 0, np.inf], "a_h"),
    ]:
        with pytest.raises(NonFiniteError, match=rf"^{name}: "):
            autonomy.step(0.1, np.array(bad_s, dtype=float), np.array(bad_a, dtype=float))
        np.testing.assert_array_equal(autonomy.belief, before)
    with pytest.raises(NonFiniteError, match=r"^t: "):
        autonomy.step(np.nan, s, np.zeros(3))


@pytest.mark.parametrize(
    ("override", "argument"),
    [
        (dict(alpha=1.2), "alpha"),
        (dict(beta=-0.1), "beta"),
        (dict(horizon=0.0), "horizon"),
        (dict(max_speed=np.inf), "max_speed"),
        (dict(deadband=-1.0), "deadband"),
        (dict(sigma=np.nan), "sigma"),
        (dict(refractory_s=-1.0), "refractory_s"),
    ],
)
def test_construction_refuses_bad_parameters(override, argument):
    with pytest.raises(ParameterError, match=rf"^{argument}: "):
        make(**override)


def test_construction_refuses_bad_arrays():
    with pytest.raises(ShapeError, match=r"^prompts: "):
        make(prompts=PROMPTS[:, :, :2])
    with pytest.raises(ShapeError, match=r"^prompts: "):
        make(prompts=np.zeros((0, 2, 3)))
    with pytest.raises(ShapeError, match=r"^prior: "):
        make(prior=[1.0])
    with pytest.raises(ShapeError, match=r"^goals: "):
        make(goals=np.zeros(3))


def test_ties_between_prompts_go_to_the_lowest_index():
    s = np.array([0.55, 0.0, 0.35])
    # the same prompt twice, and up/down given both ways round: exact and mirrored ties
    prompts = np.array([LEFT_RIGHT, UP_DOWN, UP_DOWN, UP_DOWN[::-1]])
    gain = information_gain([0.5, 0.5], s, SHELVES, prompts, beta=0.1, horizon=1.0)
    assert gain[1] == gain[2] and gain[1] == pytest.approx(gain[3], abs=1e-15)
    assert select_prompt([0.5, 0.5], s, SHELVES, prompts, beta=0.1, horizon=1.0) == 1
    mirrored = prompts[[0, 3, 1, 2]]
    assert select_prompt([0.5, 0.5], s, SHELVES, mirrored, beta=0.1, horizon=1.0) == 1
    autonomy = make(prompts=prompts, sigma=-np.inf)
    assert autonomy.step(0.0, s, np.zeros(3)).prompt == 1


def test_prompt_beta_sets_the_prompts_response_model_apart_from_the_update():
    # beta 0 learns nothing from input; the prompts still choose by eq. 8 with prompt_beta,
    # exactly as an autonomy whose beta is prompt_beta would.
    front, down = np.array([0.55, 0.0, 0.35]), np.array([0.0, 0.0, -0.1])
    deaf = make(beta=0.0, prompt_beta=0.1, sigma=-np.inf, refractory_s=0.0)
    learning = make(sigma=-np.inf, refractory_s=0.0)  # beta 0.1 for both
    tick, reference = deaf.step(0.0, front, down), learning.step(0.0, front, down)
    assert tick.updated and reference.updated
    np.testing.assert_array_equal(tick.belief, [0.5, 0.5])
    assert reference.belief[1] > 0.5
    expected = information_gain([0.5, 0.5], front, SHELVES, PROMPTS, beta=0.1, horizon=1.0)
    np.testing.assert_allclose(tick.information_gain, expected, atol=1e-14)
    assert tick.prompt == 2 == deaf.alert_prompt(front, np.inf)
    # without it, beta 0 would tell the prompts nothing: every gain 0
    silent = make(beta=0.0, sigma=-np.inf, refractory_s=0.0).step(0.0, front, down)
    np.testing.assert_array_equal(silent.information_gain, np.zeros(3))
    with pytest.raises(ParameterError, match=r"^prompt_beta: "):
        make(prompt_beta=-1.0)


def test_the_no_action_normaliser_measures_the_input_against_standing_still():
    # b'(g) ∝ b(g) exp(beta [Q_g(s, a_h) - Q_g(s, 0)]) = b(g) exp(2 beta Delta (g - s) . a_h)
    # after normalisation: eqs. 3-4 without the regret of standing still, the original code's.
    # Nearer the top shelf than the bottom one, so the two goals' regrets differ.
    front, down = np.array([0.55, 0.0, 0.45]), np.array([0.0, 0.0, -0.05])
    kw = dict(beta=10.0, horizon=1.0, max_speed=0.1)
    logits = np.log([0.3, 0.7]) + 2.0 * 10.0 * 1.0 * ((SHELVES - front) @ down)
    expected = np.exp(logits - logits.max()) / np.exp(logits - logits.max()).sum()
    ours = update_belief([0.3, 0.7], front, down, SHELVES, normaliser="no_action", **kw)
    np.testing.assert_allclose(ours, expected, rtol=1e-12)
    eqs = update_belief([0.3, 0.7], front, down, SHELVES, **kw)
    assert not np.allclose(eqs, ours)  # the regret term moves it
    tick = make(beta=10.0, prior=[0.3, 0.7], belief_normaliser="no_action").step(0.0, front, down)
    np.testing.assert_array_equal(tick.belief, ours)
    # a command far outside the speed ball neither overflows nor empties the belief
    huge = update_belief([0.3, 0.7], front, 1e6 * down, SHELVES, normaliser="no_action", **kw)
    assert np.isfinite(huge).all() and huge[1] == 1.0
    with pytest.raises(ParameterError, match=r"^belief_normaliser: "):
        make(belief_normaliser="none")
