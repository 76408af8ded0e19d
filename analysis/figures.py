"""The paper's figures for any study: bars per condition with SE and which conditions differ.

Fig. 4 of Mullen et al. (2021) shows the objective measures (interaction time, teaching
efficiency, distractor score), Fig. 5 the five subjective scales; :func:`objective_figure` and
:func:`subjective_figure` draw them from tidy tables, and :func:`save_figure` writes a 300 dpi PNG
beside the vector PDF. The post-hoc results are a compact letter display over the bars
(:func:`analysis.letters.compact_letters`: conditions sharing a letter do not differ), one line
high however many pairs differ; the value axis always reaches the top of every whisker; the
legend is one row. Only the non-interactive Agg canvas is used, so this runs on a headless
machine.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
import pandas as pd
from matplotlib.artist import Artist
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from analysis.letters import compact_letters
from labkit.errors import AnalysisInputError
from labkit.record.measures import MEASURES
from labkit.record.tables import check_columns

__all__ = [
    "CONDITION_COLOURS",
    "condition_summary",
    "interaction_figure",
    "objective_figure",
    "save_figure",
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

#: Panels per row of a figure of several measures (more wrap to the next row).
PANELS_PER_ROW = 4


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


def _different(
    pairs: pd.DataFrame | None, significance: float, levels: Sequence[str]
) -> list[tuple[str, str]]:
    """The pairs of a post-hoc table among ``levels`` whose corrected p is below
    ``significance``."""
    if pairs is None or pairs.empty:
        return []
    return [
        (str(p.A), str(p.B))
        for p in pairs.itertuples(index=False)
        if p.p_corr < significance and p.A in levels and p.B in levels
    ]


def _letters(ax: Axes, xs: Sequence[float], tops: Sequence[float], labels: Sequence[str]) -> None:
    """Each bar's letters just above the top of its whisker."""
    for x, top, label in zip(xs, tops, labels, strict=True):
        if np.isfinite(top):
            ax.annotate(
                label,
                (x, top),
                xytext=(0, 2),
                textcoords="offset points",
                ha="center",
                va="bottom",
                fontsize=7,
                gid="letters",
            )


#: Room above the highest whisker for a line of letters, as a fraction of the axis range.
_LETTER_ROOM = 0.12
#: Room above a whisker that passes the quantity's end, so its cap is not cut.
_CAP_ROOM = 0.02


def _value_axis(
    ax: Axes,
    unit: str | None,
    tops: Sequence[float],
    *,
    scale: tuple[int, int] | None = None,
    letters: bool = False,
) -> None:
    """Limits that fit the quantity and show every whisker whole.

    A rating scale's ticks are its answers and a probability's run to 1; the axis itself goes
    on to the highest whisker (``tops``, a mean plus its SE or SD, can pass the scale's top
    answer) and, with ``letters``, a line above it. Where it passes the quantity's end, the
    spine stops at that end, so the reader still sees where the scale ends.
    """
    finite = [float(t) for t in tops if np.isfinite(t)]
    whisker = max(finite) if finite else 0.0
    if scale is not None:
        low, end = float(scale[0]), float(scale[1])
        ax.set_yticks(range(scale[0], scale[1] + 1))
    elif unit == "probability":
        low, end = 0.0, 1.0
    else:
        low = 0.0
        end = max(whisker * 1.05, np.finfo(float).tiny)
    top = max(end, whisker)
    if letters:  # a line of letters above the highest whisker, inside the axes
        top = max(end, whisker + _LETTER_ROOM * (top - low))
    elif whisker > end:  # the whisker's cap whole, not cut by the axes' edge
        top = whisker + _CAP_ROOM * (whisker - low)
    ax.set_ylim(low, top)
    if top > end and (scale is not None or unit == "probability"):
        ax.spines["left"].set_bounds(low, end)
        if scale is None:
            ax.set_yticks([t for t in ax.get_yticks() if low <= t <= end])


