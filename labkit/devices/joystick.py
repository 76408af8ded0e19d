"""A gamepad read through pygame's joystick API, with hot-plug.

:class:`PygameJoystick` returns the raw axes and buttons (the protocol's mapping, with its
deadband, scaling and mode button, lives in :mod:`labkit.devices.joystick_mapping`). Its state
changes only on SDL's joystick events (see :mod:`labkit.devices._pygame`):

* ``JOYAXISMOTION`` / ``JOYBUTTONDOWN`` / ``JOYBUTTONUP`` of the opened device update the reading;
* ``JOYDEVICEREMOVED`` of the opened device makes every reading ``connected=False`` with zero
  axes and released buttons: the trial loop then stops the robot and records a fault;
* ``JOYDEVICEADDED`` of a device with the same GUID (the same model plugged back in) reopens
  it and readings resume, starting from the device's current state.

Hats (a d-pad reported as a hat) are not part of the reading.
"""

from __future__ import annotations

from typing import Any, ClassVar

from labkit.devices._pygame import EventDevice, ensure_video
from labkit.devices.inputs import JoystickReading
from labkit.errors import DeviceError

__all__ = ["JoystickNotFoundError", "PygameJoystick", "list_joysticks"]


class JoystickNotFoundError(DeviceError):
    """No joystick, or none matching the request, is plugged in."""


def list_joysticks() -> list[str]:
    """Names of the joysticks SDL sees now, in device-index order (initialises pygame's video)."""
    ensure_video(window=False)
    import pygame

    pygame.joystick.init()
    return [pygame.joystick.Joystick(i).get_name() for i in range(pygame.joystick.get_count())]


class PygameJoystick(EventDevice):
    """A pygame joystick as a :class:`~labkit.devices.inputs.JoystickDevice`.

    Parameters
    ----------
    index : int
        Which of the joysticks to open, in SDL's device order (among those matching ``name``).
    name : str, optional
        Open only a joystick whose name contains this text (case-insensitive).
    pump_events : bool
        ``True`` (default) to take joystick events off the queue in :meth:`read`: the right
        choice in the controller's process, which has no window.

    Attributes
    ----------
    disconnects : int
        How many times the device went away since :meth:`connect`.
    """

    event_types: ClassVar[tuple[str, ...]] = (
        "JOYAXISMOTION",
        "JOYBUTTONDOWN",
        "JOYBUTTONUP",
        "JOYDEVICEADDED",
        "JOYDEVICEREMOVED",
    )
    #: What the trial loop records as the input's ``source``.
    source = "gamepad"

    def __init__(self, index: int = 0, *, name: str | None = None, pump_events: bool = True):
        super().__init__(pump_events=pump_events)
        self.index = index
        self.name_filter = name
        self.disconnects = 0
        self._joystick: Any = None
        self._instance_id: int | None = None
        self._guid = ""
        self._name = ""
        self._axes: list[float] = []
        self._buttons: list[bool] = []
        self._connected = False
        self._opened = False

    @property
    def name(self) -> str:
        """The device's name as SDL reports it (empty before :meth:`connect`)."""
        return self._name

    @property
    def connected(self) -> bool:
        return self._connected

    def connect(self) -> None:
        """Open the joystick.

        Raises
        ------
        JoystickNotFoundError
            When no joystick (or none matching ``name`` and ``index``) is plugged in; the
            message lists what SDL found.
        """
        ensure_video(window=False)
        import pygame

        self._resolve_event_types()
        pygame.joystick.init()
        found = [pygame.joystick.Joystick(i) for i in range(pygame.joystick.get_count())]
        wanted = [
            j
            for j in found
            if self.name_filter is None or self.name_filter.lower() in j.get_name().lower()
        ]
        if self.index >= len(wanted):
            raise JoystickNotFoundError(self._not_found(found))
        joystick = wanted[self.index]
        self._guid = joystick.get_guid()
        self._name = joystick.get_name()
        self._adopt(joystick)
        self._opened = True
        self.disconnects = 0

    def _not_found(self, found: list[Any]) -> str:
        """Why :meth:`connect` found no joystick to open, and what to do (one line)."""
        fallback = "or use the keyboard fallback (--joystick keyboard)"
        if not found:
            return f"no joystick found: plug a gamepad in, {fallback}"
        names = ", ".join(f"{i}: {j.get_name()!r}" for i, j in enumerate(found))
        request = f"joystick {self.index}" + (
            f" with a name containing {self.name_filter!r}" if self.name_filter else ""
        )
        return (
            f"expected {request}, but found {len(found)} joystick(s) ({names}); plug it in, "
            f"give the index or name of one found, {fallback}"
        )

    def close(self) -> None:
        if self._joystick is not None:
            self._joystick.quit()
        self._joystick = None
        self._instance_id = None
        self._connected = False
        self._opened = False

    def pump(self) -> None:
        """Take the joystick's events; in a process without a window, drop all the others.

        Nothing else reads the queue of a window-less process (the controller's), and events
        nobody takes (hats, the system's) would pile up to SDL's limit, after which SDL drops
        new events, the joystick's among them.
        """
        if not self.pump_events:
            return
        super().pump()
        import pygame

        if pygame.display.get_surface() is None:
            pygame.event.clear()

    def read(self) -> JoystickReading:
        """The latest reading (zeros and ``connected=False`` while unplugged); never blocks."""
        self.pump()
        return JoystickReading(tuple(self._axes), tuple(self._buttons), self._connected)

    def handle_event(self, event: Any) -> None:
        import pygame

        kind = event.type
        if kind == pygame.JOYAXISMOTION:
            if event.instance_id == self._instance_id and event.axis < len(self._axes):
                self._axes[event.axis] = min(max(float(event.value), -1.0), 1.0)
        elif kind in (pygame.JOYBUTTONDOWN, pygame.JOYBUTTONUP):
            if event.instance_id == self._instance_id and event.button < len(self._buttons):
                self._buttons[event.button] = kind == pygame.JOYBUTTONDOWN
        elif kind == pygame.JOYDEVICEREMOVED:
            if self._connected and event.instance_id == self._instance_id:
                self._lose()
        elif kind == pygame.JOYDEVICEADDED and self._opened and not self._connected:
            joystick = pygame.joystick.Joystick(event.device_index)
            if joystick.get_guid() == self._guid:
                self._adopt(joystick)

    def _adopt(self, joystick: Any) -> None:
        joystick.init()
        self._joystick = joystick
        self._instance_id = joystick.get_instance_id()
        self._axes = [
            min(max(joystick.get_axis(i), -1.0), 1.0) for i in range(joystick.get_numaxes())
        ]
        self._buttons = [bool(joystick.get_button(i)) for i in range(joystick.get_numbuttons())]
        self._connected = True

    def _lose(self) -> None:
        self._connected = False
        self.disconnects += 1
        self._axes = [0.0] * len(self._axes)
        self._buttons = [False] * len(self._buttons)
        self._instance_id = None
        self._joystick = None
