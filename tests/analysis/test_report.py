"""analyze_study + write_report on a synthetic study written through the real ledger/recorder."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from study_builder import build_study
from typer.testing import CliRunner

from analysis.pipeline import PERSON_MEANS, aggregate, analyze, analyze_study, sensitivity
from analysis.report import main_table, write_report
from analysis.table_format import markdown_table
from labkit.cli import app


@pytest.fixture(scope="module")
def study(built_once, tmp_path_factory) -> Path:
    """The synthetic study (``build_study``), built once per test run, copied here."""
    built = built_once("synthetic-study", lambda home: build_study(home / "study"))
    folder = tmp_path_factory.mktemp("synthetic") / "study"
    shutil.copytree(built / "study", folder, symlinks=True)
    return folder


@pytest.fixture(scope="module")
def analysed(study: Path):
    """The plan's analysis of the study, once per module (tests only read it)."""
    return analyze_study(study)


@pytest.mark.slow
def test_plan_runs_on_the_study_and_finds_the_built_in_effect(analysed) -> None:
    result = analysed
    assert result.context["participants"] == ["P01", "P02", "P03", "P04", "P05"]  # P06 excluded
    assert result.context["trials_analysed"] == 20 and result.context["practice_trials"] == 5
    # P02's aborted attempt and everything of the excluded P06 are counted as left out
    left_out = result.context["trial_selection"].set_index("reason")["trials"]
    assert left_out["aborted: stop_button"] == 1 and left_out["participant excluded"] == 5
    assert left_out["practice"] == 5 and not result.context["simulated"]
    assert list(result.anova["measure"]) == list(result.measures)
    means = result.descriptives.set_index(["measure", "condition"])["mean"]
    assert means[("interaction_time_s", "ar_haptic")] < means[("interaction_time_s", "gui")]
    pair = result.posthoc["interaction_time_s"].iloc[0]
    assert (pair.A, pair.B) == ("gui", "ar_haptic") and pair.mean_diff > 0 and pair.p_corr < 0.01
    # alpha per condition, then on the 5 participants' means, for each of the five scales;
    # never over the 10 questionnaires pooled as if from 10 people
    assert result.reliability["condition"].tolist() == ["gui", "ar_haptic", PERSON_MEANS] * 5
    # n counts the people whose answers are analysed, not their questionnaires (two each)
    people = result.scale_scores["participant"].nunique()
    assert (result.reliability["n"] == people).all()
    assert len(result.scale_scores.query("scale == 'intent'")) == 2 * people


@pytest.mark.slow
def test_report_is_self_contained_and_has_every_section(analysed, tmp_path: Path) -> None:
    result = analysed
    files = write_report(result, tmp_path / "report")
    page = files.html.read_text()
    assert page.count("data:image/png;base64,") == 2
    assert not re.search(r"""(src|href)=["']https?:""", page)
    text = files.markdown.read_text()
    for heading in (
        "Analysis plan",
        "Trials left out",
        "Excluded or withdrawn participants",
        "Demographics",
        "Results",
        "Descriptives",
        "Repeated-measures ANOVA",
        "Post-hoc tests",
        "Reliability",
        "Provenance",
        "Fig. 4",
        "Fig. 5",
        "Sensitivity",
    ):
        assert f"## {heading}" in text, heading
    assert "did not follow instructions" in text
    assert result.context["protocol_sha256"] in text
    assert "| age | 23.0 ± 1.6 (mean ± SD), range 21–25 | 5 |" in text  # P06 not in it
    # privacy: no small cell, no free text, no note text without the flag
    assert "| gender | other values: 5 | 5 |" in text  # f: 3 and m: 2 are both too small
    assert "job 1" not in text and "Jane" not in text and "migraine" not in text
    assert "2 experimenter notes and 0 protocol deviations recorded" in text
    # provenance: one row per distinct set of versions, with its session count
    provenance = text.split("## Provenance")[1]
    assert provenance.count("\n| ") == 2  # the header and one row
    # written results: per measure the test with df, p, effect size with CI
    assert re.search(
        r"\*\*Interaction time \(s\)\.\*\* GUI: M = [\d.]+, SD = [\d.]+; "
        r"AR\+Haptic: M = [\d.]+, SD = [\d.]+ \(n = 5 participants\)\. One-way "
        r"repeated-measures ANOVA: F\(1, 4\) = [\d.]+, p [<=] \.\d{3}, "
        r"ηp² = (\.\d\d|1\.00), "
        r"90% CI \[(\.\d\d|1\.00), (\.\d\d|1\.00)\]",
        text,
    )
    assert "Post-hoc paired t-tests (Holm-corrected p): GUI vs AR+Haptic: t(4) = " in text
    assert "SIMULATED" not in text
    tables = json.loads(files.json.read_text())
    assert {"main", "anova", "posthoc", "reliability"} <= set(tables)
    assert all(f.exists() for f in files.figures) and len(files.figures) == 4


