"""Exports and privacy (issue 27, items 12-16), through the command line on a real study.

The issue found names enrolled as ids (``JohnSmith``, ``Jane_Doe``, ``jane-doe``,
``MariaGarcia``) and written unchanged by ``export --anonymise``; ``--gender '=HYPERLINK(...)'``
reaching ``demographics.csv`` raw; ``notes.csv`` with ``1.0`` in its integer ``session``
column; ``KeyError: 'session'`` exporting a study with no trials; and the report's
``--include-notes`` printing each note's participant code.
"""

from __future__ import annotations

import csv
import json
import re
import shutil
from pathlib import Path

import pandas as pd
import pytest
import yaml
from typer.testing import CliRunner

from labkit.cli import app
from labkit.protocol.model import bundled_protocol
from labkit.record.pseudonyms import PSEUDONYM_FILE
from labkit.record.spreadsheet_safety import FORMULA_STARTS

frictionless = pytest.importorskip("frictionless")

NAMES = ["JohnSmith", "Jane_Doe", "jane-doe", "MariaGarcia"]
CODES = ["P01", "S12", "pilot3"]
HYPERLINK = '=HYPERLINK("http://example.invalid/x","click me")'


def _run(*args: object, ok: bool = True):
    result = CliRunner().invoke(app, [str(a) for a in args], terminal_width=400)
    if ok:
        assert result.exit_code == 0, result.output
    return result


def _build_study(folder: Path) -> None:
    """demo-quick with the issue's names and three ordinary ids enrolled, two sessions run by
    simulated participants, free text that a spreadsheet would run, and notes with and
    without a session."""
    _run("study", "init", folder, "--protocol", "demo-quick")
    gender = {"JohnSmith": HYPERLINK, "Jane_Doe": "@SUM(1+1)", "MariaGarcia": "-2+3"}
    for code in NAMES + CODES:
        extra = ["--gender", gender[code]] if code in gender else []
        age = ["--age", "30"] if code in ("JohnSmith", "P01") else []
        _run("participant", "add", folder, code, "--consent", *extra, *age)
    for code in ("JohnSmith", "Jane_Doe"):
        _run(
            "session",
            "run",
            folder,
            code,
            "--participant",
            "sim",
            "--yes",
            "--no-familiarisation",
        )
    _run("note", folder, "JohnSmith", "fire alarm during the second trial")
    _run("note", folder, "MariaGarcia", "+rescheduled", "--deviation")  # no session yet


