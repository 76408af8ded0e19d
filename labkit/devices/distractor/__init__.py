"""The distractor game (a pure model) and the participant's screen that draws it and the GUI."""

from labkit.devices.distractor.game import (
    DistractorConfig,
    DistractorError,
    DistractorFrame,
    DistractorGame,
    DistractorScore,
)

__all__ = [
    "DistractorConfig",
    "DistractorError",
    "DistractorFrame",
    "DistractorGame",
    "DistractorScore",
]
