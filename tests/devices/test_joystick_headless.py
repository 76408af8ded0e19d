"""``labkit devices check`` on a machine without a display (an SSH session, a server): the
joystick's row says what to do in one line, and SDL prints nothing of its own."""

from __future__ import annotations

import json
import os
import subprocess
import sys


def test_devices_check_without_a_display_is_one_clear_line() -> None:
    env = {
        k: v
        for k, v in os.environ.items()
        if k not in ("DISPLAY", "WAYLAND_DISPLAY", "XDG_RUNTIME_DIR", "SDL_VIDEODRIVER")
    }
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "labkit",
            "devices",
            "check",
            "--no-timing",
            "--no-window",
            "--json",
        ],
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    # Observed before: "error: XDG_RUNTIME_DIR is invalid or not set in the environment."
    assert "XDG_RUNTIME_DIR" not in done.stderr, done.stderr
    assert done.stderr.strip() == "", done.stderr
    report = json.loads(done.stdout)
    joystick = next(d for d in report["devices"] if d["device"] == "joystick")
    if joystick["ready"]:  # a gamepad is plugged into this machine
        assert joystick["detail"].startswith("gamepad"), joystick
    else:
        assert joystick["detail"] == (
            "no joystick found: plug a gamepad in, or use the keyboard fallback "
            "(--joystick keyboard)"
        ), joystick
