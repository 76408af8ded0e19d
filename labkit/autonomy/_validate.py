"""Checks on the inputs of the shared-autonomy mathematics, and the errors they raise.

The public functions validate everything they are given; :class:`SharedAutonomy` validates at
construction and in ``set_goals``/``reset`` so that its 1 kHz ``step`` does not have to.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from labkit.autonomy.kernel import ASSISTANCE_LAWS, BELIEF_NORMALISERS, CRITICALITY_LAWS
from labkit.errors import AutonomyError

__all__ = [
    "BeliefError",
    "NonFiniteError",
    "ParameterError",
    "ShapeError",
    "as_actions",
    "as_belief",
    "as_goals",
    "as_prompts",
    "as_state_and_goals",
    "as_vector",
    "check_fraction",
    "check_nonnegative",
    "check_positive",
    "check_threshold",
]

#: How far from 1 the sum of a belief may be before it is refused (rounding, not a re-weighting).
BELIEF_SUM_TOLERANCE = 1e-6


class ShapeError(AutonomyError):
    """An array argument has the wrong shape.

    Attributes
    ----------
    argument : str
        The parameter's name.
    expected : str
        The expected shape, e.g. ``"(G, D) = (8, 6)"``.
    actual : tuple of int
        The shape that was given.
    """

    def __init__(self, argument: str, expected: str, actual: tuple[int, ...]) -> None:
        self.argument = argument
        self.expected = expected
        self.actual = actual
        super().__init__(
            f"{argument}: expected shape {expected}, got {actual}; "
            f"pass {argument} with shape {expected}"
        )


class NonFiniteError(AutonomyError):
    """An argument contains NaN or an infinity."""

    def __init__(self, argument: str) -> None:
        self.argument = argument
        super().__init__(
            f"{argument}: expected finite numbers, found NaN or infinity; "
            f"check where {argument} was computed"
        )


class BeliefError(AutonomyError):
    """A belief (or prior) that is not a probability distribution over the goals."""

    def __init__(self, argument: str, problem: str) -> None:
        self.argument = argument
        super().__init__(
            f"{argument}: expected a probability distribution over the goals "
            f"(non-negative, summing to 1), but {problem}"
        )


class ParameterError(AutonomyError):
    """A scalar parameter (horizon, max_speed, beta, ...) outside its range."""

    def __init__(self, argument: str, expected: str, actual: object) -> None:
        self.argument = argument
        super().__init__(f"{argument}: expected {expected}, got {actual!r}")


def _float_array(value: ArrayLike, argument: str) -> NDArray[np.float64]:
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise AutonomyError(f"{argument}: expected an array of numbers, got {value!r}") from exc
    if not np.isfinite(array).all():
        raise NonFiniteError(argument)
    return array


def as_vector(value: ArrayLike, argument: str, d: int | None = None) -> NDArray[np.float64]:
    """A finite (D,) float array; ``d`` fixes D."""
    array = _float_array(value, argument)
    if array.ndim != 1 or array.shape[0] == 0 or (d is not None and array.shape[0] != d):
        raise ShapeError(argument, "(D,)" if d is None else f"(D,) = ({d},)", array.shape)
    return array


def as_goals(
    value: ArrayLike, argument: str = "goals", d: int | None = None
) -> NDArray[np.float64]:
    """A finite, C-contiguous (G, D) float array with G, D >= 1; ``d`` fixes D."""
    array = _float_array(value, argument)
    if (
        array.ndim != 2
        or array.shape[0] == 0
        or array.shape[1] == 0
        or (d is not None and array.shape[1] != d)
    ):
        expected = "(G, D)" if d is None else f"(G, D) = (G, {d})"
        raise ShapeError(argument, expected, array.shape)
    return np.ascontiguousarray(array)


def as_state_and_goals(
    s: ArrayLike, goals: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The state (D,) and the goals (G, D); the goals fix D."""
    goals = as_goals(goals)
    return as_vector(s, "s", goals.shape[1]), goals