def _panels(n: int, width_in: float, height_in: float = 3.9) -> tuple[Figure, list[Axes]]:
    """A figure of ``n`` panels, at most :data:`PANELS_PER_ROW` to a row (a study with many
    measures, e.g. NASA-TLX's seven scores, wraps instead of making one very wide row); panels
    ``width_in`` × ``height_in`` inches. Unused cells of the last row are removed."""
    cols = min(n, PANELS_PER_ROW)
    rows = -(-n // cols)
    figure = Figure(figsize=(max(6.0, width_in * cols), height_in * rows), layout="constrained")
    FigureCanvasAgg(figure)
    grid = figure.subplots(rows, cols, squeeze=False).ravel().tolist()
    for ax in grid[n:]:
        ax.remove()
    return figure, grid[:n]


def _legend(figure: Figure, handles: Sequence[Artist]) -> None:
    """One row under the axes; the figure widens when the row is wider than it."""
    legend = figure.legend(
        handles=list(handles),
        loc="outside lower center",
        ncols=len(handles),
        fontsize=7,
        frameon=False,
    )
    figure.canvas.draw()
    needed = legend.get_window_extent().width / figure.dpi + 0.3
    width, height = figure.get_size_inches()
    if needed > width:
        figure.set_size_inches(needed, height)


def _key_handles(error_label: str, significance: float, posthoc_label: str | None) -> list:
    from matplotlib.lines import Line2D

    handles = [
        Line2D([], [], color="black", marker="|", markersize=9, linestyle="none", label=error_label)
    ]
    if posthoc_label:
        alpha = str(significance).lstrip("0")
        handles.append(
            Line2D(
                [],
                [],
                color="none",
                label=f"shared letter: no difference ({posthoc_label} ≥ {alpha})",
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
        :func:`analysis.anova.posthoc` tables; a measure with one gets a compact letter
        display over its bars (:func:`analysis.letters.compact_letters`): two conditions that
        share a letter do not differ (``p_corr >= significance``), two that share none do.
    significance : float
        The corrected p below which a pair differs.
    condition_names : mapping, optional
        Display names of the conditions.
    title : str, optional
    labels : mapping, optional
        Y-axis labels by measure, overriding the built-in ones (e.g. another unit).
    units : mapping, optional
        Unit by measure; ``"probability"`` makes the axis end at 1.
    posthoc_label : str
        How the pairs were tested, for the legend (e.g. "paired t, Holm-corrected p").

    Returns
    -------
    figure : :py:class:`matplotlib.figure.Figure`
        Drawn on an Agg canvas; write it with :func:`save_figure`. Its one-row legend says
        what the error bars are and what the letters mean.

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
    figure, axes = _panels(len(measures), 3.0)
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
        tops = (summary["mean"] + summary["se"].fillna(0)).tolist()
        pairs = (posthoc or {}).get(measure)
        _value_axis(ax, (units or {}).get(measure), tops, letters=pairs is not None)
        if pairs is not None:
            letters = compact_letters(levels, _different(pairs, significance, levels))
            _letters(ax, x.tolist(), tops, [letters[level] for level in levels])
    handles = _key_handles(
        f"error bars: ±1 SE of the participant means (n = {n_max})",
        significance,
        posthoc_label if posthoc else None,
    )
    if title:
        figure.suptitle(title)
    _legend(figure, handles)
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
        Post-hoc tables per scale; a scale with one gets a compact letter display over its
        bars, as in :func:`objective_figure`.
    scale_max : int
        Top answer of the scale: the bars rise from 1 and the ticks run 1 .. ``scale_max``
        (the axis goes higher only to show a whisker whole, and the letters above it).
    reference : :py:class:`pandas.DataFrame`, optional
        Published values for comparison: ``scale, condition, mean, sd``. Drawn as hollow black
        diamonds (± SD) over the recomputed bars, or, when ``scores`` is empty, as hatched
        bars (± SD); labelled "published mean ± SD" in the legend either way.
    condition_names : mapping, optional
    title : str, optional
    posthoc_label : str
        How the pairs were tested, for the legend.

    Returns
    -------
    figure : :py:class:`matplotlib.figure.Figure`
        With a one-row legend: the conditions, what the error bars are, what the letters
        mean and, with ``reference``, the published values.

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
    # the highest whisker at each bar (its SE, or a published SD drawn there)
    tops: dict[str, dict[str, float]] = {scale: {} for scale in scales}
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
            for scale, top in (summary["mean"] + summary["se"].fillna(0)).items():
                tops[scale][condition] = float(top)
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
            for scale, top in (ref["mean"] + ref["sd"].fillna(0)).items():
                tops[scale][condition] = np.fmax(tops[scale].get(condition, np.nan), float(top))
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
    lettered = [scale for scale in scales if (posthoc or {}).get(scale) is not None]
    _value_axis(
        ax,
        None,
        [top for per in tops.values() for top in per.values()],
        scale=(1, scale_max),
        letters=bool(lettered),
    )
    ax.set_ylabel(f"Rating (1–{scale_max}, Likert points)")
    ax.spines[["top", "right"]].set_visible(False)
    for scale in lettered:
        levels = [c for c in order if np.isfinite(tops[scale].get(c, np.nan))]
        letters = compact_letters(levels, _different((posthoc or {})[scale], significance, levels))
        _letters(
            ax,
            [positions[scale][c] for c in levels],
            [tops[scale][c] for c in levels],
            [letters[c] for c in levels],
        )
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
    if title:
        figure.suptitle(title)
    _legend(figure, handles + key)
    return figure


def interaction_figure(
    data: pd.DataFrame,
    *,
    measures: Sequence[str],
    x: str,
    trace: str,
    orders: Mapping[str, Sequence[str]] | None = None,
    factor_names: Mapping[str, str] | None = None,
    level_names: Mapping[str, Mapping[str, str]] | None = None,
    title: str | None = None,
    labels: Mapping[str, str] | None = None,
    units: Mapping[str, str] | None = None,
) -> Figure:
    """Interaction plot: one panel per measure, the levels of ``x`` along the axis and one
    line per level of ``trace`` (mean ± 1 SE over participants at each point).

    Parameters
    ----------
    data : :py:class:`pandas.DataFrame`
        ``participant, measure, value`` and the columns ``x`` and ``trace``, one row per
        participant × cell × measure (aggregated, as for :func:`objective_figure`).
    measures : sequence of str
        One panel each, in this order.
    x : str
        The factor along the horizontal axis (the design's first within factor).
    trace : str
        The factor drawn as lines (the second within factor, or the between factor).
    orders : mapping, optional
        Level order per factor (the protocol's; default: first seen).
    factor_names, level_names : mapping, optional
        Display names of the factors, and of each factor's levels.
    title, labels, units :
        As in :func:`objective_figure`.

    Returns
    -------
    figure : :py:class:`matplotlib.figure.Figure`

    Notes
    -----
    Each point is the mean of the participants' values in that cell, its error bar
    :math:`s/\\sqrt{n}` over them, as the bars of :func:`objective_figure` (the
    between-participant SE, not a within-subject SE). Lines that are not parallel show an
    interaction; the points of one ``x`` level are spread a little so that their error bars
    do not hide each other.

    Examples
    --------
    >>> import pandas as pd
    >>> d = pd.DataFrame({"participant": [1] * 4 + [2] * 4, "measure": "interaction_time_s",
    ...                   "feedback": ["gui", "gui", "ar", "ar"] * 2,
    ...                   "assistance": ["low", "high"] * 4, "value": [9., 8, 7, 4, 10, 9, 8, 5]})
    >>> fig = interaction_figure(d, measures=["interaction_time_s"], x="feedback",
    ...                          trace="assistance")
    >>> [len(ax.get_lines()) >= 2 for ax in fig.axes]
    [True]
    """
    from matplotlib.lines import Line2D

    check_columns(data, ["participant", "measure", "value", x, trace])
    if not measures:
        raise AnalysisInputError("interaction_figure needs at least one measure")
    orders = dict(orders or {})
    names = dict(factor_names or {})
    levels_named = {f: dict(m) for f, m in (level_names or {}).items()}
    x_levels = [str(v) for v in orders.get(x) or pd.unique(data[x].dropna())]
    traces = [str(v) for v in orders.get(trace) or pd.unique(data[trace].dropna())]
    figure, axes = _panels(len(measures), 3.2)
    colours = _colours(traces)
    width = 0.12 if len(traces) > 1 else 0.0
    counts: list[int] = []
    for ax, measure in zip(axes, measures, strict=True):
        rows = data[data["measure"].astype(str) == measure]
        if rows.empty:
            raise AnalysisInputError(f"no values of measure {measure!r} to draw")
        tops: list[float] = []
        for j, level in enumerate(traces):
            part = rows[rows[trace].astype(str) == level].assign(_x=lambda f: f[x].astype(str))
            summary = condition_summary(part, value="value", within="_x", order=x_levels)
            summary = summary.reindex(x_levels)
            counts += [int(c) for c in summary["n"].dropna() if c > 0]
            offset = (j - (len(traces) - 1) / 2) * width
            ax.errorbar(
                np.arange(len(x_levels)) + offset,
                summary["mean"],
                yerr=summary["se"],
                color=colours[j],
                marker="o",
                markersize=4,
                capsize=3,
                linewidth=1.2,
            )
            tops += (summary["mean"] + summary["se"].fillna(0)).tolist()
        ax.set_xticks(
            np.arange(len(x_levels)), [levels_named.get(x, {}).get(v, v) for v in x_levels]
        )
        ax.set_xlim(-0.5, len(x_levels) - 0.5)
        ax.set_xlabel(names.get(x, x))
        ax.set_ylabel((labels or {}).get(measure) or LABELS.get(measure, measure))
        ax.spines[["top", "right"]].set_visible(False)
        _value_axis(ax, (units or {}).get(measure), tops)
    handles: list[Artist] = [
        Line2D(
            [],
            [],
            color=colours[j],
            marker="o",
            markersize=4,
            label=f"{names.get(trace, trace)}: {levels_named.get(trace, {}).get(level, level)}",
        )
        for j, level in enumerate(traces)
    ]
    low, high = (min(counts), max(counts)) if counts else (0, 0)
    n = f"{low}" if low == high else f"{low}–{high}"
    handles += _key_handles(
        f"error bars: ±1 SE of the participant means (n = {n} per point)", 0.05, None
    )
    if title:
        figure.suptitle(title)
    _legend(figure, handles)
    return figure


def save_figure(figure: Figure, stem: str | Path, *, dpi: int = 300) -> list[Path]:
    """Write ``stem.png`` (raster at ``dpi``, 300 by default: print resolution) and
    ``stem.pdf`` (vector); returns both paths."""
    stem = Path(stem)
    stem.parent.mkdir(parents=True, exist_ok=True)
    paths = [stem.with_suffix(".png"), stem.with_suffix(".pdf")]
    for path in paths:
        figure.savefig(path, dpi=dpi)
    return paths
