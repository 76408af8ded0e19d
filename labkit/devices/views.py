"""What a feedback channel shows, as plain values that renderers and the simulated participant read.

These are the hand-offs between :mod:`labkit.feedback` (which computes them from the inference)
and whatever displays them: the distractor screen draws a :class:`GuiView`, the AR sink
renders an AR frame, the wristband plays a :class:`HapticCue`. The simulated participant
perceives the same values, subject to where it is looking.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["GuiView", "HapticCue"]


@dataclass(frozen=True, slots=True)
class GuiView:
    """The GUI channel's content: belief bars per goal and the critical-state alert.

    Attributes
    ----------
    goal_names : tuple of str
        The protocol's display names of the goals, in goal order.
    belief : numpy.ndarray
        Shape (G,), the belief over the goals (sums to 1).
    alert : bool
        ``True`` while the state is critical; the screen shows a text alert.
    alert_text : str
        The alert's text.
    alert_prompt : str or None
        The prompt the alert names (``feedback.gui_alert: prompt``), or None.
    """

    goal_names: tuple[str, ...]
    belief: np.ndarray
    alert: bool = False
    alert_text: str = "The robot is unsure: please guide it"
    alert_prompt: str | None = None


@dataclass(frozen=True, slots=True)
class HapticCue:
    """A prompt played on the wristband: a squeeze, then the pattern of prompt ``prompt_id``.

    Attributes
    ----------
    prompt_id : str
        ``"up_down"``, ``"left_right"`` or ``"circular"``.
    responses : numpy.ndarray
        Shape (2, D): the two actions a participant may answer the prompt with (state units/s).
    onset_s : float
        Trial time at which the squeeze starts, in seconds.
    duration_s : float
        How long the squeeze and the pattern last, in seconds.
    """

    prompt_id: str
    responses: np.ndarray
    onset_s: float
    duration_s: float
