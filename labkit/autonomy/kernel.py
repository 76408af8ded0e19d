"""The per-tick arithmetic, written once, compiled, in one summation order on every CPU.

Every number a trial computes each control tick and records or decides on — the goal
distance, the moving goals' nearest path points, the belief update, the assistance, the
criticality, the prompts' information gain — comes from the functions of this module. They
are numba-compiled loops that add in index order, ``((x_0 + x_1) + x_2) + ...``, with
numba's default strict IEEE arithmetic (no ``fastmath``: no reassociation, no fused
multiply-add), and take ``exp``, ``log`` and ``tanh`` from the C library. No BLAS call and no
CPU-dispatched numpy loop is involved, so the bits do not depend on which BLAS kernel or SIMD
level the CPU gets (OpenBLAS rounds ``d.dot(d)`` one way on its Haswell kernel and another on
SkylakeX; numpy's float64 ``exp``/``tanh`` have AVX2 and AVX-512 versions). What is and is not
guaranteed is written down in ``docs/numerics.md``; ``tests/test_goldens.py`` runs a seeded
study under a second BLAS kernel, SIMD level and numba target and compares the bytes.

The trial loop (:class:`~labkit.autonomy.SharedAutonomy`, :class:`~labkit.protocol.tasks.Task`,
the trial controller) calls these functions once a tick, and the design runs' fast path
(:mod:`labkit.design._quiet_kernel`) calls the very same functions from its compiled loop, so
the two agree bit for bit by construction.

Numba compiles each function on its first call in a process and caches the machine code in
``__pycache__`` beside this file, or under ``NUMBA_CACHE_DIR``; where no cache folder is
writable (a read-only install and home) it compiles in every process instead. numba itself is
imported then too, not with this module (:func:`compiled`), so a command that never runs the
arithmetic (``labkit study init``, ``participant add``, ``session status``) does not pay
its quarter second of CPU to import.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from typing import Any, TypeVar, cast

import numpy as np

__all__ = [
    "ASSISTANCE_LAWS",
    "ASSIST_MEAN_GOAL",
    "ASSIST_PER_GOAL",
    "ASSIST_PER_GOAL_SPLIT",
    "BELIEF_NORMALISERS",
    "BELIEF_NO_ACTION",
    "BELIEF_OPTIMAL_ACTION",
    "CRITICALITY_LAWS",
    "CRIT_DISTANCE",
    "CRIT_QUADRATIC",
    "at_rest",
    "compiled",
    "infer",
    "information_gain",
    "log_of",
    "path_targets",
    "row_sq_norms",
    "sin_of",
    "sq_distance",
]

F = TypeVar("F", bound=Callable[..., Any])

#: Above this exponent the belief update shifts its log-posterior by the maximum first, and
#: below this sum the normalising total may be denormal (see :func:`infer`).
EXP_CAP = 700.0
SMALLEST_SAFE_TOTAL = 1e-250
#: Keeps 0 * log(0) at 0 in the information gain; below every probability that matters.
TINY = 1e-300
_LN2 = math.log(2.0)
#: The assistance law (:func:`infer`'s ``law``): eq. 2's clip of the belief's mean offset, or
#: the belief-weighted mean of each goal's own clipped action (the original study's code),
#: or that with each goal's rotation clipped apart from its translation (the original's
#: Placing task: ``autonomy.rotation_max_speed``; not a name a protocol gives the law).
ASSIST_MEAN_GOAL, ASSIST_PER_GOAL, ASSIST_PER_GOAL_SPLIT = 0, 1, 2
#: The laws by the names a protocol gives them (``autonomy.assistance``).
ASSISTANCE_LAWS = {"mean_goal": ASSIST_MEAN_GOAL, "per_goal": ASSIST_PER_GOAL}
#: The criticality (:func:`infer`'s ``crit_law``): eq. 5 with the quadratic Q (m², the
#: default), or the original study's code's loss in distance to go (m).
CRIT_QUADRATIC, CRIT_DISTANCE = 0, 1
#: The criticalities by the names a protocol gives them (``autonomy.criticality``).
CRITICALITY_LAWS = {"quadratic": CRIT_QUADRATIC, "distance": CRIT_DISTANCE}
#: What the belief update (:func:`infer`'s ``belief_law``) measures the input's value
#: against: the optimal action :math:`a_g` (eqs. 3-4, the paper's Laplace approximation, the
#: default) or no action (the original study's code).
BELIEF_OPTIMAL_ACTION, BELIEF_NO_ACTION = 0, 1
#: The references by the names a protocol gives them (``autonomy.belief_normaliser``).
BELIEF_NORMALISERS = {"optimal_action": BELIEF_OPTIMAL_ACTION, "no_action": BELIEF_NO_ACTION}


def compiled(function: F) -> F:
    """``function`` compiled by numba (strict IEEE, no fastmath), cached where it can be.

    The compiled function is made, and numba imported, on the first call (or when numba
    compiles a caller that names it), not here at import: see :class:`_Compiled`.
    """
    return cast(F, _Compiled(function))


class _Compiled:
    """A function that numba compiles when it is first needed; a stand-in for its dispatcher.

    Called from Python, it calls the dispatcher. Named by another compiled function (a
    global of its module), numba types it as that dispatcher (:func:`_teach_numba`), so
    compiled code calls compiled code directly, as if ``njit`` had been applied at import.
    ``py_func`` is the plain Python function, as on a numba dispatcher.
    """

    def __init__(self, function: Callable[..., Any]) -> None:
        functools.update_wrapper(self, function)
        self.py_func = function

    @functools.cached_property
    def dispatcher(self) -> Any:
        """The numba dispatcher (``njit(cache=True, nogil=True)``), made on first use."""
        from numba import njit  # type: ignore[import-untyped]

        _teach_numba()
        try:
            return njit(cache=True, nogil=True)(self.py_func)
        except RuntimeError:  # "cannot cache function ...: no locator available": nowhere to write
            return njit(nogil=True)(self.py_func)

    def __call__(self, *args: Any) -> Any:
        return self.dispatcher(*args)

    def __reduce__(self) -> str:
        return self.py_func.__qualname__  # pickled by name, as a module-level function is


@functools.cache
def _teach_numba() -> None:
    """Register :class:`_Compiled` with numba's ``typeof``: it types as its dispatcher."""
    from numba.core.typing.typeof import typeof  # type: ignore[import-untyped]
    from numba.extending import typeof_impl  # type: ignore[import-untyped]

    @typeof_impl.register(_Compiled)
    def _typeof_compiled(value: _Compiled, context: Any) -> Any:
        return typeof(value.dispatcher, context.purpose)


