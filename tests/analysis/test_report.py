"""analyse_study + write_report on a synthetic study written through the real ledger/recorder."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pandas as pd
import pytest
from study_builder import build_study
from typer.testing import CliRunner

from analysis.pipeline import aggregate, analyse, analyse_study, sensitivity
from analysis.report import markdown_table, write_report
from labkit.cli import app


@pytest.fixture(scope="module")
def study(tmp_path_factory) -> Path:
    return build_study(tmp_path_factory.mktemp("synthetic") / "study")


def test_plan_runs_on_the_study_and_finds_the_built_in_effect(study: Path) -> None:
    result = analyse_study(study)
    assert result.context["participants"] == ["P01", "P02", "P03", "P04", "P05"]  # P06 excluded
    assert result.context["trials_analysed"] == 20 and result.context["practice_trials"] == 5
    assert list(result.anova["measure"]) == list(result.measures)
    means = result.descriptives.set_index(["measure", "condition"])["mean"]
    assert means[("interaction_time_s", "ar_haptic")] < means[("interaction_time_s", "gui")]
    pair = result.posthoc["interaction_time_s"].iloc[0]
    assert (pair.A, pair.B) == ("gui", "ar_haptic") and pair.mean_diff > 0 and pair.p_corr < 0.01
    # alpha over all 10 responses and per condition, for each of the five scales
    assert set(result.reliability["condition"]) == {"all", "gui", "ar_haptic"}
    assert len(result.reliability) == 15
    assert result.reliability.query("condition == 'all'")["alpha"].min() > 0.7


def test_report_is_self_contained_and_has_every_section(study: Path, tmp_path: Path) -> None:
    result = analyse_study(study)
    files = write_report(result, tmp_path / "report")
    page = files.html.read_text()
    assert page.count("data:image/png;base64,") == 2
    assert not re.search(r"""(src|href)=["']https?:""", page)
    text = files.markdown.read_text()
    for heading in ("Analysis plan", "Excluded or withdrawn participants", "Demographics",
                    "Descriptives", "Repeated-measures ANOVA", "Post-hoc tests",
                    "Reliability", "Provenance", "Fig. 4", "Fig. 5", "Sensitivity"):
        assert f"## {heading}" in text, heading
    assert "did not follow instructions" in text
    assert result.context["protocol_sha256"] in text
    assert "| age | 23.0 ± 1.6 (mean ± SD), range 21–25 | 5 |" in text  # P06 not in it
    tables = json.loads(files.json.read_text())
    assert {"main", "anova", "posthoc", "reliability"} <= set(tables)
    assert all(f.exists() for f in files.figures) and len(files.figures) == 4


def test_analyze_command_prints_the_main_table_and_json(study: Path, tmp_path: Path) -> None:
    runner = CliRunner()
    result = runner.invoke(app, ["analyze", str(study), "--out", str(tmp_path / "r")])
    assert result.exit_code == 0, result.output
    assert "interaction_time_s" in result.output and "report:" in result.output
    as_json = runner.invoke(app, ["analyze", str(study), "--out", str(tmp_path / "j"),
                                  "--json"])
    assert as_json.exit_code == 0
    assert json.loads(as_json.output)["plan"]["correction"] == "holm"
    missing = runner.invoke(app, ["analyze", str(tmp_path / "nope")])
    assert missing.exit_code == 2
    assert "not a study folder" in " ".join(missing.output.split())


def test_sensitivity_covers_aggregations_and_corrections() -> None:
    rows = []
    for p in range(6):
        for c, shift in (("a", 0.0), ("b", 1.0)):
            for t in range(3):
                rows.append((p, c, f"t{t}", len(rows), "m", shift + p * 0.1 + t * 0.5))
    long = pd.DataFrame(rows, columns=["participant", "condition", "task", "trial", "measure",
                                       "value"])
    table = sensitivity(long, order=["a", "b"], measures=["m"])
    assert set(table["aggregation"]) == {"participant_mean", "participant_median", "trial"}
    assert set(table["correction"]) == {"none", "holm", "bonferroni"}
    trial_level = table.query("aggregation == 'trial' and correction == 'none'").iloc[0]
    assert trial_level.dof == 17  # 6 participants x 3 tasks - 1
    agg = analyse(long, order=["a", "b"], measures=["m"])
    assert agg.anova.iloc[0]["n"] == 6
    assert aggregate(long).shape[0] == 12


def test_metrics_and_plan_refuse_unknown_measures() -> None:
    long = pd.DataFrame({"participant": [1], "condition": ["a"], "task": ["t"], "trial": [1],
                         "measure": ["m"], "value": [1.0]})
    with pytest.raises(Exception, match="not in the data"):
        analyse(long, order=["a"], measures=["other"])
    assert markdown_table(pd.DataFrame()) == "_(none)_"
