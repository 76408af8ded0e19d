"""Progress of long commands in a log file: plain lines with the count and the time left."""

from __future__ import annotations

import io
import subprocess
import sys
import time
from pathlib import Path

import pytest
from rich.console import Console

from labkit.cli import _progress
from labkit.cli._progress import counted_progress


class _LogClock:
    """A console writing to a string, as into a log file, and the clock its lines read."""

    def __init__(self, monkeypatch, start_s: float = 0.0) -> None:
        self.now = start_s
        monkeypatch.setattr(_progress, "CLOCK", lambda: self.now)
        self.out = io.StringIO()
        self.console = Console(file=self.out, force_terminal=False, width=60)  # lines longer

    def lines(self) -> list[str]:
        return self.out.getvalue().splitlines()


def test_in_a_log_it_prints_a_line_per_interval_and_one_at_the_end(monkeypatch) -> None:
    log = _LogClock(monkeypatch, 100.0)
    with counted_progress(
        log.console, "simulated participants", interval_s=30.0, beat_s=None
    ) as update:
        update(0, 240)
        for done, at in ((10, 110.0), (40, 160.0), (41, 161.0), (240, 700.0), (240, 701.0)):
            log.now = at
            update(done)
    assert log.lines() == [
        "simulated participants: 0/240 (0 %), 0 s elapsed, estimating…",
        # 10 done at 10 s is not shown (30 s since the last line have not passed); the pace
        # is from the first finished unit on: 30 in 50 s
        "simulated participants: 40/240 (16 %), 1 min 00 s elapsed, about 5 min 33 s left",
        "simulated participants: 240/240 (100 %), 10 min 00 s elapsed",
    ]


def test_a_resumed_run_estimates_the_time_left_from_its_own_work(monkeypatch) -> None:
    log = _LogClock(monkeypatch)
    with counted_progress(log.console, "simulated participants", beat_s=None) as update:
        update(200, 240)  # found done on disk: no estimate yet
        log.now = 30.0
        update(201)  # the first one of this run carries the start-up (workers, compilation)
        log.now = 60.0
        update(202)  # one in 30 s since: 38 more take 19 min
        log.now = 90.0
        update(239)
    assert log.lines() == [
        "simulated participants: 200/240 (83 %), 0 s elapsed, estimating…",
        "simulated participants: 201/240 (83 %), 30 s elapsed, estimating…",
        "simulated participants: 202/240 (84 %), 1 min 00 s elapsed, about 19 min 00 s left",
        "simulated participants: 239/240 (99 %), 1 min 30 s elapsed, about 2 s left",
    ]


def test_units_found_done_among_the_worked_ones_take_no_time_in_the_pace(monkeypatch) -> None:
    # A resumed fit replays its optimiser: the cache's participants come in bursts as the
    # replayed evaluations ask for them, before and between the ones it simulates.
    log = _LogClock(monkeypatch)
    with counted_progress(log.console, "simulated participants", beat_s=None) as update:
        update(0, 1000, found=0)
        log.now = 5.0
        update(600, found=600)  # replayed from the cache in 5 s: no pace yet
        log.now = 20.0
        update(601, found=600)  # the first simulated one (start-up)
        log.now = 25.0
        update(700, found=690)  # 90 found and 9 simulated in 5 s: 9 in 5 s is the pace
    assert log.lines()[-1] == (
        "simulated participants: 700/1000 (70 %), 25 s elapsed, about 2 min 47 s left"
    )


def test_the_first_unit_with_its_compilation_is_left_out_of_the_pace(monkeypatch) -> None:
    # The first participant took 60 s (numba compiling the kernels), the next ones 5 s each:
    # the time left is 5 s a participant, not 60 s or the mean of the two.
    log = _LogClock(monkeypatch)
    with counted_progress(log.console, "simulated trials", interval_s=5.0, beat_s=None) as update:
        update(0, 20)
        log.now = 60.0
        update(1)
        log.now = 70.0
        update(3)
    assert log.lines() == [
        "simulated trials: 0/20 (0 %), 0 s elapsed, estimating…",
        "simulated trials: 1/20 (5 %), 1 min 00 s elapsed, estimating…",
        "simulated trials: 3/20 (15 %), 1 min 10 s elapsed, about 1 min 25 s left",
    ]


def test_in_a_log_lines_come_at_a_steady_interval_while_nothing_finishes(monkeypatch) -> None:
    # A participant that takes minutes must not leave the log silent: the heartbeat prints
    # the same count again once an interval has passed on the clock.
    log = _LogClock(monkeypatch)
    with counted_progress(log.console, "analysis", interval_s=5.0, beat_s=0.05) as update:
        update(0, 4)
        for at in (6.0, 12.0):
            log.now = at
            deadline = time.monotonic() + 60
            while len(log.lines()) < (2 if at == 6.0 else 3) and time.monotonic() < deadline:
                time.sleep(0.05)
    assert log.lines() == [
        "analysis: 0/4 (0 %), 0 s elapsed, estimating…",
        "analysis: 0/4 (0 %), 6 s elapsed, estimating…",
        "analysis: 0/4 (0 %), 12 s elapsed, estimating…",
    ]


@pytest.mark.slow
def test_a_simulate_run_into_a_log_file_shows_its_progress(tmp_path: Path) -> None:
    log = tmp_path / "run.log"
    with open(log, "w") as handle:
        done = subprocess.run(
            [
                sys.executable,
                "-m",
                "labkit",
                "simulate",
                "demo-quick",
                "--participants",
                "2",
                "--replicates",
                "2",
                "--workers",
                "1",
                "--out",
                str(tmp_path / "run"),
            ],
            stdout=handle,
            stderr=subprocess.STDOUT,
            timeout=300,
        )
    text = log.read_text()
    assert done.returncode == 0, text
    assert "simulated participants: 0/4 (0 %)" in text
    assert "simulated participants: 4/4 (100 %)" in text


def test_the_pace_is_taken_from_the_first_finished_unit_on(monkeypatch) -> None:
    # fit-model's first batch (a Latin hypercube of 12 studies) reports after 4 min: the time
    # left comes from the pace after it (2 studies in 50 s), not from 14 studies in 5 min.
    log = _LogClock(monkeypatch)
    with counted_progress(log.console, "simulated studies", beat_s=None) as update:
        update(0, 47)
        log.now = 254.0
        update(12, 47)
        log.now = 304.0
        update(14, 47)
    assert log.lines()[-1] == (
        "simulated studies: 14/47 (29 %), 5 min 04 s elapsed, about 13 min 45 s left"
    )
