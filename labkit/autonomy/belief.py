"""Bayesian inference of the human's goal from their commands (Mullen et al., 2021, eqs. 3-4)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from labkit.autonomy import kernel
from labkit.autonomy._validate import (
    as_belief,
    as_state_and_goals,
    as_vector,
    check_belief_normaliser,
    check_nonnegative,
    check_positive,
)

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
    normaliser: str = "optimal_action",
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
    normaliser : str
        ``"optimal_action"`` (default): eqs. 3-4 as below; ``"no_action"``: the input's value
        against no action, :math:`Q_g(s, a_h) - Q_g(s, 0)`, as the original study's code had
        it (below).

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
    goals, which biases the belief toward nearer goals in the same direction. The original
    study's code measured the command against standing still instead,
    :math:`b'(g) \\propto b(g) \\exp(\\beta [Q_g(s, a_h) - Q_g(s, 0)])
    = b(g) \\exp(2 \\beta \\Delta\\, (g - s) \\cdot a_h)` after normalisation, which has no such
    bias (``normaliser="no_action"``).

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
    law = check_belief_normaliser(normaliser, "normaliser")
    reach = horizon * max_speed
    # Always an update (a deadband of -1): ignoring commands is SharedAutonomy's job.
    _, _, posterior, _, _, _, _ = kernel.infer(
        kernel.log_of(belief),
        belief,
        goals,
        s,
        a_h,
        beta,
        horizon,
        max_speed,
        reach,
        -1.0,
        1.0,
        0.0,
        kernel.ASSIST_MEAN_GOAL,  # the assistance is not used here
        kernel.CRIT_QUADRATIC,  # nor the criticality
        math.inf,  # nor the split clip's rotation reach
        np.zeros(s.shape[0], dtype=np.bool_),
        law,
    )
    return posterior  # type: ignore[no-any-return]
