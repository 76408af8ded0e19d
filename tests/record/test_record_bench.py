"""Smoke test of ``labkit bench recorder``: it runs and prints each measurement."""

from __future__ import annotations

import pytest

from labkit.bench import recorder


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
