"""What the simulated participant is shown each decision: the condition's channels, no more."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from labkit.feedback import ARChannel, FeedbackStack, GuiChannel
from labkit.study.distractor_drivers import DistractorDriver
from labkit.study.participant import ParticipantView
from labkit.study.trial import TrialDevices

__all__ = ["ViewBuilder"]


class ViewBuilder:
    """Fills a :class:`ParticipantView` with what the condition shows (and no more).

    The AR overlay's belief comes from the headset when it reports what it showed
    (:attr:`~labkit.devices.ar_sink.ARSink.reports_seen`), else from the AR channel; the
    GUI's view from its channel; the prompt cue from the channels that deliver prompts (the
    haptic channel, a plugin's audio channel: :meth:`FeedbackStack.last_cue`); the
    distractor's target from its driver.
    """

    def __init__(
        self, stack: FeedbackStack, devices: TrialDevices, distractor: DistractorDriver
    ) -> None:
        ar, gui = stack.get("ar"), stack.get("gui")
        self._ar = ar if isinstance(ar, ARChannel) else None
        self._gui = gui if isinstance(gui, GuiChannel) else None
        self._stack = stack if stack.delivers_prompts else None
        sink = devices.ar_sink if self._ar is not None else None
        self._headset = sink if sink is not None and sink.reports_seen else None
        self._distractor = distractor

    def __call__(self, s: NDArray[np.float64], goals: NDArray[np.float64]) -> ParticipantView:
        ar_belief = None
        if self._ar is not None:
            shown = (
                self._headset.seen_belief() if self._headset is not None else self._ar.shown_belief
            )
            ar_belief = None if shown is None else np.asarray(shown)
        return ParticipantView(
            s,
            goals,
            ar_belief,
            self._gui.view if self._gui is not None else None,
            self._stack.last_cue() if self._stack is not None else None,
            self._distractor.target_xy,
            self._distractor.radius,
        )
