"""Real SIGKILLs at random points of every step that writes (issue 11, "sessions that can no
longer resume"); after each, the same command completes.

The issue found three steps that a kill left unable to continue: (a) the resume's own
recovery step, which left a partial ``.recovered.mcap`` that blocked every later resume;
(b) a simulated session killed between a condition's last trial and its questionnaire, which
then failed with "the participant has no experience of condition ..."; (c) ``study init``,
which left a ``study.db`` without ``study.json``. Each step is killed here with SIGKILL in a
subprocess (the random points come from a seeded generator, printed), then the same command
is run again and must complete, and ``labkit audit`` must find no error.
"""

from __future__ import annotations

import os
import random
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
from faultkit import ENV, labkit, labkit_popen, new_quick_study

from labkit.protocol.model import bundled_protocol
from labkit.record.mcap_scan import scan_mcap
from labkit.record.study_folder import open_study

pytestmark = pytest.mark.slow  # every test runs and kills several labkit processes

#: A whole simulated session, each condition's familiarisation (its 10 s practice trial) first.
WHOLE_SIM = ("--participant", "sim", "--yes")
#: The same session without the familiarisations, where a test's kill concerns a trial, a
#: resume or a questionnaire, not the practice trials (which are recorded like any other).
SIM = (*WHOLE_SIM, "--no-familiarisation")
KILLS: dict[str, int] = {}


def _kill(proc: subprocess.Popen, step: str) -> None:
    if proc.poll() is None:
        os.kill(proc.pid, signal.SIGKILL)
        KILLS[step] = KILLS.get(step, 0) + 1
    proc.communicate(timeout=60)


def _states(study: Path) -> list[tuple[int, str, int]]:
    """(trial id, state, file bytes) straight from SQLite (read-only, no migration)."""
    db = sqlite3.connect(f"file:{study / 'study.db'}?mode=ro", uri=True, timeout=10)
    try:
        rows = db.execute("SELECT id, state, mcap_path FROM trial ORDER BY id").fetchall()
    finally:
        db.close()
    return [
        (i, s, (study / p).stat().st_size if p and (study / p).exists() else 0) for i, s, p in rows
    ]


def _audit_ok(study: Path) -> None:
    proc = labkit("audit", study, "--json")
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr


def _recoveries_are_whole(study: Path) -> None:
    """No recovered file under its final name is partial or empty."""
    for path in (study / "recordings").glob("*.recovered*.mcap"):
        assert path.stat().st_size > 0 and scan_mcap(path).complete, path


def test_killed_study_init_is_never_half_made_and_completes_when_run_again(tmp_path: Path):
    rng = random.Random(20261215)
    protocol = bundled_protocol("demo-quick")
    landed = []
    points = 5
    for k in range(points):
        folder = tmp_path / f"S{k}"
        proc = labkit_popen("study", "init", folder, "--protocol", protocol)
        time.sleep(rng.uniform(0.3, 2.5))
        _kill(proc, "study init")
        # Nothing half-made: no folder, or a whole study.
        if folder.exists():
            with open_study(folder) as ledger:
                assert ledger.protocol().sha256
            landed.append("after")
        else:
            landed.append("before")
        assert not (
            folder.exists()
            and (folder / "study.db").exists()
            and not (folder / "study.json").exists()
        )
        again = labkit("study", "init", folder, "--protocol", protocol)
        assert again.returncode == 0, again.stdout + again.stderr
        assert not list(tmp_path.glob(f".S{k}.init-*"))  # the killed one's staging is gone
        with open_study(folder) as ledger:
            assert ledger.study().name == f"S{k}"
    print(
        f"study init killed {points} times; the study existed after the kill"
        f" {landed.count('after')} times, not at all {landed.count('before')} times; each rerun"
        " completed"
    )


def _start_with_a_running_trial(study: Path, code: str = "P01", enrol: bool = False) -> None:
    """SIGKILL ``code``'s simulated session (enrolling them first if ``enrol``) while a trial
    is being recorded."""
    if enrol:
        assert labkit("participant", "add", study, code, "--consent").returncode == 0
    proc = labkit_popen("session", "run", study, code, *SIM)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if any(s == "running" and size > 150_000 for _, s, size in _states(study)):
            break
        time.sleep(0.005)
    _kill(proc, "session (to leave a running trial)")
    assert any(s == "running" for _, s, _ in _states(study))


def test_kills_during_the_resumes_recovery_never_block_the_next_resume(tmp_path: Path):
    rng = random.Random(7)
    study = new_quick_study(tmp_path, enrolled=("P01",))
    code = "P01"
    _start_with_a_running_trial(study, code)
    recordings = study / "recordings"
    during = 0
    points = 5
    for k in range(points):
        proc = labkit_popen("session", "run", study, code, *SIM)
        deadline = time.monotonic() + 30
        seen = False
        while time.monotonic() < deadline and proc.poll() is None:
            if any(recordings.glob(".*.recovered*.tmp")):
                seen = True
                break
            time.sleep(0.001)
        time.sleep(rng.uniform(0.0, 0.04))
        during += seen
        _kill(proc, "resume's recovery")
        _recoveries_are_whole(study)
        if not any(s == "running" for _, s, _ in _states(study)):
            code = f"P{10 + k}"  # the kill came after the session ended: start another
            _start_with_a_running_trial(study, code, enrol=True)
    done = labkit("session", "run", study, code, *SIM)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr
    _recoveries_are_whole(study)
    assert not list(recordings.glob(".*.tmp"))
    _audit_ok(study)
    print(
        f"resume killed {points} times, {during} of them while its recovery was writing; the "
        f"next run completed the session"
    )


