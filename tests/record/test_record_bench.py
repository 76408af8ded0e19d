"""Smoke tests of ``labkit bench recorder`` and ``labkit bench reader``: they run and print each
measurement."""

from __future__ import annotations

import re

import pytest

from labkit.bench import reader, recorder


@pytest.mark.slow
def test_recorder_benchmark_prints_its_table(capsys: pytest.CaptureFixture[str]) -> None:
    recorder.main(quick=True)
    out = capsys.readouterr().out
    for needle in (
        "write(),",
        "sustained",
        "write_many()",
        "mcap.Writer",
        "fsync on",
        "synchronous=FULL",
        "SIGKILL of a 1 kHz writer",
        "zstd level 1",
        "lz4 level 0",
    ):
        assert needle in out, needle


@pytest.mark.slow
def test_reader_benchmark_reads_every_recorded_tick(capsys: pytest.CaptureFixture[str]) -> None:
    reader.main(quick=True)  # raises unless each pass read every tick it recorded
    out = capsys.readouterr().out
    assert re.search(r"protocol demo-quick, \d+ trial files", out), out
    for what in ("with robot state", "without robot state"):
        assert re.search(rf"read_trial_samples {what}.*: [\d,]+ ticks/s of CPU", out), out
