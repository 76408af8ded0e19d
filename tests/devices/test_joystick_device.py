"""PygameJoystick against SDL's virtual joystick driver: readings, unplug, replug, errors.

pygame 2.6 does not expose ``SDL_JoystickAttachVirtual``, but it links SDL 2.28, which has it;
the tests call it through ctypes on the very SDL library pygame loaded. The virtual device goes
through SDL's joystick subsystem like a USB pad (device added/removed events, axis and button
state, event generation on ``SDL_JoystickUpdate``), so everything above the kernel driver is
the real code path: pygame's joystick and event modules and :class:`PygameJoystick`.
Not covered without hardware: a physical pad's evdev/udev driver, its axis order and ranges.
"""

from __future__ import annotations

import ctypes
import glob
import os
from collections.abc import Iterator

import pytest

from labkit.devices.inputs import JoystickDevice, JoystickReading
from labkit.devices.joystick import JoystickNotFoundError, PygameJoystick, list_joysticks

SDL_JOYSTICK_TYPE_GAMECONTROLLER = 1
SDL_JOYSTICK_TYPE_WHEEL = 2
# A gamepad at rest in SDL's standard layout: sticks centred, both triggers released (-1).
REST_AXES = (0.0, 0.0, 0.0, 0.0, -1.0, -1.0)


class VirtualGamepad:
    """A gamepad plugged into SDL's virtual joystick driver (the hardware boundary's twin)."""

    def __init__(
        self,
        sdl: ctypes.CDLL,
        n_axes: int = 6,
        n_buttons: int = 11,
        kind: int = SDL_JOYSTICK_TYPE_GAMECONTROLLER,
    ) -> None:
        self._sdl = sdl
        self.n_axes, self.n_buttons, self.kind = n_axes, n_buttons, kind
        self.index = -1
        self._handle: int | None = None

    def plug(self) -> None:
        self.index = self._sdl.SDL_JoystickAttachVirtual(self.kind, self.n_axes, self.n_buttons, 0)
        if self.index < 0:
            raise RuntimeError(self._sdl.SDL_GetError().decode())
        self._handle = self._sdl.SDL_JoystickOpen(self.index)

    def unplug(self) -> None:
        if self._handle is not None:
            self._sdl.SDL_JoystickClose(self._handle)
            self._handle = None
            self._sdl.SDL_JoystickDetachVirtual(self.index)

    def set_axis(self, axis: int, value: float) -> None:
        raw = max(-32768, min(32767, round(value * 32767)))
        assert self._sdl.SDL_JoystickSetVirtualAxis(self._handle, axis, raw) == 0

    def set_button(self, button: int, pressed: bool) -> None:
        assert self._sdl.SDL_JoystickSetVirtualButton(self._handle, button, int(pressed)) == 0


@pytest.fixture
def pygame_video(monkeypatch: pytest.MonkeyPatch) -> Iterator[object]:
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    import pygame

    pygame.display.init()
    pygame.joystick.init()
    yield pygame
    pygame.joystick.quit()
    pygame.display.quit()


@pytest.fixture
def sdl(pygame_video: object) -> ctypes.CDLL:
    import pygame

    libs = os.path.join(os.path.dirname(pygame.__file__), os.pardir, "pygame.libs")
    found = sorted(glob.glob(os.path.join(libs, "libSDL2-2*")))
    lib = ctypes.CDLL(found[0] if found else "libSDL2-2.0.so.0")
    if not hasattr(lib, "SDL_JoystickAttachVirtual"):
        pytest.skip("this SDL has no virtual joystick API")
    lib.SDL_JoystickAttachVirtual.restype = ctypes.c_int
    lib.SDL_JoystickOpen.restype = ctypes.c_void_p
    lib.SDL_JoystickClose.argtypes = [ctypes.c_void_p]
    lib.SDL_JoystickSetVirtualAxis.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_int16]
    lib.SDL_JoystickSetVirtualButton.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_uint8]
    lib.SDL_GetError.restype = ctypes.c_char_p
    return lib


@pytest.fixture
def gamepad(sdl: ctypes.CDLL) -> Iterator[VirtualGamepad]:
    pad = VirtualGamepad(sdl)
    pad.plug()
    yield pad
    pad.unplug()


def test_connect_without_a_joystick_says_so_and_names_the_fallback(pygame_video: object) -> None:
    device = PygameJoystick()
    with pytest.raises(JoystickNotFoundError, match=r"^no joystick found: .*--joystick keyboard"):
        device.connect()


def test_connect_names_the_joysticks_that_do_not_match(gamepad: VirtualGamepad) -> None:
    with pytest.raises(JoystickNotFoundError, match=r"'Xbox'.*0: 'Virtual Controller'"):
        PygameJoystick(name="Xbox").connect()
    with pytest.raises(JoystickNotFoundError, match="joystick 1"):
        PygameJoystick(index=1).connect()
    assert list_joysticks() == ["Virtual Controller"]


def test_readings_follow_the_device(gamepad: VirtualGamepad) -> None:
    device = PygameJoystick(name="virtual")
    assert isinstance(device, JoystickDevice)
    device.connect()
    first = device.read()
    assert first == JoystickReading(REST_AXES, (False,) * 11, True)
    gamepad.set_axis(1, -1.0)
    gamepad.set_axis(3, 0.5)
    gamepad.set_button(2, True)
    reading = device.read()
    assert reading.connected
    assert reading.axes[1] == -1.0
    assert reading.axes[3] == pytest.approx(0.5, abs=1e-4)
    assert reading.buttons[2] and not any(reading.buttons[:2])
    gamepad.set_button(2, False)
    gamepad.set_axis(1, 0.0)
    reading = device.read()
    assert reading.axes[1] == 0.0 and not reading.buttons[2]
    device.close()
    device.close()  # safe twice


