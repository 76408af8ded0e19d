"""The paper's figures for any study: bars per condition with SE and significance markers.

Fig. 4 of Mullen et al. (2021) shows the objective measures (interaction time, teaching
efficiency, distractor score), Fig. 5 the five subjective scales; :func:`objective_figure` and
:func:`subjective_figure` draw them from tidy tables, and :func:`save_figure` writes PNG and PDF.
Only the non-interactive Agg canvas is used, so this runs on a headless machine.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from labkit.errors import AnalysisInputError
from labkit.record.measures import MEASURES
from labkit.record.tables import check_columns

__all__ = [
    "CONDITION_COLOURS",
    "condition_summary",
    "objective_figure",
    "save_figure",
    "significance_label",
    "subjective_figure",
]

#: One colour per labkit condition id (others get the default cycle).
CONDITION_COLOURS = {
    "gui": "#8c8c8c",
    "haptic": "#4c72b0",
    "ar": "#dd8452",
    "ar_haptic": "#55a868",
}
_FALLBACK = ("#c44e52", "#8172b3", "#937860", "#da8bc3", "#ccb974", "#64b5cd")

#: Axis labels of the measures (from the one registry, :data:`labkit.record.measures.MEASURES`).
LABELS = {name: m.label for name, m in MEASURES.items()}


def significance_label(p: float) -> str:
    """Stars for a p-value: ``***`` < .001, ``**`` < .01, ``*`` < .05, else ``''``.

    >>> [significance_label(p) for p in (0.0004, 0.004, 0.04, 0.4)]
    ['***', '**', '*', '']
    """
    if not np.isfinite(p):
        return ""
    return "***" if p < 0.001 else "**" if p < 0.01 else "*" if p < 0.05 else ""


def condition_summary(
    data: pd.DataFrame, *, value: str, within: str = "condition",
    order: Sequence[str] | None = None,
) -> pd.DataFrame:
    """Mean, standard error and n of ``value`` per level of ``within``, in ``order``.

    ``data`` has one row per subject × level (aggregate first); the SE is
    :math:`s/\\sqrt{n}` over those rows.

    >>> import pandas as pd
    >>> d = pd.DataFrame({"condition": ["a", "a", "b", "b"], "v": [1.0, 3.0, 2.0, 2.0]})
    >>> condition_summary(d, value="v", order=["b", "a"])
               mean   se  n
    condition
    b           2.0  0.0  2
    a           2.0  1.0  2
    """
    check_columns(data, [within, value])
    grouped = data.groupby(within, observed=True)[value]
    summary = pd.DataFrame({"mean": grouped.mean(), "se": grouped.sem(), "n": grouped.count()})
    if order is not None:
        summary = summary.reindex([level for level in order if level in summary.index])
    return summary


def _colours(levels: Sequence[str]) -> list[str]:
    spare = iter(_FALLBACK * (1 + len(levels) // len(_FALLBACK)))
    return [CONDITION_COLOURS.get(level) or next(spare) for level in levels]


def _bar_panel(ax, summary: pd.DataFrame, pairs: pd.DataFrame | None, significance: float,
               ylabel: str, names: Mapping[str, str]) -> None:
    levels = list(summary.index)
    x = np.arange(len(levels))
    ax.bar(x, summary["mean"], yerr=summary["se"], color=_colours(levels), capsize=4,
           edgecolor="black", linewidth=0.6)
    ax.set_xticks(x, [names.get(level, level) for level in levels], rotation=20, ha="right")
    ax.set_ylabel(ylabel)
    ax.spines[["top", "right"]].set_visible(False)
    if pairs is None or pairs.empty:
        return
    top = float(np.nanmax(summary["mean"] + summary["se"].fillna(0)))
    step = 0.08 * (top if top > 0 else 1.0)
    height = top + step * 0.5
    significant = pairs[pairs["p_corr"] < significance]
    for pair in significant.itertuples(index=False):
        if pair.A not in levels or pair.B not in levels:
            continue
        xa, xb = levels.index(pair.A), levels.index(pair.B)
        ax.plot([xa, xa, xb, xb], [height, height + step * 0.3, height + step * 0.3, height],
                color="black", linewidth=0.8, gid="significance")
        ax.text((xa + xb) / 2, height + step * 0.3, significance_label(pair.p_corr) or "*",
                ha="center", va="bottom", fontsize=9)
        height += step
    ax.set_ylim(top=max(ax.get_ylim()[1], height + step * 0.5))


def objective_figure(
    data: pd.DataFrame,
    *,
    measures: Sequence[str],
    order: Sequence[str],
    posthoc: Mapping[str, pd.DataFrame] | None = None,
    significance: float = 0.05,
    condition_names: Mapping[str, str] | None = None,
    title: str | None = None,
    labels: Mapping[str, str] | None = None,
) -> Figure:
    """Fig. 4: one panel per measure, one bar per condition (mean ± SE over participants).

    Parameters
    ----------
    data : :py:class:`pandas.DataFrame`
        Long table with ``participant, condition, measure, value`` and one row per participant
        × condition × measure (aggregate the trials first, as the analysis plan says).
    measures : sequence of str
        Measures to draw, one panel each, in this order.
    order : sequence of str
        Condition order (the protocol's).
    posthoc : mapping of measure to DataFrame, optional
        :func:`analysis.anova.posthoc` tables; pairs with ``p_corr < significance`` get a
        bracket with stars (``*`` < .05, ``**`` < .01, ``***`` < .001).
    significance : float
        Threshold for drawing a bracket.
    condition_names : mapping, optional
        Display names of the conditions.
    title : str, optional
    labels : mapping, optional
        Y-axis labels by measure, overriding the built-in ones (e.g. another unit).

    Returns
    -------
    figure : :py:class:`matplotlib.figure.Figure`
        Drawn on an Agg canvas; write it with :func:`save_figure`.

    Examples
    --------
    >>> import pandas as pd
    >>> d = pd.DataFrame({"participant": [1, 1, 2, 2], "condition": ["gui", "ar"] * 2,
    ...                   "measure": "interaction_time_s", "value": [10.0, 8.0, 12.0, 7.0]})
    >>> fig = objective_figure(d, measures=["interaction_time_s"], order=["gui", "ar"])
    >>> [ax.get_ylabel() for ax in fig.axes]
    ['Interaction time (s)']
    """
    check_columns(data, ["participant", "condition", "measure", "value"])
    if not measures:
        raise AnalysisInputError("objective_figure needs at least one measure")
    names = dict(condition_names or {})
    figure = Figure(figsize=(3.2 * len(measures), 3.4), layout="constrained")
    FigureCanvasAgg(figure)
    axes = figure.subplots(1, len(measures), squeeze=False)[0]
    for ax, measure in zip(axes, measures, strict=True):
        rows = data[data["measure"] == measure]
        if rows.empty:
            raise AnalysisInputError(f"no values of measure {measure!r} to draw")
        summary = condition_summary(rows, value="value", order=order)
        pairs = (posthoc or {}).get(measure)
        label = (labels or {}).get(measure) or LABELS.get(measure, measure)
        _bar_panel(ax, summary, pairs, significance, label, names)
    if title:
        figure.suptitle(title)
    return figure


def subjective_figure(
    scores: pd.DataFrame,
    *,
    scales: Sequence[str],
    order: Sequence[str],
    posthoc: Mapping[str, pd.DataFrame] | None = None,
    significance: float = 0.05,
    scale_max: int = 7,
    reference: pd.DataFrame | None = None,
    condition_names: Mapping[str, str] | None = None,
    title: str | None = None,
) -> Figure:
    """Fig. 5: grouped bars of the questionnaire scales, one group per scale.

    Parameters
    ----------
    scores : :py:class:`pandas.DataFrame`
        ``participant, condition, scale, score``: each participant's scale score (mean of the
        scale's scored items) per condition. May be empty when only ``reference`` is drawn.
    scales : sequence of str
        Scales in display order.
    order : sequence of str
        Condition order.
    posthoc : mapping of scale to DataFrame, optional
        Post-hoc tables per scale; significant pairs are listed under the group.
    scale_max : int
        Top of the answer scale (the y axis).
    reference : :py:class:`pandas.DataFrame`, optional
        Published values for comparison: ``scale, condition, mean, sd``. Drawn as hollow black
        diamonds (± SD) over the recomputed bars, or, when ``scores`` is empty, as hatched
        bars (± SD); labelled "published" in the legend either way.
    condition_names : mapping, optional
    title : str, optional

    Returns
    -------
    figure : :py:class:`matplotlib.figure.Figure`

    Examples
    --------
    >>> import pandas as pd
    >>> s = pd.DataFrame({"participant": [1, 1, 2, 2], "condition": ["gui", "ar"] * 2,
    ...                   "scale": "intent", "score": [4.0, 6.0, 5.0, 6.5]})
    >>> fig = subjective_figure(s, scales=["intent"], order=["gui", "ar"])
    >>> bool(fig.axes[0].get_ylim()[1] >= 7)
    True
    """
    check_columns(scores, ["participant", "condition", "scale", "score"])
    names = dict(condition_names or {})
    figure = Figure(figsize=(max(5.0, 1.6 * len(scales) + 1.5), 3.6), layout="constrained")
    FigureCanvasAgg(figure)
    ax = figure.subplots()
    width = 0.8 / max(1, len(order))
    colours = _colours(list(order))
    for j, condition in enumerate(order):
        offsets = np.arange(len(scales)) + (j - (len(order) - 1) / 2) * width
        if not scores.empty:
            rows = scores[scores["condition"] == condition]
            summary = condition_summary(rows, value="score", within="scale", order=scales)
            summary = summary.reindex(scales)
            ax.bar(offsets, summary["mean"], width * 0.95, yerr=summary["se"], capsize=2,
                   color=colours[j], edgecolor="black", linewidth=0.5,
                   label=names.get(condition, condition))
        if reference is not None:
            ref = reference[reference["condition"] == condition].set_index("scale")
            ref = ref.reindex(scales)
            if scores.empty:
                # nothing recomputed: the published values are the bars, hatched to say so
                ax.bar(offsets, ref["mean"], width * 0.95, yerr=ref["sd"], capsize=2,
                       color=colours[j], alpha=0.55, hatch="//", edgecolor="black",
                       linewidth=0.5, label=f"{names.get(condition, condition)} (published "
                       f"mean ± SD)")
            else:
                ax.errorbar(offsets, ref["mean"], yerr=ref["sd"], fmt="D", mfc="none",
                            mec="black", ecolor="black", elinewidth=0.6, markersize=4,
                            label="published mean ± SD" if j == 0 else None)
    for i, scale in enumerate(scales):
        pairs = (posthoc or {}).get(scale)
        if pairs is None:
            continue
        significant = pairs[pairs["p_corr"] < significance]
        text = "\n".join(f"{names.get(p.A, p.A)}–{names.get(p.B, p.B)}"
                         f"{significance_label(p.p_corr)}" for p in significant.itertuples())
        if text:
            ax.text(i, scale_max + 0.15, text, ha="center", va="bottom", fontsize=6)
    ax.set_xticks(np.arange(len(scales)), scales)
    ax.set_ylim(0, scale_max + 1.2)
    ax.set_ylabel(f"Rating (1–{scale_max})")
    ax.spines[["top", "right"]].set_visible(False)
    ax.legend(fontsize=7, ncols=min(4, len(order) + 1), loc="upper center",
              bbox_to_anchor=(0.5, -0.08), frameon=False)
    if title:
        figure.suptitle(title)
    return figure


def save_figure(figure: Figure, stem: str | Path, *, dpi: int = 150) -> list[Path]:
    """Write ``stem.png`` and ``stem.pdf``; returns both paths."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    paths = [stem.with_suffix(".png"), stem.with_suffix(".pdf")]
    for path in paths:
        figure.savefig(path, dpi=dpi)
    return paths
