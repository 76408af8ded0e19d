"""The devices of a session, opened once and handed to each trial.

Which devices a session uses follows from its options: a simulated participant brings its own
hands (:class:`~labkit.sim.SimJoystick`, :class:`~labkit.sim.SimPointer`) and sees through the
simulated headset and feels the simulated wristband; a person uses a gamepad (or the keyboard
fallback) and the distractor window, which runs in its own process so its rendering never
delays the controller. The robot is the chosen backend in both cases.

The wristband is chosen per session (``--wristband``): ``sim``, the twin on the session clock
(:class:`~labkit.devices.wristband.SimulatedWristband`), or a serial port with the firmware of
``firmware/`` (:class:`~labkit.devices.wristband_serial.SerialWristband`, wall clock only), opened
once for the session. The headset client is not yet part of labkit, so the AR channel drives
its twin (:class:`~labkit.devices.ar_sink.SimulatedHeadset`); ``labkit devices check`` says so.

Whether the devices are ready is checked before a session, by :mod:`labkit.preflight` (a
person's session may not start without a real display); this module only opens them.
"""

from __future__ import annotations

import contextlib
from typing import TYPE_CHECKING, Protocol

from labkit.clock import Clock
from labkit.devices.ar_sink import ARSink, SimulatedHeadset
from labkit.devices.distractor import ScreenProcess, ScreenSpec
from labkit.devices.inputs import JoystickDevice
from labkit.devices.joystick import PygameJoystick
from labkit.devices.robot import make_robot
from labkit.devices.robot.base import Robot
from labkit.devices.wristband import SimulatedWristband, Wristband
from labkit.devices.wristband_serial import SerialWristband, parse_port_spec
from labkit.errors import DeviceError
from labkit.protocol.model import Protocol as StudyProtocol
from labkit.study.distractor_drivers import distractor_config
from labkit.study.participant import SimulatedSubject
from labkit.study.session_options import SessionOptions
from labkit.study.trial import TrialDevices

if TYPE_CHECKING:  # pygame is imported only when a person's window opens
    from labkit.devices.distractor.process import ScreenProcess

__all__ = ["Enrolled", "SessionDevices"]


class Enrolled(Protocol):
    """The part of a participant's ledger row the session's devices read."""

    @property
    def enrolment_index(self) -> int:
        """The participant's place in enrolment order (seeds a simulated one's traits)."""
        ...


