"""The per-tick forms of the inference's products give the same bits as the textbook forms.

:class:`~labkit.autonomy.SharedAutonomy` runs 1,000 times a second, so its step writes
``b.dot(M)`` for ``b @ M``, keeps scalar weights as 0-d arrays and doubles with ``r + r``; each
is cheaper per call and must not change a single bit (the golden digests of a seeded study
depend on it). These checks run the shapes a protocol can have on random, widely scaled data.
"""

from __future__ import annotations

import numpy as np
import pytest


@pytest.mark.parametrize("seed", range(3))
def test_dot_and_zero_d_weights_equal_the_operators_bit_for_bit(seed: int) -> None:
    rng = np.random.default_rng(seed)
    for _ in range(2000):
        g, d = int(rng.integers(1, 10)), int(rng.integers(1, 8))
        scale = 10.0 ** rng.uniform(-4, 2)
        m = rng.standard_normal((g, d)) * scale
        b = rng.dirichlet(np.ones(g))
        x = rng.standard_normal(d) * scale
        r = np.abs(rng.standard_normal(g)) * scale
        w = float(rng.uniform())
        assert np.array_equal(b.dot(m), b @ m)
        assert np.array_equal(m.dot(x), m @ x)
        assert x.dot(x) == x @ x
        assert b.dot(r) == b @ r
        assert np.array_equal(np.array(w) * x, w * x)
        assert np.array_equal(np.minimum(r, np.array(w)), np.minimum(r, w))
        assert np.array_equal(r + r, 2.0 * r)