@pytest.fixture(scope="module")
def study(built_once, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The module's study (:func:`_build_study`, a folder named ``study``), built once per
    test run and copied here: an anonymised export writes its pseudonym key into it."""
    built = built_once("export-privacy", lambda home: _build_study(home / "study"))
    folder = tmp_path_factory.mktemp("privacy") / "study"
    shutil.copytree(built / "study", folder, symlinks=True)
    return folder


def _text_of(folder: Path) -> str:
    """Every text file in ``folder`` (CSV, JSON, Markdown, HTML without its embedded images,
    whose base64 could hold any short string by chance)."""
    parts = []
    for path in sorted(folder.rglob("*")):
        if path.suffix in (".csv", ".json", ".md", ".html"):
            text = path.read_text("utf-8")
            parts.append(re.sub(r"data:image/png;base64,[A-Za-z0-9+/=]+", "", text))
    return "\n".join(parts)


#: The export variants: every optional part alone, and two combinations.
VARIANTS = {
    "plain": [],
    "anonymise": ["--anonymise"],
    "include-notes": ["--include-notes"],
    "include-demographics": ["--include-demographics"],
    "per-condition": ["--per-condition"],
    "all": ["--include-notes", "--include-demographics", "--per-condition", "--samples"],
    "anonymise-all": ["--anonymise", "--include-demographics", "--per-condition", "--samples"],
}


@pytest.fixture(scope="module")
def exported(study: Path, tmp_path_factory: pytest.TempPathFactory):
    """``exported(variant)``: the study exported once per module with :data:`VARIANTS`'
    flags (tests only read the folders; a test that needs another export makes its own).

    The first anonymised export writes the study's pseudonym key; every later one reuses it.
    """
    home = tmp_path_factory.mktemp("exports")
    made: dict[str, Path] = {}

    def get(variant: str) -> Path:
        if variant not in made:
            out = home / variant
            _run("export", study, "--out", out, *VARIANTS[variant])
            made[variant] = out
        return made[variant]

    return get


# ------------------------------------------------------------------------------ item 12
def test_enrolment_warns_about_ids_that_look_like_names(tmp_path: Path) -> None:
    folder = tmp_path / "s"
    _run("study", "init", folder, "--protocol", "demo-quick")
    for code in NAMES:
        result = _run("participant", "add", folder, code, "--consent")
        assert f"warning: participant id {code!r} looks like a person's name" in result.output
        assert "Enrolled" in result.output
    for code in [*CODES, "sub-04", "Pilot", "demo_user"]:
        result = _run("participant", "add", folder, code, "--consent")
        assert "warning" not in result.output, result.output


def test_a_protocol_can_refuse_ids_that_look_like_names(tmp_path: Path) -> None:
    data = yaml.safe_load(bundled_protocol("demo-quick").read_text("utf-8"))
    data.setdefault("enrolment", {})["name_like_ids"] = "refuse"
    protocol = tmp_path / "strict.yaml"
    protocol.write_text(yaml.safe_dump(data, sort_keys=False))
    folder = tmp_path / "s"
    _run("study", "init", folder, "--protocol", protocol)
    for code in NAMES:
        result = _run("participant", "add", folder, code, "--consent", ok=False)
        assert result.exit_code == 2
        lines = [line for line in result.output.splitlines() if line.strip()]
        assert len(lines) == 1 and "looks" not in lines[0], result.output
        assert f"participant id {code!r} is not allowed: it reads as the name" in lines[0]
        assert "enrolment.name_like_ids is refuse" in lines[0]
    for code in CODES:
        assert "warning" not in _run("participant", "add", folder, code, "--consent").output


def test_anonymise_replaces_codes_by_pseudonyms_kept_only_in_the_study_folder(
    study: Path, exported, tmp_path: Path
) -> None:
    plain = exported("include-demographics")
    anonymous = exported("anonymise-all")  # --include-demographics --per-condition --samples
    again = tmp_path / "again"  # a later export: the same pseudonyms
    _run("export", study, "--out", again, "--anonymise", "--include-demographics")
    text = _text_of(anonymous)
    for code in NAMES + CODES:
        assert code not in text and code.lower() not in text.lower(), code
    assert not (anonymous / PSEUDONYM_FILE).exists() and (study / PSEUDONYM_FILE).is_file()
    # the same trial, by trial_id, names its participant by code in one and by pseudonym in
    # the other: one pseudonym per code, distinct, the same in a later export
    named = pd.read_csv(plain / "trials.csv").set_index("trial_id")["participant"]
    hidden = pd.read_csv(anonymous / "trials.csv").set_index("trial_id")["participant"]
    pairs = pd.DataFrame({"code": named, "pseudonym": hidden}).drop_duplicates()
    assert set(pairs.code) == {"JohnSmith", "Jane_Doe"}
    assert pairs.pseudonym.is_unique and pairs.pseudonym.str.fullmatch(r"anon-[0-9a-f]{6}").all()
    later = pd.read_csv(again / "trials.csv").set_index("trial_id")["participant"]
    assert later.equals(hidden)
    demographics = pd.read_csv(anonymous / "demographics.csv")
    key = dict(zip(pairs.code, pairs.pseudonym, strict=True))
    assert key["JohnSmith"] in set(demographics.participant)
    assert set(demographics.participant) <= set(pd.read_csv(again / "demographics.csv").participant)
    refused = _run("export", study, "--out", study, "--anonymise", ok=False)
    assert refused.exit_code == 2 and PSEUDONYM_FILE in refused.output


# ------------------------------------------------------------------------------ item 13
def test_csv_cells_a_spreadsheet_would_run_are_defused(
    study: Path, exported, tmp_path: Path
) -> None:
    out = exported("all")  # --include-notes --include-demographics --per-condition --samples
    demographics = pd.read_csv(out / "demographics.csv", keep_default_na=False)
    gender = dict(zip(demographics.participant, demographics.gender, strict=True))
    assert gender["JohnSmith"] == "'" + HYPERLINK
    assert gender["Jane_Doe"] == "'@SUM(1+1)" and gender["MariaGarcia"] == "'-2+3"
    notes = pd.read_csv(out / "notes.csv", keep_default_na=False)
    assert "'[MariaGarcia] +rescheduled" not in set(notes.text)  # starts with '[': harmless
    assert "[MariaGarcia] +rescheduled" in set(notes.text)
    for path in out.glob("*.csv"):
        with path.open(newline="", encoding="utf-8") as handle:
            for row in csv.reader(handle):
                for cell in row:
                    try:
                        float(cell)
                        continue  # a number (a negative one starts with '-'): not text
                    except ValueError:
                        pass
                    assert not cell.startswith(FORMULA_STARTS), (path.name, cell)
    dictionary = (out / "data_dictionary.md").read_text("utf-8")
    assert "apostrophe" in dictionary and "CSV injection" in dictionary
    # Parquet is no spreadsheet input: the text is kept as recorded
    pq = tmp_path / "pq"
    _run("export", study, "--out", pq, "--format", "parquet", "--include-demographics")
    raw = pd.read_parquet(pq / "demographics.parquet")
    assert HYPERLINK in set(raw.gender)


# ------------------------------------------------------------------------------ item 14
@pytest.mark.parametrize(
    "variant",
    [
        pytest.param(name, id=name, marks=[pytest.mark.slow] if "--samples" in flags else [])
        for name, flags in VARIANTS.items()
    ],
)
def test_every_export_variant_is_a_valid_data_package(exported, variant: str) -> None:
    out = exported(variant)
    report = frictionless.validate(out / "datapackage.json")
    assert report.valid, report.flatten(["resourcePath", "rowNumber", "fieldName", "note"])


def test_optional_integer_columns_stay_integer(exported) -> None:
    out = exported("all")  # --include-notes --include-demographics (and more)
    with (out / "notes.csv").open(newline="", encoding="utf-8") as handle:
        rows = list(csv.DictReader(handle))
    assert sorted(r["session"] for r in rows) == ["", "1"], rows
    with (out / "demographics.csv").open(newline="", encoding="utf-8") as handle:
        ages = sorted(r["age"] for r in csv.DictReader(handle))
    assert "30" in ages and "30.0" not in ages and "" in ages, ages
    package = json.loads((out / "datapackage.json").read_text("utf-8"))
    fields = {
        f["name"]: f["type"]
        for r in package["resources"]
        if r["name"] == "demographics"
        for f in r["schema"]["fields"]
    }
    assert fields["age"] == "integer" and fields["gender"] == "string"


# ------------------------------------------------------------------------------ item 15
@pytest.mark.parametrize("enrolled", [False, True], ids=["nobody", "enrolled"])
def test_a_study_with_no_trials_exports_an_empty_valid_package(
    tmp_path: Path, enrolled: bool
) -> None:
    folder = tmp_path / "s"
    _run("study", "init", folder, "--protocol", "demo-quick")
    if enrolled:
        _run("participant", "add", folder, "P01", "--consent", "--gender", "=1+1")
    for name, flags in VARIANTS.items():
        out = tmp_path / name
        result = _run("export", folder, "--out", out, *flags)
        assert "Traceback" not in result.output
        report = frictionless.validate(out / "datapackage.json")
        assert report.valid, (name, report.flatten(["resourcePath", "fieldName", "note"]))
        trials = pd.read_csv(out / "trials.csv")
        assert trials.empty and "participant" in trials.columns and "trial_id" in trials


# ------------------------------------------------------------------------------ item 16
@pytest.mark.slow
def test_the_anonymised_report_shows_the_exports_pseudonyms(
    study: Path, exported, tmp_path: Path
) -> None:
    plain, anonymous, report = exported("plain"), exported("anonymise"), tmp_path / "report"
    named = pd.read_csv(plain / "trials.csv").set_index("trial_id")["participant"]
    hidden = pd.read_csv(anonymous / "trials.csv").set_index("trial_id")["participant"]
    pairs = pd.DataFrame({"code": named, "pseudonym": hidden}).drop_duplicates()  # by trial_id
    key = dict(zip(pairs.code, pairs.pseudonym, strict=True))
    shown = _run("analyze", study, "--out", report, "--include-notes", "--anonymise")
    text = shown.output + _text_of(report)
    for code in NAMES + CODES:
        assert code not in text and code.lower() not in text.lower(), code
    markdown = (report / "report.md").read_text("utf-8")
    assert f"[{key['JohnSmith']}] fire alarm during the second trial" in markdown
    # without --anonymise the report names the participant, as before
    plain_report = tmp_path / "named"
    _run("analyze", study, "--out", plain_report, "--include-notes")
    assert "[JohnSmith] fire alarm" in (plain_report / "report.md").read_text("utf-8")
