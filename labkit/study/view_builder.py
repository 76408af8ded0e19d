"""What the simulated participant is shown each decision: the condition's channels, no more."""

from __future__ import annotations

from typing import Any

import numpy as np

from labkit.feedback import FeedbackStack
from labkit.study.distractor_drivers import DistractorDriver
from labkit.study.participant import ParticipantView
from labkit.study.trial import TrialDevices

__all__ = ["ViewBuilder"]


class ViewBuilder:
    """Fills a :class:`ParticipantView` with what the condition shows (and no more).

    The AR overlay's belief comes from the headset when it reports what it showed
    (``seen_belief``), else from the AR channel; the GUI's view and the haptic cue from their
    channels; the distractor's target from its driver.
    """

    def __init__(self, stack: FeedbackStack, devices: TrialDevices,
                 distractor: DistractorDriver) -> None:
        self._ar: Any = stack.get("ar")
        self._gui: Any = stack.get("gui")
        self._haptic: Any = stack.get("haptic")
        self._headset = devices.ar_sink if self._ar is not None else None
        self._distractor = distractor

    def __call__(self, s: np.ndarray, goals: np.ndarray) -> ParticipantView:
        ar_belief = None
        if self._ar is not None:
            seen = getattr(self._headset, "seen_belief", None)
            shown = seen() if seen is not None else self._ar.shown_belief
            ar_belief = None if shown is None else np.asarray(shown)
        return ParticipantView(
            s, goals, ar_belief,
            self._gui.view if self._gui is not None else None,
            self._haptic.last_cue if self._haptic is not None else None,
            self._distractor.target_xy, self._distractor.radius,
        )
