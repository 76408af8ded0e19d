"""The original study's prompt rule as a protocol option: its criticality, its prompt choice,
each prompt's own threshold and each prompt once (``SharedAutonomy``'s ``criticality``,
``prompt_sigma`` and ``prompt_once``), against straight transcriptions of the original code
(``teleop_utils.py``: ``cost_to_go``, ``boltzmann``, ``info_gain``; ``teleop_task3.py``: C)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from labkit.autonomy import SharedAutonomy, assistive_action
from labkit.autonomy.prompts import distance_information_gain
from labkit.errors import AutonomyError

SHELVES = np.array([[0.6, 0.0, 0.5], [0.6, 0.0, 0.2], [0.6, 0.3, 0.35]])
UP_DOWN = [[0.0, 0.0, 0.05], [0.0, 0.0, -0.05]]
LEFT_RIGHT = [[0.0, 0.05, 0.0], [0.0, -0.05, 0.0]]
PROMPTS = np.array([UP_DOWN, LEFT_RIGHT])


def _original_cost(s: np.ndarray, belief: np.ndarray, goals: np.ndarray, cap: float) -> float:
    """teleop_task3.py: a* = clip(g - s, cap), a_r = sum b a*, C = sum b (|s + a_r - g| -
    |s + a* - g|)."""
    a_star = [
        (g - s) * (cap / np.linalg.norm(g - s) if np.linalg.norm(g - s) > cap else 1.0)
        for g in goals
    ]
    a_r = sum(b * a for b, a in zip(belief, a_star, strict=True))
    return float(
        sum(
            b * (np.linalg.norm(s + a_r - g) - np.linalg.norm(s + a - g))
            for b, a, g in zip(belief, a_star, goals, strict=True)
        )
    )


def _original_gain(
    beta: float, pair: list[list[float]], s: np.ndarray, goals: np.ndarray, belief: np.ndarray
) -> float:
    """teleop_utils.py's info_gain, as written (natural exp of minus the distance to go)."""

    def p(u: np.ndarray, g: np.ndarray) -> float:
        def f(a: np.ndarray) -> float:
            return math.exp(-beta * float(np.linalg.norm(s + a - g)))

        return f(u) / (f(np.asarray(pair[0])) + f(np.asarray(pair[1])))

    total = 0.0
    for u in map(np.asarray, pair):
        z = sum(b * p(u, g) for b, g in zip(belief, goals, strict=True))
        for b, g in zip(belief, goals, strict=True):
            total += b * p(u, g) * math.log2(p(u, g) / z)
    return total


def _autonomy(**kwargs: object) -> SharedAutonomy:
    options: dict[str, object] = dict(
        alpha=0.4,
        beta=2.5,
        horizon=1.0,
        max_speed=0.05,
        deadband=0.0005,
        sigma=0.011,
        prompts=PROMPTS,
        refractory_s=5.5,
        assistance="per_goal",
        criticality="distance",
    )
    options.update(kwargs)
    return SharedAutonomy(SHELVES, **options)  # type: ignore[arg-type]


@pytest.mark.parametrize("s", [[0.0, 0.0, 0.35], [0.45, 0.05, 0.36], [0.58, 0.01, 0.45]])
@pytest.mark.parametrize("belief", [[0.5, 0.5, 0.0], [0.2, 0.5, 0.3], [0.9, 0.05, 0.05]])
def test_the_distance_criticality_is_the_original_code_s_cost(
    s: list[float], belief: list[float]
) -> None:
    sa = _autonomy(prior=belief)
    tick = sa.step(0.0, np.array(s), np.zeros(3))
    expected = _original_cost(np.array(s), np.array(belief), SHELVES, 0.05)
    assert tick.criticality == pytest.approx(expected, abs=1e-12)
    # the quadratic criticality (the default) is another number, in m^2
    quadratic = _autonomy(prior=belief, criticality="quadratic").step(0.0, np.array(s), np.zeros(3))
    assert tick.a_r == pytest.approx(quadratic.a_r)
    if expected > 1e-6:
        assert abs(quadratic.criticality - expected) > 1e-4


