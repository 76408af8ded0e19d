"""What the experimenter reads at a trial's end, in a real pseudo-terminal: the progress bar's
last line agrees with the ``done`` line under it (time, belief)."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from labkit.cli import app

pexpect = pytest.importorskip("pexpect")

ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]")
BAR = re.compile(r"trial (\d+) of \d+ \w+ \S+ t=\s*([\d.]+) s\s+max b=([\d.]+)")
DONE = re.compile(r"Trial (\d+) of \d+ done: \w+ after ([\d.]+) s; b\(true goal\)=([\d.]+)")


@pytest.mark.slow
def test_the_bar_ends_on_the_trials_end_state(tmp_path: Path) -> None:
    study = tmp_path / "study"
    runner = CliRunner()
    assert (
        runner.invoke(app, ["study", "init", str(study), "--protocol", "demo-quick"]).exit_code == 0
    )
    assert (
        runner.invoke(
            app,
            [
                "participant",
                "add",
                str(study),
                "P01",
                "--age",
                "30",
                "--handedness",
                "right",
                "--consent",
            ],
        ).exit_code
        == 0
    )
    child = pexpect.spawn(
        sys.executable,
        [
            "-m",
            "labkit",
            "session",
            "run",
            str(study),
            "P01",
            "--participant",
            "sim",
            "--yes",
            "--no-familiarisation",
        ],
        encoding="utf-8",
        timeout=240,
        dimensions=(50, 160),
    )
    child.expect(pexpect.EOF)
    child.close()
    assert child.exitstatus == 0, child.before
    screen = ANSI.sub("", child.before).replace("\r\n", "\n")
    lines = [line.split("\r")[-1] for line in screen.split("\n")]
    done = {m.group(1): (i, m) for i, m in enumerate(map(DONE.search, lines)) if m}
    assert len(done) == 4, screen
    for number, (at, end) in done.items():
        # the bar's last rendering of this trial is the last one above its done line
        bars = [m for m in map(BAR.search, lines[:at]) if m and m.group(1) == number]
        assert bars, f"no progress bar for trial {number}"
        last = bars[-1]
        assert abs(float(last.group(2)) - float(end.group(2))) <= 0.1, (last.group(0), end.group(0))
        # the bar shows the largest belief, the done line the true goal's: never more
        assert float(last.group(3)) >= float(end.group(3)) - 0.005, (last.group(0), end.group(0))
