"""When to prompt: how much worse the assistance is than acting on the true goal (eq. 5)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from labkit.autonomy import kernel
from labkit.autonomy._validate import as_belief, as_state_and_goals, check_positive

__all__ = ["criticality"]

FloatArray = NDArray[np.float64]


def criticality(
    belief: ArrayLike, s: ArrayLike, goals: ArrayLike, *, horizon: float, max_speed: float
) -> float:
    """The expected loss of following the assistance instead of each goal's optimal action.

    Parameters
    ----------
    belief : array_like, shape (G,)
        :math:`b`, a probability distribution over the goals.
    s : array_like, shape (D,)
        State (metres).
    goals : array_like, shape (G, D)
        Candidate goals (metres).
    horizon : float
        :math:`\\Delta` in seconds.
    max_speed : float
        :math:`v_{max}` in m/s.

    Returns
    -------
    float
        :math:`C(s) \\ge 0` in square metres; the state is critical when :math:`C(s) > \\sigma`.

    Notes
    -----
    Eq. 5 of the paper, with :math:`a_r` from eq. 2 and :math:`a_g` the optimal action for
    goal :math:`g`:

    .. math:: C(s) = \\sum_g b(g) \\left[ Q_g(s, a_g) - Q_g(s, a_r) \\right]

    Every term is non-negative (:math:`a_g` maximises :math:`Q_g` over the ball that contains
    :math:`a_r`), so :math:`C` is clamped at 0 against rounding. It is 0 for a point-mass
    belief. With :math:`d_g = g - s`, :math:`R = \\Delta v_{max}` and the regret of standing
    still :math:`\\rho(d) = Q(a^*) - Q(0) = r'(2\\lVert d \\rVert - r')`,
    :math:`r' = \\min(\\lVert d \\rVert, R)`, the sum is evaluated in closed form as a Jensen
    gap:

    .. math:: C(s) = \\sum_g b(g)\\, \\rho(d_g) - \\rho\\Big(\\sum_g b(g)\\, d_g\\Big)

    References
    ----------
    Huang, S. H., Bhatia, K., Abbeel, P., & Dragan, A. D. (2018). Establishing appropriate trust
    via critical states. IEEE/RSJ International Conference on Intelligent Robots and Systems.

    Examples
    --------
    Two shelves one above the other: far away, heading between them costs little; in front of
    them, it costs about five times more.

    >>> import numpy as np
    >>> from labkit.autonomy import criticality
    >>> goals = np.array([[0.6, 0.0, 0.5], [0.6, 0.0, 0.2]])
    >>> far = criticality([0.5, 0.5], [0.0, 0.0, 0.35], goals, horizon=1.0, max_speed=0.1)
    >>> near = criticality([0.5, 0.5], [0.55, 0.0, 0.35], goals, horizon=1.0, max_speed=0.1)
    >>> round(far, 4), round(near, 4)
    (0.0037, 0.0191)
    >>> criticality([0.0, 1.0], [0.55, 0.0, 0.35], goals, horizon=1.0, max_speed=0.1)
    0.0
    """
    s, goals = as_state_and_goals(s, goals)
    belief = as_belief(belief, goals.shape[0])
    horizon = check_positive(horizon, "horizon")
    reach = horizon * check_positive(max_speed, "max_speed")
    _, crit = kernel.at_rest(belief, s, goals, horizon, reach)
    return float(crit)