def as_actions(value: ArrayLike, argument: str, d: int) -> NDArray[np.float64]:
    """A finite (D,) or (K, D) float array."""
    array = _float_array(value, argument)
    if array.ndim not in (1, 2) or array.shape[-1] != d or array.size == 0:
        raise ShapeError(argument, f"(D,) or (K, D) with D = {d}", array.shape)
    return array


def as_prompts(value: ArrayLike, d: int, argument: str = "prompts") -> NDArray[np.float64]:
    """A finite (U, 2, D) float array with U >= 1: each prompt is a pair of response actions."""
    array = _float_array(value, argument)
    if array.ndim != 3 or array.shape[0] == 0 or array.shape[1:] != (2, d):
        raise ShapeError(argument, f"(U, 2, D) with U >= 1 and D = {d}", array.shape)
    return array


def as_belief(value: ArrayLike, g: int, argument: str = "belief") -> NDArray[np.float64]:
    """A (G,) probability distribution, renormalised exactly (its sum may be off by rounding)."""
    array = _float_array(value, argument)
    if array.shape != (g,):
        raise ShapeError(argument, f"(G,) = ({g},)", array.shape)
    if (array < 0).any():
        raise BeliefError(argument, f"it has negative entries: {array.tolist()}")
    total = float(array.sum())
    if abs(total - 1.0) > BELIEF_SUM_TOLERANCE:
        raise BeliefError(argument, f"it sums to {total!r}; divide it by its sum")
    return array / total


def _as_float(value: object, argument: str) -> float:
    try:
        return float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError) as exc:
        raise ParameterError(argument, "a number", value) from exc


def check_positive(value: object, argument: str) -> float:
    """A finite number > 0."""
    number = _as_float(value, argument)
    if not (math.isfinite(number) and number > 0):
        raise ParameterError(argument, "a finite number > 0", value)
    return number


def check_nonnegative(value: object, argument: str, *, allow_inf: bool = False) -> float:
    """A number >= 0 (finite unless ``allow_inf``)."""
    number = _as_float(value, argument)
    if math.isnan(number) or number < 0 or (math.isinf(number) and not allow_inf):
        finite = "" if allow_inf else "finite "
        raise ParameterError(argument, f"a {finite}number >= 0", value)
    return number


def check_fraction(value: object, argument: str) -> float:
    """A number in [0, 1]."""
    number = _as_float(value, argument)
    if not 0.0 <= number <= 1.0:
        raise ParameterError(argument, "a number in [0, 1]", value)
    return number


def check_assistance(value: object, argument: str = "assistance") -> int:
    """The kernel's code of an assistance law named ``"mean_goal"`` or ``"per_goal"``."""
    if not isinstance(value, str) or value not in ASSISTANCE_LAWS:
        expected = " or ".join(repr(name) for name in ASSISTANCE_LAWS)
        raise ParameterError(argument, f"{expected} (the assistance law)", value)
    return ASSISTANCE_LAWS[value]


def check_criticality(value: object, argument: str = "criticality") -> int:
    """The kernel's code of a criticality named ``"quadratic"`` or ``"distance"``."""
    if not isinstance(value, str) or value not in CRITICALITY_LAWS:
        expected = " or ".join(repr(name) for name in CRITICALITY_LAWS)
        raise ParameterError(argument, f"{expected} (the criticality)", value)
    return CRITICALITY_LAWS[value]


def check_belief_normaliser(value: object, argument: str = "belief_normaliser") -> int:
    """The kernel's code of a belief normaliser named ``"optimal_action"`` or ``"no_action"``."""
    if not isinstance(value, str) or value not in BELIEF_NORMALISERS:
        expected = " or ".join(repr(name) for name in BELIEF_NORMALISERS)
        raise ParameterError(
            argument, f"{expected} (what the belief update measures against)", value
        )
    return BELIEF_NORMALISERS[value]


def check_threshold(value: object, argument: str) -> float:
    """Any number but NaN (an infinite threshold means always or never)."""
    number = _as_float(value, argument)
    if math.isnan(number):
        raise ParameterError(argument, "a number (not NaN)", value)
    return number
