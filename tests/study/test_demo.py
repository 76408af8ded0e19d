"""``labkit demo --quick`` as a new user runs it: a subprocess on a fresh study folder."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from labkit.record.audit import audit_study
from labkit.record.models import TrialState
from labkit.record.study_folder import open_study
from labkit.study.demo import default_out


@pytest.mark.slow
def test_demo_quick_runs_a_whole_simulated_study(quick_demo):
    out, proc = quick_demo.folder, quick_demo.proc
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "Ran 4 simulated participants" in proc.stdout
    assert "interaction_time_s" in proc.stdout and "teaching_efficiency" in proc.stdout
    report = out / "reports" / "analysis" / "report.html"
    assert report.is_file() and str(report) in proc.stdout.replace("\n", "")
    # demo-quick's plan states three directional hypotheses: each is tested and judged
    assert "The plan's 3 hypotheses: " in proc.stdout
    assert "hypotheses (3)</h2>" in report.read_text("utf-8")

    with open_study(out) as ledger:
        participants = ledger.participants()
        trials = ledger.trials()
        orders = [tuple(p.condition_order) for p in participants]
        seeds = {s.seed for p in participants for s in ledger.sessions(p.code)}
        sessions = [[s.id for s in ledger.sessions(p.code)] for p in participants]
    assert len(participants) == 4
    assert orders[0] == orders[2] and orders[1] == orders[3] and orders[0] != orders[1]
    assert len(seeds) == 4  # one recorded seed per participant
    # the sessions are numbered in the participants' order, not in the order the parallel
    # workers happened to reach the ledger: P01's first session is session 1
    assert [p.code for p in participants] == ["P01", "P02", "P03", "P04"]
    assert sessions == [[1], [2], [3], [4]]
    assert trials and all(t.state is TrialState.COMPLETE for t in trials)
    assert not any(t.practice for t in trials)  # the demo skips familiarisation
    assert all(t.message_counts["/control/tick"] > 0 for t in trials)

    audit = audit_study(out)
    assert audit.ok, [p for t in audit.trials for p in t.problems]

    status = subprocess.run(
        [sys.executable, "-m", "labkit", "session", "status", str(out), "--json"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert json.loads(status.stdout)["balanced"] is True


def test_demo_refuses_a_folder_that_is_not_empty(tmp_path):
    (tmp_path / "keep.txt").write_text("precious")
    proc = subprocess.run(
        [sys.executable, "-m", "labkit", "demo", "--quick", "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 2
    assert "not empty" in proc.stderr
    assert (tmp_path / "keep.txt").read_text() == "precious"


def test_default_out_is_a_new_timestamped_folder_name():
    from datetime import UTC, datetime

    assert (
        default_out(datetime(2026, 1, 2, 3, 4, 5, tzinfo=UTC)).name == "labkit-demo-20260102-030405"
    )


@pytest.mark.slow
def test_demo_progress_counts_every_sessions_trials_from_the_start(tmp_path):
    # Sessions plan their trials in the ledger only as they begin; the progress total is the
    # whole demo's from the first report (2 participants x 4 trials of demo-quick).
    from labkit.sim import SimulatedParticipant
    from labkit.study.demo import run_demo

    seen: list[tuple[int, int]] = []
    run_demo(
        tmp_path / "demo",
        simulated=SimulatedParticipant.from_protocol,
        participants=2,
        seed=1,
        quick=True,
        workers=1,
        on_progress=lambda done, total: seen.append((done, total)),
    )
    assert seen and {total for _, total in seen} == {8}
    assert seen[-1] == (8, 8)
