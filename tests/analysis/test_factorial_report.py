"""A two-way or mixed design through the plan, the JSON of ``labkit analyze``, the APA text and
the interaction plot; the one-factor design's output as before; the protocol-factor adapter."""

from __future__ import annotations

import itertools
import json
import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from analysis.anova import posthoc, rm_anova
from analysis.apa import effect_sentence
from analysis.factorial import factorial_anova
from analysis.factors import add_within_columns, design_factors, factor_levels
from analysis.figures import interaction_figure, save_figure
from analysis.pipeline import analyze
from analysis.report import main_table, tables_json, write_report
from labkit.errors import AnalysisInputError
from labkit.protocol.model import bundled_protocol, load_protocol

CONDITIONS = ["gui_haptic-low", "gui_haptic-high", "ar_haptic-low", "ar_haptic-high"]
MEASURES = ["interaction_time_s", "teaching_efficiency"]


def factorial_trials(n: int = 8, seed: int = 5) -> pd.DataFrame:
    """Per-trial measures of a 2×2 study (two tasks per condition): AR+Haptic with high
    assistance is slow; teaching efficiency has no effect built in."""
    rng = np.random.default_rng(seed)
    rows = []
    for p in range(n):
        person = rng.normal()
        for condition in CONDITIONS:
            feedback, assistance = condition.split("-")
            for task in ("sorting", "pouring"):
                slow = 4.0 if condition == "ar_haptic-high" else 0.0
                for measure, value in (
                    ("interaction_time_s", 12 + person + slow + rng.normal()),
                    ("teaching_efficiency", rng.uniform(0.2, 0.8)),
                ):
                    rows.append(
                        {
                            "participant": f"P{p:02d}",
                            "condition": condition,
                            "feedback": feedback,
                            "assistance": assistance,
                            "task": task,
                            "trial": len(rows),
                            "measure": measure,
                            "value": value,
                        }
                    )
    return pd.DataFrame(rows)


def test_the_plan_runs_the_two_way_anova_per_measure_and_json_has_a_row_per_effect() -> None:
    trials = factorial_trials()
    result = analyze(trials, order=CONDITIONS, measures=MEASURES, within=["feedback", "assistance"])
    payload = json.loads(tables_json(result))
    effects = {
        measure: [row["Source"] for row in payload["anova"] if row["measure"] == measure]
        for measure in MEASURES
    }
    assert effects == {m: ["feedback", "assistance", "feedback * assistance"] for m in MEASURES}
    row = next(r for r in payload["anova"] if r["Source"] == "feedback * assistance")
    for key in ("F", "ddof1", "ddof2", "ddof1_gg", "ddof2_gg", "p_unc", "p_gg", "np2", "ng2"):
        assert isinstance(row[key], float | int), key
    # the same numbers as the ANOVA run directly on the participants' means
    means = trials.groupby(["participant", "feedback", "assistance", "measure"], as_index=False)[
        "value"
    ].mean()
    direct = factorial_anova(
        means[means["measure"] == "interaction_time_s"],
        dv="value",
        within=["feedback", "assistance"],
        subject="participant",
    ).set_index("Source")
    assert row["F"] == pytest.approx(direct.loc["feedback * assistance", "F"], rel=1e-12)
    assert row["p_gg"] < 0.001
    # the post-hoc rows: main pairs per factor, simple effects for the significant measure
    pairs = [r for r in payload["posthoc"] if r["measure"] == "interaction_time_s"]
    assert {r["family"] for r in pairs} == {"main", "simple"}
    assert {"effect", "by", "at", "A", "B", "T", "dof", "p_corr", "hedges"} <= set(pairs[0])
    # the main table shows each effect, not a row per measure
    assert (
        main_table(result)["effect"].tolist()
        == [
            "feedback",
            "assistance",
            "feedback * assistance",
        ]
        * 2
    )
    assert "two-way repeated-measures ANOVA" in payload["plan"]["test"]
    assert payload["plan"]["design"] == "within: feedback, assistance; between: none"
    # the written result names the interaction with its test
    assert (
        "The interaction of feedback and assistance on interaction time was significant, "
        f"F(1, 7) = {row['F']:.2f}, p < .001" in payload["results_text"]
    )


