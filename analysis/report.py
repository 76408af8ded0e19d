"""Write an :class:`~analysis.pipeline.AnalysisResult` as a report: HTML, Markdown, figures, JSON.

The report is a list of sections (a heading and Markdown prose, a table or a figure with its
caption), written twice: as ``report.md`` (figures linked beside it) and as ``report.html``,
whose prose goes through a Markdown renderer and whose tables and figures are written as HTML
directly. The HTML file is self-contained (figures embedded as base64 PNG, no external CSS or
script), so it can be mailed or archived as one file.

What a reader sees is formatted for reading (:mod:`analysis.table_format`, which the console of
``labkit analyze`` shares): one number format per column, counts as integers, p-values in APA
style (``< .001``, else ``.027``), timestamps as ISO 8601 UTC, numbers never broken inside a
cell; conditions in the protocol's order and by their names, provenance one row per distinct
set of values.
"""

from __future__ import annotations

import base64
import html
import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import markdown as markdown_lib
import pandas as pd
from matplotlib.figure import Figure

from analysis.apa import CORRECTION_NAMES, TEST_NAMES, factorial_results_text, results_text
from analysis.figures import (
    LABELS,
    interaction_figure,
    objective_figure,
    save_figure,
    subjective_figure,
)
from analysis.hypotheses import hypotheses_summary
from analysis.pipeline import AnalysisResult
from analysis.table_format import html_table, markdown_table
from labkit.clock import utc_iso

__all__ = [
    "ReportFigure",
    "ReportFiles",
    "main_table",
    "measure_label",
    "posthoc_console_table",
    "report_figures",
    "result_tables",
    "tables_json",
    "write_report",
]


@dataclass(frozen=True)
class ReportFiles:
    """Paths written by :func:`write_report`."""

    html: Path
    markdown: Path
    json: Path
    figures: list[Path]


def measure_label(measure: str, labels: Mapping[str, str] | None = None) -> str:
    """A measure's name with its unit: the protocol's label, else labkit's."""
    return (labels or {}).get(measure) or LABELS.get(measure, measure)


def _posthoc_frame(pairs: dict[str, pd.DataFrame], key: str) -> pd.DataFrame:
    if not pairs:
        return pd.DataFrame()
    return pd.concat(
        [table.assign(**{key: name}) for name, table in pairs.items()], ignore_index=True
    ).pipe(lambda f: f[[key, *f.columns[:-1]]])


def main_table(result: AnalysisResult) -> pd.DataFrame:
    """The table ``labkit analyze`` prints: per measure, the condition means, F and corrected p.

    ``p (GG)`` is the Greenhouse–Geisser corrected p (the plain p with two conditions, where
    sphericity holds trivially), the p the written results report; the uncorrected p is in
    :func:`result_tables` and the report.
    """
    if result.factorial:
        return _factorial_main_table(result)
    rows = []
    means = result.descriptives.pivot_table(
        index="measure", columns="condition", values="mean", observed=False
    )
    tested = {record["measure"]: record for record in result.anova.to_dict("records")}
    # Every described measure has a row: one too thin to test (a pilot of one participant)
    # shows its means with the test's cells empty, and the messages say why.
    for measure in [*tested, *(m for m in means.index if m not in tested)]:
        row: dict[str, Any] = {"measure": measure}
        for condition in result.order:
            row[condition] = means.loc[measure, condition]
        record = tested.get(measure)
        row.update(
            {
                "F": record["F"] if record else math.nan,
                "df": f"{record['ddof1']:g}, {record['ddof2']:g}" if record else "",
                "p (GG)": record["p_gg"] if record else math.nan,
                "ηp²": record["np2"] if record else math.nan,
                "n": int(record["n"]) if record else "",
            }
        )
        rows.append(row)
    return pd.DataFrame(rows)


def _factorial_main_table(result: AnalysisResult) -> pd.DataFrame:
    """A two-way or mixed design's main table: one row per measure × effect, with the df
    and p to report (Greenhouse–Geisser corrected where sphericity applies)."""
    rows = [
        {
            "measure": record["measure"],
            "effect": record["Source"],
            "F": record["F"],
            "df": f"{record['ddof1_gg']:.3g}, {record['ddof2_gg']:.3g}",
            "p (GG)": record["p_gg"],
            "ηp²": record["np2"],
            "n": int(record["n"]),
        }
        for record in result.anova.to_dict("records")
    ]
    return pd.DataFrame(rows)


