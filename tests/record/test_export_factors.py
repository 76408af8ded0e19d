"""Each factor of a designed study is its own column: in read_study's frames, the export's
files, their Table Schemas and the data dictionary; a flat study adds none."""

from __future__ import annotations

import copy
import json
from pathlib import Path

import design_protocols as designs
import pandas as pd
import pytest

from analysis._data import with_factors
from labkit.record.export import TRIAL_COLUMNS, export_study
from labkit.record.tables import read_study
from labkit.sim import SimulatedParticipant
from labkit.study.demo import run_demo


def _build_mixed_study(folder: Path) -> None:
    """Four simulated participants of a mixed design (experience x feedback), Sorting only,
    with the SUS after each condition: ``folder/study``."""
    feedback = copy.deepcopy(designs.FEEDBACK)
    for level in feedback["levels"]:
        level["tasks"] = ["sorting"]
    data = designs.designed([feedback], designs.EXPERIENCE)
    data["questionnaire"]["instruments"] = ["sus"]  # a standard instrument's tables too
    protocol = designs.write(data, folder / "m.yaml")
    run_demo(
        folder / "study",
        simulated=SimulatedParticipant.from_protocol,
        participants=4,
        seed=1,
        workers=1,
        protocol=protocol,
    )


@pytest.fixture(scope="module")
def mixed_study(built_once) -> Path:
    """The mixed-design study (:func:`_build_mixed_study`), built once per test run: under
    pytest-xdist the workers that share this module's tests share it too (they only read it)."""
    return built_once("export-factors-mixed", _build_mixed_study) / "study"


@pytest.mark.slow
def test_the_frames_carry_each_factor(mixed_study: Path) -> None:
    study = read_study(mixed_study)
    people = study.participants.set_index("participant")["experience"]
    assert sorted(people) == ["expert", "expert", "novice", "novice"]
    trials = study.trials
    cols = list(trials.columns)
    assert cols[cols.index("condition") + 1 : cols.index("condition") + 3] == [
        "feedback",
        "experience",
    ]
    assert (trials["feedback"] == trials["condition"]).all()  # one within factor: its level
    assert (trials["experience"] == trials["participant"].map(people)).all()
    answers = study.questionnaire
    assert (answers["experience"] == answers["participant"].map(people)).all()
    for frame in (study.instrument_answers, study.instrument_scores):
        assert len(frame) and {"feedback", "experience"} <= set(frame.columns)
        assert (frame["experience"] == frame["participant"].map(people)).all()
        assert (frame["feedback"] == frame["condition"]).all()
    # a table aggregated per participant x condition gets them back
    means = trials.groupby(["participant", "condition"], as_index=False)["task"].count()
    assert list(with_factors(means, study).columns) == [
        "participant",
        "condition",
        "feedback",
        "experience",
        "task",
    ]


@pytest.mark.slow
def test_the_export_and_its_schemas_carry_each_factor(mixed_study: Path, tmp_path: Path) -> None:
    out = tmp_path / "csv"
    export_study(mixed_study, out)
    trials = pd.read_csv(out / "trials.csv")
    at = TRIAL_COLUMNS.index("condition") + 1
    assert list(trials.columns[: len(TRIAL_COLUMNS) + 2]) == [
        *TRIAL_COLUMNS[:at],
        "feedback",
        "experience",
        *TRIAL_COLUMNS[at:],
    ]
    assert set(trials["experience"]) == {"novice", "expert"}
    assert set(trials["feedback"]) == {"gui", "ar_haptic"}
    answers = pd.read_csv(out / "questionnaire.csv")
    assert {"feedback", "experience"} <= set(answers.columns)
    package = json.loads((out / "datapackage.json").read_text())
    for resource in package["resources"]:
        fields = {f["name"]: f for f in resource["schema"]["fields"]}
        assert fields["experience"]["type"] == "string"
        assert (
            "between-subjects factor 'Operator experience'" in fields["experience"]["description"]
        )
        assert "within-subjects factor 'Feedback'" in fields["feedback"]["description"]
    dictionary = (out / "data_dictionary.md").read_text()
    assert "| `experience` | string |" in dictionary and "| `feedback` | string |" in dictionary
    frictionless = pytest.importorskip("frictionless")
    report = frictionless.validate(out / "datapackage.json")
    assert report.valid, report.flatten(["type", "message"])[:5]


def test_a_flat_study_exports_no_factor_column(tmp_path: Path) -> None:
    # demo-quick's ledger with one participant planned: the export's header is as before
    from labkit.protocol.model import bundled_protocol
    from labkit.record.study_folder import create_study
    from labkit.study.enrolment import enrol

    with create_study(tmp_path / "study", bundled_protocol("demo-quick")) as ledger:
        enrol(ledger, "P01", consent=True)
    export_study(tmp_path / "study", tmp_path / "csv")
    assert list(pd.read_csv(tmp_path / "csv" / "trials.csv").columns[: len(TRIAL_COLUMNS)]) == list(
        TRIAL_COLUMNS
    )
    assert list(read_study(tmp_path / "study").participants.columns) == [
        "participant",
        "status",
        "status_reason",
        "enrolment_index",
        "condition_order",
        "erased_utc_ns",
    ]


@pytest.mark.slow
def test_a_mixed_designs_analysis_tests_the_instrument_scores_by_factor(mixed_study: Path) -> None:
    """The SUS score is analysed with the mixed ANOVA as the trial measures are: its rows carry
    the factors (a score without them fell out of every cell, and its figure failed)."""
    from analysis.pipeline import analyze_study

    result = analyze_study(mixed_study)
    sus = result.anova[result.anova["measure"] == "sus"]
    assert sus["Source"].tolist() == ["experience", "feedback", "feedback * experience"]
    assert (sus["n"] == 4).all() and sus["F"].notna().all()
    cells = result.aggregated[result.aggregated["measure"] == "sus"]
    assert len(cells) == 4 * 2 and cells[["feedback", "experience"]].notna().all().all()
