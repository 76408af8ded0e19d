"""Bayesian inference of the human's goal from their commands (Mullen et al., 2021, eqs. 3-4)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from labkit.autonomy._validate import (
    as_belief,
    as_state_and_goals,
    as_vector,
    check_nonnegative,
    check_positive,
)
from labkit.autonomy.model import _offsets, _rest_regret

__all__ = ["update_belief"]

FloatArray = NDArray[np.float64]


def update_belief(
    belief: ArrayLike,
    s: ArrayLike,
    a_h: ArrayLike,
    goals: ArrayLike,
    *,
    beta: float,
    horizon: float,
    max_speed: float,
) -> FloatArray:
    """One Bayesian update of the belief from one human command.

    Parameters
    ----------
    belief : array_like, shape (G,)
        :math:`b`, the prior of this update: a probability distribution over the goals.
    s : array_like, shape (D,)
        State (metres) at which the human gave the command.
    a_h : array_like, shape (D,)
        The human's command (m/s). This function always updates; ignoring commands inside the
        input deadband is the caller's job (see :class:`~labkit.autonomy.SharedAutonomy`).
    goals : array_like, shape (G, D)
        Candidate goals (metres).
    beta : float
        :math:`\\beta \\ge 0`, the rationality of the Boltzmann model per update; the paper used
        0.1 per tick at 1 kHz.
    horizon : float
        :math:`\\Delta` in seconds.
    max_speed : float
        :math:`v_{max}` in m/s (for :math:`a_g`).

    Returns
    -------
    numpy.ndarray, shape (G,)
        :math:`b'`, the posterior: non-negative and summing to 1. Goals with prior 0 stay at 0.

    Notes
    -----
    Eqs. 3-4 of the paper, with the Laplace approximation of the normaliser of the Boltzmann
    model (the optimal action :math:`a_g` in place of the integral over actions):

    .. math::

        b'(g) \\propto b(g)\\, \\frac{e^{\\beta Q_g(s, a_h)}}{e^{\\beta Q_g(s, a_g)}}
              = b(g) \\exp\\left(\\beta\\, [Q_g(s, a_h) - Q_g(s, a_g)]\\right)

    computed in log space (subtracting the largest log-posterior before exponentiating), so
    that :math:`\\beta\\,\\Delta Q` of :math:`\\pm 10^6` neither overflows nor empties the belief.
    With the approximation, a command slower than :math:`v_{max}` is penalised more for distant
    goals, which biases the belief toward nearer goals in the same direction.

    References
    ----------
    Dragan, A. D., & Srinivasa, S. S. (2013). A policy-blending formalism for shared control.
    The International Journal of Robotics Research, 32(7), 790-805.

    Examples
    --------
    A command downward at the top speed, just in front of two shelves, shifts the belief
    toward the bottom shelf:

    >>> import numpy as np
    >>> from labkit.autonomy import update_belief
    >>> goals = np.array([[0.6, 0.0, 0.5], [0.6, 0.0, 0.2]])
    >>> b = update_belief([0.5, 0.5], [0.55, 0.0, 0.35], [0.0, 0.0, -0.1], goals,
    ...                   beta=10.0, horizon=1.0, max_speed=0.1)
    >>> b.round(3)
    array([0.354, 0.646])
    >>> update_belief(b, [0.55, 0.0, 0.35], [0.0, 0.0, -0.1], goals,
    ...               beta=0.0, horizon=1.0, max_speed=0.1).round(3)
    array([0.354, 0.646])
    """
    s, goals = as_state_and_goals(s, goals)
    belief = as_belief(belief, goals.shape[0])
    a_h = as_vector(a_h, "a_h", s.shape[0])
    beta = check_nonnegative(beta, "beta")
    horizon = check_positive(horizon, "horizon")
    max_speed = check_positive(max_speed, "max_speed")
    reach = horizon * max_speed
    diff, dist2 = _offsets(s, goals)
    with np.errstate(divide="ignore"):
        log_prior = np.log(belief)
    _, posterior = _log_update(
        log_prior,
        diff,
        a_h,
        _rest_regret(dist2, reach),
        beta=beta,
        horizon=horizon,
        speed_sq=float(a_h @ a_h),
        max_speed=max_speed,
    )
    return posterior


def _log_update(
    log_belief: FloatArray,
    diff: FloatArray,
    a_h: FloatArray,
    regret: FloatArray,
    *,
    beta: float,
    horizon: float,
    speed_sq: float,
    max_speed: float,
) -> tuple[FloatArray, FloatArray]:
    """The posterior's logarithm and the posterior, from the prior's logarithm (-inf for 0).

    ``diff`` is g - s (G, D), ``regret`` is Q_g(s, a_g) - Q_g(s, 0) (G,) and ``speed_sq`` is
    |a_h|^2. Since Q_g(s, a_h) - Q_g(s, 0) = 2 horizon (g - s).a_h - horizon^2 |a_h|^2, the
    log-posterior is, up to the constant c = beta horizon^2 |a_h|^2 that normalisation removes,
    log b(g) + 2 beta horizon (g - s).a_h - beta regret_g: one matrix-vector product.

    Exponentiating needs no shift by the maximum when nothing can overflow: the log-prior is
    normalised (largest entry <= 0) and, for a command inside the speed ball, every
    beta [Q_g(s, a_h) - Q_g(s, a_g)] <= 0 because a_g is the best action in the ball, so every
    entry is <= c. Otherwise (a command outside the ball, c > 700, or a sum that underflowed)
    the largest entry is subtracted first and the largest term is exp(0) = 1. So the result is
    never NaN or all zero, and the stored logarithm stays finite where the posterior underflows
    to 0, so such a goal can still recover.
    """
    log_post = diff.dot(a_h)
    log_post *= 2.0 * beta * horizon
    log_post -= beta * regret
    log_post += log_belief
    safe = speed_sq <= max_speed * max_speed and beta * horizon * horizon * speed_sq <= 700.0
    if safe:
        posterior = np.exp(log_post)
        total = float(np.add.reduce(posterior))
    if not safe or not total > _SMALLEST_SAFE_TOTAL:
        log_post -= log_post.max()
        posterior = np.exp(log_post)
        total = float(np.add.reduce(posterior))  # >= 1: the largest term is exp(0)
    posterior /= total
    log_post -= math.log(total)
    return log_post, posterior


# Below this sum the largest posterior term may be denormal or zero: shift before normalising.
_SMALLEST_SAFE_TOTAL = 1e-250