@compiled
def sq_distance(a, b):  # type: ignore[no-untyped-def]
    """:math:`\\lVert a - b \\rVert^2 = \\sum_k (a_k - b_k)^2`, summed in index order."""
    total = 0.0
    for k in range(a.shape[0]):
        d = a[k] - b[k]
        total += d * d
    return total


@compiled
def log_of(belief):  # type: ignore[no-untyped-def]
    """``log b`` elementwise, ``-inf`` where ``b = 0`` (a goal ruled out stays ruled out)."""
    out = np.empty(belief.shape[0])
    for g in range(belief.shape[0]):
        out[g] = math.log(belief[g]) if belief[g] > 0.0 else -np.inf
    return out


@compiled
def path_targets(dense, dense_flat, dense_sq, dense_last, lookahead, s, out):  # type: ignore[no-untyped-def]
    """Each moving goal's target: ``lookahead`` points past its path point nearest ``s``.

    ``dense`` (G, N, D) holds every path resampled to N points (short ones padded with their
    last point, ``dense_last`` (G,) its index), ``dense_flat`` the same as (G·N, D) and
    ``dense_sq`` each point's :math:`\\lVert p \\rVert^2`. Since
    :math:`\\lVert p - s \\rVert^2 = \\lVert p \\rVert^2 - 2\\, p \\cdot s + \\lVert s \\rVert^2`
    and the last term is the same for every point, the nearest point minimises
    :math:`\\lVert p \\rVert^2 - 2\\, p \\cdot s`; the first of equal minima wins, as
    ``numpy.argmin``'s. Writes the targets into ``out`` (G, D) and returns it.
    """
    n_goals, n_points, dim = dense.shape
    for g in range(n_goals):
        best, nearest = np.inf, 0
        for m in range(n_points):
            row = g * n_points + m
            along = 0.0
            for k in range(dim):
                along += dense_flat[row, k] * s[k]
            distance = dense_sq[row] - 2.0 * along
            if distance < best:
                best, nearest = distance, m
        index = min(nearest + lookahead, dense_last[g])
        for k in range(dim):
            out[g, k] = dense[g, index, k]
    return out


