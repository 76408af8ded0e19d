"""Feedback channels (GUI, AR, haptic) composed per condition.

A condition is a :class:`FeedbackStack` of channels built from the protocol's channel ids
through the registry :data:`CHANNEL_TYPES`; the prompt decisions are recorded in every condition
by a :class:`PromptLog`, which is not a channel.
"""

from labkit.feedback.ar import ARChannel, build_scene_update
from labkit.feedback.channel import (
    CHANNEL_TYPES,
    FeedbackChannel,
    FeedbackContext,
    FeedbackError,
    FeedbackStack,
    register_channel,
)
from labkit.feedback.gui import GuiChannel
from labkit.feedback.haptic import HapticChannel
from labkit.feedback.prompts import PromptLog
from labkit.feedback.views import GuiView, HapticCue

__all__ = [
    "CHANNEL_TYPES",
    "ARChannel",
    "FeedbackChannel",
    "FeedbackContext",
    "FeedbackError",
    "FeedbackStack",
    "GuiChannel",
    "GuiView",
    "HapticChannel",
    "HapticCue",
    "PromptLog",
    "build_scene_update",
    "register_channel",
]
