"""Fig. 4 and Fig. 5 from synthetic studies: files written, bars and markers where they belong."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from analysis.anova import posthoc
from analysis.figures import objective_figure, save_figure, subjective_figure

ORDER = ["gui", "haptic", "ar", "ar_haptic"]


def _study(seed: int = 3) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    effect = {"gui": 0.0, "haptic": 0.0, "ar": 0.0, "ar_haptic": -5.0}
    rows = []
    for participant in range(10):
        base = rng.normal(20, 2)
        for condition in ORDER:
            for measure in ("interaction_time_s", "teaching_efficiency"):
                value = base + effect[condition] + rng.normal(0, 0.5)
                rows.append((participant, condition, measure, value))
    return pd.DataFrame(rows, columns=["participant", "condition", "measure", "value"])


def test_objective_figure_marks_exactly_the_significant_pairs(tmp_path, artifacts_dir) -> None:
    data = _study()
    tables = {m: posthoc(g, dv="value", within="condition", subject="participant", order=ORDER)
              for m, g in data.groupby("measure")}
    figure = objective_figure(data, measures=["interaction_time_s", "teaching_efficiency"],
                              order=ORDER, posthoc=tables, significance=0.01)
    for ax, measure in zip(figure.axes, ["interaction_time_s", "teaching_efficiency"],
                           strict=True):
        heights = [bar.get_height() for bar in ax.patches]
        means = data[data.measure == measure].groupby("condition")["value"].mean()
        assert heights == pytest.approx(means.reindex(ORDER).tolist())
        brackets = [line for line in ax.lines if line.get_gid() == "significance"]
        assert len(brackets) == int((tables[measure].p_corr < 0.01).sum()) == 3
    paths = save_figure(figure, tmp_path / "fig4")
    assert [p.suffix for p in paths] == [".png", ".pdf"]
    assert paths[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert paths[1].read_bytes()[:5] == b"%PDF-"
    save_figure(figure, artifacts_dir / "analysis" / "synthetic_fig4")


def test_subjective_figure_with_published_reference(tmp_path) -> None:
    scores = pd.DataFrame({
        "participant": np.repeat(np.arange(5), 4), "condition": ORDER * 5, "scale": "prefer",
        "score": np.tile([4.0, 5.0, 4.5, 6.5], 5),
    })
    reference = pd.DataFrame({"scale": "prefer", "condition": ORDER,
                              "mean": [4.9, 5.6, 4.7, 6.7], "sd": [1.6, 1.35, 1.49, 0.48]})
    figure = subjective_figure(scores, scales=["prefer"], order=ORDER, reference=reference)
    labels = figure.axes[0].get_legend_handles_labels()[1]
    assert "published mean ± SD" in labels
    assert save_figure(figure, tmp_path / "fig5")[0].stat().st_size > 1000