def test_unplug_gives_disconnected_zero_readings_and_replug_resumes(
    gamepad: VirtualGamepad,
) -> None:
    with PygameJoystick() as device:
        _unplug_and_replug(gamepad, device)
    assert not device.connected


def _unplug_and_replug(gamepad: VirtualGamepad, device: PygameJoystick) -> None:
    gamepad.set_axis(0, 0.8)
    gamepad.set_button(0, True)
    assert device.read().axes[0] == pytest.approx(0.8, abs=1e-4)
    gamepad.unplug()
    lost = device.read()
    assert lost == JoystickReading((0.0,) * 6, (False,) * 11, False)
    assert device.disconnects == 1
    assert device.read().connected is False  # stays disconnected until it comes back
    gamepad.plug()
    back = device.read()
    assert back.connected and back.axes == REST_AXES
    gamepad.set_axis(4, -0.25)
    assert device.read().axes[4] == pytest.approx(-0.25, abs=1e-4)
    assert device.disconnects == 1


def test_a_different_model_plugged_in_is_not_adopted(sdl: ctypes.CDLL) -> None:
    pad = VirtualGamepad(sdl)
    pad.plug()
    device = PygameJoystick()
    device.connect()
    pad.unplug()
    assert not device.read().connected
    other = VirtualGamepad(sdl, kind=SDL_JOYSTICK_TYPE_WHEEL)  # another GUID
    other.plug()
    try:
        assert not device.read().connected
    finally:
        other.unplug()


def test_events_fed_by_an_owner_of_the_queue_drive_the_same_logic(
    gamepad: VirtualGamepad,
) -> None:
    """The distractor screen feeds devices with events it took off the queue itself."""
    import pygame

    device = PygameJoystick(pump_events=False)
    device.connect()
    instance = pygame.joystick.Joystick(gamepad.index).get_instance_id()
    pygame.event.post(
        pygame.event.Event(
            pygame.JOYAXISMOTION, joy=0, instance_id=instance, axis=3, value=-1.00003
        )
    )
    pygame.event.post(
        pygame.event.Event(pygame.JOYBUTTONDOWN, joy=0, instance_id=instance, button=7)
    )
    pygame.event.post(
        pygame.event.Event(pygame.JOYAXISMOTION, joy=0, instance_id=instance + 9, axis=0, value=1.0)
    )  # another device's event
    assert device.read().axes[3] == 0.0  # nothing is pumped by a device that does not own it
    for event in pygame.event.get():
        device.handle_event(event)
    reading = device.read()
    assert reading.axes[3] == -1.0  # clipped to [-1, 1]
    assert reading.axes[0] == 0.0
    assert reading.buttons[7]
    pygame.event.post(pygame.event.Event(pygame.JOYDEVICEREMOVED, instance_id=instance))
    for event in pygame.event.get():
        device.handle_event(event)
    assert device.read().connected is False


def test_in_a_process_without_a_window_unclaimed_events_do_not_pile_up(
    gamepad: VirtualGamepad,
) -> None:
    """SDL drops new events once its queue is full; nothing else drains a window-less queue."""
    import pygame

    device = PygameJoystick()
    device.connect()
    for _ in range(100):
        pygame.event.post(
            pygame.event.Event(pygame.JOYHATMOTION, joy=0, instance_id=0, hat=0, value=(1, 0))
        )
    device.read()
    assert not pygame.event.peek(pygame.JOYHATMOTION)
    gamepad.set_axis(0, 1.0)
    assert device.read().axes[0] == 1.0
    assert device.source == "gamepad"


@pytest.mark.timeout(120)  # read() never blocks: with no input coming, a blocking read hangs
@pytest.mark.parametrize("kind", ["gamepad", "keyboard", "screen_keyboard"])
def test_every_joystick_device_reads_the_same_raw_layout(
    kind: str, sdl: ctypes.CDLL, request: pytest.FixtureRequest
) -> None:
    """One conformance body over every JoystickDevice of this package (same layout at rest)."""
    import time

    from labkit.devices.distractor import ScreenProcess, ScreenSpec
    from labkit.devices.keyboard import KeyboardJoystick

    process = None
    if kind == "gamepad":
        pad = VirtualGamepad(sdl)
        pad.plug()
        request.addfinalizer(pad.unplug)
        device: JoystickDevice = PygameJoystick()
    elif kind == "keyboard":
        device = KeyboardJoystick()
    else:
        process = ScreenProcess(
            ScreenSpec(seed=0, gui_channel=False, keyboard=True, video_driver="dummy")
        )
        process.connect()
        request.addfinalizer(process.close)
        device = process.keyboard
        deadline = time.monotonic() + 60
        while not device.read().connected:  # the child shares its first reading
            assert time.monotonic() < deadline
            time.sleep(0.01)
    assert isinstance(device, JoystickDevice)
    device.connect()
    readings = [device.read() for _ in range(100)]  # no event arrives while it reads
    for reading in readings:
        assert isinstance(reading, JoystickReading) and reading.connected
        assert reading.axes == REST_AXES
        assert reading.buttons == (False,) * 11
    assert isinstance(getattr(device, "source", None), str)
    device.close()
    device.close()
