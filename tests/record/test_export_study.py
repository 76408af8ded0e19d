"""`labkit export`: tidy files, per-condition splits, samples, demographics only on request."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pandas as pd
import pytest
from typer.testing import CliRunner

from labkit.cli import app
from labkit.errors import RecordError
from labkit.record.export import export_study

REPO = Path(__file__).resolve().parents[2]


def _builder():
    # the synthetic-study helper lives with the analysis tests (one copy, loaded by path)
    spec = importlib.util.spec_from_file_location(
        "_study_builder", REPO / "tests" / "analysis" / "study_builder.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.build_study


@pytest.fixture(scope="module")
def study(tmp_path_factory) -> Path:
    return _builder()(tmp_path_factory.mktemp("export") / "study")


def test_csv_export_is_tidy_and_documented(study: Path, tmp_path: Path) -> None:
    out = tmp_path / "csv"
    paths = export_study(study, out)
    assert sorted(p.name for p in paths) == ["data_dictionary.md", "questionnaire.csv",
                                              "trials.csv"]
    trials = pd.read_csv(out / "trials.csv")
    assert list(trials.columns) == ["participant", "condition", "task", "trial", "measure",
                                    "value"]
    assert "P06" not in set(trials.participant)  # excluded participants are not exported
    assert trials.groupby(["participant", "condition"]).trial.nunique().eq(2).all()  # no practice
    questionnaire = pd.read_csv(out / "questionnaire.csv")
    assert list(questionnaire.columns) == ["participant", "condition", "scale", "item",
                                           "reverse", "raw", "scored"]
    reversed_rows = questionnaire[questionnaire.reverse]
    assert (reversed_rows.scored == 8 - reversed_rows.raw).all()
    assert not (out / "demographics.csv").exists()
    dictionary = (out / "data_dictionary.md").read_text()
    for column in [*trials.columns, *questionnaire.columns]:
        assert f"| `{column}` |" in dictionary
    assert "`interaction_time_s` | s |" in dictionary


def test_parquet_per_condition_with_samples_and_demographics(study: Path, tmp_path: Path) -> None:
    out = tmp_path / "pq"
    export_study(study, out, fmt="parquet", per_condition=True, samples=True,
                 include_demographics=True)
    names = {p.name for p in out.iterdir()}
    for table in ("trials", "questionnaire", "ticks", "prompts", "frames"):
        assert {f"{table}.parquet", f"{table}_gui.parquet", f"{table}_ar_haptic.parquet"} <= names
    ticks = pd.read_parquet(out / "ticks.parquet")
    assert {"trial", "tick", "t_s", "a_h_norm", "critical", "belief_0", "C"} <= set(ticks)
    gui = pd.read_parquet(out / "trials_gui.parquet")
    assert set(gui.condition) == {"gui"}
    per_condition = pd.read_parquet(out / "ticks_gui.parquet")
    assert len(per_condition) < len(ticks)
    demographics = pd.read_parquet(out / "demographics.parquet")
    assert set(demographics.participant) == {"P01", "P02", "P03", "P04", "P05"}
    dictionary = (out / "data_dictionary.md").read_text()
    assert "`belief_3`" in dictionary and "probability" in dictionary


def test_export_command_and_bad_format(study: Path, tmp_path: Path) -> None:
    result = CliRunner().invoke(app, ["export", str(study), "--out", str(tmp_path / "cli"),
                                      "--format", "csv"])
    assert result.exit_code == 0, result.output
    assert (tmp_path / "cli" / "trials.csv").exists()
    with pytest.raises(RecordError, match="format"):
        export_study(study, tmp_path / "x", fmt="xlsx")
    bad = CliRunner().invoke(app, ["export", str(study), "--format", "xlsx"])
    assert bad.exit_code == 2
