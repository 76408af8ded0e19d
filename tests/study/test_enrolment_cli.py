"""Enrolment, withdrawal, exclusion, notes and the ledger view, through the real CLI."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from labkit.cli import app
from labkit.protocol.model import bundled_protocol
from labkit.record.study_folder import open_study
from labkit.study.counterbalance import williams_square

runner = CliRunner()


@pytest.fixture()
def study(tmp_path):
    folder = tmp_path / "study"
    result = runner.invoke(
        app, ["study", "init", str(folder), "--protocol", str(bundled_protocol("mullen2021"))]
    )
    assert result.exit_code == 0, result.output
    return folder


def status(folder, *args):
    result = runner.invoke(app, ["session", "status", str(folder), *args, "--json"])
    assert result.exit_code == 0, result.output
    return json.loads(result.output)


@pytest.mark.slow
def test_enrolment_assigns_williams_rows_in_order(study):
    for i in range(5):
        result = runner.invoke(
            app,
            [
                "participant",
                "add",
                str(study),
                f"P{i + 1:02d}",
                "--consent",
                "--age",
                "25",
                "--handedness",
                "right",
            ],
        )
        assert result.exit_code == 0, result.output
    data = status(study)
    conditions = ["gui", "ar", "haptic", "ar_haptic"]
    rows = williams_square(4)
    orders = [p["order"] for p in data["participants"]]
    assert orders == [[conditions[c] for c in rows[i % 4]] for i in range(5)]
    assert data["balanced"] is False and "enrol 3 more" in data["balance_note"]
    with open_study(study) as ledger:
        assert ledger.demographics("P01") == {"age": 25, "handedness": "right"}


@pytest.mark.slow
def test_four_participants_are_balanced(study):
    for i in range(4):
        runner.invoke(app, ["participant", "add", str(study), f"P{i}", "--consent"])
    assert status(study)["balanced"] is True


def test_duplicate_id_is_refused_cleanly(study):
    assert runner.invoke(app, ["participant", "add", str(study), "P01", "--consent"]).exit_code == 0
    result = runner.invoke(app, ["participant", "add", str(study), "P01", "--consent"])
    assert result.exit_code == 2
    assert "already enrolled" in result.output
    assert len(status(study)["participants"]) == 1


def test_consent_is_asked_for_and_required(study):
    declined = runner.invoke(app, ["participant", "add", str(study), "P01"], input="n\n")
    assert declined.exit_code == 2 and "informed consent" in declined.output
    assert status(study)["participants"] == []
    given = runner.invoke(app, ["participant", "add", str(study), "P01"], input="y\n")
    assert given.exit_code == 0, given.output
    assert status(study)["participants"][0]["consent"] is True


def test_withdraw_and_exclude_keep_the_participant_and_need_a_reason(study):
    for code in ("P01", "P02"):
        runner.invoke(app, ["participant", "add", str(study), code, "--consent"])
    assert runner.invoke(app, ["participant", "withdraw", str(study), "P01"]).exit_code != 0
    assert (
        runner.invoke(
            app, ["participant", "withdraw", str(study), "P01", "--reason", "felt unwell"]
        ).exit_code
        == 0
    )
    assert (
        runner.invoke(
            app,
            [
                "participant",
                "exclude",
                str(study),
                "P02",
                "--reason",
                "did not follow instructions",
            ],
        ).exit_code
        == 0
    )
    people = {p["id"]: p for p in status(study)["participants"]}
    assert people["P01"]["status"] == "withdrawn"
    assert people["P01"]["status_reason"] == "felt unwell"
    assert people["P02"]["status"] == "excluded"
    result = runner.invoke(
        app, ["session", "run", str(study), "P01", "--participant", "sim", "--yes"]
    )
    assert result.exit_code == 2 and "withdrawn" in result.output


def test_note_for_unknown_participant_is_an_error_and_known_one_is_stored(study):
    assert runner.invoke(app, ["note", str(study), "P09", "hello"]).exit_code == 2
    runner.invoke(app, ["participant", "add", str(study), "P01", "--consent"])
    assert (
        runner.invoke(app, ["note", str(study), "P01", "fire alarm", "--deviation"]).exit_code == 0
    )
    with open_study(study) as ledger:
        notes = ledger.notes()
    assert [(n.kind, n.text) for n in notes] == [("deviation", "[P01] fire alarm")]


def test_devices_check_reports_twins_for_a_simulated_participant():
    result = runner.invoke(app, ["devices", "check", "--participant", "sim"])
    assert result.exit_code == 0, result.output
    for device in ("robot", "joystick", "distractor screen", "wristband", "AR headset"):
        assert device in result.output
    assert "simulated twin" in result.output