def posthoc_console_table(result: AnalysisResult) -> pd.DataFrame:
    """The post-hoc pairs ``labkit analyze`` prints, with the plan's corrected p."""
    pairs = _posthoc_frame(result.posthoc, "measure")
    if pairs.empty:
        return pairs
    label = f"p ({result.plan.get('correction')})"
    if result.factorial:
        stats = [c for c in ("T", "dof", "W", "U") if c in pairs and pairs[c].notna().any()]
        return pairs.assign(**{label: pairs["p_corr"]})[
            ["measure", "effect", "by", "at", "A", "B", *stats, "mean_diff", label]
        ]
    stat = "T" if "T" in pairs else "W"
    return pairs.assign(**{label: pairs["p_corr"]})[
        ["measure", "A", "B", stat, *(["dof"] if "dof" in pairs else []), "mean_diff", label]
    ]


def hypotheses_console_table(result: AnalysisResult) -> pd.DataFrame:
    """The plan's hypotheses ``labkit analyze`` prints: each with d_z, corrected p, verdict."""
    label = f"p ({result.plan.get('hypotheses_correction')})"
    return result.hypotheses.rename(columns={"p": label})[
        ["measure", "hypothesis", "n", "mean_difference", "d_z", label, "verdict"]
    ]


def _factor_names(result: AnalysisResult) -> dict[str, str]:
    """Display name by factor id (the ids when the result has no protocol context)."""
    return {f: level.name for f, level in result.context.get("factors", {}).items()}


def _level_names(result: AnalysisResult) -> dict[str, dict[str, str]]:
    """Display name of each factor's levels, by factor id."""
    return {f: dict(level.level_names) for f, level in result.context.get("factors", {}).items()}


def _factorial_pairs_by_name(result: AnalysisResult, pairs: pd.DataFrame) -> pd.DataFrame:
    """A factorial post-hoc table with factors and levels by display name."""
    if pairs.empty:
        return pairs
    factors, levels = _factor_names(result), _level_names(result)
    frame = pairs.copy()
    for column in ("A", "B"):
        frame[column] = [
            levels.get(str(e), {}).get(str(v), str(v))
            for e, v in zip(pairs["effect"], pairs[column], strict=True)
        ]
    frame["at"] = [
        levels.get(str(b), {}).get(str(v), str(v))
        for b, v in zip(pairs["by"], pairs["at"], strict=True)
    ]
    for column in ("effect", "by"):
        frame[column] = frame[column].map(lambda f: factors.get(str(f), str(f)))
    return frame


def _anova_heading(result: AnalysisResult) -> str:
    if not result.factorial:
        return "Repeated-measures ANOVA"
    if result.between is None:
        return "Two-way repeated-measures ANOVA (one row per effect)"
    return "Mixed ANOVA (one row per effect)"


def _anova_test_name(result: AnalysisResult) -> str:
    """How the written results name the factorial test, with the factors' names."""
    names = _factor_names(result)
    within = " × ".join(names.get(f, f) for f in result.within)
    if result.between is None:
        return f"Two-way repeated-measures ANOVA ({within})"
    return f"Mixed ANOVA (within: {within}; between: {names.get(result.between, result.between)})"


def result_tables(result: AnalysisResult) -> dict[str, pd.DataFrame]:
    """Every table of the report, by name (what ``--json`` prints)."""
    return {
        "main": main_table(result),
        "descriptives": result.descriptives.assign(condition=lambda f: f.condition.astype(str)),
        "anova": result.anova,
        "posthoc": _posthoc_frame(result.posthoc, "measure"),
        "friedman": result.friedman,
        **({"hypotheses": result.hypotheses} if len(result.hypotheses) else {}),
        "reliability": result.reliability,
        "scale_anova": result.scale_anova,
        "scale_posthoc": _posthoc_frame(result.scale_posthoc, "scale"),
        **(
            {"instrument_reliability": result.context["instrument_reliability"]}
            if result.context.get("instrument_reliability") is not None
            else {}
        ),
    }


# --- the report's content -------------------------------------------------------------------


@dataclass(frozen=True)
class _Figure:
    path: Path
    caption: str


@dataclass(frozen=True)
class _Table:
    """A table with the notes printed under it (what its empty cells and its rows mean)."""

    frame: pd.DataFrame
    notes: list[str]


