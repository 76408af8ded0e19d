"""The task model of Mullen et al. (2021), §IV-A: transition, action values, optimal actions.

The state space is Euclidean with dimension D (metres, with orientation scaled to metres by the
protocol), actions are velocities (state units per second) and one step of the model lasts
``horizon`` seconds. The private helpers compute the intermediates that
:class:`~labkit.autonomy.SharedAutonomy` shares between the equations of one tick.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from labkit.autonomy._validate import as_actions, as_state_and_goals, as_vector, check_positive

__all__ = ["clip", "optimal_actions", "q_values", "transition"]

FloatArray = NDArray[np.float64]


def clip(v: ArrayLike, m: float) -> FloatArray:
    """Limit the Euclidean norm of a vector (or of each row) to ``m``.

    Parameters
    ----------
    v : array_like, shape (D,) or (K, D)
        Vector(s), e.g. velocities in m/s.
    m : float
        Largest allowed norm, > 0, in the units of ``v``.

    Returns
    -------
    numpy.ndarray, shape of ``v``
        ``v`` where its norm is at most ``m``, else ``v`` scaled onto the sphere of radius ``m``.

    Notes
    -----
    .. math::

        \\operatorname{clip}(v, m) = v \\cdot \\frac{m}{\\max(\\lVert v \\rVert, m)}

    which is :math:`v` when :math:`\\lVert v \\rVert \\le m` and :math:`v\\,m/\\lVert v\\rVert`
    otherwise, with no division by zero at :math:`v = 0`.

    Examples
    --------
    >>> from labkit.autonomy.model import clip
    >>> clip([3.0, 4.0], 1.0)
    array([0.6, 0.8])
    >>> clip([[0.1, 0.0], [0.0, 2.0]], 1.0)
    array([[0.1, 0. ],
           [0. , 1. ]])
    """
    array = np.asarray(v, dtype=np.float64)
    m = check_positive(m, "m")
    norm = np.sqrt(np.einsum("...i,...i->...", array, array))
    return array * (m / np.maximum(norm, m))[..., np.newaxis]


def transition(s: ArrayLike, a: ArrayLike, *, horizon: float) -> FloatArray:
    """The state after applying velocity ``a`` for ``horizon`` seconds.

    Parameters
    ----------
    s : array_like, shape (D,)
        State (metres).
    a : array_like, shape (D,) or (K, D)
        Action(s), velocities in m/s.
    horizon : float
        :math:`\\Delta`, the duration of one step of the model in seconds.

    Returns
    -------
    numpy.ndarray, shape of ``a``
        :math:`T(s, a)`.

    Notes
    -----
    .. math:: T(s, a) = s + \\Delta \\cdot a

    Examples
    --------
    >>> from labkit.autonomy.model import transition
    >>> transition([0.0, 1.0], [0.1, 0.0], horizon=2.0)
    array([0.2, 1. ])
    """
    s = as_vector(s, "s")
    a = as_actions(a, "a", s.shape[0])
    return s + check_positive(horizon, "horizon") * a


def q_values(s: ArrayLike, actions: ArrayLike, goals: ArrayLike, *, horizon: float) -> FloatArray:
    """The value of each action for each goal: minus the squared distance left after the step.

    Parameters
    ----------
    s : array_like, shape (D,)
        State (metres).
    actions : array_like, shape (D,) or (K, D)
        One action or K actions (m/s).
    goals : array_like, shape (G, D)
        Candidate goals (metres).
    horizon : float
        :math:`\\Delta` in seconds.

    Returns
    -------
    numpy.ndarray, shape (G,) or (K, G)
        :math:`Q_g(s, a)` in square metres; (G,) for one action, (K, G) for K actions.

    Notes
    -----
    The closed-form value used in the paper's user study:

    .. math:: Q_g(s, a) = -\\lVert T(s, a) - g \\rVert^2, \\qquad T(s, a) = s + \\Delta a

    References
    ----------
    Mullen, J. F., Mosier, J., Chakrabarti, S., Chen, A., White, T., & Losey, D. P. (2021).
    Communicating inferred goals with passive augmented reality and active haptic feedback.
    IEEE Robotics and Automation Letters, 6(4), 8522-8529.

    Examples
    --------
    >>> import numpy as np
    >>> from labkit.autonomy import q_values
    >>> goals = np.array([[1.0, 0.0], [0.0, 1.0]])
    >>> q_values(np.zeros(2), [0.5, 0.0], goals, horizon=1.0)
    array([-0.25, -1.25])
    >>> q_values(np.zeros(2), [[0.5, 0.0], [0.0, 0.0]], goals, horizon=1.0)
    array([[-0.25, -1.25],
           [-1.  , -1.  ]])
    """
    s, goals = as_state_and_goals(s, goals)
    actions = as_actions(actions, "actions", s.shape[0])
    horizon = check_positive(horizon, "horizon")
    reached = s + horizon * actions  # (D,) or (K, D)
    gap = reached[..., np.newaxis, :] - goals  # (G, D) or (K, G, D)
    return -np.einsum("...i,...i->...", gap, gap)


def optimal_actions(
    s: ArrayLike, goals: ArrayLike, *, horizon: float, max_speed: float
) -> FloatArray:
    """The best action for each goal on its own: straight at it, no faster than ``max_speed``.

    Parameters
    ----------
    s : array_like, shape (D,)
        State (metres).
    goals : array_like, shape (G, D)
        Candidate goals (metres).
    horizon : float
        :math:`\\Delta` in seconds.
    max_speed : float
        :math:`v_{max}`, the largest action norm in m/s.

    Returns
    -------
    numpy.ndarray, shape (G, D)
        :math:`a_g` for every goal, in m/s.

    Notes
    -----
    :math:`a_g` maximises :math:`Q_g(s, a)` over the ball :math:`\\lVert a \\rVert \\le v_{max}`:

    .. math:: a_g = \\operatorname{clip}\\left(\\frac{g - s}{\\Delta}, v_{max}\\right)

    so :math:`Q_g(s, a_g) = -\\max(0, \\lVert g - s \\rVert - \\Delta v_{max})^2`. A goal equal
    to the state gives :math:`a_g = 0`.

    References
    ----------
    Mullen, J. F., Mosier, J., Chakrabarti, S., Chen, A., White, T., & Losey, D. P. (2021).
    Communicating inferred goals with passive augmented reality and active haptic feedback.
    IEEE Robotics and Automation Letters, 6(4), 8522-8529.

    Examples
    --------
    >>> import numpy as np
    >>> from labkit.autonomy import optimal_actions
    >>> goals = np.array([[1.0, 0.0], [0.0, 0.05], [0.0, 0.0]])
    >>> optimal_actions(np.zeros(2), goals, horizon=1.0, max_speed=0.1)
    array([[0.1 , 0.  ],
           [0.  , 0.05],
           [0.  , 0.  ]])
    """
    s, goals = as_state_and_goals(s, goals)
    horizon = check_positive(horizon, "horizon")
    reach = horizon * check_positive(max_speed, "max_speed")
    diff, dist2 = _offsets(s, goals)
    return diff * (reach / np.maximum(np.sqrt(dist2), reach) / horizon)[:, np.newaxis]


if hasattr(np, "vecdot"):  # numpy >= 2: twice as fast as einsum on a (8, 6) array

    def _rowwise_sq_norm(rows: FloatArray) -> FloatArray:
        """The squared norm of each row of a 2-D array."""
        return np.vecdot(rows, rows)  # type: ignore[no-any-return]

else:  # pragma: no cover - numpy 1.26

    def _rowwise_sq_norm(rows: FloatArray) -> FloatArray:
        """The squared norm of each row of a 2-D array."""
        return np.einsum("ij,ij->i", rows, rows)


def _offsets(s: FloatArray, goals: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``g - s`` for every goal, (G, D), and its squared norm, (G,) (= -Q_g(s, 0))."""
    diff = goals - s
    return diff, _rowwise_sq_norm(diff)
