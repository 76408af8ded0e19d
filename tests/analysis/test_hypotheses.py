"""The plan's directional hypotheses in one analysed study: the table a report shows.

Synthetic studies with a known per-participant effect go through the plan's own analysis
(:func:`analysis.pipeline.analyze`); each row's means, d_z, p and verdict are checked against
numbers computed here.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy import stats

from analysis.hypotheses import HYPOTHESIS_COLUMNS, hypotheses_summary, hypothesis_table
from analysis.pipeline import analyze
from analysis.report import write_report
from labkit.protocol.model import Hypothesis, load_protocol

REPO = Path(__file__).resolve().parents[2]
PLAN = load_protocol(REPO / "protocols" / "demo-quick.yaml").analysis


def _analysed(shift: float, *, n: int = 12, seed: int = 3):
    """Interaction time ``shift`` s higher in ar_haptic than in gui, per participant."""
    rng = np.random.default_rng(seed)
    rows = []
    for p in range(n):
        base, diff = rng.normal(5.0, 1.0), rng.normal(shift, 0.6)
        rows += [
            (f"P{p:02d}", "gui", "sorting", 1, "interaction_time_s", base),
            (f"P{p:02d}", "ar_haptic", "sorting", 2, "interaction_time_s", base + diff),
        ]
    trials = pd.DataFrame(
        rows, columns=["participant", "condition", "task", "trial", "measure", "value"]
    )
    result = analyze(trials, order=["gui", "ar_haptic"], measures=["interaction_time_s"])
    wide = trials.pivot_table(index="participant", columns="condition", values="value")
    return result, wide


def _plan(*texts: str):
    hs = []
    for text in texts:
        a, rel, b = text.split()
        low, high = (a, b) if rel == "<" else (b, a)
        hs.append(Hypothesis("interaction_time_s", low, high, text))
    return replace(PLAN, hypotheses=tuple(hs), family_correction="holm")


def test_each_hypothesis_gets_its_means_effect_corrected_p_and_verdict() -> None:
    result, wide = _analysed(shift=-1.2)  # ar_haptic clearly lower
    table = hypothesis_table(result, _plan("ar_haptic < gui", "ar_haptic > gui"))
    assert list(table.columns) == HYPOTHESIS_COLUMNS
    right, wrong = table.to_dict("records")
    d = wide["gui"] - wide["ar_haptic"]
    assert right["n"] == 12
    assert right["mean_lower"] == pytest.approx(wide["ar_haptic"].mean(), rel=1e-12)
    assert right["mean_higher"] == pytest.approx(wide["gui"].mean(), rel=1e-12)
    assert right["mean_difference"] == pytest.approx(d.mean(), rel=1e-12)
    assert right["d_z"] == pytest.approx(d.mean() / d.std(ddof=1), rel=1e-12)
    raw = stats.ttest_rel(wide["gui"], wide["ar_haptic"]).pvalue
    assert right["p"] == pytest.approx(min(1.0, 2 * raw), rel=1e-9)  # Holm over two equal p
    assert (right["verdict"], wrong["verdict"]) == ("supported", "against")
    assert hypotheses_summary(table) == (
        "The plan's 2 hypotheses: 1 supported, 1 in the stated direction, "
        "1 significant the other way."
    )


def test_a_small_effect_is_judged_by_its_sign_only() -> None:
    result, wide = _analysed(shift=0.05, n=6)
    [row] = hypothesis_table(result, _plan("ar_haptic > gui")).to_dict("records")
    assert row["p"] > 0.05
    expected = (
        "direction only" if (wide["ar_haptic"] - wide["gui"]).mean() > 0 else "opposite, n.s."
    )
    assert row["verdict"] == expected


def test_a_hypothesis_on_a_condition_the_study_lacks_is_not_testable() -> None:
    result, _ = _analysed(shift=-1.0)
    [row] = hypothesis_table(result, _plan("ar < gui")).to_dict("records")
    assert row["verdict"] == "not testable" and row["n"] == 0 and np.isnan(row["p"])
    table = hypothesis_table(result, _plan("ar < gui"))
    assert hypotheses_summary(table).endswith(
        "1 not testable (a test needs 2 or more participants with both conditions, whose "
        "differences are not all zero)."
    )
    assert hypotheses_summary(pd.DataFrame(columns=HYPOTHESIS_COLUMNS)) is None


def test_the_report_has_a_section_with_the_table(tmp_path: Path) -> None:
    result, _ = _analysed(shift=-1.2)
    result.hypotheses = hypothesis_table(result, _plan("ar_haptic < gui"))
    result.plan["hypotheses_correction"] = "holm"
    files = write_report(result, tmp_path / "report")
    text = Path(files.markdown).read_text("utf-8")
    assert "## The plan's hypotheses (1)" in text
    assert "ar_haptic < gui" in text and "supported" in text
    assert "The plan's 1 hypothesis: 1 supported" in text