def test_mixed_design_through_the_plan_with_questionnaire_scores() -> None:
    rng = np.random.default_rng(9)
    rows, answers = [], []
    for p in range(10):
        group = "novice" if p % 2 else "experienced"
        for condition in ("gui", "ar_haptic"):
            for task in ("a", "b"):
                value = 10 + rng.normal() + (3.0 if (group, condition) == ("novice", "gui") else 0)
                rows.append(
                    {
                        "participant": f"P{p:02d}",
                        "condition": condition,
                        "experience": group,
                        "task": task,
                        "trial": len(rows),
                        "measure": "interaction_time_s",
                        "value": value,
                    }
                )
            # a reliable scale (the items share the person's view), so the plan analyses it
            view = int(rng.integers(2, 7))
            for item in ("i1", "i2", "i3"):
                answers.append(
                    {
                        "participant": f"P{p:02d}",
                        "condition": condition,
                        "scale": "intent",
                        "item": item,
                        "reverse": False,
                        "raw": float(np.clip(view + rng.integers(-1, 2), 1, 7)),
                    }
                )
    result = analyze(
        pd.DataFrame(rows),
        order=["gui", "ar_haptic"],
        measures=["interaction_time_s"],
        between="experience",
        questionnaire=pd.DataFrame(answers),
        factor_orders={"experience": ["novice", "experienced"]},
    )
    assert result.anova["Source"].tolist() == ["experience", "condition", "condition * experience"]
    assert result.scale_anova["Source"].tolist() == result.anova["Source"].tolist()
    assert result.factor_orders["experience"] == ["novice", "experienced"]
    # the descriptives per condition and group, groups in the protocol's order
    cells = result.descriptives[["condition", "experience", "n"]].astype(str).values.tolist()
    assert sorted(cells) == sorted(
        [c, g, "5"] for c in ("gui", "ar_haptic") for g in ("novice", "experienced")
    )
    text = json.loads(tables_json(result))["results_text"]
    novice_gui = result.descriptives.query("condition == 'gui' and experience == 'novice'")
    assert text.startswith(
        f"**Interaction time (s).** gui, novice: M = {novice_gui['mean'].iloc[0]:.2f}, SD = "
    )
    assert "(n = 10 participants)" in text
    assert "Mixed ANOVA (within: condition; between: experience)" in text
    assert "The main effect of experience on interaction time was" in text
    assert "t-tests (paired within participants, independent between groups)" in text


def test_effect_sentence_reports_the_greenhouse_geisser_df_and_the_plain_between_df() -> None:
    within = {
        "Source": "assistance",
        "kind": "within",
        "F": 5.0,
        "ddof1": 2,
        "ddof2": 14,
        "p_unc": 0.023,
        "p_gg": 0.041,
        "eps_gg": 0.7,
        "np2": 5 * 2 / (5 * 2 + 14),
    }
    text = effect_sentence(
        within, measure="Interaction time (s)", factor_names={"assistance": "Assistance"}
    )
    assert text.startswith(
        "The main effect of assistance on interaction time was significant, "
        "F(1.40, 9.80) = 5.00, p = .041 (Greenhouse–Geisser ε = .70), ηp² = .42, 90% CI ["
    )
    between = dict(within, Source="experience", kind="between", ddof1=1, ddof2=8)
    between.update(eps_gg=float("nan"), p_unc=0.2, p_gg=0.2)
    text = effect_sentence(between, measure="NASA-TLX", significance=0.05)
    assert "The main effect of experience on NASA-TLX was not significant, F(1, 8) = 5.00" in text


