"""Smoke test of ``labkit bench screen``: it runs every mode and prints its table (no timing)."""

from __future__ import annotations

import pytest

from labkit.bench import screen


@pytest.mark.slow
def test_the_screen_benchmark_prints_a_row_per_mode(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    screen.main(quick=True)
    out = capsys.readouterr().out
    rows = {line.split()[0]: line.split() for line in out.splitlines() if line.split()}
    for mode in screen.MODES:
        assert rows[mode][1] == "normal"
        ticks, skipped, frames = int(rows[mode][2]), int(rows[mode][8]), int(rows[mode][9])
        # A 1 s trial at 1 kHz: every grid tick either ran or was skipped after a stall.
        assert 900 <= ticks + skipped <= 1100
        # About a second of 60 Hz distractor frames (the thread also renders while the trial
        # is set up and torn down).
        assert 20 < frames <= 120
