"""Fig. 4 and Fig. 5 rendered and checked from the figure objects, as a reader would check them.

Every figure is drawn: bars in the protocol's order, axes that fit the quantity (a probability
ends at 1, ratings run 1-7), a unit on every measure, error bars named in the legend, stars
explained, brackets that never overlap each other or the bars.
"""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import pytest

from analysis.anova import posthoc
from analysis.figures import (
    bracket_levels,
    objective_figure,
    save_figure,
    star_key,
    subjective_figure,
)

ORDER = ["gui", "haptic", "ar", "ar_haptic"]
NAMES = {"gui": "GUI", "haptic": "Haptic", "ar": "AR", "ar_haptic": "AR+Haptic"}
MEASURES = ["interaction_time_s", "teaching_efficiency", "final_belief_true_goal"]
UNITS = {
    "interaction_time_s": "s",
    "teaching_efficiency": "1/s",
    "final_belief_true_goal": "probability",
}


def _study(seed: int = 3) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    # every condition differs from every other: all six pairs get a bracket
    effect = {"gui": 0.0, "haptic": -2.0, "ar": -4.0, "ar_haptic": -6.0}
    rows = []
    for participant in range(10):
        base = rng.normal(20, 2)
        for condition in ORDER:
            for measure in MEASURES:
                value = base + effect[condition] + rng.normal(0, 0.3)
                if measure == "final_belief_true_goal":
                    value = 0.6 + 0.015 * value
                rows.append((participant, condition, measure, value))
    return pd.DataFrame(rows, columns=["participant", "condition", "measure", "value"])


def _scores(seed: int = 4) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    shift = {"gui": 3.0, "haptic": 4.0, "ar": 5.0, "ar_haptic": 6.2}
    return pd.DataFrame(
        [
            (p, c, s, float(np.clip(shift[c] + rng.normal(0, 0.3), 1, 7)))
            for p in range(10)
            for c in ORDER
            for s in ("intent", "prefer")
        ],
        columns=["participant", "condition", "scale", "score"],
    )


def _pairs(data: pd.DataFrame, key: str, value: str) -> dict[str, pd.DataFrame]:
    return {
        m: posthoc(g, dv=value, within="condition", subject="participant", order=ORDER)
        for m, g in data.groupby(key)
    }


def _legend_texts(figure) -> list[str]:
    return [t.get_text() for legend in figure.legends for t in legend.get_texts()]


def _no_overlap(figure) -> None:
    """Brackets and stars sit above their axes and never overlap one another."""
    renderer = figure.canvas.get_renderer()
    for ax in figure.axes:
        marks = [a for a in [*ax.lines, *ax.texts] if a.get_gid() == "significance"]
        boxes = [(a, a.get_window_extent(renderer)) for a in marks]
        top = ax.get_window_extent(renderer).y1
        for _, box in boxes:
            assert box.y0 >= top - 0.5, "a bracket dips into the bars"
        for (a, box_a), (b, box_b) in itertools.combinations(boxes, 2):
            if a.get_gid() == b.get_gid() and hasattr(a, "get_text") and hasattr(b, "get_text"):
                assert not box_a.overlaps(box_b), "two stars overlap"
            if hasattr(a, "get_text") != hasattr(b, "get_text"):
                text, line = (a, b) if hasattr(a, "get_text") else (b, a)
                text_box = text.get_window_extent(renderer)
                line_box = line.get_window_extent(renderer)
                # a star may rest on its own bracket, never on another one
                same = (
                    abs(text.get_position()[0] - np.mean(line.get_xdata())) < 1e-9
                    and abs(line_box.y1 - text_box.y0) < 3
                )
                if not same:
                    assert not text_box.overlaps(line_box), "stars cross another bracket"


