"""Every message a real simulated session records validates against its channel's schema, and
the study it leaves passes the audit."""

from __future__ import annotations

import functools
from pathlib import Path

import pytest

from labkit.record.audit import audit_study
from labkit.record.recorder import TrialRecorder
from labkit.record.study_folder import create_study


@pytest.mark.slow
def test_a_simulated_session_records_only_schema_valid_messages(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from labkit.protocol.model import bundled_protocol
    from labkit.sim import SimulatedParticipant
    from labkit.study import session, trial_attempt
    from labkit.study.enrolment import enrol

    # The session's recorders validate every payload on the writer thread; a payload that
    # breaks its schema fails the recorder's close and so the session.
    monkeypatch.setattr(
        trial_attempt, "TrialRecorder", functools.partial(TrialRecorder, validate=True)
    )
    folder = tmp_path / "study"
    with create_study(folder, bundled_protocol("demo-quick")) as ledger:
        enrol(ledger, "P01", consent=True, demographics={"age": 30})
    options = session.SessionOptions(
        participant="sim",
        clock="virtual",
        yes=True,
        familiarisation=False,
        seed=3,
        simulated=SimulatedParticipant.from_protocol,
    )
    outcome = session.run_session(folder, "P01", options)
    assert outcome.trials_run >= 4 and outcome.trials_aborted == 0
    report = audit_study(folder)
    assert report.ok, report.as_dict()
    assert report.codes() <= {"gap"}  # isolated gaps would be warnings, never errors
    assert all(t.channels["/control/tick"] > 0 for t in report.trials)