def _reliability_section(result: AnalysisResult, names: Mapping[str, str]) -> _Table | str:
    """The reliability table, with a note for each empty cell and one on the person means."""
    from analysis.pipeline import PERSON_MEANS

    table = result.reliability
    if not len(table):
        return "No item-level questionnaire answers in this study."
    table = _by_name(_in_order(table, "scale", result.context.get("scales", [])), names)
    notes = [
        f"Each condition's α is over its n questionnaires, one per participant. "
        f"“{PERSON_MEANS}”: α over one row per participant, the mean of their "
        f"questionnaires with each condition's mean removed (the between-person "
        f"reliability); no α pools every questionnaire as if each came from a different "
        f"person, which overstates it."
    ]
    if "note" in table:
        notes += [
            f"{row.scale}, {row.condition}: {row.note}."
            for row in table.itertuples(index=False)
            if row.note
        ]
        table = table.drop(columns="note")
    return _Table(table, notes)


def _instrument_section(result: AnalysisResult, names: Mapping[str, str]) -> _Table:
    """The standard instruments' reliability, with each instrument's citation under it (their
    scores are measures: the descriptives, the ANOVA and the post-hoc tests above hold them)."""
    table = result.context["instrument_reliability"]
    notes = [
        "Each instrument's scores are analysed as measures (one value per participant and "
        "condition): their means per condition are in the descriptives, their tests in the "
        "ANOVA and post-hoc tables. α is on the published item scores; a score without α "
        "says why."
    ]
    notes += [f"{i['name']}: {i['citation']}" for i in result.context.get("instruments", [])]
    return _Table(_by_name(table, names), notes)


def _posthoc_label(plan: Mapping[str, Any]) -> str:
    test = TEST_NAMES.get(str(plan.get("posthoc")), str(plan.get("posthoc")))
    correction = CORRECTION_NAMES.get(str(plan.get("correction")), str(plan.get("correction")))
    return f"{test}, {correction}-corrected p"


def _simulated_tag(ctx: Mapping[str, Any]) -> str:
    return "SIMULATED DATA: " if ctx.get("simulated") else ""


@dataclass(frozen=True)
class ReportFigure:
    """A figure of the report before it is written: what :func:`report_figures` draws."""

    heading: str
    figure: Figure
    caption: str
    stem: str


def report_figures(result: AnalysisResult) -> list[ReportFigure]:
    """Fig. 4 (objective measures) and, with questionnaire answers or published values, Fig. 5,
    as the report draws them: titles without the study's folder name, captions that say what
    the bars, error bars and letters are."""
    ctx = result.context
    names = ctx.get("condition_names", {})
    significance = result.plan.get("significance", 0.05)
    tag = _simulated_tag(ctx)
    heading = "SIMULATED DATA — " if tag else ""
    how = _posthoc_label(result.plan)
    letters = (
        f"Letters: conditions that share a letter do not differ by the post-hoc test "
        f"({how} ≥ {str(significance).lstrip('0')}); conditions with no letter in common do."
    )
    if result.factorial:  # the pairs compare factor levels, not the bars' conditions
        letters = ""
    aggregated = result.aggregated.assign(measure=lambda f: f.measure.astype(str))
    n = int(aggregated["participant"].nunique())
    # the standard instruments' scores are measures of the result, drawn in a figure of their own
    reliability = ctx.get("instrument_reliability")
    scored = set(reliability["score"]) if reliability is not None else set()
    objective = [m for m in result.measures if m not in scored]
    instrument_scores = [m for m in result.measures if m in scored]

    def bars(measures: Sequence[str], title: str) -> Figure:
        return objective_figure(
            aggregated,
            measures=measures,
            order=result.order,
            posthoc=None if result.factorial else result.posthoc,
            significance=significance,
            condition_names=names,
            title=f"{heading}{title}",
            labels={m: measure_label(m, ctx.get("measure_labels")) for m in measures},
            units=ctx.get("units"),
            posthoc_label=how,
        )

    fig4 = bars(objective, "Objective measures")
    caption = (
        f"{tag}Fig. 4. Objective measures by condition (protocol order). Bars: mean over "
        f"the {n} participants of each participant's {ctx.get('statistic', 'mean')} over "
        f"the trials of a condition; error bars: ±1 standard error (SE) of those "
        f"participant values. {letters}"
    ).rstrip()
    figures = [ReportFigure("Fig. 4: objective measures", fig4, caption, "fig4_objective")]
    if result.factorial:
        figures.append(_interaction(result, aggregated, heading, tag))
    if instrument_scores:
        figures.append(
            ReportFigure(
                "Standard instruments",
                bars(instrument_scores, "Standard instruments"),
                f"{tag}Standard instruments' scores by condition (protocol order), each on "
                f"its published range (axis labels). Bars: mean over the {n} participants of "
                f"each participant's score (one questionnaire per condition); error bars: ±1 "
                f"SE. {letters}",
                "instruments",
            )
        )
    scales: Sequence[str] = ctx.get("scales", [])
    reference = ctx.get("reference")
    if scales and (len(result.scale_scores) or reference is not None):
        published_only = not len(result.scale_scores)
        fig5 = subjective_figure(
            result.scale_scores,
            scales=scales,
            order=result.order,
            posthoc=None if result.factorial else result.scale_posthoc,
            significance=significance,
            scale_max=ctx.get("scale_max", 7),
            reference=reference,
            condition_names=names,
            title=f"{heading}Subjective scales"
            + (" (published values only, not recomputed)" if published_only else ""),
            posthoc_label=how,
        )
        points = ctx.get("scale_max", 7)
        if published_only:
            caption = (
                f"{tag}Fig. 5. Subjective scales (1–{points} Likert points) as published "
                f"by the source study: hatched bars are the published means and the "
                f"error bars the published standard deviations (SD) across "
                f"participants, not recomputed (the answers were not published item by "
                f"item, so no test could be run)."
            )
        else:
            caption = (
                f"{tag}Fig. 5. Subjective scales by condition (protocol order), on the "
                f"1–{points} answer scale. Bars: mean over participants of each "
                f"participant's scale score (the mean of the scale's scored items); "
                f"error bars: ±1 SE. {letters}".rstrip()
                + (
                    " Diamonds: published mean ± SD of the source study."
                    if reference is not None
                    else ""
                )
            )
        figures.append(ReportFigure("Fig. 5: subjective scales", fig5, caption, "fig5_subjective"))
    return figures


