"""``audit`` notices a ledger that describes fewer messages than a file of the same trial.

The issue's two sessions at once: the second recovered the first one's running trial (the
ledger then pointed at a 7,883-message ``.recovered.mcap``) while the first went on writing
(50,780 messages), and ``audit`` said ok. The session lock now prevents the two sessions; this
checks the audit's own net for it: a real session is SIGKILLed during a trial, its file is cut
short before the resume recovers it (so the ledger records fewer messages), then the file's
full bytes are put back, as the first process would have gone on writing them.
"""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import time
from pathlib import Path

import pytest
from faultkit import labkit, labkit_popen, new_quick_study

pytestmark = pytest.mark.slow
#: A simulated session without the familiarisations (practice trials): the trial killed here
#: is whichever is running.
SIM = ("--participant", "sim", "--yes", "--no-familiarisation")


def _running(study: Path) -> tuple[int, Path] | None:
    db = sqlite3.connect(f"file:{study / 'study.db'}?mode=ro", uri=True, timeout=10)
    try:
        row = db.execute("SELECT id, mcap_path FROM trial WHERE state = 'running'").fetchone()
    finally:
        db.close()
    if row and row[1] and (study / row[1]).is_file() and (study / row[1]).stat().st_size > 200_000:
        return row[0], study / row[1]
    return None


def test_audit_reports_a_file_that_outgrew_the_ledger(tmp_path: Path):
    study = new_quick_study(tmp_path, enrolled=("P01",))
    proc = labkit_popen("session", "run", study, "P01", *SIM)
    deadline = time.monotonic() + 60
    while (found := _running(study)) is None and time.monotonic() < deadline:
        time.sleep(0.005)
    os.kill(proc.pid, signal.SIGKILL)
    proc.communicate(timeout=30)
    assert found is not None
    trial_id, original = found
    full = original.read_bytes()
    original.write_bytes(full[: len(full) // 2])  # what the resume sees and recovers
    stopper = labkit_popen("session", "run", study, "P01", *SIM)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        db = sqlite3.connect(f"file:{study / 'study.db'}?mode=ro", uri=True, timeout=10)
        state = db.execute("SELECT state FROM trial WHERE id = ?", (trial_id,)).fetchone()[0]
        db.close()
        if state == "aborted":
            break
        time.sleep(0.01)
    os.kill(stopper.pid, signal.SIGKILL)
    stopper.communicate(timeout=30)
    original.write_bytes(full)  # the first process "went on writing"
    report = labkit("audit", study, "--trial", str(trial_id), "--json")
    assert report.returncode == 1, report.stdout + report.stderr
    codes = [p["code"] for t in json.loads(report.stdout)["trials"] for p in t["problems"]]
    assert "ledger_behind" in codes, codes