@pytest.mark.parametrize("s", [[0.45, 0.05, 0.36], [0.58, 0.2, 0.3]])
def test_the_distance_prompt_gain_is_the_original_code_s_info_gain(s: list[float]) -> None:
    belief = np.array([0.45, 0.4, 0.15])
    bits = distance_information_gain(belief, np.array(s), SHELVES, PROMPTS, beta=2.5, horizon=1.0)
    expected = [
        _original_gain(2.5, pair, np.array(s), SHELVES, belief) for pair in (UP_DOWN, LEFT_RIGHT)
    ]
    assert bits == pytest.approx(expected, abs=1e-12)


def test_each_prompt_once_and_the_next_most_informative_is_not_given_instead() -> None:
    # In front of the shelves, split between top and bottom: up-down is the prompt. With
    # prompt_once it comes once however long the state stays critical; without, every 5.5 s.
    s = np.array([0.5, 0.0, 0.35])
    once = _autonomy(prior=[0.5, 0.5, 0.0], prompt_once=True)
    again = _autonomy(prior=[0.5, 0.5, 0.0])
    given_once = [once.step(t, s, np.zeros(3)).prompt for t in np.arange(0.0, 30.0, 0.1)]
    given_again = [again.step(t, s, np.zeros(3)).prompt for t in np.arange(0.0, 30.0, 0.1)]
    assert [p for p in given_once if p is not None] == [0]
    assert [p for p in given_again if p is not None] == [0] * 6
    assert once.can_prompt  # left-right was never the most informative, so it may still come
    assert not once.step(40.0, s, np.zeros(3)).prompt


def test_once_every_prompt_was_given_no_tick_computes_the_information_gain(monkeypatch) -> None:
    # With prompt_once and the one prompt given, nothing a tick could compute would prompt:
    # the gain (the costliest part of a critical tick) is not computed only to be discarded.
    import labkit.autonomy.shared_autonomy as shared

    calls: list[int] = []
    real = shared.distance_information_gain

    def counted(*args: object, **kwargs: object) -> object:
        calls.append(1)
        return real(*args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(shared, "distance_information_gain", counted)
    s = np.array([0.5, 0.0, 0.35])
    once = _autonomy(prior=[0.5, 0.5, 0.0], prompt_once=True, prompts=PROMPTS[:1])
    ticks = [once.step(t, s, np.zeros(3)) for t in np.arange(0.0, 30.0, 0.1)]
    assert [k for k, tick in enumerate(ticks) if tick.prompt is not None] == [0]
    assert all(tick.critical for tick in ticks) and not once.can_prompt
    assert len(calls) == 1 and all(tick.information_gain is None for tick in ticks[1:])


def test_a_prompt_s_own_threshold_holds_it_back_and_a_lower_one_lets_it_come_first() -> None:
    s = np.array([0.5, 0.0, 0.35])
    crit = _autonomy(prior=[0.5, 0.5, 0.0]).step(0.0, s, np.zeros(3)).criticality
    assert crit > 0.011
    held = _autonomy(prior=[0.5, 0.5, 0.0], prompt_sigma=[crit + 0.001, 0.011])
    tick = held.step(0.0, s, np.zeros(3))
    assert tick.critical and tick.prompt is None and held.last_prompt_t is None
    # a threshold below the task's: the prompt comes on a tick that is not critical
    early = _autonomy(prior=[0.5, 0.5, 0.0], sigma=crit + 0.001, prompt_sigma=[crit - 0.001, 1.0])
    tick = early.step(0.0, s, np.zeros(3))
    assert not tick.critical and tick.prompt == 0
    assert early.prompt_gate == pytest.approx(crit - 0.001)


def test_bad_options_are_named() -> None:
    with pytest.raises(AutonomyError, match="criticality"):
        _autonomy(criticality="linear")
    with pytest.raises(AutonomyError, match="prompt_sigma"):
        _autonomy(prompt_sigma=[0.01])
    with pytest.raises(AutonomyError, match="prompt_sigma"):
        _autonomy(prompt_sigma=[0.01, float("nan")])


def test_the_assistance_does_not_depend_on_the_criticality() -> None:
    s, belief = np.array([0.45, 0.05, 0.36]), np.array([0.2, 0.5, 0.3])
    tick = _autonomy(prior=belief).step(0.0, s, np.zeros(3))
    law = assistive_action(belief, s, SHELVES, horizon=1.0, max_speed=0.05, assistance="per_goal")
    assert tick.a_r == pytest.approx(law, abs=1e-15)
