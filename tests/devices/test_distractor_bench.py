"""Smoke test of ``labkit bench screen``: it runs every mode and prints its table (no timing).

How many ticks ran on time and how many frames a second the window drew depend on the machine
and its load; the benchmark prints them. Here only what holds at any speed is checked.
"""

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
    assert rows["window"][-2:] == ["frames", "fps"]
    for mode in screen.MODES:
        assert rows[mode][1] == "normal"
        ticks, skipped, frames = int(rows[mode][2]), int(rows[mode][8]), int(rows[mode][9])
        # A 1 s trial on the 1 kHz grid ends at its first tick at or after 1 s: every grid
        # point before it either ran or was skipped after a stall, however slow the machine.
        assert ticks >= 1 and ticks + skipped >= 1000
        # The window drew (or, without one, the loop stepped) frames, and they were counted.
        assert frames >= 1 and float(rows[mode][10]) > 0
