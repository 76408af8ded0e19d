"""µs per SharedAutonomy.step (G = 4, 8, 64; D = 3, 6) against the same tick in plain numpy.

Each configuration runs the same sequence of ticks (a random walk of the state, human commands
inside the speed ball, 3 prompts) through :class:`labkit.autonomy.SharedAutonomy` and through
:func:`_inline_tick`, the tick written out as plain numpy straight from the equations, after
checking that both give the same outputs. "prompt every tick" uses ``sigma = -inf`` and
``refractory_s = 0``, so every tick computes the information gain of every prompt;
"non-critical" uses ``sigma = inf`` (no prompt), which is the common tick of a trial.
``ratio`` = inline time / step time (>= 1 means step is at least as fast); the step is the
compiled tick of :mod:`labkit.autonomy.kernel`, the one every trial runs. Times are the
thread's CPU time (so other processes on a busy machine inflate them less than wall time), the
best of several repeats of the mean over the sequence, on one core.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from labkit.autonomy import SharedAutonomy

__all__ = ["main"]

FloatArray = NDArray[np.float64]

ALPHA, BETA, HORIZON, MAX_SPEED = 0.4, 0.1, 1.0, 0.1
SHAPES = [(4, 3), (8, 3), (64, 3), (4, 6), (8, 6), (64, 6)]
N_PROMPTS = 3


@dataclass
class _InlineState:
    """The state of the plain-numpy tick: the belief and the time of the last prompt."""

    belief: FloatArray
    last_prompt_t: float = -np.inf
    outputs: list[tuple[object, ...]] = field(default_factory=list)


def _inline_tick(
    state: _InlineState,
    t: float,
    s: FloatArray,
    a_h: FloatArray,
    goals: FloatArray,
    prompts: FloatArray,
    sigma: float,
    refractory_s: float,
) -> tuple[FloatArray, FloatArray, FloatArray, float, int | None, FloatArray | None]:
    """One tick as plain numpy, transcribed from the table in ARCHITECTURE.md."""
    b = state.belief
    # a_g = clip((g - s) / horizon, max_speed) and Q_g(s, a) = -|s + horizon a - g|^2
    to_goal = (goals - s) / HORIZON
    speed = np.linalg.norm(to_goal, axis=1)
    a_g = to_goal * (MAX_SPEED / np.maximum(speed, MAX_SPEED))[:, None]
    q_opt = -np.sum((s + HORIZON * a_g - goals) ** 2, axis=1)
    if np.linalg.norm(a_h) > 0.0:  # deadband 0
        q_h = -np.sum((s + HORIZON * a_h - goals) ** 2, axis=1)
        logits = np.log(b) + BETA * (q_h - q_opt)
        logits -= logits.max()
        b = np.exp(logits)
        b /= b.sum()
        state.belief = b
    to_mean = (b @ goals - s) / HORIZON
    a_r = to_mean * (MAX_SPEED / max(float(np.linalg.norm(to_mean)), MAX_SPEED))
    a = (1 - ALPHA) * a_h + ALPHA * a_r
    q_r = -np.sum((s + HORIZON * a_r - goals) ** 2, axis=1)
    crit = max(float(b @ (q_opt - q_r)), 0.0)
    prompt, gain = None, None
    if crit > sigma and t - state.last_prompt_t >= refractory_s:
        reached = s + HORIZON * prompts  # (U, 2, D)
        q = -np.sum((reached[:, :, None, :] - goals) ** 2, axis=-1)  # (U, 2, G)
        z = BETA * q
        z -= z.max(axis=1, keepdims=True)
        p = np.exp(z)
        p /= p.sum(axis=1, keepdims=True)  # P(a | u, s, g)
        marginal = p @ b  # (U, 2)
        gain = np.sum(b * p * np.log2(p / marginal[:, :, None]), axis=(1, 2))
        prompt = int(np.argmax(gain))
        state.last_prompt_t = t
    return b, a_r, a, crit, prompt, gain


def _scenario(g: int, d: int, n: int, seed: int) -> tuple[FloatArray, FloatArray, list]:
    """Goals, prompts and n (t, s, a_h) ticks: a random walk of commands inside the ball."""
    rng = np.random.default_rng(seed)
    goals = rng.uniform(-0.5, 0.5, size=(g, d))
    prompts = np.zeros((N_PROMPTS, 2, d))
    for u in range(N_PROMPTS):
        prompts[u, 0, u % d] = MAX_SPEED
        prompts[u, 1, u % d] = -MAX_SPEED
    directions = rng.normal(size=(n, d))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    commands = directions * rng.uniform(0.3, 1.0, size=(n, 1)) * MAX_SPEED
    states = np.cumsum(commands * 1e-3, axis=0)
    ticks = [(i * 1e-3, states[i].copy(), commands[i].copy()) for i in range(n)]
    return goals, prompts, ticks


def _time_per_call(run: Callable[[], object], n: int, repeats: int) -> float:
    best = float("inf")
    for _ in range(repeats):
        start = time.thread_time_ns()
        run()
        best = min(best, (time.thread_time_ns() - start) / n / 1000.0)
    return best


def _make(goals: FloatArray, prompts: FloatArray, sigma: float) -> SharedAutonomy:
    return SharedAutonomy(
        goals,
        alpha=ALPHA,
        beta=BETA,
        horizon=HORIZON,
        max_speed=MAX_SPEED,
        deadband=0.0,
        sigma=sigma,
        prompts=prompts,
        refractory_s=0.0,
    )


def _check_same(goals: FloatArray, prompts: FloatArray, ticks: list) -> None:
    """Raise if ``SharedAutonomy.step`` and the inline tick disagree on any output of any tick."""
    autonomy = _make(goals, prompts, -np.inf)
    state = _InlineState(np.full(goals.shape[0], 1.0 / goals.shape[0]))
    for t, s, a_h in ticks:
        tick = autonomy.step(t, s, a_h)
        b, a_r, a, crit, prompt, gain = _inline_tick(state, t, s, a_h, goals, prompts, -np.inf, 0.0)
        same = (
            np.allclose(tick.belief, b, rtol=1e-9, atol=1e-12)
            and np.allclose(tick.a_r, a_r, rtol=1e-9, atol=1e-12)
            and np.allclose(tick.a, a, rtol=1e-9, atol=1e-12)
            and np.isclose(tick.criticality, crit, rtol=1e-7, atol=1e-12)
            and tick.information_gain is not None
            and gain is not None
            and np.allclose(tick.information_gain, gain, rtol=1e-6, atol=1e-12)
            and tick.prompt == prompt
        )
        if not same:
            raise RuntimeError(f"SharedAutonomy.step and the inline tick differ at t = {t}")


def _bench_shape(g: int, d: int, n: int, repeats: int) -> dict[str, float]:
    goals, prompts, ticks = _scenario(g, d, n, seed=g * 100 + d)
    _check_same(goals, prompts, ticks[: min(n, 300)])

    def run_step(sigma: float) -> Callable[[], object]:
        def run() -> None:
            autonomy = _make(goals, prompts, sigma)
            step = autonomy.step
            for t, s, a_h in ticks:
                step(t, s, a_h)

        return run

    def run_inline() -> None:
        state = _InlineState(np.full(g, 1.0 / g))
        for t, s, a_h in ticks:
            _inline_tick(state, t, s, a_h, goals, prompts, -np.inf, 0.0)

    step_us = _time_per_call(run_step(-np.inf), n, repeats)
    inline_us = _time_per_call(run_inline, n, repeats)
    quiet_us = _time_per_call(run_step(np.inf), n, repeats)
    return {"step": step_us, "inline": inline_us, "quiet": quiet_us}


def main(quick: bool) -> None:
    """Print µs per tick for every shape, the ratio to plain numpy and steps/s."""
    n, repeats = (300, 2) if quick else (5000, 5)
    print(
        f"SharedAutonomy.step, {N_PROMPTS} prompts, beta={BETA}, horizon={HORIZON} s, "
        f"max_speed={MAX_SPEED} m/s; {n} ticks x {repeats} repeats (best); numpy {np.__version__}"
    )
    print()
    print(
        "|  G |  D | step, prompt every tick (µs) | inline numpy (µs) | ratio | "
        "step, non-critical (µs) | steps/s (prompt every tick) |"
    )
    print("|---:|---:|---:|---:|---:|---:|---:|")
    for g, d in SHAPES:
        r = _bench_shape(g, d, n, repeats)
        print(
            f"| {g:2d} | {d:2d} | {r['step']:.1f} | {r['inline']:.1f} | "
            f"{r['inline'] / r['step']:.2f} | {r['quiet']:.1f} | "
            f"{1e6 / r['step']:,.0f} |"
        )
    print()
    print("ratio = inline / step (>= 1: step at least as fast); outputs checked equal first.")
