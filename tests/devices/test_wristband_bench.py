"""Smoke test of ``labkit bench wristband`` (numbers are printed, never asserted)."""

from __future__ import annotations

import pytest

from labkit.bench import wristband


@pytest.mark.timeout(120)
def test_bench_prints_latency_rows_and_the_play_cost(capsys: pytest.CaptureFixture[str]) -> None:
    wristband.main(quick=True)
    out = capsys.readouterr().out
    lines = out.splitlines()
    assert lines[0].startswith("command -> ACK over a pty")
    twin = next(line for line in lines if line.startswith("python twin"))
    assert "p50" in twin and "not acknowledged" not in twin
    for name in ("native C core", "emulated AVR"):
        row = next(line for line in lines if line.startswith(name))
        assert "p50" in row or "not built" in row or "no ACK" in row
    assert any(line.strip().startswith("wall p50") for line in lines)
    assert any(line.strip().startswith("CPU  p50") for line in lines)
