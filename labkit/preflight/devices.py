"""Is every device a session needs ready? One check per device, opening and closing each.

``labkit devices check`` prints these checks; :func:`~labkit.preflight.run.run_preflight` runs
them before a session, which is refused when one is not ready
(:meth:`~labkit.preflight.result.PreflightResult.require`: a person with no real display, a
robot that does not answer, a wristband whose firmware does not reply). Each check says what
answered (``backend``) and whether it is a simulated twin, so an experimenter sees at a glance
what a session would really drive.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from labkit.devices.display import find_display
from labkit.devices.joystick import PygameJoystick
from labkit.devices.robot import make_robot
from labkit.devices.robot.base import Robot
from labkit.devices.robot.pose import Pose
from labkit.devices.wristband_serial import ping_wristband
from labkit.errors import DeviceError
from labkit.protocol.model import Protocol
from labkit.protocol.rotation import angle_between, rotvec_from_rpy
from labkit.study.plan import plan_session
from labkit.study.session_options import LiveLink
from labkit.study.simulated_devices import SimulatedPerception, simulated_perception

__all__ = ["DeviceCheck", "check_devices", "check_robot_pose"]


@dataclass(frozen=True)
class DeviceCheck:
    """One device's readiness, as ``labkit devices check`` reports it.

    ``backend`` names what answered (``sim``, ``franka``, ``keyboard``, ``x11``...);
    :meth:`as_dict` is the ``--json`` form.
    """

    device: str
    ready: bool
    simulated: bool
    detail: str
    backend: str = ""

    @property
    def status(self) -> str:
        """``ready`` or ``not ready``."""
        return "ready" if self.ready else "not ready"

    def as_dict(self) -> dict[str, str | bool]:
        """``{"device", "status", "backend", "detail", "ready", "simulated"}``."""
        return {
            "device": self.device,
            "status": self.status,
            "backend": self.backend,
            "detail": self.detail,
            "ready": self.ready,
            "simulated": self.simulated,
        }


def _pose_offset(
    protocol: Protocol, pose: Pose, *, familiarisation: bool = True
) -> tuple[float, float, str]:
    """(metres, degrees, which task) from ``pose`` to the start pose of a session's first trial.

    The first trial is the session plan's (:func:`labkit.study.plan.plan_session`): the
    familiarisation task when the session has a familiarisation, else the first task.
    """
    import numpy as np

    first = plan_session(protocol, [protocol.condition_ids[0]], familiarisation=familiarisation)[0]
    task = protocol.task(first.task)
    metres = float(np.linalg.norm(np.asarray(pose.position) - task.start_position))
    turn = angle_between(rotvec_from_rpy(task.start_rpy), pose.orientation)
    which = f"the first trial ({task.name}{', the familiarisation' if first.practice else ''})"
    return metres, math.degrees(turn), which


def _check_robot(protocol: Protocol, robot: str, familiarisation: bool) -> DeviceCheck:

    try:
        with make_robot(robot) as arm:
            return check_robot_pose(protocol, arm, familiarisation=familiarisation)
    except DeviceError as error:
        return DeviceCheck("robot", False, robot != "franka", str(error), robot)


def check_robot_pose(
    protocol: Protocol, arm: Robot, *, familiarisation: bool = True
) -> DeviceCheck:
    """The robot check of a connected ``arm``: how far its end effector is from the start pose.

    The distance is the Euclidean distance of the end effector's position from the start
    position of a session's first trial, in metres, and the angle of the rotation between their
    orientations, in degrees. A real robot (``franka``) drives itself to the start pose when a
    trial starts, so the message asks to clear its path; a simulated one (``sim``,
    ``pybullet``) is put there, so there is nothing to do.
    """
    kind = arm.kind
    metres, degrees, task = _pose_offset(
        protocol, arm.state().pose, familiarisation=familiarisation
    )
    where = f"end effector {metres:.3f} m and {degrees:.0f}° from the start pose of {task}"
    if kind != "franka":
        return DeviceCheck(
            "robot",
            True,
            True,
            f"{kind} backend answered: {where}; the "
            "simulated robot resets itself to each trial's start pose",
            kind,
        )
    return DeviceCheck(
        "robot",
        True,
        False,
        f"{kind} answered: {where}; it drives itself "
        "there when a trial starts, so clear its path first",
        kind,
    )


def _needs(protocol: Protocol, channel: str) -> bool:
    return any(c.has(channel) for c in protocol.conditions)


def check_devices(
    protocol: Protocol,
    *,
    robot: str = "sim",
    participant: str = "human",
    joystick: str = "pygame",
    window: bool = True,
    live: LiveLink | None = None,
    wristband: str = "sim",
    play_test: bool = False,
    familiarisation: bool = True,
    allow_simulated: frozenset[str] = frozenset(),
) -> list[DeviceCheck]:
    """Check every device the protocol needs, opening and closing each one.

    ``wristband`` is ``sim`` or a serial ``PORT[@BAUD]``; with ``play_test`` a serial wristband
    also plays its ``test`` pattern (every vibrotactor in turn, a short squeeze).
    ``familiarisation`` says whether the session starts with one (the robot's start pose is
    then the familiarisation task's).

    For a person, a simulated twin of a device the participant must perceive (the headset in
    the AR conditions, the wristband in the haptic ones) is *not ready*, and says what the
    participant would miss, unless its channel is in ``allow_simulated``
    (:mod:`labkit.study.simulated_devices`); a simulated robot is ready and says that the
    participant sees it on the screen's view.

    Returns
    -------
    list of DeviceCheck
        robot, joystick, distractor screen, wristband (if a condition has the haptic channel)
        and AR sink (if a condition has the AR channel): with ``live`` (a started
        ``labkit.live.LiveServer``) the headset page's URL, whether a headset is connected
        and whether it is calibrated.
    """
    checks = [_check_robot(protocol, robot, familiarisation)]
    twins = {
        t.channel: t
        for t in simulated_perception(
            protocol,
            participant=participant,
            live=live is not None,
            wristband=wristband,
            allow=allow_simulated,
        )
    }
    if participant == "human" and checks[0].simulated and checks[0].ready:
        robot_check = checks[0]
        checks[0] = DeviceCheck(
            robot_check.device,
            True,
            True,
            "simulated twin — the participant sees it on the screen view (the distractor "
            f"window's robot view); {robot_check.detail}",
            robot_check.backend,
        )
    if participant == "sim":
        checks.append(
            DeviceCheck("joystick", True, True, "the simulated participant's hand", "sim")
        )
        checks.append(
            DeviceCheck(
                "distractor screen",
                True,
                True,
                "headless: a simulated participant needs no display (the "
                "game runs as a model, without a window)",
                "model",
            )
        )
    else:
        checks.append(_check_joystick(joystick))
        checks.append(_check_screen(window))
    if _needs(protocol, "haptic"):
        checks.append(_perceived(_check_wristband(wristband, play_test), twins.get("haptic")))
    if _needs(protocol, "ar"):
        checks.append(_perceived(_check_headset(live), twins.get("ar")))
    return checks


def _perceived(check: DeviceCheck, twin: SimulatedPerception | None) -> DeviceCheck:
    """A person's check of a perceived device that is only its twin: refused unless allowed."""
    if twin is None:
        return check
    return DeviceCheck(check.device, twin.allowed, True, twin.detail(), check.backend)


def _check_headset(live: LiveLink | None) -> DeviceCheck:
    if live is None:
        return DeviceCheck(
            "AR headset",
            True,
            True,
            "simulated headset only (add --live [HOST:]PORT to serve the headset page)",
            "sim",
        )
    status = live.status()
    calibration = (
        f"calibrated (RMS {(status.calibration_rms_m or 0.0) * 1000:.1f} mm)"
        if status.calibrated
        else "not calibrated"
    )
    link = "connected" if status.headset_connected else "not connected yet"
    return DeviceCheck(
        "AR headset",
        True,
        not status.headset_connected,
        f"{link}, {calibration}; page {status.page_url}",
        "live",
    )


def _check_screen(window: bool) -> DeviceCheck:

    if not window:
        return DeviceCheck(
            "distractor screen",
            False,
            False,
            "--no-window: a person would have no game to play and no GUI "
            "condition to see; only --participant sim runs without a window",
            "none",
        )
    display = find_display()
    if not display.ready:
        return DeviceCheck("distractor screen", False, False, display.detail, display.kind)
    return DeviceCheck(
        "distractor screen",
        True,
        False,
        f"pygame window in its own process on {display.detail}",
        display.kind,
    )


def _check_wristband(spec: str, play_test: bool) -> DeviceCheck:
    if spec == "sim":
        return DeviceCheck(
            "wristband",
            True,
            True,
            "simulated wristband (the twin; --wristband PORT for the device)",
            "sim",
        )

    try:
        r = ping_wristband(spec, pattern="test" if play_test else None)
    except DeviceError as error:
        return DeviceCheck("wristband", False, False, str(error), "serial")
    detail = (
        f"firmware {r['firmware']} ({r['target']}) on {r['port']}, protocol "
        f"{r['protocol']}, {r['motors']} motors"
        + (f", PING {r['ping_ms']:.1f} ms" if r["ping_ms"] is not None else "")
        + (
            ""
            if r["table_matches"]
            else f"; its pattern table {r['table_crc']} differs from labkit's"
        )
    )
    if play_test:
        if not r["done"]:
            return DeviceCheck(
                "wristband",
                False,
                False,
                f"{detail}; the test pattern did not finish: {r['detail']}",
                "serial",
            )
        detail += f"; test pattern played (ACK {r['ack_latency_ms']:.1f} ms, DONE)"
    return DeviceCheck("wristband", True, False, detail, "serial")


def _check_joystick(kind: str) -> DeviceCheck:
    if kind == "keyboard":
        return DeviceCheck(
            "joystick",
            True,
            False,
            "keyboard fallback in the distractor window (the controls table says what "
            "each key does)",
            "keyboard",
        )

    device = PygameJoystick()
    try:
        device.connect()
    except DeviceError as error:
        return DeviceCheck("joystick", False, False, str(error), "pygame")
    try:
        return DeviceCheck("joystick", True, False, f"gamepad {device.name!r}", "pygame")
    finally:
        device.close()
