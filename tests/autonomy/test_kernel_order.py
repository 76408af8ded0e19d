"""The compiled kernel computes exactly what its source says, in the order it says it.

:mod:`labkit.autonomy.kernel` promises the same bits on every CPU because numba compiles its
loops without ``fastmath``: no reassociated sums, no fused multiply-adds, no vectorised
reductions. Each compiled function is run here against its own Python source (numba's
``py_func``: the same statements executed by the interpreter, one IEEE operation at a time)
on random, widely scaled data of every shape a protocol can have, and must agree to the bit.
A compiler that reordered or fused anything would show up here as a last-bit difference.
"""

from __future__ import annotations

import numpy as np
import pytest

from labkit.autonomy import kernel


def _same(compiled: object, interpreted: object) -> bool:
    if isinstance(compiled, tuple):
        return all(_same(a, b) for a, b in zip(compiled, interpreted, strict=True))  # type: ignore[arg-type]
    if isinstance(compiled, np.ndarray):
        return (
            compiled.shape == np.shape(interpreted)
            and compiled.tobytes() == np.asarray(interpreted, dtype=compiled.dtype).tobytes()
        )
    return bool(compiled == interpreted) or (compiled != compiled and interpreted != interpreted)


def _cases(seed: int, n: int):  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(seed)
    for _ in range(n):
        g, d = int(rng.integers(1, 10)), int(rng.integers(1, 8))
        scale = 10.0 ** rng.uniform(-3, 1)
        goals = rng.standard_normal((g, d)) * scale
        s = rng.standard_normal(d) * scale
        belief = rng.dirichlet(np.ones(g))
        a_h = rng.standard_normal(d) * scale * rng.uniform(0, 2)
        yield rng, goals, s, belief, a_h


@pytest.mark.parametrize("seed", range(3))
def test_the_tick_equals_its_own_source_bit_for_bit(seed: int) -> None:
    for rng, goals, s, belief, a_h in _cases(seed, 300):
        beta = float(10.0 ** rng.uniform(-2, 3))
        horizon, max_speed = float(rng.uniform(0.1, 2)), float(rng.uniform(0.01, 1))
        args = (
            kernel.log_of(belief),
            belief,
            goals,
            s,
            a_h,
            beta,
            horizon,
            max_speed,
            horizon * max_speed,
            float(rng.uniform(0, 1e-3)),
            0.6,
            0.4,
        )
        # the split clip's rotation components: a random subset (its law reads them only)
        rotation = rng.random(goals.shape[1]) < 0.5
        split = (float(horizon * rng.uniform(0.01, 1)), rotation)
        for law in (*kernel.ASSISTANCE_LAWS.values(), kernel.ASSIST_PER_GOAL_SPLIT):
            for crit in kernel.CRITICALITY_LAWS.values():
                for normaliser in kernel.BELIEF_NORMALISERS.values():
                    laws = (law, crit, *split, normaliser)
                    compiled = kernel.infer(*args, *laws)
                    assert _same(compiled, kernel.infer.py_func(*args, *laws))
        prompts = rng.standard_normal((int(rng.integers(1, 4)), goals.shape[1])) * 0.1
        offsets = rng.standard_normal(prompts.shape[0]) * 0.01
        assert _same(
            kernel.information_gain(belief, goals, s, prompts, offsets),
            kernel.information_gain.py_func(belief, goals, s, prompts, offsets),
        )
        assert kernel.sq_distance(goals[0], s) == kernel.sq_distance.py_func(goals[0], s)
        assert _same(kernel.row_sq_norms(goals), kernel.row_sq_norms.py_func(goals))
        assert _same(kernel.log_of(belief), kernel.log_of.py_func(belief))
        angles = goals.reshape(-1) * 10.0
        for which in range(4):
            values = np.abs(angles) + 1e-3 if which == 1 else angles
            assert _same(kernel._from_libm(values, which), kernel._from_libm.py_func(values, which))


@pytest.mark.parametrize("seed", range(2))
def test_the_path_targets_equal_their_own_source_bit_for_bit(seed: int) -> None:
    for rng, goals, s, _, _ in _cases(seed, 200):
        n = int(rng.integers(2, 40))
        dense = goals[:, None, :] + rng.standard_normal((goals.shape[0], n, goals.shape[1]))
        flat = np.ascontiguousarray(dense.reshape(-1, goals.shape[1]))
        last = rng.integers(0, n, goals.shape[0])
        args = (dense, flat, kernel.row_sq_norms(flat), last, int(rng.integers(0, 5)), s)
        assert _same(
            kernel.path_targets(*args, np.empty_like(goals)),
            kernel.path_targets.py_func(*args, np.empty_like(goals)),
        )


def test_the_nearest_path_point_is_the_first_of_equal_minima() -> None:
    """As ``numpy.argmin``: a tie goes to the lower index, and a NaN state picks the first."""
    dense = np.array([[[1.0, 0.0], [-1.0, 0.0], [0.0, 5.0]]])
    flat = dense.reshape(-1, 2)
    args = (dense, flat, kernel.row_sq_norms(flat), np.array([2]), 0)
    out = np.empty((1, 2))
    assert kernel.path_targets(*args, np.zeros(2), out).tolist() == [[1.0, 0.0]]
    assert kernel.path_targets(*args, np.array([-0.5, 0.0]), out).tolist() == [[-1.0, 0.0]]
    assert kernel.path_targets(*args, np.array([np.nan, 0.0]), out).tolist() == [[1.0, 0.0]]
    lookahead = (dense, flat, kernel.row_sq_norms(flat), np.array([2]), 5)
    assert kernel.path_targets(*lookahead, np.zeros(2), out).tolist() == [[0.0, 5.0]]
