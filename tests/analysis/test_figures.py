"""Fig. 4 and Fig. 5 rendered and checked from the figure objects, as a reader would check them.

Every figure is drawn: bars in the protocol's order, axes that fit the quantity (a probability
ends at 1, ratings run 1-7) yet show every whisker whole, a unit on every measure, error bars
named in a one-row legend inside the figure, and a compact letter display that says which
conditions differ, one line high, inside the axes.
"""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.collections import LineCollection
from PIL import Image

from analysis.anova import posthoc
from analysis.figures import objective_figure, save_figure, subjective_figure
from analysis.letters import compact_letters
from labkit.errors import AnalysisInputError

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


def _one_row_legend_inside(figure) -> None:
    """One legend, all its entries in one row, wholly inside the figure (not cut at an edge)."""
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    [legend] = figure.legends
    texts = legend.get_texts()
    assert legend._ncols == len(texts)
    rows = {round(t.get_window_extent(renderer).y0) for t in texts}
    assert len(rows) == 1, "legend entries on more than one row"
    box, page = legend.get_window_extent(renderer), figure.bbox
    assert box.x0 >= page.x0 and box.x1 <= page.x1 and box.y0 >= page.y0 and box.y1 <= page.y1


def _whisker_tops(ax, x: float | None = None) -> list[float]:
    """The top of every error bar drawn on ``ax`` (its vertical line segments), data units;
    only those at ``x`` when given."""
    segments = [
        np.asarray(segment).reshape(-1, 2)
        for collection in ax.collections
        if isinstance(collection, LineCollection)
        for segment in collection.get_segments()
    ]
    return [
        float(segment[:, 1].max())
        for segment in segments
        if len(segment) and (x is None or abs(segment[0, 0] - x) < 1e-9)
    ]


def _letters_inside_and_above(figure) -> list[list[str]]:
    """Each axes' letters: inside the axes (never above the plot, however many pairs differ)
    and resting on the highest whisker of their own bar."""
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    found = []
    for ax in figure.axes:
        letters = [t for t in ax.texts if t.get_gid() == "letters"]
        frame = ax.get_window_extent(renderer)
        for text in letters:
            box = text.get_window_extent(renderer)
            assert frame.y0 <= box.y0 and box.y1 <= frame.y1 + 0.5, "a letter leaves its axes"
            x, y = text.xy
            assert y == pytest.approx(max(_whisker_tops(ax, x)))
            assert box.y0 >= ax.transData.transform((x, y))[1]  # above, not across, it
        found.append([t.get_text() for t in letters])
    return found


def _share(letters: dict[str, str], a: str, b: str) -> bool:
    return bool(set(letters[a]) & set(letters[b]))


def test_objective_figure_letters_axes_and_one_row_legend() -> None:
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
        title="SIMULATED DATA — Objective measures",
        posthoc_label="paired t-tests, Holm-corrected p",
    )
    assert figure.get_suptitle() == "SIMULATED DATA — Objective measures"
    for ax, measure, letters in zip(
        figure.axes, MEASURES, _letters_inside_and_above(figure), strict=True
    ):
        assert [t.get_text() for t in ax.get_xticklabels()] == [NAMES[c] for c in ORDER]
        heights = [bar.get_height() for bar in ax.patches]
        means = data[data.measure == measure].groupby("condition")["value"].mean()
        assert heights == pytest.approx(means.reindex(ORDER).tolist())
        assert ax.get_ylabel().endswith(")") and "(" in ax.get_ylabel()  # a unit on every axis
        low, high = ax.get_ylim()
        assert low == 0 and high >= max(_whisker_tops(ax))  # every whisker whole
        if UNITS[measure] == "probability":
            assert max(ax.get_yticks()) <= 1
        # all six pairs differ: four letters, none shared; one line of them, one per bar
        assert letters == ["a", "b", "c", "d"]
        for pair in tables[measure].itertuples():
            assert pair.p_corr < 0.05
    legend = " | ".join(_legend_texts(figure))
    assert "error bars: ±1 SE of the participant means (n = 10)" in legend
    assert "shared letter: no difference (paired t-tests, Holm-corrected p ≥ .05)" in legend
    _one_row_legend_inside(figure)


