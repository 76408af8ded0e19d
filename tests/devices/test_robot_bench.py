"""Smoke test of ``labkit bench robot`` (numbers are printed, never asserted)."""

from __future__ import annotations

import pytest

from labkit.bench import robot


def test_bench_prints_a_row_per_backend(capsys: pytest.CaptureFixture[str]) -> None:
    robot.main(quick=True)
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].split()[:2] == ["backend", "calls"]
    assert [line.split()[0] for line in lines[1:]] == ["sim", "pybullet", "franka", "scipy"]
    for line in lines[1:4]:
        assert all(float(x) > 0 for x in line.split()[2:4])
