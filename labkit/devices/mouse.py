"""The mouse on the distractor screen, as a :class:`~labkit.devices.inputs.PointerDevice`.

Positions come from SDL's ``MOUSEMOTION`` events (see :mod:`labkit.devices._pygame`), divided
by the window's size, so a full-screen window of any resolution reports the same normalised
coordinates: ``(0, 0)`` top-left, ``(1, 1)`` bottom-right.

Examples
--------
>>> import os   # no display in doctests
>>> _ = os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
>>> _ = os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
>>> import pygame
>>> _ = pygame.display.set_mode((400, 200))
>>> mouse = PygameMouse()
>>> mouse.connect()
>>> _ = pygame.event.post(pygame.event.Event(pygame.MOUSEMOTION, pos=(100, 150), rel=(0, 0),
...                                          buttons=(0, 0, 0)))
>>> mouse.position()
(0.25, 0.75)
>>> mouse.close(); pygame.display.quit()
"""

from __future__ import annotations

from typing import Any, ClassVar

from labkit.devices._pygame import EventDevice, ensure_video
from labkit.errors import DeviceError

__all__ = ["PygameMouse"]


class PygameMouse(EventDevice):
    """The pygame mouse cursor, in normalised window coordinates.

    Parameters
    ----------
    pump_events : bool
        ``True`` to take ``MOUSEMOTION`` events off the queue in :meth:`position`; the
        distractor screen sets it to ``False`` and feeds the events itself.
    """

    event_types: ClassVar[tuple[str, ...]] = ("MOUSEMOTION", "WINDOWSIZECHANGED")

    def __init__(self, *, pump_events: bool = True) -> None:
        super().__init__(pump_events=pump_events)
        self._pos_px = (0.0, 0.0)
        self._size_px = (1, 1)
        self._connected = False

    def connect(self) -> None:
        """Start reading the cursor of the open pygame window.

        Raises
        ------
        DeviceError
            When no pygame window is open (the mouse is read relative to the window).
        """
        ensure_video()
        import pygame

        surface = pygame.display.get_surface()
        width, height = surface.get_size() if surface is not None else (0, 0)
        if width <= 0 or height <= 0:
            raise DeviceError(
                "the mouse is read relative to the distractor window, but no pygame window is "
                "open; connect the DistractorScreen first"
            )
        self._resolve_event_types()
        self._size_px = (width, height)
        x, y = pygame.mouse.get_pos()
        self._pos_px = (float(x), float(y))
        self._connected = True

    def close(self) -> None:
        self._connected = False

    def position(self) -> tuple[float, float]:
        """Cursor position, normalised (x right, y down), each clipped to [0, 1]."""
        self.pump()
        width, height = self._size_px
        x = min(max(self._pos_px[0] / width, 0.0), 1.0)
        y = min(max(self._pos_px[1] / height, 0.0), 1.0)
        return (x, y)

    def handle_event(self, event: Any) -> None:
        import pygame

        if event.type == pygame.MOUSEMOTION:
            self._pos_px = (float(event.pos[0]), float(event.pos[1]))
        elif event.type == pygame.WINDOWSIZECHANGED:
            self._size_px = (max(1, int(event.x)), max(1, int(event.y)))
