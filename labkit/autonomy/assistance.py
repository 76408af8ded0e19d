"""The robot's assistance and its blend with the human's command (Mullen et al., 2021, eqs. 1-2)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from labkit.autonomy import kernel
from labkit.autonomy._validate import (
    as_belief,
    as_state_and_goals,
    as_vector,
    check_assistance,
    check_fraction,
    check_positive,
)

__all__ = ["assistive_action", "blend"]

FloatArray = NDArray[np.float64]


def assistive_action(
    belief: ArrayLike,
    s: ArrayLike,
    goals: ArrayLike,
    *,
    horizon: float,
    max_speed: float,
    assistance: str = "mean_goal",
) -> FloatArray:
    """The robot's assistance: the action that is best in expectation over the belief.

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
    assistance : {"mean_goal", "per_goal"}
        The law: ``"mean_goal"`` (default) is eq. 2 below; ``"per_goal"`` averages each
        goal's own clipped action, as the original study's code did (see Notes).

    Returns
    -------
    numpy.ndarray, shape (D,)
        :math:`a_r` in m/s.

    Notes
    -----
    Eq. 2 of the paper with :math:`Q_g(s, a) = -\\lVert s + \\Delta a - g \\rVert^2`. Because
    :math:`\\sum_g b(g) = 1`, the expected value is, up to a constant, minus the squared distance
    of :math:`s + \\Delta a` to the belief-weighted mean goal, so the argmax over the ball is a
    projection:

    .. math::

        a_r = \\arg\\max_{\\lVert a \\rVert \\le v_{max}} \\sum_g b(g)\\, Q_g(s, a)
            = \\operatorname{clip}\\left(\\frac{\\sum_g b(g)\\, g - s}{\\Delta}, v_{max}\\right)

    The original study's code (``teleop_task*.py`` of Mullen et al.; the logged a_r is
    exactly this, ``protocols/CALIBRATION.md``) instead averaged each goal's own optimal
    action, ``assistance="per_goal"``:

    .. math::

        a_r = \\sum_g b(g)\\, \\operatorname{clip}\\left(\\frac{g - s}{\\Delta}, v_{max}\\right)

    The two agree when the belief is certain. Otherwise eq. 2 comes to rest at the mean goal,
    :math:`\\sum_g b(g)\\, g`, short of the likeliest goal by its share of the spread of the
    others, while the per-goal law's far goals pull with at most :math:`b(g)\\, v_{max}` each,
    so it comes to rest within :math:`\\Delta v_{max} (1 - b(g^*)) / b(g^*)` of a goal
    :math:`g^*` holding most of the belief (1.25 cm at :math:`b = 0.8`, 5 cm, 1 s).

    References
    ----------
    Javdani, S., Admoni, H., Pellegrinelli, S., Srinivasa, S. S., & Bagnell, J. A. (2018).
    Shared autonomy via hindsight optimization for teleoperation and teaming. The International
    Journal of Robotics Research, 37(7), 717-742.

    Examples
    --------
    Two shelves one above the other, both 0.6 m ahead: with an even belief the robot heads
    between them, at its top speed.

    >>> import numpy as np
    >>> from labkit.autonomy import assistive_action
    >>> goals = np.array([[0.6, 0.0, 0.5], [0.6, 0.0, 0.2]])
    >>> assistive_action([0.5, 0.5], [0.0, 0.0, 0.35], goals, horizon=1.0, max_speed=0.1).round(12)
    array([0.1, 0. , 0. ])
    """
    s, goals = as_state_and_goals(s, goals)
    belief = as_belief(belief, goals.shape[0])
    horizon = check_positive(horizon, "horizon")
    reach = horizon * check_positive(max_speed, "max_speed")
    a_r, _ = kernel.at_rest(belief, s, goals, horizon, reach, check_assistance(assistance))
    return a_r  # type: ignore[no-any-return]


def blend(a_h: ArrayLike, a_r: ArrayLike, *, alpha: float) -> FloatArray:
    """Linear arbitration between the human's command and the robot's assistance.

    Parameters
    ----------
    a_h : array_like, shape (D,)
        The human's command (m/s).
    a_r : array_like, shape (D,)
        The robot's assistance (m/s).
    alpha : float
        :math:`\\alpha \\in [0, 1]`, the robot's share; the paper used 0.4.

    Returns
    -------
    numpy.ndarray, shape (D,)
        :math:`a`, the command sent to the robot (m/s).

    Notes
    -----
    Eq. 1 of the paper:

    .. math:: a = (1 - \\alpha)\\, a_h + \\alpha\\, a_r

    References
    ----------
    Dragan, A. D., & Srinivasa, S. S. (2013). A policy-blending formalism for shared control.
    The International Journal of Robotics Research, 32(7), 790-805.

    Examples
    --------
    >>> from labkit.autonomy import blend
    >>> blend([0.1, 0.0], [0.0, 0.1], alpha=0.4)
    array([0.06, 0.04])
    """
    a_h = as_vector(a_h, "a_h")
    a_r = as_vector(a_r, "a_r", a_h.shape[0])
    alpha = check_fraction(alpha, "alpha")
    # Elementwise, so the same bits as the tick's own blend in labkit.autonomy.kernel.infer.
    return (1.0 - alpha) * a_h + alpha * a_r  # type: ignore[no-any-return]
