"""Write an :class:`~analysis.pipeline.AnalysisResult` as a report: HTML, Markdown, figures, JSON.

The HTML file is self-contained (figures embedded as base64 PNG, no external CSS or script),
so it can be mailed or archived as one file. The Markdown file has the same sections and links
the figure files beside it.
"""

from __future__ import annotations

import base64
import html
import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from analysis.figures import objective_figure, save_figure, subjective_figure
from analysis.pipeline import AnalysisResult

__all__ = [
    "ReportFiles",
    "main_table",
    "markdown_table",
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


def _format(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool | np.bool_):
        return "yes" if value else "no"
    if isinstance(value, float | np.floating):
        value = float(value)
        if math.isnan(value):
            return ""
        if value != 0 and (abs(value) < 0.001 or abs(value) >= 1e5):
            return f"{value:.2e}"
        return f"{value:.3f}"
    return str(value)


def markdown_table(frame: pd.DataFrame) -> str:
    """A GitHub-flavoured Markdown table of ``frame`` (floats to 3 decimals).

    >>> import pandas as pd
    >>> print(markdown_table(pd.DataFrame({"a": [1.23456], "b": ["x"]})))
    | a | b |
    |---|---|
    | 1.235 | x |
    """
    if frame.empty:
        return "_(none)_"
    header = "| " + " | ".join(map(str, frame.columns)) + " |"
    rule = "|" + "---|" * len(frame.columns)
    body = ["| " + " | ".join(_format(v).replace("|", "\\|") for v in row) + " |"
            for row in frame.itertuples(index=False)]
    return "\n".join([header, rule, *body])


def _html_table(frame: pd.DataFrame) -> str:
    if frame.empty:
        return "<p><em>(none)</em></p>"
    head = "".join(f"<th>{html.escape(str(c))}</th>" for c in frame.columns)
    rows = "".join("<tr>" + "".join(f"<td>{html.escape(_format(v))}</td>" for v in row)
                   + "</tr>" for row in frame.itertuples(index=False))
    return f"<table><thead><tr>{head}</tr></thead><tbody>{rows}</tbody></table>"


def _posthoc_frame(pairs: dict[str, pd.DataFrame], key: str) -> pd.DataFrame:
    if not pairs:
        return pd.DataFrame()
    return pd.concat([table.assign(**{key: name}) for name, table in pairs.items()],
                     ignore_index=True).pipe(lambda f: f[[key, *f.columns[:-1]]])


def main_table(result: AnalysisResult) -> pd.DataFrame:
    """The table ``labkit analyze`` prints: per measure, the condition means, F and p-values."""
    rows = []
    means = result.descriptives.pivot_table(index="measure", columns="condition", values="mean",
                                            observed=False)
    for record in result.anova.to_dict("records"):
        row = {"measure": record["measure"]}
        for condition in result.order:
            row[condition] = means.loc[record["measure"], condition]
        row.update(F=record["F"], df=f"{record['ddof1']}, {record['ddof2']}",
                   p=record["p_unc"], p_gg=record["p_gg"], n=record["n"])
        rows.append(row)
    return pd.DataFrame(rows)


def result_tables(result: AnalysisResult) -> dict[str, pd.DataFrame]:
    """Every table of the report, by name (what ``--json`` prints)."""
    return {
        "main": main_table(result),
        "descriptives": result.descriptives.assign(condition=lambda f: f.condition.astype(str)),
        "anova": result.anova,
        "posthoc": _posthoc_frame(result.posthoc, "measure"),
        "friedman": result.friedman,
        "reliability": result.reliability,
        "scale_anova": result.scale_anova,
        "scale_posthoc": _posthoc_frame(result.scale_posthoc, "scale"),
    }


def _figures(result: AnalysisResult, out: Path) -> list[tuple[str, Path]]:
    names = result.context.get("condition_names", {})
    significance = result.plan.get("significance", 0.05)
    figures = []
    fig4 = objective_figure(
        result.aggregated.assign(measure=lambda f: f.measure.astype(str)),
        measures=result.measures, order=result.order, posthoc=result.posthoc,
        significance=significance, condition_names=names,
        title=f"Objective measures ({result.context.get('study', '')})",
        labels=result.context.get("measure_labels"),
    )
    figures.append(("Fig. 4: objective measures", save_figure(fig4, out / "fig4_objective")[0]))
    scales: Sequence[str] = result.context.get("scales", [])
    reference = result.context.get("reference")
    if scales and (len(result.scale_scores) or reference is not None):
        fig5 = subjective_figure(
            result.scale_scores, scales=scales, order=result.order,
            posthoc=result.scale_posthoc, significance=significance,
            scale_max=result.context.get("scale_max", 7), reference=reference,
            condition_names=names,
            title="Subjective scales" + ("" if len(result.scale_scores) else
                                         " (published values only, not recomputed)"),
        )
        figures.append(("Fig. 5: subjective scales",
                        save_figure(fig5, out / "fig5_subjective")[0]))
    return figures


def _sections(result: AnalysisResult, figures: list[tuple[str, Path]]) -> list[tuple[str, Any]]:
    """(heading, content) pairs; content is text, a DataFrame, or a figure path."""
    ctx = result.context
    tables = result_tables(result)
    plan = pd.DataFrame([{"setting": k, "value": ", ".join(v) if isinstance(v, list) else v}
                         for k, v in result.plan.items()])
    excluded = ctx.get("excluded", pd.DataFrame())
    demographics = ctx.get("demographics", pd.DataFrame())
    notes = ctx.get("notes", pd.DataFrame())
    provenance = pd.DataFrame([
        {k: (json.dumps(v, sort_keys=True) if isinstance(v, dict) else v)
         for k, v in p.items()} for p in ctx.get("provenance", [])])
    sections: list[tuple[str, Any]] = [
        ("Study", (f"Study **{ctx.get('study', '?')}**, protocol `{ctx.get('protocol_id', '?')}`"
                   f" ({ctx.get('protocol_name', '')}), protocol sha256 "
                   f"`{ctx.get('protocol_sha256', '?')}`. {len(ctx.get('participants', []))} "
                   f"participants analysed, {ctx.get('trials_analysed', '?')} trials "
                   f"(practice trials excluded: {ctx.get('practice_trials', 0)}).")),
        ("Analysis plan", plan),
        ("Excluded or withdrawn participants",
         excluded if len(excluded) else "None: every enrolled participant is analysed."),
        ("Demographics", demographics if len(demographics) else
         "No demographics recorded for the analysed participants (see the notes)."),
        ("Descriptives (one value per participant and condition)", tables["descriptives"]),
    ]
    sections += [(title, path) for title, path in figures]
    sections += [
        ("Repeated-measures ANOVA", tables["anova"]),
        (f"Post-hoc tests ({result.plan.get('posthoc')}, {result.plan.get('correction')} "
         f"correction)", tables["posthoc"]),
        ("Friedman test (rank-based check)", tables["friedman"]),
        ("Reliability (Cronbach's alpha per scale; overall and per condition)",
         tables["reliability"] if len(tables["reliability"]) else
         "No item-level questionnaire answers in this study."),
        ("Subjective scales: ANOVA", tables["scale_anova"]),
        ("Subjective scales: post-hoc", tables["scale_posthoc"]),
    ]
    robustness = ctx.get("sensitivity")
    if robustness is not None and len(robustness):
        wide = robustness.assign(pair=robustness["A"] + " vs " + robustness["B"],
                                 choice=robustness["aggregation"] + " / "
                                 + robustness["correction"])
        wide = wide.pivot_table(index=["measure", "pair"], columns="choice", values="p",
                                aggfunc="first", sort=False).reset_index()
        wide.columns.name = None
        sections.append(("Sensitivity: post-hoc p under other aggregations and corrections "
                         "(paired t; 'trial' pairs trials by participant × task, treating "
                         "them as independent)", wide))
    reference = ctx.get("reference")
    if reference is not None:
        sections.append(("Published questionnaire summary (typed in by the original authors; "
                         "NOT recomputed from answers)", reference))
    if result.messages:
        sections.append(("Messages", "\n".join(f"- {m}" for m in result.messages)))
    sections += [("Notes and deviations", notes), ("Provenance", provenance)]
    return sections


def write_report(result: AnalysisResult, out: str | Path) -> ReportFiles:
    """Write ``report.html``, ``report.md``, ``results.json`` and the figures into ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    figures = _figures(result, out)
    sections = _sections(result, figures)
    title = f"labkit analysis: {result.context.get('study', 'study')}"
    md = [f"# {title}", ""]
    body = [f"<h1>{html.escape(title)}</h1>"]
    for heading, content in sections:
        md += [f"## {heading}", ""]
        body.append(f"<h2>{html.escape(heading)}</h2>")
        if isinstance(content, pd.DataFrame):
            md.append(markdown_table(content))
            body.append(_html_table(content))
        elif isinstance(content, Path):
            md.append(f"![{heading}]({content.name}) ([PDF]({content.with_suffix('.pdf').name}))")
            encoded = base64.b64encode(content.read_bytes()).decode("ascii")
            body.append(f'<img alt="{html.escape(heading)}" src="data:image/png;base64,'
                        f'{encoded}">')
        else:
            md.append(str(content))
            body.append("".join(f"<p>{html.escape(line)}</p>"
                                for line in str(content).splitlines()))
        md.append("")
    style = ("body{font-family:sans-serif;max-width:70em;margin:2em auto;line-height:1.4}"
             "table{border-collapse:collapse;margin:0.5em 0;font-size:0.85em}"
             "td,th{border:1px solid #bbb;padding:2px 6px;text-align:right}"
             "th{background:#eee}img{max-width:100%}")
    document = (f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}"
                f"</title><style>{style}</style></head><body>{''.join(body)}</body></html>")
    html_path, md_path, json_path = out / "report.html", out / "report.md", out / "results.json"
    html_path.write_text(document, encoding="utf-8")
    md_path.write_text("\n".join(md), encoding="utf-8")
    json_path.write_text(tables_json(result), encoding="utf-8")
    paths = [p for _, png in figures for p in (png, png.with_suffix(".pdf"))]
    return ReportFiles(html=html_path, markdown=md_path, json=json_path, figures=paths)


def tables_json(result: AnalysisResult) -> str:
    """Every table of :func:`result_tables` as one JSON document (NaN → null)."""
    payload = {name: json.loads(table.to_json(orient="records"))
               for name, table in result_tables(result).items()}
    payload["plan"] = result.plan
    payload["messages"] = result.messages
    return json.dumps(payload, indent=1, default=str)


