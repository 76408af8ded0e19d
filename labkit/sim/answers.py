"""How the simulated participant answers the questionnaire: from what it experienced.

During a condition the participant accumulates an :class:`Experience` (how long it could see
the robot's belief, how often it was prompted or alerted, how much it had to teach and to
intervene, how much of its time went to the distractor, how many trials reached the goal).
After the condition it answers each item through this response model:

1. Five *features* in [0, 1] summarise the experience:

   * ``seen`` — belief visibility: the fraction of trial time the belief was in view (AR while
     looking at the robot, GUI while looking at the screen), saturating at 30 % of the time;
   * ``asked`` — being asked: haptic prompts per trial, plus half a prompt for each GUI alert it
     read (a text alert must be noticed and read), saturating at one per trial;
   * ``easy`` — 1 − the fraction of trial time spent teaching (joystick in use) or checking,
     with 50 % of the time counting as "not easy at all";
   * ``success`` — the fraction of trials that reached the true goal;
   * ``focus`` — the fraction of trial time spent on the distractor.

2. Each scale has a *latent agreement* in [0, 1], a weighted sum of the features
   (:data:`SCALE_WEIGHTS`; each row sums to 1 with its intercept). The weights say which
   experience a scale is about: *intent* mostly on ``seen``, *prompt* mostly on ``asked``,
   *teaching* on ``easy`` and ``success``, *reveal* on ``seen`` and ``asked``, *prefer* on all.

3. An item's answer on the 1..P scale is

   .. math::

      x = 1 + (P - 1)\\,\\ell_{scale} + b + \\varepsilon, \\qquad
      \\varepsilon \\sim N(0, \\sigma_{item})

   with the participant's bias ``b`` (``answer_bias``) and item-level noise ``σ``
   (``answer_noise_sd``); a reverse-coded item is answered ``P + 1 − x`` (agreeing with a
   negative statement means disagreeing with the positive one). The answer is ``x`` rounded and
   clipped to 1..P.

These are mechanisms with plausible directions, not a fit to the paper's table: nothing here
knows which condition it is in, only what the participant saw and did.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from labkit.autonomy import kernel

__all__ = ["FEATURES", "SCALE_WEIGHTS", "Experience", "answer_item", "scale_latent"]

#: Feature names, in the order of :data:`SCALE_WEIGHTS`' columns.
FEATURES = ("seen", "asked", "easy", "success", "focus")

#: Per scale: (intercept, weight per feature); intercept + weights = 1.
SCALE_WEIGHTS: dict[str, tuple[float, tuple[float, float, float, float, float]]] = {
    "intent": (0.25, (0.60, 0.00, 0.00, 0.15, 0.00)),
    "prompt": (0.10, (0.00, 0.75, 0.00, 0.00, 0.15)),
    "teaching": (0.20, (0.10, 0.10, 0.30, 0.30, 0.00)),
    "reveal": (0.20, (0.40, 0.30, 0.00, 0.10, 0.00)),
    "prefer": (0.15, (0.20, 0.20, 0.15, 0.10, 0.20)),
}
# Scales the model does not know get the mean of the known rows.
_DEFAULT_WEIGHTS = (
    float(np.mean([w[0] for w in SCALE_WEIGHTS.values()])),
    tuple(float(x) for x in np.mean([w[1] for w in SCALE_WEIGHTS.values()], axis=0)),
)


@dataclass(slots=True)
class Experience:
    """What the participant lived through in one condition (seconds and counts)."""

    trials: int = 0
    time_s: float = 0.0
    looking_at_robot_s: float = 0.0
    teaching_s: float = 0.0
    checking_s: float = 0.0
    belief_seen_s: float = 0.0
    prompts: int = 0
    alerts_read: int = 0
    interventions: int = 0
    reached_goal: int = 0

    def features(self) -> np.ndarray:
        """The five features in [0, 1], in :data:`FEATURES` order.

        Examples
        --------
        >>> Experience(trials=2, time_s=20, belief_seen_s=6, prompts=1, teaching_s=5,
        ...            reached_goal=2, looking_at_robot_s=8).features().round(3)
        array([1. , 0.5, 0.5, 1. , 0.6])
        """
        total = max(self.time_s, 1e-9)
        trials = max(self.trials, 1)
        seen = min(1.0, self.belief_seen_s / (0.3 * total))
        asked = min(1.0, (self.prompts + 0.5 * self.alerts_read) / trials)
        easy = 1.0 - min(1.0, (self.teaching_s + self.checking_s) / (0.5 * total))
        success = self.reached_goal / trials
        focus = 1.0 - min(1.0, self.looking_at_robot_s / total)
        return np.array([seen, asked, easy, success, focus])


def scale_latent(scale_id: str, features: np.ndarray) -> float:
    """The latent agreement in [0, 1] of scale ``scale_id`` given the features."""
    intercept, weights = SCALE_WEIGHTS.get(scale_id, _DEFAULT_WEIGHTS)
    value = intercept + kernel.dot(np.asarray(weights, dtype=np.float64), features)
    return float(np.clip(value, 0.0, 1.0))


def answer_item(latent: float, *, reverse: bool, points: int, bias: float, noise: float) -> int:
    """One item's answer on ``1..points`` (see the module docstring).

    Parameters
    ----------
    latent : float
        The scale's latent agreement, [0, 1].
    reverse : bool
        Whether the item is reverse-coded.
    points : int
        Number of scale points (7).
    bias, noise : float
        The participant's bias and this item's noise draw, in scale points.

    Examples
    --------
    >>> answer_item(1.0, reverse=False, points=7, bias=0.0, noise=0.0)
    7
    >>> answer_item(1.0, reverse=True, points=7, bias=0.0, noise=0.0)
    1
    >>> answer_item(0.5, reverse=False, points=7, bias=0.0, noise=9.0)
    7
    """
    x = 1.0 + (points - 1) * latent + bias + noise
    if reverse:
        x = points + 1 - x
    return int(np.clip(np.rint(x), 1, points))
