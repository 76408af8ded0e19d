"""A trial file's name carries the participant's own trial number (issue 25, 8).

Observed: a file was named ``P01_s1_p08_haptic_placing_t8_a3.mcap``: ``t8`` was the
study-wide ledger id, not the "trial 6 of 16" every screen showed. Now the name carries the
participant's number (``..._placing_trial06_a3.mcap``), and files of the old naming, which
studies recorded before keep, are still found by audit and export (both read a trial's file
through the ledger, never by its name).
"""

from __future__ import annotations

import csv
import json
import sqlite3
from pathlib import Path

import pytest
from typer.testing import CliRunner

from labkit.cli import app

pytestmark = pytest.mark.slow  # a simulated session, then audit and export


def test_file_names_carry_the_trial_number_and_old_names_stay_readable(
    enrolled_study, tmp_path: Path
) -> None:
    study = enrolled_study("P01")
    runner = CliRunner()
    ran = runner.invoke(app, ["session", "run", str(study), "P01", "--participant", "sim", "--yes"])
    assert ran.exit_code == 0, ran.output
    status = json.loads(runner.invoke(app, ["session", "status", str(study), "--json"]).output)
    rows = {t["trial"]: t for t in status["participants"][0]["trials"]}
    db = sqlite3.connect(study / "study.db")
    files = db.execute("SELECT id, session_id, position, attempt, mcap_path FROM trial").fetchall()
    assert files and all(path for *_, path in files)
    for trial_id, session_id, position, attempt, path in files:
        row = rows[trial_id]
        kind = "practice" if row["practice"] else f"{row['task']}_trial{row['number']:02d}"
        assert Path(path).name == (
            f"P01_s{session_id}_p{position:02d}_{row['condition']}_{kind}_a{attempt}.mcap"
        )
        assert (study / path).is_file()

    # A study recorded before: the files of the older naming (the ledger id), in the ledger too.
    for trial_id, _, _, attempt, path in files:
        row = rows[trial_id]
        kind = "practice" if row["practice"] else row["task"]
        old = Path(path).name.split(f"_{kind}_")[0] + f"_{kind}_t{trial_id}_a{attempt}.mcap"
        (study / path).rename(study / "recordings" / old)
        db.execute("UPDATE trial SET mcap_path = ? WHERE id = ?", (f"recordings/{old}", trial_id))
    db.commit()
    db.close()
    assert not any("_trial" in p.name for p in (study / "recordings").glob("*.mcap"))

    audited = runner.invoke(app, ["audit", str(study), "--json"])
    assert audited.exit_code == 0, audited.output
    report = json.loads(audited.output)
    assert report["ok"] is True, report
    assert len(report["trials"]) == len(files) and all(t["ok"] for t in report["trials"])
    assert all("_t" in t["file"] and "_trial" not in t["file"] for t in report["trials"])
    out = tmp_path / "export"
    exported = runner.invoke(app, ["export", str(study), "--out", str(out), "--samples"])
    assert exported.exit_code == 0, exported.output
    with (out / "trials.csv").open(newline="") as f:
        exported_rows = list(csv.DictReader(f))
    assert len(exported_rows) == len(files)
    # The per-tick streams are read from the files themselves: every trial's are there.
    with (out / "ticks.csv").open(newline="") as f:
        sampled = {r["trial_id"] for r in csv.DictReader(f)}
    assert sampled == {str(trial_id) for trial_id, *_ in files}
