"""Output sent to a file or a pipe is not cut or wrapped at 80 columns (as git and kubectl print).

Each command runs as a real subprocess whose stdout and stderr are a pipe and whose environment
has no ``COLUMNS``: what a research assistant gets with ``labkit session status study | tee log``.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path


def _labkit(*args: str) -> str:
    env = {key: value for key, value in os.environ.items() if key != "COLUMNS"}
    done = subprocess.run(
        [sys.executable, "-m", "labkit", *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,  # warnings go to stderr: a pipe too
        text=True,
        env=env,
        timeout=300,
        check=True,
    )
    return done.stdout


def test_a_piped_command_prints_whole_lines_and_whole_table_cells(tmp_path: Path) -> None:
    study = tmp_path / "s1"
    created = _labkit("study", "init", str(study), "--protocol", "mullen2021").splitlines()
    sha = next(line for line in created if "sha256" in line)
    assert len(sha.split("sha256")[1].strip()) == 64, created  # the hash on its label's line

    _labkit("participant", "add", str(study), "P01", "--age", "24", "--consent")
    status = _labkit("session", "status", str(study))
    # One message, one line: the counterbalancing note is longer than 80 columns.
    note = next(line for line in status.splitlines() if line.startswith("Counterbalancing"))
    assert note.endswith("for a balanced study"), status
    header = next(line for line in status.splitlines() if "trial" in line and "condition" in line)
    assert "duration (s)" in header and "ledger id" in header, status
    assert "…" not in status