class SessionDevices:
    """Open a session's devices on entry, close them on exit (context manager).

    Parameters
    ----------
    protocol : Protocol
        The study's protocol.
    options : SessionOptions
        The session's options (robot backend, participant kind, joystick, window).
    participant : Enrolled
        The ledger row (its enrolment index seeds the simulated participant's traits).
    seed : int
        The session's seed.
    """

    def __init__(
        self, protocol: StudyProtocol, options: SessionOptions, participant: Enrolled, seed: int
    ) -> None:
        self.protocol = protocol
        self.options = options
        self.participant_row = participant
        self.seed = seed
        #: The simulated participant, or ``None`` for a person.
        self.simulated: SimulatedSubject | None = None
        self._robot: Robot | None = None
        self._screen: ScreenProcess | None = None
        self._joystick: JoystickDevice | None = None
        self._clock: Clock | None = None
        self._wristband: Wristband | None = None
        self._headset: ARSink | None = None

    def __enter__(self) -> SessionDevices:

        box = self.protocol.workspace  # the protocol's box is the safety stage's too
        robot = make_robot(
            self.options.robot, limits={"workspace_min": box.min, "workspace_max": box.max}
        )
        robot.connect()
        self._robot = robot
        try:
            if self.options.simulated is not None:
                self.simulated = self.options.simulated(
                    self.protocol, self.participant_row.enrolment_index, self.seed
                )
        except BaseException:
            robot.close()
            raise
        return self

    @property
    def robot(self) -> Robot:
        """The connected robot (from entry to exit)."""
        if self._robot is None:
            raise DeviceError("the session's devices are not open (use them in a `with` block)")
        return self._robot

    def for_trial(self, clock: Clock, condition: str) -> TrialDevices:
        """The trial's devices on the session ``clock`` (twins are made on first use).

        A person's distractor window is reopened when the GUI channel comes or goes with the
        condition, so that outside the GUI condition the screen cannot show any inference, and
        when the condition's distractor settings differ (a level that sets the game's speed).
        """

        if self._clock is not clock:
            self._clock = clock
            if self._wristband is not None:
                self._wristband.close()
            self._wristband = self._open_wristband(clock)
            headset = self._headset = SimulatedHeadset()
            headset.connect()
        if self.simulated is None:
            self._open_person_devices(clock, condition)
        if self.simulated is not None:
            return TrialDevices(
                robot=self.robot,
                participant=self.simulated,
                wristband=self._wristband,
                ar_sink=self._headset,
            )
        gui = (
            self._screen.show_gui
            if (self._screen is not None and self.protocol.condition(condition).has("gui"))
            else None
        )
        return TrialDevices(
            robot=self.robot,
            joystick=self._joystick,
            wristband=self._wristband,
            ar_sink=self._headset,
            screen=self._screen,
            gui_screen=gui,
        )

    def participant_screen(self, clock: Clock, condition: str) -> ScreenProcess | None:
        """A person's window for ``condition``, opened now if it is not yet (``None``: a
        simulated participant or no window), so that it shows the trial's card before the
        trial."""
        if self.simulated is not None:
            return None
        self._open_person_devices(clock, condition)
        return self._screen

    def _open_wristband(self, clock: Clock) -> Wristband:
        """The twin, or the serial wristband (wall clock only), stamping events on ``clock``."""
        band: Wristband
        if self.options.wristband == "sim":
            band = SimulatedWristband(clock, seed=self.seed)
        else:
            port, baud = parse_port_spec(self.options.wristband)
            f = self.protocol.feedback
            band = SerialWristband(
                port,
                clock=clock,
                baud=baud,
                squeeze_s=f.haptic_squeeze_s,
                pattern_s=f.haptic_pattern_s,
                power=f.haptic_power,
            )
        band.connect()
        return band

    def _open_person_devices(self, clock: Clock, condition: str) -> None:
        """The person's window and joystick for ``condition``: (re)opened when the GUI channel
        or the condition's distractor settings (``protocol.distractor_for``: a level may set the
        target's speed or size) differ from the open window's."""
        gui = self.protocol.condition(condition).has("gui")
        config = distractor_config(self.protocol.distractor_for(condition))
        screen = self._screen
        if screen is not None and screen.spec.gui_channel == gui and screen.spec.config == config:
            return
        for device in (self._joystick, self._screen):
            if device is not None:
                device.close()
        self._screen = self._joystick = None
        if self.options.window:
            spec = ScreenSpec(
                seed=self.seed,
                gui_channel=gui,
                config=config,
                fullscreen=self.options.fullscreen,
                keyboard=self.options.joystick == "keyboard",
            )
            screen = self._screen = ScreenProcess(spec, clock)
            screen.connect()
        joystick: JoystickDevice
        if self.options.joystick == "keyboard":
            if self._screen is None:
                raise DeviceError(
                    "the keyboard fallback reads keys in the distractor window; "
                    "it needs the window (drop --no-window)"
                )
            joystick = self._screen.keyboard
        else:
            joystick = PygameJoystick()
        self._joystick = joystick
        joystick.connect()

    def __exit__(self, *exc: object) -> None:
        devices: tuple[JoystickDevice | ScreenProcess | Wristband | ARSink | Robot | None, ...] = (
            self._joystick,
            self._screen,
            self._wristband,
            self._headset,
            self._robot,
        )
        for device in devices:
            if device is not None:
                with contextlib.suppress(DeviceError):
                    device.close()