@compiled
def infer(
    log_belief,
    belief,
    goals,
    s,
    a_h,
    beta,
    horizon,
    max_speed,
    reach,  # type: ignore[no-untyped-def]
    deadband_sq,
    human_weight,
    robot_weight,
    law,
    crit_law,
    rot_reach,
    rotation,
    belief_law,
):
    """Eqs. 1-5 for one tick; ``(updated, log_belief', belief', a_r, a, C, |a_h|^2)``.

    With :math:`d_g = g - s`, :math:`r_g = \\lVert d_g \\rVert`, :math:`R = \\Delta v_{max}`
    (``reach``) and the regret of standing still
    :math:`\\rho_g = Q_g(s, a_g) - Q_g(s, 0) = m_g (2 r_g - m_g)`, :math:`m_g = \\min(r_g, R)`:

    * belief (eqs. 3-4), only when :math:`\\lVert a_h \\rVert^2 >` ``deadband_sq``: since
      :math:`Q_g(s, a_h) - Q_g(s, 0) = 2 \\Delta\\, d_g \\cdot a_h - \\Delta^2 \\lVert a_h
      \\rVert^2` and the last term is the same for every goal (normalisation removes it),
      :math:`\\log b'(g) = \\log b(g) + 2 \\beta \\Delta\\, d_g \\cdot a_h - \\beta \\rho_g`,
      normalised. With ``belief_law`` :data:`BELIEF_NO_ACTION` (the original study's code,
      which measured the input against doing nothing, :math:`\\beta [Q_g(s, a_h) -
      Q_g(s, 0)]`, not against :math:`a_g`) the regret term is left out:
      :math:`\\log b'(g) = \\log b(g) + 2 \\beta \\Delta\\, d_g \\cdot a_h`, normalised. The
      exponential needs no shift by the maximum when nothing can overflow: the log-prior's
      largest entry is :math:`\\le 0` and, for a command inside the speed ball, every
      :math:`\\beta [Q_g(s, a_h) - Q_g(s, a_g)] \\le 0`. Otherwise (a command outside the
      ball, :math:`\\beta \\Delta^2 \\lVert a_h \\rVert^2 >` :data:`EXP_CAP`, a sum below
      :data:`SMALLEST_SAFE_TOTAL`, or the no-action reference, whose terms may be positive)
      the largest entry is subtracted first. So the belief is
      never NaN or all zero, and the logarithm stays finite where the belief underflows to 0,
      so such a goal can recover;
    * assistance (eq. 2), by ``law``: :data:`ASSIST_MEAN_GOAL`,
      :math:`a_r = \\operatorname{clip}(\\bar d / \\Delta, v_{max})` with
      :math:`\\bar d = \\sum_g b'(g)\\, d_g`; :data:`ASSIST_PER_GOAL`, each goal's own
      clipped action averaged, :math:`a_r = \\sum_g b'(g)\\, \\operatorname{clip}(d_g /
      \\Delta, v_{max}) = \\sum_g b'(g)\\, d_g\\, m_g / (r_g \\Delta)` (the two agree when the
      belief is certain; near the true goal of a split belief the second still heads there,
      the first toward the mean goal);
    * blend (eq. 1): :math:`a = (1 - \\alpha) a_h + \\alpha a_r`
      (``human_weight``, ``robot_weight``);
    * criticality (eq. 5): :math:`C = \\max(0, \\sum_g b'(g) \\rho_g - \\bar m (2 \\lVert \\bar
      d \\rVert - \\bar m))`, :math:`\\bar m = \\min(\\lVert \\bar d \\rVert, R)`; a NaN passes,
      for the caller's finiteness check. With ``crit_law`` :data:`CRIT_DISTANCE`, the original
      study's code's loss in distance to go after one horizon's step (metres), with the tick's
      own :math:`a_r`: :math:`C = \\max(0, \\sum_g b'(g) [\\lVert d_g - \\Delta a_r \\rVert -
      (r_g - m_g)])`, since :math:`\\lVert d_g - \\Delta a_g \\rVert = r_g - m_g`.

    When not updated, the returned belief and its logarithm are the arguments themselves.
    """
    n_goals, dim = goals.shape
    diff = np.empty((n_goals, dim))
    regret = np.empty(n_goals)
    ranges = np.empty(n_goals)
    for g in range(n_goals):
        dist2 = 0.0
        for k in range(dim):
            x = goals[g, k] - s[k]
            diff[g, k] = x
            dist2 += x * x
        r = math.sqrt(dist2)
        ranges[g] = r
        covered = min(r, reach)
        regret[g] = (r + r - covered) * covered
    speed_sq = 0.0
    for k in range(dim):
        speed_sq += a_h[k] * a_h[k]
    updated = speed_sq > deadband_sq
    if updated:
        log_post = np.empty(n_goals)
        post = np.empty(n_goals)
        scale = 2.0 * beta * horizon
        charged = 0.0 if belief_law == BELIEF_NO_ACTION else beta
        for g in range(n_goals):
            along = 0.0
            for k in range(dim):
                along += diff[g, k] * a_h[k]
            log_post[g] = along * scale - charged * regret[g] + log_belief[g]
        safe = (
            belief_law != BELIEF_NO_ACTION
            and speed_sq <= max_speed * max_speed
            and beta * horizon * horizon * speed_sq <= EXP_CAP
        )
        total = 0.0
        if safe:
            for g in range(n_goals):
                post[g] = math.exp(log_post[g])
                total += post[g]
        if not safe or not total > SMALLEST_SAFE_TOTAL:
            top = log_post[0]
            for g in range(1, n_goals):
                if log_post[g] > top:
                    top = log_post[g]
            total = 0.0
            for g in range(n_goals):
                log_post[g] -= top
                post[g] = math.exp(log_post[g])
                total += post[g]
        log_total = math.log(total)
        for g in range(n_goals):
            post[g] /= total
            log_post[g] -= log_total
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
    a_r = np.empty(dim)
    left_star = np.empty(n_goals)
    if law == ASSIST_PER_GOAL:
        for k in range(dim):
            a_r[k] = 0.0
        for g in range(n_goals):
            weight = post[g] * (reach / ranges[g] if ranges[g] > reach else 1.0) / horizon
            for k in range(dim):
                a_r[k] += weight * diff[g, k]
    elif law == ASSIST_PER_GOAL_SPLIT:
        for k in range(dim):
            a_r[k] = 0.0
        for g in range(n_goals):
            moved_sq, turned_sq = 0.0, 0.0
            for k in range(dim):
                if rotation[k]:
                    turned_sq += diff[g, k] * diff[g, k]
                else:
                    moved_sq += diff[g, k] * diff[g, k]
            moved, turned = math.sqrt(moved_sq), math.sqrt(turned_sq)
            shift = post[g] * (reach / moved if moved > reach else 1.0) / horizon
            spin = post[g] * (rot_reach / turned if turned > rot_reach else 1.0) / horizon
            for k in range(dim):
                a_r[k] += (spin if rotation[k] else shift) * diff[g, k]
            short, unturned = max(moved - reach, 0.0), max(turned - rot_reach, 0.0)
            left_star[g] = math.sqrt(short * short + unturned * unturned)
    else:
        shrink = (covered / distance if distance > reach else 1.0) / horizon
        for k in range(dim):
            a_r[k] = mean[k] * shrink
    a = np.empty(dim)
    for k in range(dim):
        a[k] = human_weight * a_h[k] + robot_weight * a_r[k]
    if crit_law == CRIT_DISTANCE:
        crit = 0.0
        for g in range(n_goals):
            left = 0.0
            for k in range(dim):
                x = diff[g, k] - horizon * a_r[k]
                left += x * x
            if law == ASSIST_PER_GOAL_SPLIT:
                crit += post[g] * (math.sqrt(left) - left_star[g])
            else:
                crit += post[g] * (math.sqrt(left) - ranges[g] + min(ranges[g], reach))
    else:
        crit = expected_regret - covered * (2.0 * distance - covered)
    if crit < 0.0:
        crit = 0.0
    return updated, log_post, post, a_r, a, crit, speed_sq


