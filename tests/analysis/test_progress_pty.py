"""``labkit analyze`` in a real pseudo-terminal shows its progress with the time left.

The child runs the command under a slow fake clock (every reading 3 s after the last, so the
test depends on no real time): the bar appears, says ``estimating…`` until the pace is known
(the first trials carry the start-up), then ``about … left``.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

pexpect = pytest.importorskip("pexpect")

ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]")

CHILD = """
import itertools, sys
import labkit.cli._progress as progress
ticks = itertools.count(0.0, 3.0)
progress.CLOCK = lambda: next(ticks)
from labkit.cli import app
app(["analyze", sys.argv[1], "--out", sys.argv[2]])
"""


@pytest.mark.slow  # a real analysis of the quick demo's study (~10 s idle)
def test_analyze_shows_progress_with_the_time_left_in_a_terminal(quick_demo, tmp_path: Path):
    child = pexpect.spawn(
        sys.executable,
        ["-c", CHILD, str(quick_demo.folder), str(tmp_path / "report")],
        encoding="utf-8",
        timeout=300,
        dimensions=(40, 160),
    )
    child.expect(pexpect.EOF)
    child.close()
    screen = ANSI.sub("", child.before).replace("\r\n", "\n")
    assert child.exitstatus == 0, screen
    renders = [part for line in screen.split("\n") for part in line.split("\r")]
    bars = [r for r in renders if "analysis (trials, statistics, report)" in r]
    assert bars, screen
    assert any("estimating…" in r for r in bars), bars
    # after the count and the time elapsed: "… 2/18 0:15:36 about 36 min 12 s left"
    left = [r for r in bars if re.search(r"\d+/\d+\s+\d+:\d\d:\d\d\s+about \d+ (h|min|s)", r)]
    assert left, bars
    assert "report:" in screen
