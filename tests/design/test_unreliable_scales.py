"""A scale that fails the plan's reliability check is not analysed, and the reports say so.

Before (issue 26), ``reliability_min`` only labelled the reliability table: every scale was
tested whatever its α, and its contrasts counted in the power analysis.
"""

from __future__ import annotations

import pandas as pd

from analysis.pipeline import analyze, unreliable_scales
from labkit.design.power import dropped_scales_table
from labkit.design.report import write_report
from labkit.protocol.model import bundled_protocol, load_protocol


def _data() -> tuple[pd.DataFrame, pd.DataFrame]:
    """8 people × 2 conditions: scale ``good``'s 3 items agree; ``bad``'s contradict."""
    trials, answers = [], []
    for p in range(8):
        trait = (p % 4) + 1  # 1 … 4 on a 7-point item
        for c, condition in enumerate(("gui", "ar_haptic")):
            trials.append((f"P{p}", condition, "t", 0, "interaction_time_s", 3.0 + p + c))
            for i in range(3):
                answers.append(
                    (f"P{p}", condition, "good", f"g{i}", False, trait + c + (i == p % 3))
                )
            # b0 follows the trait, b1 runs against it, b2 is flat: α well below 0.7
            for item, raw in (("b0", trait), ("b1", 5 - trait), ("b2", 4)):
                answers.append((f"P{p}", condition, "bad", item, False, raw + (p % 2)))
    t = pd.DataFrame(
        trials, columns=["participant", "condition", "task", "trial", "measure", "value"]
    )
    a = pd.DataFrame(
        answers, columns=["participant", "condition", "scale", "item", "reverse", "raw"]
    )
    return t, a


def test_a_scale_below_the_reliability_minimum_is_not_analysed() -> None:
    trials, answers = _data()
    result = analyze(
        trials,
        order=["gui", "ar_haptic"],
        measures=["interaction_time_s"],
        questionnaire=answers,
        reliability_min=0.7,
    )
    assert set(result.dropped_scales) == {"bad"}
    alpha = result.dropped_scales["bad"]
    assert alpha < 0.7
    assert alpha == unreliable_scales(result.reliability, 0.7)["bad"]
    # its tests are gone; the reliable scale's are there
    assert list(result.scale_anova["scale"]) == ["good"]
    assert set(result.scale_posthoc) == {"good"}
    # and the analysis says which and its α
    note = next(m for m in result.messages if m.startswith("scale bad"))
    assert "not analysed" in note and f"{alpha:.2f}" in note and "0.7" in note
    # with a laxer plan it is analysed again
    lax = analyze(
        trials,
        order=["gui", "ar_haptic"],
        measures=["interaction_time_s"],
        questionnaire=answers,
        reliability_min=-10.0,
    )
    assert not lax.dropped_scales and set(lax.scale_anova["scale"]) == {"good", "bad"}


def test_the_power_report_lists_the_dropped_scales_with_their_alpha(tmp_path) -> None:
    analyses = [
        {"replicate": 0, "n": 4, "contrasts": [], "dropped_scales": {"bad": 0.31}},
        {"replicate": 1, "n": 4, "contrasts": [], "dropped_scales": {"bad": 0.11}},
        {"replicate": 2, "n": 4, "contrasts": [], "dropped_scales": {}},
        {"replicate": 0, "n": 6, "contrasts": [], "dropped_scales": {}},
    ]
    table = dropped_scales_table(analyses)
    assert table.to_dict("records") == [
        {"scale": "bad", "n": 4, "dropped": 2 / 3, "replicates": 3, "mean_alpha": 0.21}
    ]
    assert dropped_scales_table(analyses[2:]).empty
    protocol = load_protocol(bundled_protocol("demo-quick"))
    empty = pd.DataFrame(columns=["kind", "contrast", "measure", "n", "power"])
    report = write_report(
        tmp_path,
        protocol,
        empty,
        pd.DataFrame(columns=["replicate", "n", "kind", "measure", "contrast", "effect"]),
        pd.DataFrame(),
        cycle=2,
        manifest={},
        cpu_s_per_participant=0.0,
        validation="Model validation: NONE — a test",
        dropped_scales=table,
    )
    text = report.read_text()
    assert "Scales not analysed" in text and "bad (mean α 0.21)" in text


def test_an_infinite_effect_has_no_box_and_draws_no_warning(tmp_path) -> None:
    # Two simulated participants with the same value in every trial give Hedges' g = ±inf;
    # the effects figure leaves it out instead of handing it to the box plot (numpy's
    # percentile then warned "invalid value encountered in subtract" on `labkit simulate -n 2`).
    import math
    import warnings

    protocol = load_protocol(bundled_protocol("demo-quick"))
    pairs = ["ar_haptic-gui", "x-y"]
    power = pd.DataFrame(
        {
            "kind": ["two-sided"] * 2,
            "measure": ["interaction_time_s"] * 2,
            "contrast": pairs,
            "n": [2, 2],
            "power": [1.0, 0.5],
            "power_lo": [0.5, 0.1],
            "power_hi": [1.0, 0.9],
        }
    )
    effects = pd.DataFrame(
        {
            "replicate": [0, 1, 0, 1],
            "n": [2, 2, 2, 2],
            "kind": ["two-sided"] * 4,
            "measure": ["interaction_time_s"] * 4,
            "contrast": [pairs[0], pairs[0], pairs[1], pairs[1]],
            "effect": [math.inf, 0.5, -math.inf, math.nan],
            "significant": [True, False, True, False],
        }
    )
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)
        write_report(
            tmp_path,
            protocol,
            power,
            effects,
            pd.DataFrame(),
            cycle=2,
            manifest={},
            cpu_s_per_participant=0.0,
            validation="Model validation: NONE — a test",
        )
    assert (tmp_path / "effects.png").stat().st_size > 0