def _interaction(
    result: AnalysisResult, aggregated: pd.DataFrame, heading: str, tag: str
) -> ReportFigure:
    """The interaction plot of a two-way design (x: the first within factor, lines: the
    second) or of a mixed design (x: the within factor, lines: the between factor)."""
    ctx = result.context
    x = result.within[0]
    trace = result.within[1] if result.between is None else result.between
    factors = _factor_names(result)
    figure = interaction_figure(
        aggregated,
        measures=result.measures,
        x=x,
        trace=trace,
        orders=result.factor_orders,
        factor_names=factors,
        level_names=_level_names(result),
        title=f"{heading}Interaction: {factors.get(x, x)} × {factors.get(trace, trace)}",
        labels={m: measure_label(m, ctx.get("measure_labels")) for m in result.measures},
        units=ctx.get("units"),
    )
    caption = (
        f"{tag}Interaction plot. Each point: mean over the participants in that cell of "
        f"their {ctx.get('statistic', 'mean')} over the cell's trials, with ±1 SE of those "
        f"participant values (as Fig. 4); x: {factors.get(x, x)}, one line per level of "
        f"{factors.get(trace, trace)}. Lines that are not parallel show an interaction; the "
        f"ANOVA table tests it."
    )
    return ReportFigure("Interaction plot: objective measures", figure, caption, "interaction")


def _figures(result: AnalysisResult, out: Path) -> list[tuple[str, _Figure]]:
    """Draw and write the report's figures (PNG and PDF) into ``out``."""
    return [
        (item.heading, _Figure(save_figure(item.figure, out / item.stem)[0], item.caption))
        for item in report_figures(result)
    ]


def _by_name(
    frame: pd.DataFrame, names: Mapping[str, str], columns: Sequence[str] = ("condition", "A", "B")
) -> pd.DataFrame:
    """Conditions by display name (the order of the rows is kept)."""
    frame = frame.copy()
    for column in columns:
        if column in frame:
            frame[column] = frame[column].astype(str).map(lambda c: names.get(c, c))
    return frame


def _in_order(frame: pd.DataFrame, column: str, order: Sequence[str]) -> pd.DataFrame:
    """Rows sorted by ``column`` in ``order`` (stable within; unknown values last)."""
    if frame.empty or column not in frame:
        return frame
    rank = {value: i for i, value in enumerate(order)}
    return frame.sort_values(
        column, key=lambda c: c.map(lambda v: rank.get(v, len(rank))), kind="stable"
    ).reset_index(drop=True)


