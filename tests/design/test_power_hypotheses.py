"""Directional power: a plan's hypotheses count only results in their stated direction.

The analysed studies here are synthetic (a normal per-participant effect of a chosen sign), put
through the plan's own analysis (:func:`analysis.pipeline.analyze`), so the test knows which way
the data go and can check each hypothesis's support, wrong-sign flag and d_z against numbers
computed by hand.
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
import pingouin as pg
import pytest

from analysis.hypotheses import family_adjusted
from analysis.pipeline import analyze
from labkit.design.power import hypothesis_rows, power_table
from labkit.protocol.model import Hypothesis, load_protocol, parse_protocol, validate_protocol

REPO = Path(__file__).resolve().parents[2]
DEMO = REPO / "protocols" / "demo-quick.yaml"
PLAN = load_protocol(DEMO).analysis


def _study(shift: float, *, n: int = 12, seed: int = 0) -> tuple[object, pd.DataFrame]:
    """An analysed two-condition study whose interaction time is ``shift`` s higher in ar_haptic."""
    rng = np.random.default_rng(seed)
    rows = []
    for p in range(n):
        base = rng.normal(5.0, 1.0)
        diff = rng.normal(shift, 0.5)
        for cond, value in (("gui", base), ("ar_haptic", base + diff)):
            rows.append((f"P{p:02d}", cond, "sorting", 1, "interaction_time_s", value))
    trials = pd.DataFrame(
        rows, columns=["participant", "condition", "task", "trial", "measure", "value"]
    )
    result = analyze(trials, order=["gui", "ar_haptic"], measures=["interaction_time_s"])
    return result, trials


def _plan(*texts: str, **changes: object):
    hypotheses = []
    for text in texts:
        a, rel, b = text.split()
        low, high = (a, b) if rel == "<" else (b, a)
        hypotheses.append(Hypothesis("interaction_time_s", low, high, text))
    return replace(PLAN, measures=("interaction_time_s",), hypotheses=tuple(hypotheses), **changes)


def test_a_result_in_the_stated_direction_supports_it_and_against_it_is_wrong_sign() -> None:
    result, trials = _study(shift=-1.5)  # ar_haptic clearly lower
    [right, wrong] = hypothesis_rows(
        result, _plan("ar_haptic < gui", "ar_haptic > gui", family_correction="none"), {}
    )
    assert right["significant"] and not right["wrong_sign"]
    assert wrong["wrong_sign"] and not wrong["significant"]

    wide = trials.pivot_table(index="participant", columns="condition", values="value")
    d = wide["gui"] - wide["ar_haptic"]  # positive when ar_haptic < gui holds
    assert right["effect"] == pytest.approx(d.mean() / d.std(ddof=1), rel=1e-12)
    assert wrong["effect"] == pytest.approx(-right["effect"], rel=1e-12)
    assert right["p"] == pytest.approx(
        pg.ttest(wide["gui"], wide["ar_haptic"], paired=True)["p_val"].iloc[0], rel=1e-9
    )


def test_a_null_effect_supports_nothing() -> None:
    result, _ = _study(shift=0.0, seed=4)
    [row] = hypothesis_rows(result, _plan("ar_haptic < gui"), {})
    assert not row["significant"] and not row["wrong_sign"]


def test_the_family_correction_covers_every_hypothesis() -> None:
    result, _ = _study(shift=-0.35, n=10, seed=2)
    alone = hypothesis_rows(result, _plan("ar_haptic < gui", family_correction="none"), {})[0]
    in_family = hypothesis_rows(
        result,
        _plan("ar_haptic < gui", "ar_haptic > gui", "gui > ar_haptic", family_correction="holm"),
        {},
    )[0]
    assert in_family["p"] >= alone["p"]
    assert in_family["p"] == pytest.approx(min(1.0, 3 * alone["p"]), rel=1e-12) or (
        in_family["p"] == pytest.approx(min(1.0, 2 * alone["p"]), rel=1e-12)
    )


def test_holm_matches_pingouin() -> None:
    rng = np.random.default_rng(7)
    for _ in range(20):
        ps = list(rng.uniform(0, 0.2, size=rng.integers(1, 8)))
        _, expected = pg.multicomp(ps, method="holm")
        assert family_adjusted(ps, "holm") == pytest.approx(list(expected), abs=1e-12)
    assert family_adjusted([math.nan, 0.01], "holm") == pytest.approx([1.0, 0.02])


def test_gating_by_the_omnibus() -> None:
    result, _ = _study(shift=-1.5)
    plan = _plan("ar_haptic < gui", gate_by_omnibus=True)
    assert hypothesis_rows(result, plan, {"interaction_time_s": 0.001})[0]["significant"]
    assert not hypothesis_rows(result, plan, {"interaction_time_s": 0.2})[0]["significant"]


def test_power_table_gives_directional_power_and_the_wrong_sign_rate_first() -> None:
    analyses = []
    for replicate, shift in enumerate([-1.5, -1.5, 1.5, 0.0]):
        result, _ = _study(shift=shift, seed=replicate)
        contrasts = hypothesis_rows(result, _plan("ar_haptic < gui"), {})
        contrasts.append(
            {
                "kind": "two-sided",
                "measure": "interaction_time_s",
                "contrast": "omnibus",
                "p": 0.01,
                "effect": 0.3,
                "significant": True,
            }
        )
        analyses.append({"replicate": replicate, "n": 12, "contrasts": contrasts})
    table = power_table(analyses)
    first = table.iloc[0]
    assert (first["kind"], first["contrast"]) == ("hypothesis", "ar_haptic < gui")
    assert first["power"] == pytest.approx(0.5)  # two of four in the stated direction
    assert first["wrong_sign"] == pytest.approx(0.25)  # one the other way
    omnibus = table[table["contrast"] == "omnibus"].iloc[0]
    assert omnibus["power"] == 1.0 and math.isnan(omnibus["wrong_sign"])


@pytest.mark.parametrize(
    ("hypothesis", "message"),
    [
        ("{measure: interaction_time_s, expect: ar < gui}", "unknown condition"),
        ("{measure: trial_time_s, expect: ar_haptic < gui}", "does not analyse"),
        ("{measure: interaction_time_s, expect: gui < gui}", "with itself"),
        ("{measure: scale:nope, expect: ar_haptic < gui}", "does not analyse"),
    ],
)
def test_a_bad_hypothesis_is_a_located_problem(
    tmp_path: Path, hypothesis: str, message: str
) -> None:
    # demo-quick's own hypotheses follow the bad one, which is the first
    text = DEMO.read_text().replace("  hypotheses:\n", f"  hypotheses:\n    - {hypothesis}\n")
    path = tmp_path / "p.yaml"
    path.write_text(text)
    [problem] = validate_protocol(path)
    assert problem.key_path.startswith("analysis.hypotheses[0]")
    assert message in problem.message


def test_a_good_hypothesis_on_a_scale_loads() -> None:
    text = (
        DEMO.read_text()
        .replace("  family_correction: holm\n", "  family_correction: bonferroni\n")
        .replace(
            "  hypotheses:\n",
            "  hypotheses:\n    - {measure: 'scale:intent', expect: ar_haptic > gui}\n",
        )
    )
    plan = parse_protocol(text, "inline").analysis
    assert plan.hypotheses[0] == Hypothesis("scale:intent", "gui", "ar_haptic", "ar_haptic > gui")
    assert len(plan.hypotheses) == 4  # and demo-quick's own three
    assert plan.family_correction == "bonferroni"