@pytest.mark.slow
def test_notes_only_with_the_flag(study: Path, tmp_path: Path) -> None:
    files = write_report(analyze_study(study, include_notes=True, min_cell=1), tmp_path / "n")
    text = files.markdown.read_text()
    assert "P03 (Jane Roe) mentioned a migraine" in text
    assert "| gender | f: 3, m: 2 | 5 |" in text  # min_cell 1: every cell shown
    assert "job 1" in text  # ...and with cells of one, free text is a cell like any other


@pytest.mark.slow
def test_simulated_study_is_labelled_in_title_figures_and_json(tmp_path: Path) -> None:
    folder = build_study(tmp_path / "sim", simulated=True)
    result = analyze_study(folder)
    assert result.context["simulated"]
    files = write_report(result, tmp_path / "report")
    text = files.markdown.read_text()
    assert text.startswith("# SIMULATED DATA — labkit analysis")
    assert text.count("*SIMULATED DATA: Fig. ") == 2  # both captions, in italics
    assert json.loads(files.json.read_text())["simulated"] is True


@pytest.mark.slow
def test_analyze_command_prints_the_main_table_and_json(study: Path, tmp_path: Path) -> None:
    runner = CliRunner()
    result = runner.invoke(app, ["analyze", str(study), "--out", str(tmp_path / "r")])
    assert result.exit_code == 0, result.output
    assert "interaction_time_s" in result.output and "report:" in result.output
    # the progress lines come first, then the table
    lines = result.output.splitlines()
    assert lines[0].startswith("analysis (trials, statistics, report): 0/"), lines[0]
    header = next(line for line in lines if not line.startswith("analysis ("))
    assert "p (GG)" in header and not re.search(r" p(?! \()", header)  # no uncorrected p
    assert "p (holm)" in result.output  # the post-hoc pairs with the plan's correction
    # the report's formats: APA p-values, three decimals, no pandas rounding to 4 places
    assert not re.search(r"\b\d+\.\d{4}\b", result.output)
    first_row = lines[lines.index(header) + 1]
    assert re.search(r"(< \.001|  \.\d{3})\s+\S+\s+\d+$", first_row), first_row
    as_json = runner.invoke(app, ["analyze", str(study), "--out", str(tmp_path / "j"), "--json"])
    assert as_json.exit_code == 0
    # with --json the progress goes to stderr: stdout is the JSON alone
    assert json.loads(as_json.stdout)["plan"]["correction"] == "holm"
    assert "analysis (trials, statistics, report)" in as_json.stderr
    missing = runner.invoke(app, ["analyze", str(tmp_path / "nope")])
    assert missing.exit_code == 2
    assert "not a study folder" in " ".join(missing.output.split())


def test_sensitivity_covers_aggregations_and_corrections() -> None:
    rows = []
    for p in range(6):
        for c, shift in (("a", 0.0), ("b", 1.0)):
            for t in range(3):
                rows.append((p, c, f"t{t}", len(rows), "m", shift + p * 0.1 + t * 0.5))
    long = pd.DataFrame(
        rows, columns=["participant", "condition", "task", "trial", "measure", "value"]
    )
    table = sensitivity(long, order=["a", "b"], measures=["m"])
    assert set(table["aggregation"]) == {"participant_mean", "participant_median", "trial"}
    assert set(table["correction"]) == {"none", "holm", "bonferroni"}
    trial_level = table.query("aggregation == 'trial' and correction == 'none'").iloc[0]
    assert trial_level.dof == 17  # 6 participants x 3 tasks - 1
    agg = analyze(long, order=["a", "b"], measures=["m"])
    assert agg.anova.iloc[0]["n"] == 6
    assert aggregate(long).shape[0] == 12


