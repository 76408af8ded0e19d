"""Smoke tests of the trial-loop benchmarks: they run and print their tables (no timing asserts)."""

from __future__ import annotations

import pytest

from labkit.bench import loop, trial


@pytest.mark.slow
def test_bench_trial_prints_its_stage_table(capsys) -> None:
    trial.main(quick=True)
    out = capsys.readouterr().out
    for stage in ("inference", "participant", "robot", "feedback", "record_writer", "ticks/s"):
        assert stage in out


@pytest.mark.slow
def test_bench_loop_prints_lateness_percentiles(capsys) -> None:
    loop.main(quick=True, duration_s=1.0)
    out = capsys.readouterr().out
    assert "p99.9" in out and "> 5 ms" in out and "deadline rule" in out