@compiled
def information_gain(belief, goals, s, weights, offsets):  # type: ignore[no-untyped-def]
    """Bits per prompt (eqs. 6-8) from a normalised belief; shape (U,).

    Prompt u's two answers have, for goal g, the probabilities (eq. 8)
    :math:`P(a_{1,2} \\mid u, s, g) = \\tfrac12 (1 \\pm \\tanh h_{ug})` with the half logit
    :math:`h_{ug} = \\beta (Q_g(s, a_1) - Q_g(s, a_2)) / 2 = w_u \\cdot (g - s) - c_u`
    (``weights`` (U, D) and ``offsets`` (U,), from :func:`labkit.autonomy.prompts.
    _prompt_coefficients`). The gain is the mutual information of the answer and the goal,
    :math:`I_u = H(\\sum_g b_g P_{\\cdot g}) - \\sum_g b_g H(P_{\\cdot g})`, in bits, clipped to
    [0, 1] against rounding (a binary answer carries at most one bit).
    """
    n_prompts, dim = weights.shape
    n_goals = goals.shape[0]
    bits = np.empty(n_prompts)
    for u in range(n_prompts):
        answer_first, answer_second, expected_p_log_p = 0.0, 0.0, 0.0
        for g in range(n_goals):
            half_logit = 0.0
            for k in range(dim):
                half_logit += weights[u, k] * (goals[g, k] - s[k])
            t = math.tanh(half_logit - offsets[u])
            first = t * 0.5 + 0.5
            second = t * -0.5 + 0.5
            b = belief[g]
            answer_first += first * b
            answer_second += second * b
            expected_p_log_p += (
                first * math.log(first + TINY) + second * math.log(second + TINY)
            ) * b
        entropy = -(
            answer_first * math.log(answer_first + TINY)
            + answer_second * math.log(answer_second + TINY)
        )
        gain = (expected_p_log_p + entropy) / _LN2
        bits[u] = min(max(gain, 0.0), 1.0)
    return bits


