"""Standard instruments in a study's data: the ledger's raw answers, their scores per
participant × condition, the export's files and data dictionary, and the analysis's report."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

import pandas as pd
import pytest
import yaml

from labkit.protocol.model import bundled_protocol
from labkit.record.export import export_study
from labkit.record.tables import read_study

REPO = Path(__file__).resolve().parents[2]


def _builder():
    spec = importlib.util.spec_from_file_location(
        "_study_builder", REPO / "tests" / "analysis" / "study_builder.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.build_study


@pytest.fixture(scope="module")
def study(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("instruments")
    data = yaml.safe_load(bundled_protocol("demo-quick").read_text("utf-8"))
    data["questionnaire"]["instruments"] = ["nasa_tlx", "sus"]
    protocol = root / "with-instruments.yaml"
    protocol.write_text(yaml.safe_dump(data, sort_keys=False), "utf-8")
    return _builder()(root / "study", protocol_path=protocol)


def test_scores_are_stored_per_participant_and_condition_from_the_raw_answers(
    study: Path,
) -> None:
    data = read_study(study)
    answers, scores = data.instrument_answers, data.instrument_scores
    assert set(data.questionnaire["item"]).isdisjoint(answers["item"])  # Likert kept apart
    assert len(scores) == 6 * 2 * (7 + 1)  # 6 people × 2 conditions × (TLX 7 + SUS 1)
    p01 = answers[(answers["participant"] == "P01") & (answers["condition"] == "gui")]
    raw = p01.set_index("item")["raw"]
    # SUS by hand: 2.5 × (Σ odd (x − 1) + Σ even (5 − x))
    sus = 2.5 * sum(raw[f"sus_{i}"] - 1 if i % 2 else 5 - raw[f"sus_{i}"] for i in range(1, 11))
    tlx = sum(raw[i] for i in raw.index if i.startswith("nasa_tlx_")) / 6
    got = scores[(scores["participant"] == "P01") & (scores["condition"] == "gui")]
    value = got.set_index("score")["value"]
    assert value["sus"] == pytest.approx(sus)
    assert value["nasa_tlx"] == pytest.approx(tlx)
    assert set(got["unit"]) == {"points (0-100)"}


def test_the_export_has_the_instruments_files_and_their_dictionary(
    study: Path, tmp_path: Path
) -> None:
    out = tmp_path / "export"
    export_study(study, out)
    scores = pd.read_csv(out / "instrument_scores.csv")
    assert list(scores.columns) == [
        "participant", "condition", "instrument", "score", "value", "unit",
        "analysed", "left_out", "simulated",
    ]  # fmt: skip
    assert set(scores["score"]) == {
        "sus", "nasa_tlx", *(f"nasa_tlx_{s}" for s in
        ("mental", "physical", "temporal", "performance", "effort", "frustration")),
    }  # fmt: skip
    excluded = scores[scores["participant"] == "P06"]
    assert len(excluded) and not excluded["analysed"].any()  # flagged, never dropped
    answers = pd.read_csv(out / "instrument_answers.csv")
    assert list(answers.columns)[:7] == [
        "participant", "condition", "instrument", "scale", "item", "raw", "scored",
    ]  # fmt: skip
    assert answers[answers["instrument"] == "nasa_tlx"]["raw"].between(0, 100).all()
    dictionary = (out / "data_dictionary.md").read_text("utf-8")
    assert "## Instrument scores" in dictionary
    assert "| `sus` | System Usability Scale (SUS) | points (0-100) | 0 to 100 |" in dictionary
    assert "Brooke, J. (1996)" in dictionary and "Hart, S. G., & Staveland" in dictionary
    package = json.loads((out / "datapackage.json").read_text("utf-8"))
    resources = {r["name"]: r for r in package["resources"]}
    fields = {f["name"] for f in resources["instrument_scores"]["schema"]["fields"]}
    assert {"instrument", "score", "value", "unit"} <= fields


def test_a_study_without_instruments_exports_no_instrument_files(tmp_path: Path) -> None:
    folder = _builder()(tmp_path / "plain")
    export_study(folder, tmp_path / "export")
    assert not list((tmp_path / "export").glob("instrument_*"))
    assert read_study(folder).instrument_scores.empty


@pytest.mark.slow
def test_the_analysis_tests_the_scores_and_reports_their_reliability(
    study: Path, tmp_path: Path
) -> None:
    from analysis.pipeline import analyze_study
    from analysis.report import report_figures, result_tables

    result = analyze_study(study)
    assert {"sus", "nasa_tlx", "nasa_tlx_performance"} <= set(result.anova["measure"])
    described = result.descriptives.set_index(["measure", "condition"])
    assert described.loc[("sus", "gui"), "n"] == 5  # P06 is excluded
    reliability = result_tables(result)["instrument_reliability"]
    sus = reliability[reliability["score"] == "sus"]
    assert list(sus["condition"]) == ["gui", "ar_haptic", "person means"]
    assert sus["alpha"].notna().all() and (sus["k"] == 10).all()
    tlx = reliability[reliability["score"] == "nasa_tlx_mental"]
    assert tlx["alpha"].isna().all() and "single-item" in tlx["note"].iloc[0]
    assert result.context["units"]["sus"] == "points (0-100)"
    # Fig. 4 keeps the trial measures; the instruments' scores have a figure of their own
    figures = {f.stem: f for f in report_figures(result)}
    assert {"fig4_objective", "instruments"} <= set(figures)
    fig4_labels = {ax.get_ylabel() for ax in figures["fig4_objective"].figure.axes}
    assert "SUS score (0-100)" not in fig4_labels
    assert "SUS score (0-100)" in {ax.get_ylabel() for ax in figures["instruments"].figure.axes}
