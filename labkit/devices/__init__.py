"""Device drivers — robot, joystick, wristband, AR sink, distractor screen — each with a twin.

* :mod:`~labkit.devices.robot` — ``sim``, ``pybullet`` and ``franka`` backends behind one
  interface and one safety stage (:func:`make_robot`).
* :mod:`~labkit.devices.inputs` — the participant-input interfaces; :mod:`~labkit.devices.joystick`
  (pygame, hot-plug), :mod:`~labkit.devices.keyboard` (fallback), :mod:`~labkit.devices.mouse`,
  :mod:`~labkit.devices.joystick_mapping` (axes → a_h).
* :mod:`~labkit.devices.distractor` — the distractor game, its window, the window's process.
* :mod:`~labkit.devices.wristband`, :mod:`~labkit.devices.ar_sink` — interfaces and simulated
  twins of the haptic wristband and the AR headset.
* :mod:`~labkit.devices.views` — what the screen and the wristband are asked to show (the GUI's
  content, a haptic cue), the values the feedback channels hand to the devices.
"""

from __future__ import annotations

from labkit._lazy import lazy_exports

_SOURCES = {
    name: f"labkit.devices.{module}"
    for name, module in {
        "make_robot": "robot",
        "Pose": "robot",
        "RobotState": "robot",
        "SafetyLimits": "robot",
        "JoystickDevice": "inputs",
        "JoystickReading": "inputs",
        "PointerDevice": "inputs",
        "JoystickMapping": "joystick_mapping",
        "PygameJoystick": "joystick",
        "KeyboardJoystick": "keyboard",
        "PygameMouse": "mouse",
        "DistractorGame": "distractor",
        "DistractorScreen": "distractor",
        "ScreenProcess": "distractor",
        "Wristband": "wristband",
        "SimulatedWristband": "wristband",
        "ARSink": "ar_sink",
        "SimulatedHeadset": "ar_sink",
        "GuiView": "views",
        "HapticCue": "views",
    }.items()
}
__getattr__, __dir__ = lazy_exports(__name__, _SOURCES)

__all__ = sorted(_SOURCES)