def _provenance_table(provenance: Sequence[Mapping[str, Any]]) -> pd.DataFrame:
    """One row per distinct set of code, platform and package versions, with its sessions."""
    if not provenance:
        return pd.DataFrame()
    frame = pd.DataFrame(provenance)
    frame["packages"] = frame["packages"].map(
        lambda p: ", ".join(f"{k} {v}" for k, v in sorted(dict(p).items()))
    )
    frame["git_commit"] = frame["git_commit"].fillna("").str[:12]
    key = ["labkit_version", "git_commit", "python_version", "platform", "packages"]
    grouped = frame.groupby(key, sort=False, dropna=False)
    table = grouped.agg(
        records=("created_utc_ns", "size"),
        sessions=("session", lambda s: int(s.notna().sum())),
        first_utc_ns=("created_utc_ns", "min"),
        last_utc_ns=("created_utc_ns", "max"),
    ).reset_index()
    table = table.rename(
        columns={
            "labkit_version": "labkit",
            "git_commit": "git commit",
            "python_version": "Python",
            "first_utc_ns": "first (UTC)",
            "last_utc_ns": "last (UTC)",
        }
    )
    for column in ("first (UTC)", "last (UTC)"):
        table[column] = table[column].map(lambda ns: utc_iso(ns) or "")
    # the package list is long: one label per distinct set, spelled out under the table
    sets = list(dict.fromkeys(table["packages"]))
    table["package set"] = table["packages"].map(lambda p: chr(ord("A") + sets.index(p)))
    table.attrs["package_sets"] = sets
    return table[
        [
            "records",
            "sessions",
            "labkit",
            "git commit",
            "Python",
            "platform",
            "first (UTC)",
            "last (UTC)",
            "package set",
        ]
    ]


def _study_paragraph(result: AnalysisResult) -> str:
    ctx = result.context
    selection = ctx.get("trial_selection")
    left_out = int(selection["trials"].sum()) if selection is not None and len(selection) else 0
    text = (
        f"Study **{ctx.get('study', '?')}**, protocol `{ctx.get('protocol_id', '?')}` "
        f"({ctx.get('protocol_name', '')}), protocol SHA-256 "
        f"`{ctx.get('protocol_sha256', '?')}`. {len(ctx.get('participants', []))} "
        f"participants analysed, {ctx.get('trials_analysed', '?')} trials analysed; "
        f"{left_out} recorded trials left out by the plan (see below)."
    )
    degraded = int(ctx.get("degraded_analysed", 0) or 0)
    if degraded:
        text += (
            f" {degraded} of the analysed trials are marked degraded (a device fault that did "
            "not stop the trial, or a distractor drawn below the protocol's minimum frame "
            "rate); the plan keeps them (`analysis.degraded_trials: keep`)."
        )
    if ctx.get("simulated"):
        text = (
            "**Simulated data.** Every analysed session was run by simulated participants "
            "(`labkit.sim`) on a simulated robot; nothing here was measured on people. " + text
        )
    return text


def _results_prose(result: AnalysisResult) -> str:
    ctx = result.context
    names = ctx.get("condition_names", {})
    labels = ctx.get("measure_labels")
    significance = result.plan.get("significance", 0.05)
    paragraphs = []
    if result.factorial:
        return _factorial_prose(result)
    anova = result.anova.set_index("measure") if len(result.anova) else pd.DataFrame()
    for measure in result.measures:
        rows = result.descriptives[result.descriptives["measure"] == measure]
        row = anova.loc[measure].to_dict() if measure in anova.index else None
        paragraphs.append(
            results_text(
                measure_label(measure, labels),
                rows,
                row,
                result.posthoc.get(measure),
                order=result.order,
                names=names,
                posthoc_test=str(result.plan.get("posthoc")),
                correction=str(result.plan.get("correction")),
                significance=significance,
            )
        )
    if len(result.scale_anova):
        scale_rows = result.scale_anova.set_index("scale")
        descriptives = _scale_descriptives(result)
        for scale in ctx.get("scales", []):
            if scale not in scale_rows.index:
                continue
            paragraphs.append(
                results_text(
                    f"Scale {scale} (1–{ctx.get('scale_max', 7)})",
                    descriptives[descriptives["scale"] == scale],
                    scale_rows.loc[scale].to_dict(),
                    result.scale_posthoc.get(scale),
                    order=result.order,
                    names=names,
                    posthoc_test=str(result.plan.get("posthoc")),
                    correction=str(result.plan.get("correction")),
                    significance=significance,
                )
            )
    return "\n\n".join(paragraphs)