def test_a_pilot_of_one_participant_is_described_not_tested() -> None:
    # A first pilot (or `labkit demo -n 1`): the means are shown, the tests are skipped with a
    # message, and the sensitivity table keeps only the level that has subjects to pair (the
    # trials, paired by task). Before, the sensitivity table raised "post-hoc tests need 2+
    # ... complete subjects" and the whole analysis exited 2.
    rows = [
        (1, c, f"t{t}", 3 * i + t, "m", shift + t * 0.5)
        for i, (c, shift) in enumerate((("a", 0.0), ("b", 1.0)))
        for t in range(3)
    ]
    long = pd.DataFrame(
        rows, columns=["participant", "condition", "task", "trial", "measure", "value"]
    )
    table = sensitivity(long, order=["a", "b"], measures=["m"])
    assert set(table["aggregation"]) == {"trial"}
    assert sensitivity(long.iloc[[0, 3]], order=["a", "b"], measures=["m"]).empty
    result = analyze(long, order=["a", "b"], measures=["m"])
    assert result.anova.empty
    assert result.messages == ["m: too few participants or conditions to test; skipped"]
    (row,) = main_table(result).to_dict("records")
    assert (row["a"], row["b"], row["df"]) == (0.5, 1.5, "")
    assert np.isnan(row["F"]) and np.isnan(row["p (GG)"])


def test_metrics_and_plan_refuse_unknown_measures() -> None:
    long = pd.DataFrame(
        {
            "participant": [1],
            "condition": ["a"],
            "task": ["t"],
            "trial": [1],
            "measure": ["m"],
            "value": [1.0],
        }
    )
    with pytest.raises(Exception, match="not in the data"):
        analyze(long, order=["a"], measures=["other"])
    assert markdown_table(pd.DataFrame()) == "_(none)_"


def test_an_empty_standardized_alpha_is_explained_under_the_table(tmp_path: Path) -> None:
    rng = np.random.default_rng(5)
    trials = pd.DataFrame(
        [
            (p, c, "t", f"{p}{c}", "interaction_time_s", 10 - 2 * (c == "ar") + rng.normal())
            for p in range(6)
            for c in ("gui", "ar")
        ],
        columns=["participant", "condition", "task", "trial", "measure", "value"],
    )
    answers = []
    for p in range(6):
        for c in ("gui", "ar"):
            base = int(rng.integers(2, 6))
            for item in ("q1", "q2", "q3"):
                # in AR everyone answers q3 with 7: its correlations are 0/0
                raw = 7 if (c == "ar" and item == "q3") else base + int(rng.integers(0, 2))
                answers.append((p, c, "intent", item, False, raw))
    questionnaire = pd.DataFrame(
        answers, columns=["participant", "condition", "scale", "item", "reverse", "raw"]
    )
    result = analyze(
        trials, order=["gui", "ar"], measures=["interaction_time_s"], questionnaire=questionnaire
    )
    result.context["condition_names"] = {"gui": "GUI", "ar": "AR"}
    row = result.reliability.set_index("condition").loc["ar"]
    assert np.isfinite(row["alpha"]) and np.isnan(row["alpha_standardized"])
    assert "q3 has the same answer in every response" in row["note"]
    files = write_report(result, tmp_path / "report")
    text = files.markdown.read_text()
    section = text.split("## Reliability")[1].split("\n## ")[0]
    assert "| intent | AR | " in section and " |  | 6 | 3 |" in section  # the empty cell
    assert "intent, AR: standardized α undefined: q3 has the same answer" in section
    assert "person means" in section and "between-person" in section
    page = files.html.read_text()
    assert '<p class="table-note">intent, AR: standardized α undefined: q3 has' in page


def test_report_figures_are_titled_without_the_study_folder() -> None:
    from analysis.report import report_figures

    rng = np.random.default_rng(8)
    trials = pd.DataFrame(
        [
            (p, c, "t", f"{p}{c}", "interaction_time_s", 10 - 2 * (c == "ar") + rng.normal())
            for p in range(6)
            for c in ("gui", "ar")
        ],
        columns=["participant", "condition", "task", "trial", "measure", "value"],
    )
    result = analyze(trials, order=["gui", "ar"], measures=["interaction_time_s"])
    result.context.update(study="labkit-demo-20261224-030000", simulated=True)
    [fig4] = report_figures(result)
    assert fig4.figure.get_suptitle() == "SIMULATED DATA — Objective measures"
    assert "labkit-demo" not in fig4.caption
    assert "Letters: conditions that share a letter do not differ" in fig4.caption
    assert "Holm-corrected p ≥ .05" in fig4.caption