@pytest.mark.slow
def test_objective_figure_axes_units_order_legend_and_brackets(tmp_path, artifacts_dir) -> None:
    data = _study()
    tables = _pairs(data, "measure", "value")
    labels = {
        "interaction_time_s": "Interaction time (s)",
        "teaching_efficiency": "Teaching efficiency (1/s)",
        "final_belief_true_goal": "Final belief in the true goal (probability)",
    }
    figure = objective_figure(
        data,
        measures=MEASURES,
        order=ORDER,
        posthoc=tables,
        condition_names=NAMES,
        labels=labels,
        units=UNITS,
        significance=0.05,
        title="SIMULATED DATA: objective measures",
        posthoc_label="paired t-tests, Holm-corrected p",
    )
    figure.canvas.draw()
    assert figure.get_suptitle().startswith("SIMULATED DATA")
    for ax, measure in zip(figure.axes, MEASURES, strict=True):
        assert [t.get_text() for t in ax.get_xticklabels()] == [NAMES[c] for c in ORDER]
        heights = [bar.get_height() for bar in ax.patches]
        means = data[data.measure == measure].groupby("condition")["value"].mean()
        assert heights == pytest.approx(means.reindex(ORDER).tolist())
        assert ax.get_ylabel().endswith(")") and "(" in ax.get_ylabel()  # a unit on every axis
        low, high = ax.get_ylim()
        assert low == 0
        if UNITS[measure] == "probability":
            assert high == 1
        brackets = [line for line in ax.lines if line.get_gid() == "significance"]
        stars = [text.get_text() for text in ax.texts if text.get_gid() == "significance"]
        expected = tables[measure][tables[measure].p_corr < 0.05]
        assert len(brackets) == len(stars) == len(expected) == 6
        assert all(s in ("*", "**", "***") for s in stars)
    legend = " | ".join(_legend_texts(figure))
    assert "error bars: ±1 SE of the participant means (n = 10)" in legend
    assert "* p < .05, ** p < .01, *** p < .001" in legend and "Holm" in legend
    _no_overlap(figure)
    paths = save_figure(figure, tmp_path / "fig4")
    assert [p.suffix for p in paths] == [".png", ".pdf"]
    assert paths[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert paths[1].read_bytes()[:5] == b"%PDF-"
    save_figure(figure, artifacts_dir / "analysis" / "synthetic_fig4")


def test_subjective_figure_on_the_answer_scale_with_brackets(artifacts_dir) -> None:
    scores = _scores()
    tables = _pairs(scores, "scale", "score")
    reference = pd.DataFrame(
        {
            "scale": "prefer",
            "condition": ORDER,
            "mean": [4.9, 5.6, 4.7, 6.7],
            "sd": [1.6, 1.35, 1.49, 0.48],
        }
    )
    figure = subjective_figure(
        scores,
        scales=["intent", "prefer"],
        order=ORDER,
        posthoc=tables,
        reference=reference,
        condition_names=NAMES,
        posthoc_label="paired t-tests, Holm-corrected p",
    )
    figure.canvas.draw()
    ax = figure.axes[0]
    assert ax.get_ylim() == (1, 7)
    assert list(ax.get_yticks()) == [1, 2, 3, 4, 5, 6, 7]
    assert "1–7" in ax.get_ylabel()
    bars = [p for p in ax.patches if p.get_height() > 0]
    assert all(bar.get_y() == 1 for bar in bars)  # bars rise from the scale's bottom answer
    # bars in protocol order within each scale: x positions grow with the condition's rank
    xs = [bar.get_x() for bar in bars[::2]]  # first scale of each condition
    assert xs == sorted(xs)
    legend = _legend_texts(figure)
    assert legend[:4] == [NAMES[c] for c in ORDER]
    assert "error bars: ±1 SE of the participant scores (n = 10)" in legend
    assert "published mean ± SD" in legend
    assert any(star_key() in text for text in legend)
    stars = [t for t in ax.texts if t.get_gid() == "significance"]
    assert len(stars) == sum(int((t.p_corr < 0.05).sum()) for t in tables.values()) > 0
    _no_overlap(figure)
    save_figure(figure, artifacts_dir / "analysis" / "synthetic_fig5")


def test_published_only_figure_labels_the_sds_as_published() -> None:
    reference = pd.DataFrame(
        {
            "scale": "prefer",
            "condition": ORDER,
            "mean": [4.9, 5.6, 4.7, 6.7],
            "sd": [1.6, 1.35, 1.49, 0.48],
        }
    )
    empty = pd.DataFrame(columns=["participant", "condition", "scale", "score"])
    figure = subjective_figure(
        empty, scales=["prefer"], order=ORDER, reference=reference, condition_names=NAMES
    )
    legend = _legend_texts(figure)
    assert legend[:4] == [f"{NAMES[c]} (published)" for c in ORDER]
    assert "error bars: ±1 SD as published (not recomputed)" in legend
    assert not any("SE" in text for text in legend)
    assert figure.axes[0].get_ylim() == (1, 7)


def test_bracket_levels_never_share_a_level_when_spans_touch() -> None:
    spans = list(itertools.combinations(range(4), 2))
    levels = bracket_levels(spans)
    for (a, la), (b, lb) in itertools.combinations(zip(spans, levels, strict=True), 2):
        if la == lb:
            assert max(a) < min(b) or max(b) < min(a)
    assert star_key(0.01) == "** p < .01, *** p < .001"