def _hypotheses_section(result: AnalysisResult) -> _Table:
    """The plan's directional hypotheses, each with its test and verdict."""
    labels = result.context.get("measure_labels")
    frame = result.hypotheses.assign(
        measure=lambda f: [measure_label(m, labels) for m in f["measure"]]
    ).rename(
        columns={
            "mean_lower": "mean, predicted lower",
            "mean_higher": "mean, predicted higher",
            "mean_difference": "mean difference",
        }
    )
    plan = result.plan
    test = TEST_NAMES.get(str(plan.get("posthoc")), str(plan.get("posthoc")))
    correction = str(plan.get("hypotheses_correction"))
    notes = [
        hypotheses_summary(result.hypotheses) or "",
        "A < B: the measure is predicted lower in A than in B. The mean difference is the mean "
        "over participants of their (B − A), positive when the prediction holds; d_z is that "
        f"mean over its SD. p: {test} (two-sided), corrected as one family over all the plan's "
        f"hypotheses ({CORRECTION_NAMES.get(correction, correction)}).",
        "supported: p below the plan's α in the stated direction; against: p below α the other "
        "way; direction only / opposite, n.s.: not significant, with that sign.",
    ]
    return _Table(frame, notes)


def _scale_descriptives(result: AnalysisResult) -> pd.DataFrame:
    """Mean, SD and n of the scale scores per scale × condition (× group in a mixed
    design)."""
    group = [result.between] if result.between in result.scale_scores else []
    return (
        result.scale_scores.groupby(["scale", "condition", *group], observed=True)["score"]
        .agg(mean="mean", sd="std", n="count")
        .reset_index()
    )


def _factorial_prose(result: AnalysisResult) -> str:
    """The written results of a two-way or mixed design: per measure (then per scale), the
    cell descriptives, an APA sentence per effect and the planned pairs."""
    ctx = result.context
    common: dict[str, Any] = {
        "order": result.order,
        "names": ctx.get("condition_names", {}),
        "factor_names": _factor_names(result),
        "level_names": _level_names(result),
        "test": _anova_test_name(result),
        "posthoc_test": str(result.plan.get("posthoc")),
        "correction": str(result.plan.get("correction")),
        "significance": result.plan.get("significance", 0.05),
        "between": result.between,
        "groups": result.factor_orders.get(result.between or "", []),
    }
    paragraphs = []
    for measure in result.measures:
        effects = result.anova[result.anova["measure"] == measure] if len(result.anova) else None
        paragraphs.append(
            factorial_results_text(
                measure_label(measure, ctx.get("measure_labels")),
                result.descriptives[result.descriptives["measure"] == measure],
                effects,
                result.posthoc.get(measure),
                **common,
            )
        )
    if len(result.scale_anova):
        descriptives = _scale_descriptives(result)
        for scale in ctx.get("scales", []):
            effects = result.scale_anova[result.scale_anova["scale"] == scale]
            if not len(effects):
                continue
            paragraphs.append(
                factorial_results_text(
                    f"Scale {scale} (1–{ctx.get('scale_max', 7)})",
                    descriptives[descriptives["scale"] == scale],
                    effects,
                    result.scale_posthoc.get(scale),
                    **common,
                )
            )
    return "\n\n".join(paragraphs)