@compiled
def row_sq_norms(rows):  # type: ignore[no-untyped-def]
    """Each row's :math:`\\lVert r \\rVert^2` of a 2-D array, (N,), summed in index order."""
    out = np.empty(rows.shape[0])
    for i in range(rows.shape[0]):
        total = 0.0
        for k in range(rows.shape[1]):
            total += rows[i, k] * rows[i, k]
        out[i] = total
    return out


def at_rest(  # type: ignore[no-untyped-def]
    belief,
    s,
    goals,
    horizon,
    reach,
    law=ASSIST_MEAN_GOAL,
    crit_law=CRIT_QUADRATIC,
    rot_reach=math.inf,
    rotation=None,
):
    """``(a_r, C)`` of :func:`infer` for a tick that does not update the belief (eqs. 2, 5).

    The public functions :func:`~labkit.autonomy.assistive_action` and
    :func:`~labkit.autonomy.criticality` take it, so they compute what a tick computes.
    ``rotation`` (D,) marks the rotation components for the split law (none by default).
    """
    _, _, _, a_r, _, crit, _ = infer(
        log_of(belief),
        belief,
        goals,
        s,
        np.zeros(s.shape[0]),
        0.0,
        horizon,
        reach / horizon,
        reach,
        np.inf,
        0.0,
        1.0,
        law,
        crit_law,
        rot_reach,
        np.zeros(s.shape[0], dtype=np.bool_) if rotation is None else rotation,
        BELIEF_OPTIMAL_ACTION,  # no update here
    )
    return a_r, crit


@compiled
def dot(a, b):  # type: ignore[no-untyped-def]
    """:math:`a \\cdot b = \\sum_k a_k b_k`, summed in index order (not BLAS's ``ddot``)."""
    total = 0.0
    for k in range(a.shape[0]):
        total += a[k] * b[k]
    return total


@compiled
def row_dots(rows, v):  # type: ignore[no-untyped-def]
    """``rows @ v`` for a 2-D array, (N,), each row's sum in index order (not BLAS's ``dgemv``)."""
    out = np.empty(rows.shape[0])
    for i in range(rows.shape[0]):
        total = 0.0
        for k in range(rows.shape[1]):
            total += rows[i, k] * v[k]
        out[i] = total
    return out


_EXP, _LOG2, _SIN, _COS = 0, 1, 2, 3


@compiled
def _from_libm(x, which):  # type: ignore[no-untyped-def]
    """``exp``, ``log2``, ``sin`` or ``cos`` (``which``) of a 1-D array, from the C library."""
    out = np.empty(x.shape[0])
    for i in range(x.shape[0]):
        v = x[i]
        if which == _EXP:
            out[i] = math.exp(v)
        elif which == _LOG2:
            out[i] = math.log2(v)
        elif which == _SIN:
            out[i] = math.sin(v)
        else:
            out[i] = math.cos(v)
    return out


def exp_of(x):  # type: ignore[no-untyped-def]
    """``exp`` of a 1-D float64 array, elementwise, from the C library.

    numpy's own float64 ``exp``, ``log``, ``sin``, ``cos`` and ``tanh`` have AVX2 and AVX-512
    versions that it picks by CPU, which need not round alike; these do not.
    """
    return _from_libm(x, _EXP)


def log2_of(x):  # type: ignore[no-untyped-def]
    """``log2`` of a 1-D float64 array of positive numbers, elementwise, from the C library."""
    return _from_libm(x, _LOG2)


def sin_of(x):  # type: ignore[no-untyped-def]
    """``sin`` of a 1-D float64 array, elementwise, from the C library."""
    return _from_libm(x, _SIN)


def cos_of(x):  # type: ignore[no-untyped-def]
    """``cos`` of a 1-D float64 array, elementwise, from the C library."""
    return _from_libm(x, _COS)


def norm(v) -> float:  # type: ignore[no-untyped-def]
    """:math:`\\lVert v \\rVert`, the square root of :func:`dot` (``v`` a float64 vector)."""
    return math.sqrt(dot(v, v))
