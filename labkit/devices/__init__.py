"""Device drivers — robot, joystick, wristband, AR sink, distractor screen — each with a twin."""

__all__: list[str] = []
