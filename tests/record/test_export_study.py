"""`labkit export`: one row per trial attempt, a validated Frictionless Data Package, notes only
on request, anonymised on request."""

from __future__ import annotations

import importlib.util
import json
import re
import shutil
from pathlib import Path

import pandas as pd
import pytest
from typer.testing import CliRunner

from labkit.cli import app
from labkit.errors import RecordError
from labkit.record.export import TRIAL_COLUMNS, export_study

REPO = Path(__file__).resolve().parents[2]
ISO = re.compile(r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ$")


def _builder():
    # the synthetic-study helper lives with the analysis tests (one copy, loaded by path)
    spec = importlib.util.spec_from_file_location(
        "_study_builder", REPO / "tests" / "analysis" / "study_builder.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.build_study


@pytest.fixture(scope="module")
def study(built_once, tmp_path_factory) -> Path:
    """The synthetic study, built once per test run (the report tests' ``synthetic-study``,
    by the same builder) and copied here: an anonymised export writes its pseudonym key."""
    built = built_once("synthetic-study", lambda home: _builder()(home / "study"))
    folder = tmp_path_factory.mktemp("export") / "study"
    shutil.copytree(built / "study", folder, symlinks=True)
    return folder


def _all_text(folder: Path) -> str:
    return "\n".join(p.read_text(errors="replace") for p in sorted(folder.iterdir()))


@pytest.mark.slow
def test_trials_are_one_row_per_attempt_with_the_analysts_columns(
    study: Path, tmp_path: Path
) -> None:
    out = tmp_path / "csv"
    paths = export_study(study, out)
    assert sorted(p.name for p in paths) == [
        "data_dictionary.md",
        "datapackage.json",
        "questionnaire.csv",
        "trials.csv",
    ]
    trials = pd.read_csv(out / "trials.csv")
    assert list(trials.columns[: len(TRIAL_COLUMNS)]) == list(TRIAL_COLUMNS)
    assert {"interaction_time_s", "time_to_first_prompt_s"} <= set(trials.columns)
    # labkit's game's score, under its own name (an import's is distractor_points_per_s)
    assert trials.distractor_play_fraction.dropna().between(0, 1).all()
    assert not {"distractor_score", "distractor_points_per_s"} & set(trials.columns)
    assert not trials.degraded.any()  # simulated wristband, no fault
    # the excluded participant's rows are exported, flagged (never dropped)
    excluded = trials[trials.participant == "P06"]
    assert len(excluded) == 5 and not excluded.analysed.any()
    assert set(excluded.left_out) == {"participant excluded"}
    assert excluded.interaction_time_s.notna().all()
    # 6 participants x (1 practice + 4 trials) + P02's aborted attempt
    assert len(trials) == 31 and trials.trial_id.is_unique
    assert trials.analysed.sum() == 20
    assert not trials.simulated.any()  # people's sessions, row by row
    aborted = trials[trials.end_reason == "stop_button"]
    assert len(aborted) == 1 and aborted.participant.iloc[0] == "P02"
    assert not aborted.analysed.iloc[0] and aborted.left_out.iloc[0] == "aborted: stop_button"
    assert aborted.interaction_time_s.isna().all()  # its recording was never written
    rerun = trials[
        (trials.participant == "P02") & (trials.trial == aborted.trial.iloc[0]) & ~trials.practice
    ]
    assert list(rerun.attempt) == [1, 2] and list(rerun.analysed) == [False, True]
    counted = trials[~trials.practice & trials.analysed]
    assert (counted.groupby("participant").trial.apply(sorted) == [[1, 2, 3, 4]] * 5).all()
    # each measure at its stated precision: no rounding noise such as 8.222999999999999
    text = (out / "trials.csv").read_text().splitlines()
    header = text[0].split(",")
    for measure, decimals in (("interaction_time_s", 3), ("final_belief_true_goal", 4)):
        column = header.index(measure)
        cells = [line.split(",")[column] for line in text[1:]]
        written = [c.split(".")[1] if "." in c else "" for c in cells if c]
        assert written and max(len(d) for d in written) <= decimals, (measure, cells[:3])
    practice = trials[trials.practice & (trials.participant != "P06")]
    assert (practice.trial == 1).all() and (practice.left_out == "practice").all()
    assert practice.interaction_time_s.notna().all()  # practice measures are exported too
    assert set(trials.period) == {1, 2}
    first = trials[trials.participant == "P02"].sort_values("start_time_utc")
    assert first.period.iloc[0] == 1 and first.condition.iloc[0] == "ar_haptic"
    assert trials.start_time_utc.dropna().map(lambda s: bool(ISO.match(s))).all()
    # no free text by default
    assert not (out / "notes.csv").exists() and not (out / "comments.csv").exists()
    assert "Jane" not in _all_text(out)
    questionnaire = pd.read_csv(out / "questionnaire.csv")
    reversed_rows = questionnaire[questionnaire.reverse]
    assert (reversed_rows.scored == 8 - reversed_rows.raw).all()
    assert set(questionnaire[~questionnaire.analysed].participant) == {"P06"}
    assert not questionnaire.simulated.any()


@pytest.mark.slow
def test_the_export_is_a_valid_frictionless_data_package(study: Path, tmp_path: Path) -> None:
    frictionless = pytest.importorskip("frictionless")
    out = tmp_path / "pkg"
    export_study(study, out, samples=True, include_notes=True, include_demographics=True)
    report = frictionless.validate(out / "datapackage.json")
    assert report.valid, report.flatten(["rowNumber", "fieldName", "type", "note"])
    package = json.loads((out / "datapackage.json").read_text())
    assert not package["simulated"] and "SIMULATED" not in package["title"]
    by_name = {r["name"]: r for r in package["resources"]}
    assert set(by_name) == {
        "trials",
        "questionnaire",
        "comments",
        "notes",
        "ticks",
        "prompts",
        "frames",
        "demographics",
    }
    fields = {f["name"]: f for f in by_name["trials"]["schema"]["fields"]}
    assert fields["interaction_time_s"]["unit"] == "s"
    assert fields["start_time_utc"]["type"] == "datetime"
    # the standard keys, which validators act on: a column that always has a value is
    # required, and what an empty cell of another means is in its description
    assert "empty: no prompt was delivered" in fields["time_to_first_prompt_s"]["description"]
    assert "constraints" not in fields["time_to_first_prompt_s"]
    assert fields["trial_id"]["constraints"] == {"required": True}
    assert fields["simulated"]["constraints"] == {"required": True}
    assert all(
        f["description"] and "missing" not in f
        for r in package["resources"]
        for f in r["schema"]["fields"]
    )
    assert all(r["schema"]["missingValues"] == [""] for r in package["resources"])
    # the validator is not a rubber stamp: a number in an integer column fails it
    trials = (out / "trials.csv").read_text().splitlines()
    cells = trials[1].split(",")
    cells[1] = "1.5"  # session
    (out / "trials.csv").write_text("\n".join([trials[0], ",".join(cells), *trials[2:]]))
    assert not frictionless.validate(out / "datapackage.json").valid
    # nor is a required column left empty
    cells = trials[1].split(",")
    cells[0] = ""  # participant
    (out / "trials.csv").write_text("\n".join([trials[0], ",".join(cells), *trials[2:]]))
    report = frictionless.validate(out / "datapackage.json")
    assert not report.valid
    assert "constraint-error" in {row[0] for row in report.flatten(["type"])}
    # the dictionary for people: every column once, every measure with its definition
    dictionary = (out / "data_dictionary.md").read_text()
    assert dictionary.count("| `participant` |") == 1
    assert (
        "| `time_to_first_prompt_s` | s | 3 | trial time of the first prompt delivered (none "
        "without one) | no prompt was delivered in the trial |" in dictionary
    )


@pytest.mark.slow
def test_notes_on_request_and_anonymise_drops_them_and_exact_times(
    study: Path, tmp_path: Path
) -> None:
    notes = tmp_path / "notes"
    export_study(study, notes, include_notes=True)
    assert "felt dizzy, Jane" in (notes / "comments.csv").read_text()
    assert "migraine" in (notes / "notes.csv").read_text()
    anonymous = tmp_path / "anon"
    export_study(study, anonymous, include_notes=True, samples=True, anonymise=True)
    assert not (anonymous / "notes.csv").exists() and not (anonymous / "comments.csv").exists()
    text = _all_text(anonymous)
    assert "Jane" not in text and "migraine" not in text
    assert not re.search(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ,", text)  # no timestamp cell
    trials = pd.read_csv(anonymous / "trials.csv")
    assert "start_time_utc" not in trials and "start_min" in trials
    assert (trials.groupby("participant").start_min.min() == 0).all()
    assert (trials.start_min >= 0).all()
    assert "log_time_ns" not in pd.read_csv(anonymous / "ticks.csv").columns
    assert "Anonymised" in (anonymous / "data_dictionary.md").read_text()


@pytest.mark.slow
def test_parquet_per_condition_with_samples_and_demographics(study: Path, tmp_path: Path) -> None:
    out = tmp_path / "pq"
    export_study(
        study, out, fmt="parquet", per_condition=True, samples=True, include_demographics=True
    )
    names = {p.name for p in out.iterdir()}
    for table in ("trials", "questionnaire", "ticks", "prompts", "frames"):
        assert {f"{table}.parquet", f"{table}_gui.parquet", f"{table}_ar_haptic.parquet"} <= names
    ticks = pd.read_parquet(out / "ticks.parquet")
    assert {"trial_id", "tick", "t_s", "a_h_norm", "critical", "belief_0", "C"} <= set(ticks)
    gui = pd.read_parquet(out / "trials_gui.parquet")
    assert set(gui.condition) == {"gui"}
    assert len(pd.read_parquet(out / "ticks_gui.parquet")) < len(ticks)
    demographics = pd.read_parquet(out / "demographics.parquet")
    assert set(demographics.participant) == {"P01", "P02", "P03", "P04", "P05", "P06"}
    assert set(demographics[~demographics.analysed].participant) == {"P06"}
    package = json.loads((out / "datapackage.json").read_text())
    assert {r["format"] for r in package["resources"]} == {"parquet"}
    dictionary = (out / "data_dictionary.md").read_text()
    assert "`belief_3`" in dictionary and "probability" in dictionary


@pytest.mark.slow
def test_a_simulated_study_says_so_in_its_data_dictionary(tmp_path: Path) -> None:
    folder = _builder()(tmp_path / "sim", simulated=True)
    export_study(folder, tmp_path / "out")
    package = json.loads((tmp_path / "out" / "datapackage.json").read_text())
    assert package["simulated"] is True and package["title"].startswith("SIMULATED DATA")
    # and row by row, so concatenated exports keep it
    assert pd.read_csv(tmp_path / "out" / "trials.csv").simulated.all()
    assert pd.read_csv(tmp_path / "out" / "questionnaire.csv").simulated.all()
    assert (
        (tmp_path / "out" / "data_dictionary.md")
        .read_text()
        .startswith("# Data dictionary: SIMULATED DATA")
    )


def test_export_command_flags_and_bad_input(study: Path, tmp_path: Path) -> None:
    runner = CliRunner()
    result = runner.invoke(
        app,
        ["export", str(study), "--out", str(tmp_path / "cli"), "--include-notes", "--anonymise"],
    )
    assert result.exit_code == 0, result.output
    assert (tmp_path / "cli" / "trials.csv").exists()
    assert not (tmp_path / "cli" / "notes.csv").exists()
    assert "--anonymise leaves out notes and comments" in " ".join(result.output.split())
    with pytest.raises(RecordError, match="format"):
        export_study(study, tmp_path / "x", fmt="xlsx")
    bad = runner.invoke(app, ["export", str(study), "--format", "xlsx"])
    assert bad.exit_code == 2
    onto_file = tmp_path / "a_file"
    onto_file.write_text("x")
    refused = runner.invoke(app, ["export", str(study), "--out", str(onto_file)])
    assert refused.exit_code != 0 and "is a file" in refused.output
