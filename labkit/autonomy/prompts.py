"""Which prompt to give: the expected information gain of each prompt's answer (eqs. 6-8)."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from labkit.autonomy import kernel
from labkit.autonomy._validate import (
    as_belief,
    as_prompts,
    as_state_and_goals,
    check_nonnegative,
    check_positive,
)

__all__ = ["TIE_TOLERANCE_BITS", "distance_information_gain", "information_gain", "select_prompt"]

FloatArray = NDArray[np.float64]

#: Gains closer than this to the best count as ties (and the lowest index wins). The gain is a
#: difference of entropies of about 1 bit, so its rounding error is about 1e-16 bit times G;
#: closer gains cannot be told apart.
TIE_TOLERANCE_BITS = 1e-13


def information_gain(
    belief: ArrayLike,
    s: ArrayLike,
    goals: ArrayLike,
    prompts: ArrayLike,
    *,
    beta: float,
    horizon: float,
) -> FloatArray:
    """The expected information about the goal, in bits, from the answer to each prompt.

    Parameters
    ----------
    belief : array_like, shape (G,)
        :math:`b`, a probability distribution over the goals.
    s : array_like, shape (D,)
        State (metres).
    goals : array_like, shape (G, D)
        Candidate goals (metres).
    prompts : array_like, shape (U, 2, D)
        Each prompt :math:`u` as the pair of actions (m/s) a participant would answer it with,
        e.g. up and down at the prompt speed.
    beta : float
        :math:`\\beta \\ge 0`, the rationality of the response model.
    horizon : float
        :math:`\\Delta` in seconds.

    Returns
    -------
    numpy.ndarray, shape (U,)
        :math:`I(g; a_h \\mid u)` in bits for each prompt, in :math:`[0, 1]` (an answer with
        two options carries at most one bit); 0 for a point-mass belief.

    Notes
    -----
    The response model (eq. 8) is Boltzmann-rational over the prompt's two actions:

    .. math::

        P(a \\mid u, s, g) = \\frac{e^{\\beta Q_g(s, a)}}{\\sum_{a' \\in u} e^{\\beta Q_g(s, a')}}

    and the gain (eqs. 6-7, with the prime on the inner sum that the printed eq. 7 drops) is

    .. math::

        I(u) = \\sum_{a \\in u} \\sum_g b(g)\\, P(a \\mid u, s, g)
               \\log_2 \\frac{P(a \\mid u, s, g)}{\\sum_{g'} b(g')\\, P(a \\mid u, s, g')}

    evaluated as the entropy of the answer minus its expected entropy given the goal. For two
    actions :math:`P` is a logistic function of
    :math:`\\beta [Q_g(s, a_1) - Q_g(s, a_2)] = \\beta [2\\Delta (a_1 - a_2)\\cdot(g - s) -
    \\Delta^2 (\\lVert a_1 \\rVert^2 - \\lVert a_2 \\rVert^2)]`, computed with ``tanh`` so that
    any :math:`\\beta\\,\\Delta Q` is safe.

    References
    ----------
    Biyik, E., Losey, D. P., Palan, M., Landolfi, N. C., Shevchuk, G., & Sadigh, D. (2022).
    Learning reward functions from diverse sources of human feedback: Optimally integrating
    demonstrations and preferences. The International Journal of Robotics Research, 41(1).

    Examples
    --------
    In front of two shelves one above the other, asking "up or down?" is informative; asking
    "left or right?" is not.

    >>> import numpy as np
    >>> from labkit.autonomy import information_gain
    >>> goals = np.array([[0.6, 0.0, 0.5], [0.6, 0.0, 0.2]])
    >>> up_down = [[0.0, 0.0, 0.1], [0.0, 0.0, -0.1]]
    >>> left_right = [[0.0, 0.1, 0.0], [0.0, -0.1, 0.0]]
    >>> information_gain([0.5, 0.5], [0.55, 0.0, 0.35], goals, [up_down, left_right],
    ...                  beta=100.0, horizon=1.0).round(3)
    array([0.975, 0.   ])
    """
    s, goals = as_state_and_goals(s, goals)
    belief = as_belief(belief, goals.shape[0])
    prompts = as_prompts(prompts, s.shape[0])
    beta = check_nonnegative(beta, "beta")
    horizon = check_positive(horizon, "horizon")
    weights, offsets = _prompt_coefficients(prompts, beta=beta, horizon=horizon)
    return kernel.information_gain(belief, goals, s, weights, offsets)  # type: ignore[no-any-return]


def select_prompt(
    belief: ArrayLike,
    s: ArrayLike,
    goals: ArrayLike,
    prompts: ArrayLike,
    *,
    beta: float,
    horizon: float,
) -> int:
    """The index of the most informative prompt (ties: the lowest index).

    Parameters
    ----------
    belief, s, goals, prompts, beta, horizon
        As for :func:`information_gain`.

    Returns
    -------
    int
        :math:`u^* = \\arg\\max_u I(u)`, an index into ``prompts``. Gains within
        :data:`TIE_TOLERANCE_BITS` of the best are ties, and the lowest index among them wins.

    Notes
    -----
    Eq. 6 of the paper: the prompt whose answer greedily maximises the expected information gain
    about the goal,

    .. math:: u^* = \\arg\\max_{u \\in \\mathcal{U}} I(g; a_h \\mid u, s, b)

    References
    ----------
    Mullen, J. F., Mosier, J., Chakrabarti, S., Chen, A., White, T., & Losey, D. P. (2021).
    Communicating inferred goals with passive augmented reality and active haptic feedback.
    IEEE Robotics and Automation Letters, 6(4), 8522-8529.

    Examples
    --------
    >>> import numpy as np
    >>> from labkit.autonomy import select_prompt
    >>> goals = np.array([[0.6, 0.0, 0.5], [0.6, 0.0, 0.2]])
    >>> prompts = [[[0.0, 0.1, 0.0], [0.0, -0.1, 0.0]],   # left / right
    ...            [[0.0, 0.0, 0.1], [0.0, 0.0, -0.1]]]   # up / down
    >>> select_prompt([0.5, 0.5], [0.55, 0.0, 0.35], goals, prompts, beta=0.1, horizon=1.0)
    1
    >>> select_prompt([0.0, 1.0], [0.55, 0.0, 0.35], goals, prompts, beta=0.1, horizon=1.0)
    0
    """
    return _best_prompt(information_gain(belief, s, goals, prompts, beta=beta, horizon=horizon))


def distance_information_gain(
    belief: FloatArray,
    s: FloatArray,
    goals: FloatArray,
    prompts: FloatArray,
    *,
    beta: float,
    horizon: float,
) -> FloatArray:
    """Bits per prompt (eqs. 6-8) with the original study's code's Q: minus the distance to go.

    Parameters
    ----------
    belief : numpy.ndarray, shape (G,)
        A normalised belief.
    s : numpy.ndarray, shape (D,)
        State (metres).
    goals : numpy.ndarray, shape (G, D)
        Goals (metres).
    prompts : numpy.ndarray, shape (U, 2, D)
        Each prompt's two answers (m/s).
    beta, horizon : float
        :math:`\\beta \\ge 0` (per metre) and :math:`\\Delta > 0` (s), checked by the caller.

    Returns
    -------
    numpy.ndarray, shape (U,)
        :math:`I(g; a_h \\mid u)` in bits, in [0, 1].

    Notes
    -----
    As :func:`information_gain`, with :math:`Q_g(s, a) = -\\lVert g - s - \\Delta a \\rVert`
    (``cost_to_go`` of the original code, ``teleop_utils.py``) in eq. 8:
    :math:`P(a_1 \\mid u, s, g) = \\tfrac12 (1 + \\tanh h_{ug})`,
    :math:`h_{ug} = \\tfrac{\\beta}{2} (\\lVert g - s - \\Delta a_2 \\rVert - \\lVert g - s -
    \\Delta a_1 \\rVert)`, and :math:`I_u = H_2(\\sum_g b_g P_{ug}) - \\sum_g b_g H_2(P_{ug})`.
    Its response weighs each goal by the direction to it, not by its distance as the quadratic
    Q does, so near a close goal the two models can choose different prompts.
    """
    d = goals - s  # (G, D)
    to_go = np.linalg.norm(d[None, None, :, :] - horizon * prompts[:, :, None, :], axis=3)
    p_first = 0.5 + 0.5 * np.tanh(0.5 * beta * (to_go[:, 1] - to_go[:, 0]))  # (U, G)
    answer = p_first @ belief
    bits = _entropy_bits(answer) - _entropy_bits(p_first) @ belief
    return np.asarray(np.clip(bits, 0.0, 1.0), dtype=np.float64)


def _entropy_bits(p: FloatArray) -> FloatArray:
    """The binary entropy :math:`H_2(p)` in bits, elementwise (0 at p = 0 and p = 1)."""
    q = np.clip(p, 1e-300, 1.0)
    r = np.clip(1.0 - p, 1e-300, 1.0)
    return np.asarray(-(p * np.log2(q) + (1.0 - p) * np.log2(r)), dtype=np.float64)


def _prompt_coefficients(
    prompts: FloatArray, *, beta: float, horizon: float
) -> tuple[FloatArray, FloatArray]:
    """Per prompt, ``w`` (U, D) and ``c`` (U,) with beta (Q_1 - Q_2) / 2 = w . (g - s) - c.

    Depends only on the prompts and the parameters, so :class:`SharedAutonomy` computes it once.
    """
    first, second = prompts[:, 0, :], prompts[:, 1, :]
    weights = beta * horizon * (first - second)
    offsets = (
        0.5 * beta * horizon * horizon * (kernel.row_sq_norms(first) - kernel.row_sq_norms(second))
    )
    return np.ascontiguousarray(weights), offsets


def _best_prompt(bits: FloatArray) -> int:
    """The lowest index among the gains within :data:`TIE_TOLERANCE_BITS` of the best."""
    gains = bits.tolist()  # U is small: plain floats are faster than numpy reductions
    good_enough = max(gains) - TIE_TOLERANCE_BITS
    return next(index for index, gain in enumerate(gains) if gain >= good_enough)
