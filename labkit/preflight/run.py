"""The checks before a session, in their order: :func:`run_preflight`.

First every device the session's options name (the robot, the person's joystick and screen or
the simulated participant's hands, the wristband, the headset), and for a person the frame rate
the participant's screen draws (:mod:`~labkit.preflight.screen_rate`); then, for a wall-clock
session whose devices are all ready, this PC's timing (a few seconds of the real trial loop). The
experimenter's side (:class:`PreflightUI`) is told each step as it happens — the timing run
takes seconds — and the caller hands the result to
:func:`~labkit.study.session.run_session`, which refuses through it.
"""

from __future__ import annotations

from typing import Protocol

from labkit.preflight.devices import DeviceCheck, check_devices
from labkit.preflight.result import PreflightResult
from labkit.preflight.screen_rate import check_screen_rate
from labkit.preflight.timing import TimingCheck, check_timing
from labkit.protocol.model import Protocol as StudyProtocol
from labkit.study.session_options import SessionOptions

__all__ = ["PreflightUI", "run_preflight"]


class PreflightUI(Protocol):
    """What the experimenter is shown while the checks run (the CLI prints it)."""

    def devices_checked(self, checks: tuple[DeviceCheck, ...]) -> None:
        """Every device's readiness."""
        ...

    def measuring_timing(self, seconds: float) -> None:
        """The timing run starts and takes ``seconds``."""
        ...

    def timing_measured(self, check: TimingCheck, accept: bool) -> None:
        """The timing verdict; ``accept``: a failing one will be accepted."""
        ...


def run_preflight(
    protocol: StudyProtocol,
    options: SessionOptions,
    *,
    ui: PreflightUI | None = None,
    play_test: bool = False,
) -> PreflightResult:
    """Check the devices of a session with ``options``, then (wall clock) this PC's timing.

    Parameters
    ----------
    protocol : Protocol
        The study's protocol (its channels say which devices; its ``timing`` the rule).
    options : SessionOptions
        The session's options (robot, participant, joystick, window, wristband, live link).
    ui : PreflightUI, optional
        Told each step; nothing is shown by default.
    play_test : bool
        A serial wristband also plays its ``test`` pattern.

    Returns
    -------
    PreflightResult
        Never refuses by itself: :meth:`PreflightResult.require` does (``run_session`` calls it).
    """
    checks = tuple(
        check_devices(
            protocol,
            robot=options.robot,
            participant=options.participant,
            joystick=options.joystick,
            window=options.window,
            live=options.live,
            wristband=options.wristband,
            play_test=play_test,
            familiarisation=options.familiarisation,
            allow_simulated=options.allow_simulated,
        )
    )
    screen_ready = any(c.device == "distractor screen" and c.ready for c in checks)
    if options.participant != "sim" and options.window and screen_ready:
        # The participant's window on the real display, at the protocol's frame rate.
        rate = check_screen_rate(
            protocol, fullscreen=options.fullscreen, accept=options.accept_timing
        )
        checks = (*checks, rate)
    if ui is not None:
        ui.devices_checked(checks)
    result = PreflightResult(
        checks, timing_needed=options.clock_kind == "wall", accept_timing=options.accept_timing
    )
    if not (result.timing_needed and result.devices_ready):
        return result
    if ui is not None:
        ui.measuring_timing(protocol.timing.check_s)
    timing = check_timing(protocol)
    if ui is not None:
        ui.timing_measured(timing, options.accept_timing)
    return PreflightResult(checks, timing, timing_needed=True, accept_timing=options.accept_timing)
