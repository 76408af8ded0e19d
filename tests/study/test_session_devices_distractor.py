"""A person's distractor window follows the condition's distractor settings: a level that
changes the game (here the target's speed) gets a window built with its settings, as the
simulated session's in-loop game does."""

from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path

import design_protocols as designs
import pytest

from labkit.clock import WallClock
from labkit.protocol import load_protocol
from labkit.study.distractor_drivers import distractor_config
from labkit.study.session_devices import SessionDevices
from labkit.study.session_options import SessionOptions


@dataclass
class _Row:
    enrolment_index: int = 0


def test_a_persons_window_is_built_with_each_conditions_distractor_settings(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    feedback = copy.deepcopy(designs.FEEDBACK)
    feedback["levels"][1]["distractor"] = {"target_speed": 0.9}  # ar_haptic: a faster target
    protocol = load_protocol(designs.write(designs.designed([feedback]), tmp_path / "p.yaml"))
    assert protocol.distractor_for("ar_haptic").target_speed == 0.9
    assert protocol.distractor_for("gui").target_speed != 0.9
    options = SessionOptions(joystick="keyboard", window=True)
    clock = WallClock()
    with SessionDevices(protocol, options, _Row(), seed=1) as devices:
        seen = {}
        for condition in ("gui", "ar_haptic", "gui"):
            screen = devices.participant_screen(clock, condition)
            assert screen is not None
            seen.setdefault(condition, set()).add(screen.spec.config)
            assert screen.spec.config == distractor_config(protocol.distractor_for(condition))
    assert seen["gui"] != seen["ar_haptic"]
    assert len(seen["gui"]) == 1  # the same settings each time it comes back
