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

import json
import os
import random
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest
from faultkit import ENV, labkit, labkit_popen, new_quick_study

from labkit.protocol.model import bundled_protocol
from labkit.record.audit import audit_study
from labkit.record.mcap_scan import scan_mcap
from labkit.record.recover import recovered_copies, recovered_from
from labkit.record.study_folder import open_study

pytestmark = pytest.mark.slow  # every test runs and kills several labkit processes

#: A whole simulated session, each condition's familiarisation (its 10 s practice trial) first.
WHOLE_SIM = ("--participant", "sim", "--yes")
#: The same session without the familiarisations, where a test's kill concerns a trial, a
#: resume or a questionnaire, not the practice trials (which are recorded like any other).
SIM = (*WHOLE_SIM, "--no-familiarisation")
KILLS: dict[str, int] = {}
#: Runs sessions SIGKILLed at exact points, each in a child of one labkit start-up.
FORKED_SESSIONS = Path(__file__).with_name("forked_sessions.py")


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
    """``labkit audit`` finds no error: the verdict of the same audit (``audit_study``, whose
    ``ok`` is the command's exit status 0), run here rather than in a labkit process of its
    own, since the audit checks the outcome and is not the step the kill is about."""
    report = audit_study(study)
    assert report.ok, json.dumps(report.as_dict())[-3000:]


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


def _forked_sessions(tmp_path: Path, specs: list[dict[str, object]]) -> list[dict]:
    """Run ``specs`` through ``forked_sessions.py`` (one labkit start-up, a forked child per
    spec, each SIGKILLed at its point); one result per spec (see that script)."""
    specs_file, results_file = tmp_path / "specs.json", tmp_path / "results.json"
    specs_file.write_text(json.dumps(specs), "utf-8")
    proc = subprocess.run(
        [sys.executable, str(FORKED_SESSIONS), str(specs_file), str(results_file)],
        env=ENV,
        capture_output=True,
        text=True,
        timeout=600,
        check=False,
    )
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-3000:]
    results = json.loads(results_file.read_text("utf-8"))
    assert len(results) == len(specs), results
    return results


def test_kills_during_the_resumes_recovery_never_block_the_next_resume(tmp_path: Path):
    # Each resume is killed inside its recovery of the running trial's file: after a random
    # number of the recovered copy's messages (three times), once the copy is whole but not yet
    # renamed, and once it has its name but the ledger has not recorded it.
    rng = random.Random(7)
    study = new_quick_study(tmp_path, enrolled=("P01",))
    _start_with_a_running_trial(study)
    db = sqlite3.connect(study / "study.db")
    ((path,),) = db.execute("SELECT mcap_path FROM trial WHERE state = 'running'").fetchall()
    db.close()
    source = study / path
    messages = sum(scan_mcap(source).counts.values())
    points: list[dict[str, object]] = [
        *({"at": "recovery message", "n": rng.randrange(messages)} for _ in range(3)),
        {"at": "recovery written"},
        {"at": "recovery named"},
    ]
    results = _forked_sessions(
        tmp_path, [{"study": str(study), "code": "P01", "kill": point} for point in points]
    )
    for result in results:
        point = result["spec"]["kill"]
        # -9: the child reached its kill point, inside the recovery, and died there.
        assert result["status"] == -signal.SIGKILL, (point, result["status"])
        KILLS["resume's recovery"] = KILLS.get("resume's recovery", 0) + 1
        assert "running" in result["states"], (point, result["states"])
        recovered = [f for f in result["files"] if recovered_from(f["name"]) is not None]
        assert all(f["complete"] for f in recovered), (point, recovered)
        if point["at"] == "recovery message":  # killed mid-write: a partial temporary is left
            assert any(f["name"].endswith(".tmp") for f in result["files"]), result["files"]
        else:  # killed after the copy was whole: it is under its name or about to take it
            named = [f["name"] for f in recovered]
            assert named == (
                [] if point["at"] == "recovery written" else [f"{source.name}.recovered.mcap"]
            ), named
    done = labkit("session", "run", study, "P01", *SIM)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr
    _recoveries_are_whole(study)
    recordings = study / "recordings"
    assert not list(recordings.glob(".*.tmp"))
    # The whole copy the last kill left under its name was kept, not recovered again beside it.
    assert recovered_copies(source) == [source.with_name(source.name + ".recovered.mcap")]
    _audit_ok(study)
    print(
        f"resume killed {len(points)} times inside its recovery ({messages} messages to copy;"
        f" after {[p.get('n') for p in points[:3]]} of them, once written, once named; the"
        f" resumes ran {[r['seconds'] for r in results]} s); the next run completed the session"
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


def _answers(study: Path) -> list[tuple[int, str, int]]:
    with open_study(study) as ledger:
        session = ledger.sessions("P01")[-1]
        return sorted(
            (r.block_id or 0, item, value)
            for r, answers in ledger.answers(session.id)
            for item, value in answers.items()
        )


def test_a_kill_between_a_conditions_last_trial_and_its_questionnaire_resumes(tmp_path: Path):
    # One study's session runs uninterrupted; the other's is SIGKILLed after each block's last
    # trial, before its questionnaire (in children of one start-up), then resumed by the CLI.
    killed = new_quick_study(tmp_path / "killed", enrolled=("P01",))
    uninterrupted = new_quick_study(tmp_path / "uninterrupted", enrolled=("P01",))
    last_task = bundled_protocol_last_task()
    with open_study(killed) as ledger:
        order = ledger.participant("P01").condition_order
    blocks = range(1, len(order) + 1)
    results = _forked_sessions(
        tmp_path,
        [
            {"study": str(uninterrupted), "code": "P01", "kill": None},
            *(
                {
                    "study": str(killed),
                    "code": "P01",
                    "kill": {"at": "before questionnaire", "block": block, "task": last_task},
                }
                for block in blocks
            ),
        ],
    )
    assert results[0]["status"] == 0, results[0]
    for result in results[1:]:
        assert result["status"] == -signal.SIGKILL, result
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
    # Six SIGKILLs from outside at random times of the session (familiarisations included),
    # each timed from the start of its process's session work (a child forked from one
    # labkit start-up), then the CLI resumes it to the end.
    rng = random.Random(3)
    study = new_quick_study(tmp_path, enrolled=("P01",))
    delays = [round(rng.uniform(1.0, 3.0), 3) for _ in range(6)]
    results = _forked_sessions(
        tmp_path,
        [
            {
                "study": str(study),
                "code": "P01",
                "familiarisation": True,
                "kill": {"at": "after", "s": delay},
            }
            for delay in delays
        ],
    )
    for result in results:
        if result["status"] == -signal.SIGKILL:
            KILLS["session at random"] = KILLS.get("session at random", 0) + 1
        recovered = [f for f in result["files"] if recovered_from(f["name"]) is not None]
        assert all(f["complete"] for f in recovered), (result["spec"]["kill"], recovered)
    assert KILLS.get("session at random"), "no kill landed while the session ran"
    done = labkit("session", "run", study, "P01", *WHOLE_SIM)
    if "completed every planned trial" not in done.stderr:
        assert done.returncode == 0, done.stdout[-2000:] + done.stderr
    with open_study(study) as ledger:
        session = ledger.sessions("P01")[-1]
        assert session.ended_utc_ns is not None
        assert len(ledger.answers(session.id)) == len(ledger.blocks(session.id))
    _audit_ok(study)
    reached = [r["states"] for r in results]
    print(f"kills after {delays} s of session work, trial states after each: {reached}")
    print(f"kills so far: {KILLS}")
