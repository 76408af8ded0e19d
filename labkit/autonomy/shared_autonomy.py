"""The belief over one trial, and one control tick of shared autonomy with active prompts.

:class:`SharedAutonomy` runs the paper's equations in the order of ARCHITECTURE.md, once per
control tick (1 kHz in a study), sharing the intermediates between them. Its inputs are checked
once, when they are given (construction, :meth:`~SharedAutonomy.set_goals`,
:meth:`~SharedAutonomy.reset`); :meth:`~SharedAutonomy.step` only checks shapes and that the
tick's results are finite, and keeps its state unchanged when they are not. The arithmetic of a
tick is :mod:`labkit.autonomy.kernel`'s, the one implementation of eqs. 1-8 (the public
functions of this package call it too), so a tick gives the same bits on every CPU.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from labkit.autonomy import kernel
from labkit.autonomy._validate import (
    NonFiniteError,
    ParameterError,
    ShapeError,
    as_belief,
    as_goals,
    as_prompts,
    check_assistance,
    check_belief_normaliser,
    check_criticality,
    check_fraction,
    check_nonnegative,
    check_positive,
    check_threshold,
)
from labkit.autonomy.prompts import (
    _best_prompt,
    _prompt_coefficients,
    distance_information_gain,
)

__all__ = ["AutonomyParameters", "SharedAutonomy", "Tick"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True, slots=True)
class Tick:
    """What one control tick inferred and commanded.

    ``belief`` is read-only (it is the autonomy's state until the next update); the other arrays
    are fresh each tick and belong to the caller.

    Attributes
    ----------
    t : float
        The tick's time in seconds, as given to :meth:`SharedAutonomy.step`.
    belief : numpy.ndarray, shape (G,)
        The belief after this tick's update.
    a_r : numpy.ndarray, shape (D,)
        The robot's assistance (m/s), eq. 2.
    a : numpy.ndarray, shape (D,)
        The blended command sent to the robot (m/s), eq. 1.
    criticality : float
        :math:`C(s) \\ge 0`, eq. 5: square metres, or metres for the ``"distance"``
        criticality.
    critical : bool
        ``criticality > sigma``.
    prompt : int or None
        The index of the prompt to give now (eq. 6), or None: a prompt is chosen only on a
        critical tick at least ``refractory_s`` after the previous prompt, and given only if
        the criticality also exceeds that prompt's own threshold and (with ``prompt_once``)
        it was not given before.
    information_gain : numpy.ndarray of shape (U,), or None
        Bits per prompt (eqs. 6-8) when a prompt was chosen, else None.
    updated : bool
        Whether the belief was updated, i.e. the command exceeded the input deadband.
    """

    t: float
    belief: FloatArray
    a_r: FloatArray
    a: FloatArray
    criticality: float
    critical: bool
    prompt: int | None
    information_gain: FloatArray | None
    updated: bool


@dataclass(frozen=True, slots=True)
class AutonomyParameters:
    r"""The checked parameters of a :class:`SharedAutonomy` (see its docstring for each).

    ``reach`` is :math:`\Delta v_{max}` (metres) and ``deadband_sq`` the input deadband
    squared (m²/s²), the forms :func:`labkit.autonomy.kernel.infer` takes.
    """

    alpha: float
    beta: float
    horizon: float
    max_speed: float
    reach: float
    deadband_sq: float
    sigma: float
    refractory_s: float
    assistance: str = "mean_goal"
    criticality: str = "quadratic"
    rot_reach: float = math.inf
    split_rotation: bool = False
    belief_normaliser: str = "optimal_action"

    @property
    def law(self) -> int:
        """The assistance law's code for :func:`labkit.autonomy.kernel.infer`."""
        if self.split_rotation:
            return kernel.ASSIST_PER_GOAL_SPLIT
        return check_assistance(self.assistance)

    @property
    def crit_law(self) -> int:
        """The criticality's code for :func:`labkit.autonomy.kernel.infer`."""
        return check_criticality(self.criticality)

    @property
    def belief_law(self) -> int:
        """The belief normaliser's code for :func:`labkit.autonomy.kernel.infer`."""
        return check_belief_normaliser(self.belief_normaliser)


class SharedAutonomy:
    """Goal inference, assistance, criticality and prompt choice over one trial.

    Parameters
    ----------
    goals : array_like, shape (G, D)
        The candidate goals' targets (metres); see :meth:`set_goals` for moving goals.
    alpha : float
        :math:`\\alpha \\in [0, 1]`, the robot's share of the command (eq. 1).
    beta : float
        :math:`\\beta \\ge 0` per belief update, i.e. per tick (eqs. 3-4; and eq. 8's prompt
        choice unless ``prompt_beta`` is given).
    horizon : float
        :math:`\\Delta` in seconds.
    max_speed : float
        :math:`v_{max}` in m/s.
    deadband : float
        The input deadband in m/s: the belief is updated only when :math:`\\lVert a_h \\rVert`
        exceeds it.
    sigma : float
        :math:`\\sigma`, the criticality threshold in the criticality's unit (square metres;
        metres for ``"distance"``); ``-inf`` makes every tick critical, ``inf`` none.
    prompts : array_like, shape (U, 2, D)
        The prompts, each as its pair of response actions (m/s), U >= 1.
    refractory_s : float
        The least time in seconds between two prompts (may be ``inf``: prompt once).
    prior : array_like, shape (G,), optional
        The belief at the start and after :meth:`reset`; uniform by default.
    assistance : {"mean_goal", "per_goal"}
        The assistance law (:func:`~labkit.autonomy.assistive_action`): eq. 2 by default, or
        each goal's clipped action averaged, as the original study's code did.
    criticality : {"quadratic", "distance"}
        :math:`C(s)` (:func:`~labkit.autonomy.criticality`): eq. 5 with the quadratic Q by
        default, or the original study's code's loss in distance to go,
        :math:`\\sum_g b(g) [\\lVert g - s - \\Delta a_r \\rVert - \\lVert g - s - \\Delta a_g
        \\rVert]` (metres).
    prompt_sigma : array_like, shape (U,), optional
        Each prompt's own threshold, ``sigma`` for every prompt by default: a prompt is chosen
        on a tick whose :math:`C(s)` exceeds the lowest of them and given only when it exceeds
        the chosen prompt's (the original's rotation prompt needed 0.15 where the others needed
        0.04).
    prompt_once : bool
        Give each prompt at most once (the original code's trigger flags); a chosen prompt
        that was given before is not given again.
    rotation_max_speed : float, optional
        :math:`\\omega_{max}`, in the state's rotation units per second: with the
        ``"per_goal"`` law and the ``"distance"`` criticality, each goal's action clips its
        rotation components (``rotation``) at this speed apart from its translation at
        ``max_speed``, as the original study's Placing code did (0.25 rad/s beside 0.05 m/s;
        :func:`labkit.autonomy.kernel.infer`). None (default): one clip of the whole action.
    rotation : array_like of bool, shape (D,), optional
        Which state components are rotations (:attr:`labkit.protocol.tasks.Task.rotation_mask`);
        none by default. Read only with ``rotation_max_speed``.
    prompt_beta : float, optional
        :math:`\\beta_u \\ge 0`, the rationality of the prompts' response model (eq. 8's
        information gain) where it differs from the belief update's ``beta`` (the original
        study's ``sorting_certain`` learned nothing from input, :math:`\\beta = 0`, but chose
        its prompts as Sorting does); by default ``beta``.
    belief_normaliser : str, optional
        What the belief update measures the input's value against: ``"optimal_action"``
        (default), eq. 3-4's :math:`Q_g(s, a_h) - Q_g(s, a_g)`; ``"no_action"``,
        :math:`Q_g(s, a_h) - Q_g(s, 0)`, as the original study's code did, which leaves out
        eq. 3-4's penalty on distant goals (:func:`labkit.autonomy.kernel.infer`).

    Notes
    -----
    One :meth:`step` does, in this order: the belief update (only if
    :math:`\\lVert a_h \\rVert >` ``deadband``; never from :math:`a_r`), then :math:`a_r`,
    :math:`a` and :math:`C(s)` from the updated belief, then, only on a critical tick with
    :math:`t - t_{last\\,prompt} \\ge` ``refractory_s``, the information gain and the prompt.
    It is deterministic: the same calls give the same ticks.

    References
    ----------
    Mullen, J. F., Mosier, J., Chakrabarti, S., Chen, A., White, T., & Losey, D. P. (2021).
    Communicating inferred goals with passive augmented reality and active haptic feedback.
    IEEE Robotics and Automation Letters, 6(4), 8522-8529.

    Examples
    --------
    The paper's running example: a robot carries a cup toward two shelves, one above the other,
    and the human has not said which. Far from the shelves heading between them is nearly as
    good as heading to either, so the state is not critical; in front of them it is, and the
    robot asks "up or down?".

    >>> import numpy as np
    >>> from labkit.autonomy import SharedAutonomy
    >>> shelves = np.array([[0.6, 0.0, 0.5], [0.6, 0.0, 0.2]])   # top, bottom (metres)
    >>> prompts = np.array([[[0, 0.1, 0], [0, -0.1, 0]],         # left_right
    ...                     [[0, 0, 0.1], [0, 0, -0.1]]])        # up_down
    >>> sa = SharedAutonomy(shelves, alpha=0.4, beta=0.1, horizon=1.0, max_speed=0.1,
    ...                     deadband=0.01, sigma=0.01, prompts=prompts, refractory_s=2.0)
    >>> far = sa.step(0.0, np.array([0.0, 0.0, 0.35]), np.zeros(3))
    >>> far.critical, far.prompt, far.a_r.round(12)
    (False, None, array([0.1, 0. , 0. ]))
    >>> near = sa.step(6.0, np.array([0.55, 0.0, 0.35]), np.zeros(3))
    >>> near.critical, near.prompt
    (True, 1)
    >>> sa.step(6.001, np.array([0.55, 0.0, 0.35]), np.zeros(3)).prompt is None  # refractory
    True

    Half a second of "down" at 1 kHz moves the belief to the bottom shelf:

    >>> for i in range(500):
    ...     tick = sa.step(6.002 + i / 1000, np.array([0.55, 0.0, 0.35]), np.array([0, 0, -0.1]))
    >>> tick.belief.round(3), tick.updated
    (array([0.047, 0.953]), True)
    """

    def __init__(
        self,
        goals: ArrayLike,
        *,
        alpha: float,
        beta: float,
        horizon: float,
        max_speed: float,
        deadband: float,
        sigma: float,
        prompts: ArrayLike,
        refractory_s: float,
        prior: ArrayLike | None = None,
        assistance: str = "mean_goal",
        criticality: str = "quadratic",
        prompt_sigma: ArrayLike | None = None,
        prompt_once: bool = False,
        rotation_max_speed: float | None = None,
        rotation: ArrayLike | None = None,
        prompt_beta: float | None = None,
        belief_normaliser: str = "optimal_action",
    ) -> None:
        self._goals = _read_only(as_goals(goals).copy())
        g, d = self._goals.shape
        self._alpha = check_fraction(alpha, "alpha")
        self._beta = check_nonnegative(beta, "beta")
        self._prompt_beta = (
            self._beta if prompt_beta is None else check_nonnegative(prompt_beta, "prompt_beta")
        )
        self._horizon = check_positive(horizon, "horizon")
        self._max_speed = check_positive(max_speed, "max_speed")
        self._reach = self._horizon * self._max_speed
        self._deadband = check_nonnegative(deadband, "deadband")
        self._deadband_sq = self._deadband * self._deadband
        self._sigma = check_threshold(sigma, "sigma")
        self._prompts = _read_only(as_prompts(prompts, d).copy())
        self._refractory_s = check_nonnegative(refractory_s, "refractory_s", allow_inf=True)
        self._law = check_assistance(assistance)
        self._assistance = assistance
        self._crit_law = check_criticality(criticality)
        self._criticality = criticality
        self._belief_law = check_belief_normaliser(belief_normaliser)
        self._belief_normaliser = belief_normaliser
        self._rotation = np.zeros(d, dtype=np.bool_)
        self._rot_reach = math.inf
        if rotation_max_speed is not None:
            if assistance != "per_goal" or criticality != "distance":
                raise ParameterError(
                    "rotation_max_speed",
                    "the 'per_goal' assistance and the 'distance' criticality with it",
                    (assistance, criticality),
                )
            self._rot_reach = self._horizon * check_positive(
                rotation_max_speed, "rotation_max_speed"
            )
            if rotation is not None:
                mask = np.asarray(rotation, dtype=np.bool_)
                if mask.shape != (d,):
                    raise ShapeError("rotation", f"(D,) = ({d},)", mask.shape)
                self._rotation = mask.copy()
            if self._rotation.any():
                self._law = kernel.ASSIST_PER_GOAL_SPLIT
        self._rotation.setflags(write=False)
        u = self._prompts.shape[0]
        thresholds = np.full(u, self._sigma) if prompt_sigma is None else np.asarray(prompt_sigma)
        if thresholds.shape != (u,):
            raise ShapeError("prompt_sigma", f"(U,) = ({u},)", thresholds.shape)
        self._prompt_sigma = [check_threshold(v, "prompt_sigma") for v in thresholds.tolist()]
        self._prompt_gate = min(self._prompt_sigma, default=math.inf)
        self._prompt_once = bool(prompt_once)
        self._given: set[int] = set()
        self._prompt_weights, self._prompt_offsets = _prompt_coefficients(
            self._prompts, beta=self._prompt_beta, horizon=self._horizon
        )
        self._prior = _read_only(
            np.full(g, 1.0 / g) if prior is None else as_belief(prior, g, "prior")
        )
        self._vector_shape = (d,)
        self._last_prompt_t = -math.inf
        self._log_belief: FloatArray
        self._belief: FloatArray
        self._set_belief(self._prior)

    @property
    def belief(self) -> FloatArray:
        """The current belief over the goals, (G,), read-only."""
        return self._belief

    @property
    def log_belief(self) -> FloatArray:
        """The belief's logarithm, (G,): the state the next update starts from (finite where
        the belief underflowed to 0, so that goal can recover; -inf where the prior ruled a
        goal out). Do not modify it."""
        return self._log_belief

    @property
    def parameters(self) -> AutonomyParameters:
        """The parameters, checked, in the forms the tick uses."""
        return AutonomyParameters(
            self._alpha,
            self._beta,
            self._horizon,
            self._max_speed,
            self._reach,
            self._deadband_sq,
            self._sigma,
            self._refractory_s,
            self._assistance,
            self._criticality,
            self._rot_reach,
            self._law == kernel.ASSIST_PER_GOAL_SPLIT,
            self._belief_normaliser,
        )

    @property
    def rotation(self) -> NDArray[np.bool_]:
        """Which state components the split clip treats as rotations, (D,) bool, read-only."""
        return self._rotation

    def restore(
        self, log_belief: FloatArray, belief: FloatArray, goals: FloatArray | None = None
    ) -> None:
        """Take the state that ticks run elsewhere left: the belief, its logarithm, the goals.

        For a fast path that ran this autonomy's own ticks (with
        :func:`labkit.autonomy.kernel.infer`, as :meth:`step` does); the arrays are copied and
        trusted as they are, not checked (``belief`` normalised, ``goals`` of shape (G, D)).
        """
        self._log_belief = np.array(log_belief, dtype=np.float64)
        self._belief = _read_only(np.array(belief, dtype=np.float64))
        if goals is not None:
            self._goals = _read_only(np.array(goals, dtype=np.float64))

    @property
    def goals(self) -> FloatArray:
        """The current goal targets, (G, D), read-only."""
        return self._goals

    @property
    def prompts(self) -> FloatArray:
        """The prompts' response actions, (U, 2, D), read-only."""
        return self._prompts

    @property
    def prompt_gate(self) -> float:
        """The criticality a tick must exceed for a prompt to be chosen: the lowest of the
        prompts' thresholds."""
        return self._prompt_gate

    @property
    def can_prompt(self) -> bool:
        """False once no prompt can be given again (``prompt_once`` and every prompt given)."""
        return not (self._prompt_once and len(self._given) == self._prompts.shape[0])

    @property
    def last_prompt_t(self) -> float | None:
        """The time in seconds of the last prompt, or None before the first."""
        return None if self._last_prompt_t == -math.inf else self._last_prompt_t

    def alert_prompt(self, s: FloatArray, criticality: float) -> int | None:
        """The prompt the original study's GUI alert named: the most informative one now.

        With the current belief and goals at state ``s`` (the same information gain as
        :meth:`step`), the best prompt if ``criticality`` exceeds that prompt's own threshold,
        else None. Unlike :meth:`step`'s prompt it ignores ``prompt_once`` and the refractory
        period: the original GUI's text (``teleop_task1-3.py``: "Critical State Z!") named the
        prompt on every loop while C stayed over the threshold, given before or not.
        """
        s = np.asarray(s, dtype=np.float64)
        if self._crit_law == kernel.CRIT_DISTANCE:
            gain = distance_information_gain(
                self._belief,
                s,
                self._goals,
                self._prompts,
                beta=self._prompt_beta,
                horizon=self._horizon,
            )
        else:
            gain = kernel.information_gain(
                self._belief, self._goals, s, self._prompt_weights, self._prompt_offsets
            )
        best = _best_prompt(gain)
        return best if criticality > self._prompt_sigma[best] else None

    def reset(self, prior: ArrayLike | None = None) -> None:
        """Forget what was learned: set the belief to ``prior`` or to the construction prior.

        The refractory timer is left alone, so a reset does not allow an early prompt.
        """
        if prior is None:
            self._set_belief(self._prior)
        else:
            self._set_belief(as_belief(prior, self._goals.shape[0], "prior"))

    def set_goals(self, targets: ArrayLike) -> None:
        """Move the goals' targets (the *Avoiding* task's look-ahead points); same G and D."""
        targets = as_goals(targets, "targets", d=self._goals.shape[1])
        if targets.shape != self._goals.shape:
            raise ShapeError("targets", f"(G, D) = {self._goals.shape}", targets.shape)
        self._goals = _read_only(targets.copy())

    def step(self, t: float, s: FloatArray, a_h: FloatArray) -> Tick:
        """Run one control tick at time ``t`` (seconds), state ``s`` and command ``a_h``.

        Parameters
        ----------
        t : float
            Time in seconds (any origin; only differences matter, for the refractory period).
        s : numpy.ndarray, shape (D,)
            The robot's state (metres).
        a_h : numpy.ndarray, shape (D,)
            The human's command (m/s), expected inside the speed ball.

        Returns
        -------
        Tick
            The updated belief, the assistance, the blended command, the criticality and the
            prompt, if any.

        Raises
        ------
        ShapeError
            ``s`` or ``a_h`` does not have shape (D,).
        NonFiniteError
            ``s``, ``a_h`` or ``t`` is not finite; the belief is then left unchanged.
        """
        s = np.asarray(s, dtype=np.float64)
        a_h = np.asarray(a_h, dtype=np.float64)
        if s.shape != self._vector_shape or a_h.shape != self._vector_shape:
            bad, arg = (s, "s") if s.shape != self._vector_shape else (a_h, "a_h")
            raise ShapeError(arg, f"(D,) = {self._vector_shape}", bad.shape)
        updated, log_belief, belief, a_r, a, crit, speed_sq = kernel.infer(
            self._log_belief,
            self._belief,
            self._goals,
            s,
            a_h,
            self._beta,
            self._horizon,
            self._max_speed,
            self._reach,
            self._deadband_sq,
            1.0 - self._alpha,
            self._alpha,
            self._law,
            self._crit_law,
            self._rot_reach,
            self._rotation,
            self._belief_law,
        )
        # C is finite exactly when s is (a NaN or inf in s reaches it); a_h's norm likewise.
        if not (math.isfinite(crit) and math.isfinite(speed_sq) and math.isfinite(t)):
            raise NonFiniteError(_first_non_finite(s=s, a_h=a_h, t=t))
        if not updated:  # the state's own arrays, whatever numba hands back for them
            log_belief, belief = self._log_belief, self._belief
        critical = crit > self._sigma
        prompt = None
        gain = None
        # Once prompt_once has given every prompt, no tick can prompt again: the information
        # gain is not computed only to be discarded.
        if (
            crit > self._prompt_gate
            and t - self._last_prompt_t >= self._refractory_s
            and self.can_prompt
        ):
            if self._crit_law == kernel.CRIT_DISTANCE:
                gain = distance_information_gain(
                    belief,
                    s,
                    self._goals,
                    self._prompts,
                    beta=self._prompt_beta,
                    horizon=self._horizon,
                )
            else:
                gain = kernel.information_gain(
                    belief, self._goals, s, self._prompt_weights, self._prompt_offsets
                )
            prompt = _best_prompt(gain)
            if crit <= self._prompt_sigma[prompt] or (self._prompt_once and prompt in self._given):
                prompt, gain = None, None
            else:
                self._given.add(prompt)
                self._last_prompt_t = t
        if updated:
            belief.setflags(write=False)
            self._log_belief, self._belief = log_belief, belief
        return Tick(t, belief, a_r, a, crit, critical, prompt, gain, updated)

    def _set_belief(self, belief: FloatArray) -> None:
        self._log_belief = kernel.log_of(belief)  # -inf for 0: a ruled-out goal stays out
        self._belief = _read_only(belief)


def _first_non_finite(**arguments: object) -> str:
    for name, value in arguments.items():
        if not np.isfinite(value).all():  # type: ignore[call-overload]
            return name
    return "s"  # finite inputs whose squares overflow


def _read_only(array: FloatArray) -> FloatArray:
    array.setflags(write=False)
    return array