@pytest.mark.parametrize("left", ["temporary start", "empty file"])
def test_a_trial_killed_as_its_file_was_made_resumes_and_audits_clean(
    tmp_path: Path, left: str
) -> None:
    # What a kill, or a power cut, leaves at the very start of a trial's recording: only the
    # temporary start (the file never took its name) or an empty file under its name. The
    # resume records the trial aborted without a file and runs it again.
    study = new_quick_study(tmp_path, enrolled=("P01",))
    _start_with_a_running_trial(study)
    db = sqlite3.connect(study / "study.db")
    ((trial_id, path),) = db.execute(
        "SELECT id, mcap_path FROM trial WHERE state = 'running'"
    ).fetchall()
    db.close()
    source = study / path
    if left == "temporary start":
        temporary = source.with_name(f".{source.name}.0badcafe.tmp")
        source.rename(temporary)
    else:
        source.write_bytes(b"")
    done = labkit("session", "run", study, "P01", *SIM)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr
    assert not list((study / "recordings").glob(".*.tmp")) and not source.exists()
    with open_study(study) as ledger:
        trial = next(t for t in ledger.trials("P01") if t.id == trial_id)
    assert trial.state.value == "aborted" and trial.mcap_path is None, trial
    assert "no recording was written" in (trial.abort_reason or "")
    _audit_ok(study)


_KILL_AFTER_BLOCKS_LAST_TRIAL = textwrap.dedent("""
    import os, signal, sys
    from labkit.sim import SimulatedParticipant
    from labkit.study.session import QuietUI, SessionOptions, run_session

    class KillBeforeQuestionnaire(QuietUI):
        def trial_finished(self, trial, result):
            # The last trial of block N is complete in the ledger; its questionnaire is next.
            if trial.block_id == int(sys.argv[3]) and trial.task == sys.argv[4]:
                os.kill(os.getpid(), signal.SIGKILL)

    run_session(sys.argv[1], sys.argv[2], SessionOptions(
        participant="sim", simulated=SimulatedParticipant.from_protocol, yes=True,
        familiarisation=False),
        KillBeforeQuestionnaire())
""")


def _answers(study: Path) -> list[tuple[int, str, int]]:
    with open_study(study) as ledger:
        session = ledger.sessions("P01")[-1]
        return sorted(
            (r.block_id or 0, item, value)
            for r, answers in ledger.answers(session.id)
            for item, value in answers.items()
        )


def test_a_kill_between_a_conditions_last_trial_and_its_questionnaire_resumes(tmp_path: Path):
    killed = new_quick_study(tmp_path / "killed", enrolled=("P01",))
    uninterrupted = new_quick_study(tmp_path / "uninterrupted", enrolled=("P01",))
    assert labkit("session", "run", uninterrupted, "P01", *SIM).returncode == 0
    script = tmp_path / "kill_before_questionnaire.py"
    script.write_text(_KILL_AFTER_BLOCKS_LAST_TRIAL)
    last_task = bundled_protocol_last_task()
    with open_study(killed) as ledger:
        order = ledger.participant("P01").condition_order
    for block in range(1, len(order) + 1):
        proc = subprocess.run(
            [sys.executable, str(script), str(killed), "P01", str(block), last_task],
            env=ENV,
            capture_output=True,
            text=True,
            timeout=120,
            check=False,
        )
        assert proc.returncode == -signal.SIGKILL, proc.stderr[-2000:]
        KILLS["before a questionnaire"] = KILLS.get("before a questionnaire", 0) + 1
    done = labkit("session", "run", killed, "P01", *SIM)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr
    # The resumed participant answered from what it had lived through: the same answers as
    # the session that was never killed.
    assert _answers(killed) == _answers(uninterrupted)
    assert len({b for b, _, _ in _answers(killed)}) == len(order)
    _audit_ok(killed)


def bundled_protocol_last_task() -> str:
    from labkit.protocol.model import load_protocol

    return load_protocol(bundled_protocol("demo-quick")).task_ids[-1]


def test_random_kills_through_a_whole_session(tmp_path: Path):
    rng = random.Random(3)
    study = new_quick_study(tmp_path, enrolled=("P01",))
    for _ in range(6):
        proc = labkit_popen("session", "run", study, "P01", *WHOLE_SIM)
        time.sleep(rng.uniform(1.0, 4.0))
        _kill(proc, "session at random")
        _recoveries_are_whole(study)
    done = labkit("session", "run", study, "P01", *WHOLE_SIM)
    if "completed every planned trial" not in done.stderr:
        assert done.returncode == 0, done.stdout[-2000:] + done.stderr
    with open_study(study) as ledger:
        session = ledger.sessions("P01")[-1]
        assert session.ended_utc_ns is not None
        assert len(ledger.answers(session.id)) == len(ledger.blocks(session.id))
    _audit_ok(study)
    print(f"kills so far: {KILLS}")
