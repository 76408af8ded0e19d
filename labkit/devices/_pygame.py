"""pygame plumbing shared by the screen, mouse, keyboard and joystick drivers.

SDL delivers input as events on one queue per process, and only the thread that owns the
window may pump it. So every pygame input device here is *event-driven*: its state changes
only in :meth:`EventDevice.handle_event`, which is fed either

* by the device itself (``pump_events=True``, the default): :meth:`EventDevice.pump` takes
  only the device's own event types off the queue, leaving the rest for others — right for a
  joystick in a process without a window; or
* by the distractor screen, which owns the queue while its window is open and hands every
  event to the devices attached to it (``screen.attach(device)`` switches the device to
  ``pump_events=False``).

Because the logic is driven by events, the tests exercise the same code path by posting
events to SDL's queue under the dummy video driver.
"""

from __future__ import annotations

import os
from typing import Any, ClassVar, Self

from labkit.errors import DeviceError

__all__ = ["EventDevice", "ensure_video"]


def ensure_video(*, window: bool = True) -> None:
    """Initialise pygame's video subsystem (needed for its event queue), without a window.

    With ``window=False`` (a joystick: it needs the event queue, never a window) on a machine
    without a display (:func:`labkit.devices.display.find_display`) and no
    ``SDL_VIDEODRIVER`` set, SDL starts on its ``dummy`` driver: else it tries X11 and then
    Wayland, whose library prints a stray ``error: XDG_RUNTIME_DIR is invalid or not set``
    on stderr. The variable is set only while SDL starts (SDL reads it then), so a later
    display check still sees the environment as it was.

    Raises
    ------
    DeviceError
        When SDL finds no video device; on a machine without a display set
        ``SDL_VIDEODRIVER=dummy``.
    """
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    import pygame

    if pygame.display.get_init():
        return
    headless = False
    if not window and "SDL_VIDEODRIVER" not in os.environ:
        from labkit.devices.display import find_display

        headless = not find_display().ready
    if headless:
        os.environ["SDL_VIDEODRIVER"] = "dummy"
    try:
        pygame.display.init()
    except pygame.error as error:
        driver = os.environ.get("SDL_VIDEODRIVER", "<unset>")
        raise DeviceError(
            f"pygame could not start its video system (SDL_VIDEODRIVER={driver}): {error}; "
            "on a machine without a display set SDL_VIDEODRIVER=dummy"
        ) from error
    finally:
        if headless:
            del os.environ["SDL_VIDEODRIVER"]


class EventDevice:
    """Base of the event-driven pygame devices (see the module docstring)."""

    #: The pygame event types this device consumes; subclasses fill it in at connect time.
    event_types: ClassVar[tuple[str, ...]] = ()

    def __init__(self, *, pump_events: bool = True) -> None:
        self.pump_events = pump_events
        self._event_ids: list[int] = []

    def _resolve_event_types(self) -> None:
        import pygame

        self._event_ids = [getattr(pygame, name) for name in self.event_types]

    def connect(self) -> None:
        raise NotImplementedError

    def close(self) -> None:
        raise NotImplementedError

    def __enter__(self) -> Self:
        self.connect()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def pump(self) -> None:
        """Take this device's events off the queue, when it owns them (``pump_events``)."""
        if not self.pump_events:
            return
        import pygame

        for event in pygame.event.get(eventtype=self._event_ids):
            self.handle_event(event)

    def handle_event(self, event: Any) -> None:
        """Update the device's state from one pygame event (others are ignored)."""
        raise NotImplementedError
