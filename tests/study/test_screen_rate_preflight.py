"""The check before a person's session draws the participant's screen at the protocol's frame
rate on the real display (Xvfb here) and refuses a PC that cannot (issue 25, item 3)."""

from __future__ import annotations

import dataclasses

import pytest

from labkit.preflight import PreflightError, PreflightResult
from labkit.preflight.screen_rate import SCREEN_RATE_DEVICE, check_screen_rate
from labkit.protocol.model import bundled_protocol, load_protocol

PROTOCOL = load_protocol(bundled_protocol("demo-quick"))


@pytest.fixture
def on_xvfb(x_display, monkeypatch: pytest.MonkeyPatch) -> None:
    for name, value in x_display.env({}).items():
        monkeypatch.setenv(name, value)  # the spawned screen process inherits them


@pytest.mark.slow
def test_a_screen_drawing_below_min_fps_is_refused_unless_accepted(
    on_xvfb, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("LABKIT_SCREEN_FPS_CAP", "10")  # a PC that draws 10 frames a second
    refused = check_screen_rate(PROTOCOL, seconds=1.0)
    assert refused.device == SCREEN_RATE_DEVICE and not refused.ready
    assert "frames/s" in refused.detail and "at least 30" in refused.detail
    assert "would be marked degraded" in refused.detail
    with pytest.raises(PreflightError, match="Not every device is ready"):
        PreflightResult((refused,), timing_needed=False).require()
    accepted = check_screen_rate(PROTOCOL, seconds=1.0, accept=True)
    assert accepted.ready and "accepted with --accept-timing" in accepted.detail


@pytest.mark.slow
def test_a_screen_that_keeps_the_minimum_passes(on_xvfb) -> None:
    # Any PC draws 5 frames a second: the check passes and says what it measured.
    modest = dataclasses.replace(
        PROTOCOL, distractor=dataclasses.replace(PROTOCOL.distractor, min_fps=5.0)
    )
    check = check_screen_rate(modest, seconds=1.0)
    assert check.ready, check.detail
    assert "the participant's screen drew" in check.detail
