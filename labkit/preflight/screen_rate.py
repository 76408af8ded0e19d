"""Can this PC draw the participant's screen at the protocol's frame rate? The check before a
person's session, beside the loop's timing check.

A screen that draws too few frames makes the distractor jerky (the game still plays in real
time: it advances by elapsed time), and a trial below the protocol's ``distractor.min_fps`` is
marked degraded. So before a person's session, :func:`check_screen_rate` opens the participant's
window on the real display, as a session does (its own process, the GUI condition's belief panel
and, for a simulated robot, the robot view: the heaviest frame), plays the game for a couple of
seconds at the protocol's ``distractor.frame_rate_hz`` and measures the frames it drew. Below
``min_fps`` the check is *not ready*, so the session is refused as for any device that is not
ready, with the measured rate and what to do in the message, unless the experimenter accepts
this PC's timing (``--accept-timing``, which covers the screen's rate too).
"""

from __future__ import annotations

import time

import numpy as np

from labkit.devices.distractor.process import ScreenProcess, ScreenProcessError, ScreenSpec
from labkit.devices.views import GuiView
from labkit.preflight.devices import DeviceCheck
from labkit.protocol.model import Protocol
from labkit.study.distractor_drivers import distractor_config, robot_scene

__all__ = ["SCREEN_RATE_DEVICE", "check_screen_rate"]

#: The name of the check in ``labkit devices check`` and ``session run``'s table.
SCREEN_RATE_DEVICE = "screen frame rate"


def check_screen_rate(
    protocol: Protocol, *, seconds: float = 2.0, fullscreen: bool = False, accept: bool = False
) -> DeviceCheck:
    """Draw the participant's screen for ``seconds`` and judge its frame rate (module doc).

    ``accept`` (``--accept-timing``, which accepts this PC's timing) lets a session start on a
    screen that is too slow; the check says so, and every trial below ``min_fps`` is still
    marked degraded.
    """
    settings = protocol.distractor
    task = max(protocol.tasks, key=lambda t: len(t.goal_ids))
    names = tuple(g.name for g in task.goals)
    spec = ScreenSpec(
        seed=0,
        gui_channel=True,
        config=distractor_config(settings),
        fullscreen=fullscreen,
    )
    try:
        with ScreenProcess(spec) as screen:
            screen.start_trial("preflight", task.id)
            screen.show_robot_scene(robot_scene(protocol, task.id))
            screen.show_robot(tuple(float(v) for v in task.start_position[:3]))  # type: ignore[arg-type]
            belief = np.full(len(names), 1.0 / len(names))
            deadline = time.monotonic() + seconds
            while time.monotonic() < deadline:
                screen.show_gui(GuiView(names, belief, alert=True))
                screen.poll()
                time.sleep(0.02)
            final = screen.stop()
    except ScreenProcessError as error:
        return DeviceCheck(SCREEN_RATE_DEVICE, False, False, f"could not draw it: {error}", "")
    fps = final.frame_rate_hz
    measured = (
        f"drew {fps:.1f} frames/s over {final.play_s:.1f} s (the protocol asks "
        f"{settings.frame_rate_hz:g}, at least {settings.min_fps:g})"
    )
    if fps >= settings.min_fps:
        return DeviceCheck(SCREEN_RATE_DEVICE, True, False, f"the participant's screen {measured}")
    if accept:
        return DeviceCheck(
            SCREEN_RATE_DEVICE,
            True,
            False,
            f"the participant's screen {measured}: accepted with --accept-timing; every trial "
            "below the minimum is marked degraded",
        )
    return DeviceCheck(
        SCREEN_RATE_DEVICE,
        False,
        False,
        f"the participant's screen {measured}: its trials would be marked degraded. Close "
        "other programs, use a smaller window (no --fullscreen) or a faster PC, and check again",
    )
