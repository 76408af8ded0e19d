"""Every key of the keyboard fallback is documented, from one source (issue 25, 6).

Observed: only arrows/WASD and Esc were documented, while ``devices/keyboard.py`` also maps
Shift, Q/E, Space, Tab and Enter, and height and orientation need them. Now
:func:`labkit.devices.keyboard.key_bindings` lists every key with what the protocol's joystick
makes of it; ``devices check`` prints it and the README's table is its Markdown. Each row's
action is checked here against what the real keyboard device and the protocol's joystick
mapping do with that key pressed, so the table cannot say one thing while the keys do another.
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from typer.testing import CliRunner

from labkit.cli import app
from labkit.devices.joystick_mapping import JoystickMapping
from labkit.devices.keyboard import GAMEPAD_BUTTONS, KeyboardJoystick, key_bindings, markdown_table
from labkit.protocol.model import bundled_protocol, load_protocol

README = Path(__file__).resolve().parents[2] / "README.md"
#: The words a person reads for each state component's + and − direction (robot base frame).
WORDS = {
    "x": ("forward", "back"),
    "y": ("left", "right"),
    "z": ("up", "down"),
    "rx": ("roll +", "roll −"),
    "ry": ("pitch +", "pitch −"),
    "rz": ("yaw +", "yaw −"),
}
KEYS = {
    "←": "K_LEFT",
    "→": "K_RIGHT",
    "↑": "K_UP",
    "↓": "K_DOWN",
    "A": "K_a",
    "D": "K_d",
    "W": "K_w",
    "S": "K_s",
    "Q": "K_q",
    "E": "K_e",
    "Space": "K_SPACE",
    "Esc": "K_ESCAPE",
    "Tab": "K_TAB",
    "Enter": "K_RETURN",
}


@pytest.fixture
def keyboard(monkeypatch: pytest.MonkeyPatch) -> Iterator[tuple[Any, KeyboardJoystick]]:
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    import pygame

    pygame.display.init()
    pygame.event.clear()
    with KeyboardJoystick() as device:
        yield pygame, device
    pygame.display.quit()


def _press(pygame: Any, device: KeyboardJoystick, key: str, shift: bool) -> Any:
    """The reading with ``key`` held (and Shift), then every key released again."""
    code = getattr(pygame, KEYS[key])
    mod = pygame.KMOD_LSHIFT if shift else 0
    pygame.event.post(pygame.event.Event(pygame.KEYDOWN, key=code, mod=mod))
    reading = device.read()
    pygame.event.post(pygame.event.Event(pygame.KEYUP, key=code, mod=0))
    device.read()
    return reading


def test_every_binding_says_what_its_key_does(keyboard: tuple[Any, KeyboardJoystick]) -> None:
    pygame, device = keyboard
    protocol = load_protocol(bundled_protocol("mullen2021"))
    placing = protocol.task("placing")  # its state has position and orientation: both modes
    mapping = JoystickMapping.from_protocol(
        protocol.joystick, placing.state, protocol.autonomy.max_speed
    )
    rows = key_bindings(protocol.joystick)
    # Every key the keyboard device knows is in the table, each once.
    keys = [k for r in rows for k in re.split(r" or |Shift \+ ", r.key) if k]
    assert sorted(set(keys)) == sorted(KEYS) and len(rows) == 14
    for row in rows:
        shift = row.key.startswith("Shift + ")
        for key in row.key.removeprefix("Shift + ").split(" or "):
            reading = _press(pygame, device, key, shift)
            said = []
            for mode in mapping.modes:
                a_h = mapping.map(reading, mode)
                moved = [
                    WORDS[c][0 if v > 0 else 1]
                    for c, v in zip(placing.state, a_h, strict=True)
                    if abs(v) > 1e-12
                ]
                if moved:
                    said.append((mode, moved))
            pressed = [GAMEPAD_BUTTONS[i] for i, b in enumerate(reading.buttons) if b]
            if pressed:
                index = GAMEPAD_BUTTONS.index(pressed[0])
                if index == protocol.joystick.stop_button:
                    assert row.action.startswith("stop button"), row
                elif index == protocol.joystick.mode_button:
                    assert "switches between" in row.action, row
                else:
                    assert row.action == "not used by this protocol", row
            elif not said:
                assert row.action == "not used by this protocol", row
            else:
                for mode, moved in said:
                    for word in moved:
                        assert f"{mode}: {word}" in row.action, (row, mode, moved)


def test_the_readme_table_is_the_codes(tmp_path: Path) -> None:
    table = markdown_table(key_bindings(load_protocol(bundled_protocol("mullen2021")).joystick))
    text = README.read_text("utf-8")
    match = re.search(r"<!-- keys: generated[^\n]*-->\n(.*?)<!-- keys: end -->", text, re.S)
    assert match, "README.md has no generated key table"
    assert match.group(1) == table, "regenerate it with `labkit devices keys --markdown`"
    runner = CliRunner()
    printed = runner.invoke(app, ["devices", "keys", "--markdown"])
    assert printed.exit_code == 0 and printed.output == table


def test_devices_check_shows_every_binding(monkeypatch: pytest.MonkeyPatch) -> None:
    from labkit.cli._common import console

    # The console's width is fixed when labkit.cli is first imported (COLUMNS then): give it
    # room for the table's widest row, whichever test imported it first.
    monkeypatch.setattr(console, "width", 250)
    rows = key_bindings(load_protocol(bundled_protocol("mullen2021")).joystick)
    runner = CliRunner()
    args = ["devices", "check", "--joystick", "keyboard", "--no-timing", "--no-window"]
    shown = runner.invoke(app, args, env={"COLUMNS": "250"})
    # --no-window: the screen is not ready (exit 2), and the controls are shown all the same.
    assert shown.exit_code == 2, shown.output
    for row in rows:
        line = next((ln for ln in shown.output.splitlines() if f" {row.key} " in ln), None)
        assert line is not None and row.name in line and row.action in line, row
    # The simulated headset and wristband are allowed here (this machine has neither).
    data = json.loads(
        runner.invoke(app, [*args, "--allow-simulated", "ar,haptic", "--json"]).output
    )
    assert data["keys"] == [{"name": r.name, "key": r.key, "action": r.action} for r in rows]
    assert np.all([d["ready"] for d in data["devices"] if d["device"] != "distractor screen"])
