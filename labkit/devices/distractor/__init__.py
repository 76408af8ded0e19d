"""The distractor game (a pure model) and the participant's screen that draws it and the GUI.

* :mod:`~labkit.devices.distractor.game` — :class:`DistractorGame`, no pygame: the demo plays it
  window-less; the recorded payloads come from :class:`DistractorFrame` and
  :class:`DistractorScore`.
* :mod:`~labkit.devices.distractor.layout` — :data:`GUI_PANEL`, the belief panel's rectangle:
  the screen draws the panel in it and the game never moves the target into it.
* :mod:`~labkit.devices.distractor.screen` — :class:`DistractorScreen`, the pygame window.
* :mod:`~labkit.devices.distractor.process` — :class:`ScreenProcess`, the window in a process of
  its own so that rendering never delays the 1 kHz controller.
"""

from labkit.devices.distractor.game import (
    DistractorConfig,
    DistractorError,
    DistractorFrame,
    DistractorGame,
    DistractorScore,
)
from labkit.devices.distractor.layout import GUI_PANEL
from labkit.devices.distractor.process import (
    ScreenMessage,
    ScreenProcess,
    ScreenProcessError,
    ScreenSpec,
    SharedKeyboard,
)
from labkit.devices.distractor.screen import DistractorScreen, GuiChannelOffError

__all__ = [
    "GUI_PANEL",
    "DistractorConfig",
    "DistractorError",
    "DistractorFrame",
    "DistractorGame",
    "DistractorScore",
    "DistractorScreen",
    "GuiChannelOffError",
    "ScreenMessage",
    "ScreenProcess",
    "ScreenProcessError",
    "ScreenSpec",
    "SharedKeyboard",
]