def test_saved_figure_is_a_300_dpi_png_beside_a_vector_pdf(tmp_path) -> None:
    data = _study()
    measure = data[data.measure == "interaction_time_s"]
    figure = objective_figure(measure, measures=["interaction_time_s"], order=ORDER)
    png, pdf = save_figure(figure, tmp_path / "fig4")
    assert [png.suffix, pdf.suffix] == [".png", ".pdf"]
    with Image.open(png) as image:
        assert image.info["dpi"] == pytest.approx((300, 300), abs=0.01)
        width, height = figure.get_size_inches()
        assert image.size == (round(width * 300), round(height * 300))
    assert pdf.read_bytes()[:5] == b"%PDF-"
    assert b"/Subtype /Image" not in pdf.read_bytes()  # drawn as vectors, no bitmap inside


def test_subjective_figure_shows_sd_whiskers_above_the_scale_and_shared_letters() -> None:
    scores = _scores()
    tables = _pairs(scores, "scale", "score")
    # AR+Haptic's published SD reaches 6.7 + 0.48 = 7.18, past the scale's top answer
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
    [letters] = _letters_inside_and_above(figure)
    ax = figure.axes[0]
    low, high = ax.get_ylim()
    assert low == 1 and high >= 7.18 and high >= max(_whisker_tops(ax))
    assert list(ax.get_yticks()) == [1, 2, 3, 4, 5, 6, 7]  # the ticks are the answers
    assert ax.spines["left"].get_bounds() == (1, 7)  # the scale visibly ends at 7
    assert "1–7" in ax.get_ylabel()
    bars = [p for p in ax.patches if p.get_height() > 0]
    assert all(bar.get_y() == 1 for bar in bars)  # bars rise from the scale's bottom answer
    xs = [bar.get_x() for bar in bars[::2]]  # first scale of each condition
    assert xs == sorted(xs)
    # the letters agree with the post-hoc tables, pair by pair
    assert len(letters) == 2 * len(ORDER)
    for k, scale in enumerate(["intent", "prefer"]):
        # drawn scale by scale, in protocol order within each
        by_condition = dict(zip(ORDER, letters[k * len(ORDER) : (k + 1) * len(ORDER)], strict=True))
        for pair in tables[scale].itertuples():
            assert _share(by_condition, pair.A, pair.B) == (pair.p_corr >= 0.05)
    legend = _legend_texts(figure)
    assert legend[:4] == [NAMES[c] for c in ORDER]
    assert "error bars: ±1 SE of the participant scores (n = 10)" in legend
    assert "published mean ± SD" in legend
    _one_row_legend_inside(figure)


def test_published_only_figure_labels_the_sds_as_published_and_shows_them_whole() -> None:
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
    ax = figure.axes[0]
    assert ax.get_ylim()[0] == 1 and ax.get_ylim()[1] > 6.7 + 0.48  # the cap whole, not cut
    assert max(_whisker_tops(ax)) == pytest.approx(6.7 + 0.48)
    assert not [t for t in ax.texts if t.get_gid() == "letters"]  # nothing was tested
    _one_row_legend_inside(figure)


@settings(max_examples=60, deadline=None)
@given(
    st.integers(2, 6).flatmap(
        lambda n: st.tuples(
            st.just(n),
            st.sets(
                st.tuples(st.integers(0, n - 1), st.integers(0, n - 1)).filter(
                    lambda p: p[0] < p[1]
                )
            ),
        )
    )
)
def test_compact_letters_share_a_letter_exactly_when_a_pair_does_not_differ(case) -> None:
    n, pairs = case
    levels = [f"c{i}" for i in range(n)]
    different = {(levels[a], levels[b]) for a, b in pairs}
    letters = compact_letters(levels, different)
    assert list(letters) == levels and all(letters.values())
    for a, b in itertools.combinations(levels, 2):
        assert _share(letters, a, b) == ((a, b) not in different)
    # no redundant letter: none holds a subset of another's conditions
    holders = {ch: {c for c in levels if ch in letters[c]} for ch in set("".join(letters.values()))}
    for x, y in itertools.permutations(holders, 2):
        assert not holders[x] <= holders[y]
    assert letters[levels[0]].startswith("a")


def test_compact_letters_refuse_a_pair_outside_the_levels() -> None:
    with pytest.raises(AnalysisInputError, match="two of the levels"):
        compact_letters(["gui", "ar"], [("gui", "haptic")])
