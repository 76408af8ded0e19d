"""A compiled inference kernel for simulated studies: one tick of eqs. 1-5 in one machine call.

:class:`SharedAutonomy` runs a tick as a dozen numpy calls on arrays of a few dozen numbers, so
its cost is the calls' overhead (about 14 µs), not the arithmetic. :func:`_tick` does the same
arithmetic in loops compiled by numba (about 2 µs with the call), and
:class:`CompiledSharedAutonomy` is :class:`SharedAutonomy` with that kernel in place of its
numpy core: the checks, the prompt choice (eqs. 6-8, only on a prompt tick) and the state stay
the reference's own code.

The kernel is the reference's arithmetic in the reference's order, but not bit for bit: numpy
sums the few-element products through BLAS and takes ``exp`` from its own vector library, the
kernel sums in index order and calls the C library. The two differ by a few units in the last
place (seen: under 1e-15 on the belief at the protocols' beta, up to about 1e-12 at beta of
1e3 and more). Rounding could in principle tip a threshold (the deadband, sigma, the goal
tolerance) one tick earlier and so change a trajectory; on the seeded sessions the tests run
through the real trial loop with each, it never did. That is why the kernel serves design runs
only (``labkit simulate``, its ``--record`` files included, and ``labkit fit-model``); sessions
run with ``labkit session run`` and the demo use the reference.

Numba compiles the kernel on its first call in a process (about 1.7 s) and caches the machine
code in ``__pycache__`` beside this file, or under ``NUMBA_CACHE_DIR`` when that is set; a new
process then spends about 0.7 s importing numba and loading it. Where no cache folder is
writable (a read-only install and home), it compiles in every process instead.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit  # type: ignore[import-untyped]
from numpy.typing import NDArray

from labkit.autonomy.shared_autonomy import SharedAutonomy

__all__ = ["CompiledSharedAutonomy"]

FloatArray = NDArray[np.float64]


def _compiled(function):  # type: ignore[no-untyped-def]
    """``function`` compiled, its machine code cached where numba can write one."""
    try:
        return njit(cache=True, nogil=True)(function)
    except RuntimeError:  # "cannot cache function ...: no locator available": nowhere to write
        return njit(nogil=True)(function)


@_compiled
def _tick(log_belief, belief, goals, s, a_h, beta, horizon, max_speed, reach,  # type: ignore[no-untyped-def]
          deadband_sq, human_weight, robot_weight):
    """Eqs. 1-5 for one tick; ``(updated, log_belief', belief', a_r, a, C, |a_h|^2)``.

    With :math:`d_g = g - s`, :math:`r_g = \\lVert d_g \\rVert`, :math:`R = \\Delta v_{max}`
    (``reach``) and the regret of standing still
    :math:`\\rho_g = m_g (2 r_g - m_g)`, :math:`m_g = \\min(r_g, R)`:

    * belief (eqs. 3-4), only when :math:`\\lVert a_h \\rVert^2 >` ``deadband_sq``:
      :math:`\\log b'(g) = \\log b(g) + 2 \\beta \\Delta\\, d_g \\cdot a_h - \\beta \\rho_g`,
      normalised (shifted by its maximum first when the exponential could overflow or the
      sum underflow, as :func:`labkit.autonomy.belief._log_update` explains);
    * assistance (eq. 2): :math:`a_r = \\operatorname{clip}(\\bar d / \\Delta, v_{max})` with
      :math:`\\bar d = \\sum_g b'(g)\\, d_g`;
    * blend (eq. 1): :math:`a = (1 - \\alpha) a_h + \\alpha a_r`;
    * criticality (eq. 5): :math:`C = \\max(0, \\sum_g b'(g) \\rho_g - \\bar m (2 \\lVert \\bar
      d \\rVert - \\bar m))`, :math:`\\bar m = \\min(\\lVert \\bar d \\rVert, R)`.

    When not updated, the returned belief and its logarithm are the arguments themselves.
    The two constants of the shift's rule, 700 and 1e-250, are the reference's own
    (``belief._log_update``), written out since numba's cache tracks this file only; the tests
    pin both by their effect (tests/autonomy/test_kernel_edges.py).
    """
    n_goals, dim = goals.shape
    diff = np.empty((n_goals, dim))
    regret = np.empty(n_goals)
    for g in range(n_goals):
        dist2 = 0.0
        for k in range(dim):
            x = goals[g, k] - s[k]
            diff[g, k] = x
            dist2 += x * x
        r = math.sqrt(dist2)
        covered = min(r, reach)
        regret[g] = (r + r - covered) * covered
    speed_sq = 0.0
    for k in range(dim):
        speed_sq += a_h[k] * a_h[k]
    updated = speed_sq > deadband_sq
    if updated:
        log_post = np.empty(n_goals)
        scale = 2.0 * beta * horizon
        for g in range(n_goals):
            along = 0.0
            for k in range(dim):
                along += diff[g, k] * a_h[k]
            log_post[g] = along * scale - beta * regret[g] + log_belief[g]
        safe = speed_sq <= max_speed * max_speed and beta * horizon * horizon * speed_sq <= 700.0
        post = np.exp(log_post)
        total = post.sum()
        if not safe or not total > 1e-250:
            log_post -= log_post.max()
            post = np.exp(log_post)
            total = post.sum()
        post /= total
        log_post -= math.log(total)
    else:
        log_post = log_belief
        post = belief
    mean = np.zeros(dim)
    expected_regret = 0.0
    for g in range(n_goals):
        for k in range(dim):
            mean[k] += post[g] * diff[g, k]
        expected_regret += post[g] * regret[g]
    distance = 0.0
    for k in range(dim):
        distance += mean[k] * mean[k]
    distance = math.sqrt(distance)
    covered = min(distance, reach)
    mean *= (covered / distance if distance > reach else 1.0) / horizon
    crit = expected_regret - covered * (2.0 * distance - covered)
    if crit < 0.0:  # a NaN passes, for the caller's finiteness check
        crit = 0.0
    a = human_weight * a_h + robot_weight * mean
    return updated, log_post, post, mean, a, crit, speed_sq



class CompiledSharedAutonomy(SharedAutonomy):
    """:class:`SharedAutonomy` with eqs. 1-5 compiled (see the module docstring).

    Same parameters, checks, errors and ticks as the reference, to within a few units in the
    last place; a tick's offsets ``g - s`` are computed by numpy only when a prompt is chosen.
    """

    def _infer(self, s: FloatArray, a_h: FloatArray) -> tuple[
            FloatArray | None, FloatArray, FloatArray, FloatArray, FloatArray, float, bool, float]:
        updated, log_belief, belief, a_r, a, crit, speed_sq = _tick(
            self._log_belief, self._belief, self._goals, s, a_h, self._beta, self._horizon,
            self._max_speed, self._reach, self._deadband_sq, 1.0 - self._alpha, self._alpha)
        if not updated:  # the state's own arrays, whatever numba hands back for them
            log_belief, belief = self._log_belief, self._belief
        return None, log_belief, belief, a_r, a, crit, updated, speed_sq
