"""``--allow-simulated`` given once per device, as each device's hint words it.

Walking issue 25: ``devices check`` said of the wristband "... or run with --allow-simulated
haptic" and of the headset "... or run with --allow-simulated ar". Following both hints,
``--allow-simulated haptic --allow-simulated ar`` kept only the last one: the wristband was
still NOT READY with the same advice. Every one given counts now, as ``ar,haptic`` does.
"""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from labkit.cli import app
from labkit.errors import StudyError
from labkit.study.simulated_devices import parse_allow_simulated

ARGS = ["devices", "check", "--joystick", "keyboard", "--no-timing", "--no-window", "--json"]


def _twins(*flags: str) -> dict[str, bool]:
    shown = CliRunner().invoke(app, [*ARGS, *flags], env={"COLUMNS": "250"})
    devices = json.loads(shown.output)["devices"]
    return {d["device"]: d["ready"] for d in devices if d["device"] in ("wristband", "AR headset")}


def test_the_option_given_twice_allows_both_twins() -> None:
    assert _twins("--allow-simulated", "haptic") == {"wristband": True, "AR headset": False}
    both = {"wristband": True, "AR headset": True}
    assert _twins("--allow-simulated", "haptic", "--allow-simulated", "ar") == both
    assert _twins("--allow-simulated", "ar,haptic") == both


def test_an_unknown_channel_among_several_is_still_refused() -> None:
    with pytest.raises(StudyError, match="--allow-simulated takes ar and/or haptic"):
        parse_allow_simulated(["ar", "headset"])
