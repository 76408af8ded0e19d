"""Smoke tests of the calibration and simulated-participant benchmarks (they print tables)."""

from __future__ import annotations

import pytest

from labkit.bench import calibration, sim


@pytest.mark.slow
def test_calibration_quick_prints_its_tables(capsys: pytest.CaptureFixture[str]) -> None:
    calibration.main(quick=True)
    out = capsys.readouterr().out
    assert "protocol demo-quick: alpha 0.4, beta 0.1" in out
    assert "directed / brief" in out and "when and where" in out and "answer:" in out
    assert "circular prompt response direction" in out


def test_sim_bench_quick_prints_costs(capsys: pytest.CaptureFixture[str]) -> None:
    sim.main(quick=True)
    out = capsys.readouterr().out
    assert "act() between decisions (held), ns/call" in out and "us/tick" in out