def _sections(result: AnalysisResult, figures: list[tuple[str, _Figure]]) -> list[tuple[str, Any]]:
    """(heading, content) pairs; content is Markdown text, a DataFrame, a :class:`_Table` or a
    :class:`_Figure`."""
    ctx = result.context
    names = ctx.get("condition_names", {})
    tables = result_tables(result)
    plan = pd.DataFrame(
        [
            {"setting": k, "value": ", ".join(map(str, v)) if isinstance(v, list) else str(v)}
            for k, v in result.plan.items()
        ]
    )
    excluded = ctx.get("excluded", pd.DataFrame())
    demographics = ctx.get("demographics", pd.DataFrame())
    selection = ctx.get("trial_selection", pd.DataFrame())
    scales = list(ctx.get("scales", []))
    sections: list[tuple[str, Any]] = [
        ("Study", _study_paragraph(result)),
        ("Analysis plan", plan),
        (
            "Trials left out by the plan",
            selection if len(selection) else "None: every recorded trial is analysed.",
        ),
        (
            "Excluded or withdrawn participants",
            excluded if len(excluded) else "None: every enrolled participant is analysed.",
        ),
        (
            f"Demographics (aggregate only; no cell below {ctx.get('min_cell', 5)})",
            demographics
            if len(demographics)
            else "No demographics recorded per participant for the analysed participants.",
        ),
        ("Results", _results_prose(result)),
    ]
    if len(result.hypotheses):
        sections.append(
            (f"The plan's hypotheses ({len(result.hypotheses)})", _hypotheses_section(result))
        )
    sections += [(title, figure) for title, figure in figures]
    sections += [
        (
            "Descriptives (one value per participant and condition)",
            _by_name(tables["descriptives"], names),
        ),
        (_anova_heading(result), tables["anova"]),
        (
            f"Post-hoc tests ({result.plan.get('posthoc')}, {result.plan.get('correction')} "
            f"correction)",
            _factorial_pairs_by_name(result, tables["posthoc"])
            if result.factorial
            else _by_name(tables["posthoc"], names),
        ),
        ("Friedman test (rank-based check)", tables["friedman"]),
        (
            "Reliability (Cronbach's alpha per scale: per condition, then on person means)",
            _reliability_section(result, names),
        ),
        *(
            [
                (
                    "Standard instruments: reliability (Cronbach's alpha) and citations",
                    _instrument_section(result, names),
                )
            ]
            if ctx.get("instrument_reliability") is not None
            else []
        ),
        (
            "Subjective scales: ANOVA",
            _in_order(tables["scale_anova"], "scale", scales)
            if len(tables["scale_anova"])
            else "No item-level questionnaire answers to test.",
        ),
        (
            "Subjective scales: post-hoc",
            (
                _factorial_pairs_by_name(
                    result, _in_order(tables["scale_posthoc"], "scale", scales)
                )
                if result.factorial
                else _by_name(_in_order(tables["scale_posthoc"], "scale", scales), names)
            )
            if len(tables["scale_posthoc"])
            else "No item-level questionnaire answers to test.",
        ),
    ]
    robustness = ctx.get("sensitivity")
    if robustness is not None and len(robustness):
        named = _by_name(robustness, names, ("A", "B"))
        wide = named.assign(pair=named["A"] + " vs " + named["B"])
        wide = wide.pivot_table(
            index=["measure", "pair", "aggregation"],
            columns="correction",
            values="p",
            aggfunc="first",
            sort=False,
        ).reset_index()
        wide.columns.name = None
        wide = wide.rename(columns={c: f"p ({c})" for c in ("none", "holm", "bonferroni")})
        sections.append(
            (
                "Sensitivity: post-hoc p under other aggregations and corrections "
                "(paired t; 'trial' pairs trials by participant × task, treating "
                "them as independent)",
                wide,
            )
        )
    reference = ctx.get("reference")
    if reference is not None:
        cells = reference.assign(
            value=[
                f"{m:.2f} ({sd:.2f})"
                for m, sd in zip(reference["mean"], reference["sd"], strict=True)
            ]
        )
        published = cells.pivot_table(
            index="scale", columns="condition", values="value", aggfunc="first", sort=False
        )
        published = published.reindex(
            index=[s for s in scales if s in published.index],
            columns=[c for c in result.order if c in published],
        )
        published = published.rename(columns=names).reset_index()
        published.columns.name = None
        sections.append(
            (
                "Published questionnaire summary: mean (SD) per scale, typed in by the "
                "original authors, NOT recomputed from answers",
                published,
            )
        )
    if result.messages:
        sections.append(("Messages", "\n".join(f"- {m}" for m in result.messages)))
    notes = ctx.get("notes", pd.DataFrame())
    if ctx.get("include_notes"):
        sections.append(
            (
                "Notes and deviations (shown because notes were asked for)",
                notes.rename(columns={"created_utc_ns": "created_utc_ns"}),
            )
        )
    else:
        counts = notes["kind"].value_counts() if len(notes) else pd.Series(dtype=int)
        n_notes, n_deviations = int(counts.get("note", 0)), int(counts.get("deviation", 0))
        sections.append(
            (
                "Notes and deviations",
                f"{n_notes} experimenter note{'' if n_notes == 1 else 's'} and "
                f"{n_deviations} protocol deviation{'' if n_deviations == 1 else 's'} "
                f"recorded; "
                f"their text is not shown (it may identify a participant). "
                f"`labkit analyze --include-notes` shows them.",
            )
        )
    provenance = _provenance_table(ctx.get("provenance", []))
    sections.append(("Provenance (one row per distinct set of versions)", provenance))
    if len(provenance):
        lines = [
            f"Package set {chr(ord('A') + i)}: {packages}."
            for i, packages in enumerate(provenance.attrs["package_sets"])
        ]
        seeds = [
            (f"session {p['session']}" if p.get("session") else "study")
            + ": "
            + ", ".join(
                str(v) if k == "session" else f"{k} {v}"
                for k, v in sorted(dict(p["seeds"]).items())
            )
            for p in ctx.get("provenance", [])
            if p.get("seeds")
        ]
        if seeds:
            lines.append("Seeds by session: " + "; ".join(seeds) + ".")
        sections.append(("Package versions and seeds", "\n\n".join(lines)))
    return sections


