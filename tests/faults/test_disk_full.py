"""A full disk during a session, on a real small filesystem (a tmpfs mounted by the test).

The issue filled a small tmpfs: the ledger update raised SQLite's "database or disk is full" as
a traceback, a complete trial stayed ``running``, recovery left a 0-byte file, and after space
was freed the resumes failed; in another run the failure was reported only at the trial's time
limit. Here the disk fills at three different points of a simulated session; each time the
command stops at once with one line that says the disk is full and what to free, no trial is
left running, everything recorded before is intact (``labkit audit``), no empty or partial
recovery exists, and once the filler is deleted the same command completes the session.
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest
from faultkit import assert_one_line_error, labkit, new_quick_study, require_root

from labkit.record.audit import audit_study
from labkit.record.disk import RESERVE_BYTES
from labkit.record.mcap_scan import scan_mcap
from labkit.record.study_folder import open_study

pytestmark = pytest.mark.slow
SIM = ("--participant", "sim", "--yes")


@pytest.fixture()
def small_disk(tmp_path: Path):
    """A 24 MB tmpfs, mounted for the test and unmounted after it."""
    require_root("mounting a small tmpfs needs root (CI runs as root)")
    mount = tmp_path / "disk"
    mount.mkdir()
    subprocess.run(
        ["mount", "-t", "tmpfs", "-o", "size=24m,mode=0755", "tmpfs", str(mount)],
        check=True,
        capture_output=True,
    )
    try:
        yield mount
    finally:
        subprocess.run(["umount", "-l", str(mount)], check=False, capture_output=True)


def _fill(mount: Path, leave_bytes: int) -> Path:
    """A filler file that leaves ``leave_bytes`` free on the filesystem."""
    stat = os.statvfs(mount)
    free = stat.f_bavail * stat.f_frsize
    filler = mount / "filler.bin"
    with open(filler, "wb") as f:
        os.posix_fallocate(f.fileno(), 0, max(free - leave_bytes, 1))
    return filler


@pytest.mark.parametrize("room_kb", [300, 3400, 6500])
def test_a_full_disk_aborts_the_trial_at_once_and_the_session_resumes(
    small_disk: Path, room_kb: int
):
    study = new_quick_study(small_disk, enrolled=("P01",))
    filler = _fill(small_disk, RESERVE_BYTES + room_kb * 1024)

    full = labkit("session", "run", study, "P01", *SIM)
    line = assert_one_line_error(full, "the disk is full", "Free at least", str(small_disk))
    print(f"room {room_kb} KB: {line}")
    with open_study(study, read_only=True) as ledger:
        trials = ledger.trials("P01")
        assert not [t for t in trials if t.state.value == "running"]  # ended at once
        aborted = [t for t in trials if t.state.value == "aborted"]
        assert aborted and "disk is full" in (aborted[-1].abort_reason or "")
        complete_before = {t.id: t.sha256 for t in trials if t.state.value == "complete"}
    recordings = study / "recordings"
    assert not [p for p in recordings.iterdir() if p.stat().st_size == 0]
    assert not list(recordings.glob(".*.tmp"))
    for p in recordings.glob("*.recovered*.mcap"):
        assert scan_mcap(p).complete, p

    filler.unlink()
    resumed = labkit("session", "run", study, "P01", *SIM)
    assert resumed.returncode == 0, resumed.stdout[-2000:] + resumed.stderr
    with open_study(study, read_only=True) as ledger:
        after = {t.id: t.sha256 for t in ledger.trials("P01")}
        assert ledger.sessions("P01")[-1].ended_utc_ns is not None
    assert all(after[i] == sha for i, sha in complete_before.items())  # nothing rewritten
    # 'labkit audit' finds no error: its audit, run here (report.ok is its exit status 0).
    audit = audit_study(study)
    assert audit.ok, json.dumps(audit.as_dict())[-3000:]
