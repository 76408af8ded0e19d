"""The study's rules hold for a script calling the library, not only through the CLI."""

from __future__ import annotations

from pathlib import Path

import pytest

from labkit.errors import StudyError
from labkit.protocol.model import bundled_protocol
from labkit.record.planned_trial import PlannedTrial
from labkit.record.study_folder import create_study
from labkit.study.enrolment import add_note, enrol, set_status


@pytest.fixture
def ledger(tmp_path: Path):
    with create_study(tmp_path / "study", bundled_protocol("demo-quick")) as ledger:
        yield ledger


def test_no_enrolment_without_consent(ledger) -> None:
    with pytest.raises(StudyError, match="no session may run without informed consent"):
        enrol(ledger, "P01", consent=False)
    assert ledger.participants() == []
    assert enrol(ledger, "P01", consent=True).consent


def test_withdrawal_and_exclusion_are_recorded_as_deviations(ledger) -> None:
    enrol(ledger, "P01", consent=True)
    enrol(ledger, "P02", consent=True)
    set_status(ledger, "P01", "withdrawn", "felt unwell")
    set_status(ledger, "P02", "excluded", "did not follow instructions")
    notes = [(n.kind, n.text) for n in ledger.notes()]
    assert ("deviation", "participant P01 withdrawn: felt unwell") in notes
    assert ("deviation", "participant P02 excluded: did not follow instructions") in notes


def test_a_note_attaches_to_the_latest_session_and_the_running_trial(ledger, tmp_path) -> None:
    enrol(ledger, "P01", consent=True)
    assert add_note(ledger, "P01", "before any session").session_id is None
    session = ledger.start_session("P01", seed=1, clock_kind="virtual", robot_backend="sim")
    [trial] = ledger.plan_trials(session.id, [PlannedTrial(0, "gui", "sorting")])
    idle = add_note(ledger, "P01", "between trials", deviation=True)
    assert (idle.session_id, idle.trial_id, idle.kind) == (session.id, None, "deviation")
    ledger.trial_running(trial.id, tmp_path / "t.mcap", nominal_rate_hz=1000)
    during = add_note(ledger, "P01", "the participant sneezed")
    assert (during.session_id, during.trial_id, during.text) == (
        session.id,
        trial.id,
        "[P01] the participant sneezed",
    )
    with pytest.raises(StudyError):
        add_note(ledger, "P99", "nobody")
