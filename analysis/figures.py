"""The paper's figures for any study: bars per condition with SE and significance markers.

Fig. 4 of Mullen et al. (2021) shows the objective measures (interaction time, teaching
efficiency, distractor score), Fig. 5 the five subjective scales; :func:`objective_figure` and
:func:`subjective_figure` draw them from tidy tables, and :func:`save_figure` writes PNG and PDF.
Only the non-interactive Agg canvas is used, so this runs on a headless machine.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import cast

import numpy as np
import pandas as pd
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.transforms import (
    Affine2D,
    Affine2DBase,
    ScaledTranslation,
    Transform,
    blended_transform_factory,
)

from labkit.errors import AnalysisInputError
from labkit.record.measures import MEASURES
from labkit.record.tables import check_columns

__all__ = [
    "CONDITION_COLOURS",
    "bracket_levels",
    "condition_summary",
    "objective_figure",
    "save_figure",
    "significance_label",
    "star_key",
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
    data: pd.DataFrame,
    *,
    value: str,
    within: str = "condition",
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


def star_key(significance: float = 0.05) -> str:
    """What the stars over a bracket mean, for a legend (only the levels below ``significance``).

    >>> star_key(0.05)
    '* p < .05, ** p < .01, *** p < .001'
    >>> star_key(0.01)
    '** p < .01, *** p < .001'
    """
    levels = [(0.05, "*"), (0.01, "**"), (0.001, "***")]
    return ", ".join(
        f"{stars} p < {str(cut).lstrip('0')}" for cut, stars in levels if cut <= significance
    )


def bracket_levels(spans: Sequence[tuple[float, float]], *, gap: float = 0.15) -> list[int]:
    """Stack brackets: each span gets the lowest level free of every overlapping span.

    Spans are ``(x_start, x_end)`` in data units; two spans share a level only when they are at
    least ``gap`` apart, so neither their lines nor their stars touch. Shorter spans are placed
    first (they sit nearest the bars).

    >>> bracket_levels([(0, 1), (1, 2), (0, 2), (2, 3)])
    [0, 1, 2, 0]
    """
    order = sorted(range(len(spans)), key=lambda i: (abs(spans[i][1] - spans[i][0]), spans[i]))
    placed: list[tuple[float, float, int]] = []
    levels = [0] * len(spans)
    for i in order:
        lo, hi = sorted(spans[i])
        level = 0
        while any(level == lv and lo < b + gap and a < hi + gap for a, b, lv in placed):
            level += 1
        placed.append((lo, hi, level))
        levels[i] = level
    return levels


#: Height of one bracket level and of a bracket's legs, points.
_LEVEL_PT, _LEG_PT, _BASE_PT = 15.0, 3.0, 4.0


def _above_axes(ax: Axes) -> Transform:
    """x in data units, y in points above the top of ``ax`` (so brackets never meet the bars)."""
    figure = ax.get_figure(root=True)
    if figure is None:
        raise AnalysisInputError("brackets need axes that belong to a figure")
    y = (
        Affine2D().scale(1, 1 / 72)
        + figure.dpi_scale_trans
        + ScaledTranslation(0, 1, cast(Affine2DBase, ax.transAxes))
    )  # a BboxTransformTo
    return blended_transform_factory(ax.transData, y)


def _brackets(
    ax: Axes, positions: Mapping[str, float], pairs: pd.DataFrame | None, significance: float
) -> None:
    """Draw a bracket with stars over each pair with ``p_corr < significance``."""
    if pairs is None or pairs.empty:
        return
    chosen = [
        p
        for p in pairs.itertuples(index=False)
        if p.p_corr < significance and p.A in positions and p.B in positions
    ]
    spans = [(positions[p.A], positions[p.B]) for p in chosen]
    transform = _above_axes(ax)
    for pair, (xa, xb), level in zip(chosen, spans, bracket_levels(spans), strict=True):
        top = _BASE_PT + level * _LEVEL_PT + _LEG_PT
        ax.plot(
            [xa, xa, xb, xb],
            [top - _LEG_PT, top, top, top - _LEG_PT],
            color="black",
            linewidth=0.8,
            gid="significance",
            transform=transform,
            clip_on=False,
        )
        ax.text(
            (xa + xb) / 2,
            top - 1.5,
            significance_label(pair.p_corr),
            ha="center",
            va="bottom",
            fontsize=8,
            gid="significance",
            transform=transform,
            clip_on=False,
        )


def _value_axis(ax: Axes, unit: str | None, *, scale: tuple[int, int] | None = None) -> None:
    """Limits that fit the quantity: a probability ends at 1, a rating scale is its points."""
    if scale is not None:
        low, high = scale
        ax.set_ylim(low, high)
        ax.set_yticks(range(low, high + 1))
    elif unit == "probability":
        ax.set_ylim(0, 1)
    else:
        ax.set_ylim(bottom=0)


def _legend(figure: Figure, handles: list, *, ncols: int) -> None:
    figure.legend(
        handles=handles, loc="outside lower center", ncols=ncols, fontsize=7, frameon=False
    )


def _key_handles(error_label: str, significance: float, posthoc_label: str | None) -> list:
    from matplotlib.lines import Line2D

    handles = [
        Line2D([], [], color="black", marker="|", markersize=9, linestyle="none", label=error_label)
    ]
    if posthoc_label:
        handles.append(
            Line2D(
                [], [], color="none", label=f"brackets: {posthoc_label}; {star_key(significance)}"
            )
        )
    return handles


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
    units: Mapping[str, str] | None = None,
    posthoc_label: str = "post-hoc test, corrected p",
) -> Figure:
    """Fig. 4: one panel per measure, one bar per condition (mean ± 1 SE over participants).

    Parameters
    ----------
    data : :py:class:`pandas.DataFrame`
        Long table with ``participant, condition, measure, value`` and one row per participant
        × condition × measure (aggregate the trials first, as the analysis plan says).
    measures : sequence of str
        Measures to draw, one panel each, in this order.
    order : sequence of str
        Condition order (the protocol's); bars follow it.
    posthoc : mapping of measure to DataFrame, optional
        :func:`analysis.anova.posthoc` tables; pairs with ``p_corr < significance`` get a
        bracket with stars (``*`` < .05, ``**`` < .01, ``***`` < .001) above the panel, stacked
        so that no two brackets overlap.
    significance : float
        Threshold for drawing a bracket.
    condition_names : mapping, optional
        Display names of the conditions.
    title : str, optional
    labels : mapping, optional
        Y-axis labels by measure, overriding the built-in ones (e.g. another unit).
    units : mapping, optional
        Unit by measure; ``"probability"`` makes the axis end at 1.
    posthoc_label : str
        How the brackets were tested, for the legend (e.g. "paired t, Holm-corrected p").

    Returns
    -------
    figure : :py:class:`matplotlib.figure.Figure`
        Drawn on an Agg canvas; write it with :func:`save_figure`. Its legend says what the
        error bars are and what the stars mean.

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
    figure = Figure(figsize=(max(6.0, 3.0 * len(measures)), 3.9), layout="constrained")
    FigureCanvasAgg(figure)
    axes = figure.subplots(1, len(measures), squeeze=False)[0]
    n_max = 0
    for ax, measure in zip(axes, measures, strict=True):
        rows = data[data["measure"] == measure]
        if rows.empty:
            raise AnalysisInputError(f"no values of measure {measure!r} to draw")
        summary = condition_summary(rows, value="value", order=order)
        n_max = max(n_max, int(summary["n"].max()))
        levels = list(summary.index)
        x = np.arange(len(levels))
        ax.bar(
            x,
            summary["mean"],
            yerr=summary["se"],
            color=_colours(levels),
            capsize=4,
            edgecolor="black",
            linewidth=0.6,
        )
        ax.set_xticks(
            x,
            [names.get(level, level) for level in levels],
            rotation=30,
            ha="right",
            rotation_mode="anchor",
        )
        ax.set_ylabel((labels or {}).get(measure) or LABELS.get(measure, measure))
        ax.spines[["top", "right"]].set_visible(False)
        _value_axis(ax, (units or {}).get(measure))
        _brackets(
            ax,
            {level: float(i) for i, level in enumerate(levels)},
            (posthoc or {}).get(measure),
            significance,
        )
    handles = _key_handles(
        f"error bars: ±1 SE of the participant means (n = {n_max})",
        significance,
        posthoc_label if posthoc else None,
    )
    _legend(figure, handles, ncols=len(handles))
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
    posthoc_label: str = "post-hoc test, corrected p",
) -> Figure:
    """Fig. 5: grouped bars of the questionnaire scales on the answer scale (1 to ``scale_max``).

    Parameters
    ----------
    scores : :py:class:`pandas.DataFrame`
        ``participant, condition, scale, score``: each participant's scale score (mean of the
        scale's scored items) per condition. May be empty when only ``reference`` is drawn.
    scales : sequence of str
        Scales in display order.
    order : sequence of str
        Condition order (the protocol's).
    posthoc : mapping of scale to DataFrame, optional
        Post-hoc tables per scale; significant pairs get non-overlapping brackets above the
        group, as in :func:`objective_figure`.
    scale_max : int
        Top answer of the scale: the bars rise from 1 and the axis runs 1 .. ``scale_max``.
    reference : :py:class:`pandas.DataFrame`, optional
        Published values for comparison: ``scale, condition, mean, sd``. Drawn as hollow black
        diamonds (± SD) over the recomputed bars, or, when ``scores`` is empty, as hatched
        bars (± SD); labelled "published mean ± SD" in the legend either way.
    condition_names : mapping, optional
    title : str, optional
    posthoc_label : str
        How the brackets were tested, for the legend.

    Returns
    -------
    figure : :py:class:`matplotlib.figure.Figure`

    Examples
    --------
    >>> import pandas as pd
    >>> s = pd.DataFrame({"participant": [1, 1, 2, 2], "condition": ["gui", "ar"] * 2,
    ...                   "scale": "intent", "score": [4.0, 6.0, 5.0, 6.5]})
    >>> fig = subjective_figure(s, scales=["intent"], order=["gui", "ar"])
    >>> tuple(float(y) for y in fig.axes[0].get_ylim())
    (1.0, 7.0)
    """
    from matplotlib.patches import Patch

    check_columns(scores, ["participant", "condition", "scale", "score"])
    names = dict(condition_names or {})
    figure = Figure(figsize=(max(6.0, 1.7 * len(scales) + 1.5), 4.2), layout="constrained")
    FigureCanvasAgg(figure)
    ax = figure.subplots()
    width = 0.8 / max(1, len(order))
    colours = _colours(list(order))
    published_only = scores.empty and reference is not None
    handles: list = []
    positions: dict[str, dict[str, float]] = {scale: {} for scale in scales}
    n_max = 0
    for j, condition in enumerate(order):
        offsets = np.arange(len(scales)) + (j - (len(order) - 1) / 2) * width
        for scale, offset in zip(scales, offsets, strict=True):
            positions[scale][condition] = float(offset)
        label = names.get(condition, condition)
        if not scores.empty:
            rows = scores[scores["condition"] == condition]
            summary = condition_summary(rows, value="score", within="scale", order=scales)
            summary = summary.reindex(scales)
            n_max = max(n_max, int(summary["n"].max()) if summary["n"].notna().any() else 0)
            ax.bar(
                offsets,
                summary["mean"] - 1,
                width * 0.95,
                bottom=1,
                yerr=summary["se"],
                capsize=2,
                color=colours[j],
                edgecolor="black",
                linewidth=0.5,
            )
            handles.append(Patch(facecolor=colours[j], edgecolor="black", label=label))
        if reference is not None:
            ref = reference[reference["condition"] == condition].set_index("scale")
            ref = ref.reindex(scales)
            if published_only:
                # nothing recomputed: the published values are the bars, hatched to say so
                ax.bar(
                    offsets,
                    ref["mean"] - 1,
                    width * 0.95,
                    bottom=1,
                    yerr=ref["sd"],
                    capsize=2,
                    color=colours[j],
                    alpha=0.55,
                    hatch="//",
                    edgecolor="black",
                    linewidth=0.5,
                )
                handles.append(
                    Patch(
                        facecolor=colours[j],
                        alpha=0.55,
                        hatch="//",
                        edgecolor="black",
                        label=f"{label} (published)",
                    )
                )
            else:
                ax.errorbar(
                    offsets,
                    ref["mean"],
                    yerr=ref["sd"],
                    fmt="D",
                    mfc="none",
                    mec="black",
                    ecolor="black",
                    elinewidth=0.6,
                    markersize=4,
                )
    ax.set_xticks(np.arange(len(scales)), scales)
    _value_axis(ax, None, scale=(1, scale_max))
    ax.set_ylabel(f"Rating (1–{scale_max}, Likert points)")
    ax.spines[["top", "right"]].set_visible(False)
    for scale in scales:
        _brackets(ax, positions[scale], (posthoc or {}).get(scale), significance)
    from matplotlib.lines import Line2D

    if published_only:
        key = [
            Line2D(
                [],
                [],
                color="black",
                marker="|",
                markersize=9,
                linestyle="none",
                label="error bars: ±1 SD as published (not recomputed)",
            )
        ]
    else:
        key = _key_handles(
            f"error bars: ±1 SE of the participant scores (n = {n_max})",
            significance,
            posthoc_label if posthoc else None,
        )
        if reference is not None:
            key.append(
                Line2D(
                    [],
                    [],
                    color="black",
                    marker="D",
                    mfc="none",
                    markersize=4,
                    linestyle="none",
                    label="published mean ± SD",
                )
            )
    _legend(figure, handles + key, ncols=min(4, len(handles) + len(key)))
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
