"""Feedback channels (GUI, AR, haptic) composed per condition.

A condition is a :class:`FeedbackStack` of channels built from the protocol's channel ids
through the ``labkit.channels`` plugins (:func:`channel_type`, :data:`CHANNEL_TYPES`; labkit's
own channels are plugins too); the prompt decisions are recorded in every condition by a
:class:`PromptLog`, which is not a channel.
"""

from labkit.feedback.ar import ARChannel, build_scene_update
from labkit.feedback.channel import FeedbackChannel, FeedbackContext, FeedbackError, Pacer
from labkit.feedback.gui import GuiChannel
from labkit.feedback.haptic import HapticChannel
from labkit.feedback.prompts import PromptLog
from labkit.feedback.stack import CHANNEL_TYPES, FeedbackStack, channel_type, recorded_topics

__all__ = [
    "CHANNEL_TYPES",
    "ARChannel",
    "FeedbackChannel",
    "FeedbackContext",
    "FeedbackError",
    "FeedbackStack",
    "GuiChannel",
    "HapticChannel",
    "Pacer",
    "PromptLog",
    "build_scene_update",
    "channel_type",
    "recorded_topics",
]
