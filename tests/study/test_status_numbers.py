"""``session status`` numbers trials as the session's screen does (issue 12).

Observed in the README's walkthrough: the session's screen said "Trials complete: 4 of 16 (and
4 practice trials, not counted)" and "trial 1 of 16", while ``session status`` said "5/20
trials complete" and listed ledger ids (1, 2, 21, 3, ...), so a rerun looked like trial 21.
Now both count the participant's own numbered trials, practice apart, and the ledger id is
its own column (and ``trial`` in the JSON, beside the new ``number``).
"""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from labkit.cli import app


@pytest.mark.slow
def test_status_counts_and_numbers_trials_like_the_session_screen(enrolled_study) -> None:
    study = enrolled_study("P01")
    runner = CliRunner()
    ran = runner.invoke(app, ["session", "run", str(study), "P01", "--participant", "sim", "--yes"])
    assert ran.exit_code == 0, ran.output
    data = json.loads(runner.invoke(app, ["session", "status", str(study), "--json"]).output)
    trials = data["participants"][0]["trials"]
    practice = [t for t in trials if t["practice"]]
    numbered = [t for t in trials if not t["practice"]]
    assert practice and all(t["number"] is None for t in practice)
    total = len({t["number"] for t in numbered})
    assert sorted({t["number"] for t in numbered}) == list(range(1, total + 1))
    assert all(isinstance(t["trial"], int) for t in trials)  # the ledger id stays

    text = runner.invoke(app, ["session", "status", str(study)], env={"COLUMNS": "200"}).output
    assert (
        f"{total} of {total} trials complete (and {len(practice)} of {len(practice)} "
        f"practice trials, not counted)" in text
    )
    assert f"{total} of {total} " in text and "practice" in text