_STYLE = (
    "body{font-family:sans-serif;max-width:75em;margin:2em auto;padding:0 1em;"
    "line-height:1.45}"
    "table{border-collapse:collapse;margin:0.5em 0;font-size:0.85em}"
    "td,th{border:1px solid #bbb;padding:2px 6px;vertical-align:top}"
    "th{background:#eee;text-align:left}td.num{text-align:right;white-space:nowrap}"
    "td.text{text-align:left}td.id{text-align:left;white-space:nowrap}"
    "img{max-width:100%}figure{margin:1em 0}"
    "figcaption{font-size:0.9em;color:#333;max-width:60em}"
    ".simulated{background:#fff3cd;border:1px solid #d39e00;padding:0.5em 1em}"
    ".table-wrap{overflow-x:auto}"
    ".table-note{font-size:0.85em;color:#333;margin:0.2em 0}"
)


def _prose_html(text: str) -> str:
    return markdown_lib.markdown(text, extensions=["tables"], output_format="html")


def write_report(result: AnalysisResult, out: str | Path) -> ReportFiles:
    """Write ``report.html``, ``report.md``, ``results.json`` and the figures into ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    figures = _figures(result, out)
    sections = _sections(result, figures)
    ctx = result.context
    title = f"labkit analysis: {ctx.get('study', 'study')}"
    if ctx.get("simulated"):
        title = f"SIMULATED DATA — {title}"
    md = [f"# {title}", ""]
    body = [f"<h1>{html.escape(title)}</h1>"]
    for heading, content in sections:
        md += [f"## {heading}", ""]
        body.append(f"<h2>{html.escape(heading)}</h2>")
        if isinstance(content, _Table | pd.DataFrame):
            frame, notes = (
                (content.frame, content.notes) if isinstance(content, _Table) else (content, [])
            )
            md.append(markdown_table(frame))
            body.append(f'<div class="table-wrap">{html_table(frame)}</div>')
            for note in notes:
                md += ["", note]
                body.append(f'<p class="table-note">{html.escape(note)}</p>')
        elif isinstance(content, _Figure):
            path = content.path
            md += [
                f"![{heading}]({path.name}) ([PDF]({path.with_suffix('.pdf').name}))",
                "",
                f"*{content.caption.replace('*', chr(92) + '*')}*",
            ]
            encoded = base64.b64encode(path.read_bytes()).decode("ascii")
            body.append(
                f'<figure><img alt="{html.escape(heading)}" '
                f'src="data:image/png;base64,{encoded}"><figcaption>'
                f"{html.escape(content.caption)}</figcaption></figure>"
            )
        else:
            md.append(str(content))
            prose = _prose_html(str(content))
            if heading == "Study" and ctx.get("simulated"):
                prose = f'<div class="simulated">{prose}</div>'
            body.append(prose)
        md.append("")
    document = (
        f"<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'>"
        f"<title>{html.escape(title)}</title><style>{_STYLE}</style></head>"
        f"<body>{''.join(body)}</body></html>"
    )
    html_path, md_path, json_path = out / "report.html", out / "report.md", out / "results.json"
    html_path.write_text(document, encoding="utf-8")
    md_path.write_text("\n".join(md), encoding="utf-8")
    json_path.write_text(tables_json(result), encoding="utf-8")
    paths = [p for _, fig in figures for p in (fig.path, fig.path.with_suffix(".pdf"))]
    return ReportFiles(html=html_path, markdown=md_path, json=json_path, figures=paths)


def tables_json(result: AnalysisResult) -> str:
    """Every table of :func:`result_tables` as one JSON document (NaN → null), with the plan,
    the messages, the written results and whether the data are simulated."""
    payload: dict[str, Any] = {
        name: json.loads(table.to_json(orient="records"))
        for name, table in result_tables(result).items()
    }
    payload["plan"] = result.plan
    payload["messages"] = result.messages
    payload["simulated"] = bool(result.context.get("simulated", False))
    payload["results_text"] = _results_prose(result) if len(result.anova) else ""
    selection = result.context.get("trial_selection")
    if selection is not None:
        payload["trial_selection"] = json.loads(selection.to_json(orient="records"))
    return json.dumps(payload, indent=1, default=str)
