"""``session status`` and the session's banner say how far a participant is in the same words,
and the status says of each condition whether its questionnaire was answered (issue 25, 8, 9).

Observed: the banner said ``(and 4 practice trials, not counted)`` while ``session status``
said ``(and 1 of 4 practice trials, not counted)`` for the same ledger, and ``session status``
said nothing of questionnaires or notes. Here a participant's plan is stored in a real ledger,
one trial completed with a real recording, the first condition's questionnaire answered and
notes added with ``labkit note``; the banner is drawn by the session's own console UI.
"""

from __future__ import annotations

import json
from pathlib import Path

from rich.console import Console
from typer.testing import CliRunner

from labkit.cli import app
from labkit.cli._session_ui import ConsoleUI
from labkit.record.models import EndReason
from labkit.record.recorder import TrialRecorder
from labkit.record.study_folder import open_study
from labkit.study.enrolment import study_protocol
from labkit.study.plan import plan_session


def _half_done(study: Path) -> int:
    """P01's session planned; its first practice and first counted trial complete, the first
    condition's questionnaire answered. Returns the session id."""
    with open_study(study) as ledger:
        protocol = study_protocol(ledger)
        order = list(ledger.participant("P01").condition_order)
        session = ledger.start_session("P01", seed=1, clock_kind="virtual", robot_backend="sim")
        ledger.plan_trials(session.id, plan_session(protocol, order, familiarisation=True))
        trials = ledger.trials("P01")
        first_practice = next(t for t in trials if t.practice)
        first_counted = next(t for t in trials if not t.practice)
        for trial in (first_practice, first_counted):
            path = study / "recordings" / f"t{trial.id}.mcap"
            ledger.trial_running(trial.id, path)
            recorder = TrialRecorder(
                path,
                metadata={
                    "study": "s",
                    "participant": "P01",
                    "session": session.id,
                    "condition": trial.condition,
                    "task": trial.task,
                    "trial": trial.id,
                    "protocol_sha256": protocol.sha256,
                    "seed": 1,
                },
            )
            ledger.trial_complete(trial.id, recorder.close(), end_reason=EndReason.GOAL_REACHED)
        items = {item.id: 4 for item in protocol.questionnaire.items}
        ledger.add_answers(session.id, "likert", items, block_position=0)
        return session.id


def test_status_shows_questionnaires_notes_and_the_banners_progress(enrolled_study) -> None:
    study = enrolled_study("P01")
    _half_done(study)
    runner = CliRunner()
    for args in (["hello"], ["wrong cup handed over", "--deviation"], ["later"]):
        noted = runner.invoke(app, ["note", str(study), "P01", *args])
        assert noted.exit_code == 0, noted.output

    data = json.loads(runner.invoke(app, ["session", "status", str(study), "--json"]).output)
    [p] = data["participants"]
    with open_study(study) as ledger:
        protocol = study_protocol(ledger)
        order = list(ledger.participant("P01").condition_order)
        trials = ledger.trials("P01")
    per_condition = len(protocol.task_ids)
    assert p["progress"] == {
        "done": 1,
        "total": per_condition * len(order),
        "practice_done": 1,
        "practice_total": len(order),
    }
    assert [c["condition"] for c in p["conditions"]] == order
    first, *rest = p["conditions"]
    assert first["questionnaire_answered"] is True
    assert first["answers"] == len(protocol.questionnaire.items)
    assert (first["trials_done"], first["trials_total"]) == (1, per_condition)
    assert all(not c["questionnaire_answered"] and c["answers"] == 0 for c in rest)
    assert (p["notes"], p["deviations"]) == (2, 1)

    text = runner.invoke(app, ["session", "status", str(study)], env={"COLUMNS": "200"}).output
    phrase = (
        f"1 of {per_condition * len(order)} trials complete "
        f"(and 1 of {len(order)} practice trials, not counted)"
    )
    assert phrase in text
    assert "Notes: 2, deviations: 1" in text
    assert f"answered ({len(protocol.questionnaire.items)} items)" in text
    assert text.count("not yet") == len(rest)

    # The session's banner, drawn from the same ledger rows, says it in the same words.
    screen = Console(record=True, width=200)
    ConsoleUI(screen, lambda text, trial: None, yes=True).session_started(
        "P01", order, True, trials
    )
    assert phrase in screen.export_text()