def png_header(path: Path) -> tuple[int, int, float]:
    """Width and height in pixels, and dots per inch, from a PNG's IHDR and pHYs chunks."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    assert data[12:16] == b"IHDR"
    width, height = struct.unpack(">II", data[16:24])
    at = data.index(b"pHYs")
    per_metre_x, _, unit = struct.unpack(">IIB", data[at + 4 : at + 13])
    assert unit == 1  # metres
    return width, height, per_metre_x * 0.0254


def test_interaction_plot_is_a_300_dpi_png_of_the_figures_size(tmp_path: Path) -> None:
    trials = factorial_trials()
    result = analyze(trials, order=CONDITIONS, measures=MEASURES, within=["feedback", "assistance"])
    figure = interaction_figure(
        result.aggregated.assign(measure=lambda f: f["measure"].astype(str)),
        measures=MEASURES,
        x="feedback",
        trace="assistance",
        orders=result.factor_orders,
        level_names={"assistance": {"low": "Low α", "high": "High α"}},
    )
    ax = figure.axes[0]
    assert [t.get_text() for t in ax.get_xticklabels()] == ["gui_haptic", "ar_haptic"]
    lines = ax.containers  # one mean ± SE line per assistance level
    assert len(lines) == 2
    high = lines[1].lines[0].get_ydata()  # "high": slow with AR+Haptic, as built
    assert high[1] - high[0] > 2
    png, pdf = save_figure(figure, tmp_path / "interaction")
    width, height, dpi = png_header(png)
    inches = figure.get_size_inches()
    assert (width, height) == (round(inches[0] * 300), round(inches[1] * 300))
    assert dpi == pytest.approx(300, abs=0.1)
    assert pdf.read_bytes()[:5] == b"%PDF-"
    # the report writes it beside Fig. 4, whose bars carry no letters in a factorial design
    files = write_report(result, tmp_path / "report")
    assert {p.name for p in files.figures} >= {"interaction.png", "fig4_objective.png"}
    text = files.markdown.read_text()
    assert "## Two-way repeated-measures ANOVA (one row per effect)" in text
    assert "## Interaction plot: objective measures" in text
    assert "Letters:" not in text


def one_factor_trials() -> pd.DataFrame:
    rng = np.random.default_rng(2)
    rows = []
    for p, condition, task in itertools.product(range(6), ("gui", "ar", "haptic"), ("a", "b")):
        rows.append(
            {
                "participant": f"P{p}",
                "condition": condition,
                "task": task,
                "trial": len(rows),
                "measure": "interaction_time_s",
                "value": 10 + rng.normal() + (condition == "ar"),
            }
        )
    return pd.DataFrame(rows)


#: The keys of ``labkit analyze --json`` and the one-way ANOVA's columns before issue 29.
ONE_FACTOR_KEYS = [
    "main",
    "descriptives",
    "anova",
    "posthoc",
    "friedman",
    "reliability",
    "scale_anova",
    "scale_posthoc",
    "plan",
    "messages",
    "simulated",
    "results_text",
]
ONE_WAY_COLUMNS = [
    "measure",
    "Source",
    "F",
    "ddof1",
    "ddof2",
    "p_unc",
    "np2",
    "ng2",
    "W_mauchly",
    "p_mauchly",
    "eps_gg",
    "p_gg",
    "eps_hf",
    "p_hf",
    "n",
    "n_dropped",
]


def test_one_factor_output_is_unchanged() -> None:
    trials = one_factor_trials()
    order = ["gui", "ar", "haptic"]
    result = analyze(trials, order=order, measures=["interaction_time_s"])
    assert not result.factorial and result.factor_orders == {}
    payload = json.loads(tables_json(result))
    assert list(payload) == ONE_FACTOR_KEYS
    assert list(result.anova.columns) == ONE_WAY_COLUMNS
    assert "design" not in payload["plan"] and "posthoc_rule" not in payload["plan"]
    assert payload["plan"]["test"] == (
        "one-way repeated-measures ANOVA (GG and HF corrections reported)"
    )
    means = trials.groupby(["participant", "condition"], as_index=False)["value"].mean()
    direct = rm_anova(means, dv="value", within="condition", subject="participant", order=order)
    pd.testing.assert_frame_equal(
        result.anova.drop(columns="measure"), direct, check_dtype=False, check_exact=False
    )
    pairs = posthoc(means, dv="value", within="condition", subject="participant", order=order)
    pd.testing.assert_frame_equal(result.posthoc["interaction_time_s"], pairs)
    assert payload["results_text"].count("One-way repeated-measures ANOVA: F(") == 1
    assert list(main_table(result).columns) == [
        "measure",
        *order,
        "F",
        "df",
        "p (GG)",
        "ηp²",
        "n",
    ]


# --- the adapter between the protocol's design and the analysis -----------------------------


@dataclass(frozen=True)
class Level:
    """A level as the design contract of issue 29 has it (the fields the analysis reads)."""

    id: str
    name: str


@dataclass(frozen=True)
class Factor:
    id: str
    name: str
    kind: str
    levels: tuple[Level, ...]


@dataclass(frozen=True)
class Condition:
    id: str
    name: str
    levels: dict[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class DesignedProtocol:
    """The attributes of a protocol with a ``design:`` section that the analysis reads."""

    within_factors: tuple[Factor, ...]
    between_factor: Factor | None
    conditions: tuple[Condition, ...]


def gui_haptic_design(between: bool) -> DesignedProtocol:
    feedback = Factor(
        "feedback",
        "Feedback",
        "within",
        (Level("gui_haptic", "GUI+Haptic"), Level("ar_haptic", "AR+Haptic")),
    )
    assistance = Factor(
        "assistance", "Assistance", "within", (Level("low", "Low α"), Level("high", "High α"))
    )
    experience = Factor(
        "experience", "Operator experience", "between", (Level("novice", "Novice"),)
    )
    conditions = tuple(
        Condition(f"{f.id}-{a.id}", f"{f.name}, {a.name}", {"feedback": f.id, "assistance": a.id})
        for f in feedback.levels
        for a in assistance.levels
    )
    return DesignedProtocol((feedback, assistance), experience if between else None, conditions)


def test_design_factors_reads_a_flat_protocol_as_the_one_condition_factor() -> None:
    protocol = load_protocol(bundled_protocol("mullen2021"))
    assert design_factors(protocol) == (("condition",), None)
    levels = factor_levels(protocol)
    assert list(levels) == ["condition"]
    assert levels["condition"].levels == protocol.condition_ids
    frame = pd.DataFrame({"condition": list(protocol.condition_ids), "value": 1.0})
    assert add_within_columns(frame, protocol) is frame  # nothing to add


def test_design_factors_and_within_columns_of_a_factorial_protocol() -> None:
    protocol = gui_haptic_design(between=True)
    assert design_factors(protocol) == (("feedback", "assistance"), "experience")
    levels = factor_levels(protocol)
    assert list(levels) == ["feedback", "assistance", "experience"]
    assert levels["assistance"].level_names == {"low": "Low α", "high": "High α"}
    assert levels["experience"].kind == "between"
    frame = pd.DataFrame({"condition": ["ar_haptic-high", "gui_haptic-low"], "value": [1, 2]})
    added = add_within_columns(frame, protocol)
    assert added[["feedback", "assistance"]].values.tolist() == [
        ["ar_haptic", "high"],
        ["gui_haptic", "low"],
    ]
    assert "feedback" not in frame  # the caller's frame is left alone
    with pytest.raises(AnalysisInputError, match=r"conditions \['gui'\] are not in the protocol"):
        add_within_columns(pd.DataFrame({"condition": ["gui"]}), protocol)
