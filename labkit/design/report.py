"""The figures and the HTML report of a design run (power curve, effect sizes, balance)."""

from __future__ import annotations

import base64
import html
import io
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import pandas as pd

from labkit.protocol.model import Protocol

__all__ = ["balance_table", "direction_table", "write_report"]


def direction_table(effects: pd.DataFrame) -> pd.DataFrame:
    """Per pair contrast, measure and ``n``: how often it was significant in each direction.

    Power counts p < α whatever the sign; a contrast can be well powered in the direction
    opposite to a hypothesis. Columns ``contrast, measure, n, mean_effect,
    significant_positive, significant_negative`` (fractions of replicates whose effect,
    X − Y, was significant and > 0, or < 0).
    """
    columns = [
        "contrast",
        "measure",
        "n",
        "mean_effect",
        "significant_positive",
        "significant_negative",
    ]
    if not effects.empty:
        # effects.csv of a run before hypotheses had no kind: all its contrasts are two-sided.
        kind = effects["kind"].fillna("two-sided") if "kind" in effects else "two-sided"
        two_sided = pd.Series(kind, index=effects.index) == "two-sided"
        effects = effects[two_sided & (effects["contrast"] != "omnibus")]
    pairs = effects
    if pairs.empty:
        return pd.DataFrame(columns=columns)
    signed = pairs.assign(
        significant_positive=pairs["significant"].astype(bool) & (pairs["effect"] > 0),
        significant_negative=pairs["significant"].astype(bool) & (pairs["effect"] < 0),
    )
    table = (
        signed.groupby(["contrast", "measure", "n"], sort=False)
        .agg(
            mean_effect=("effect", "mean"),
            significant_positive=("significant_positive", "mean"),
            significant_negative=("significant_negative", "mean"),
        )
        .reset_index()
    )
    return table[columns]


def balance_table(power: pd.DataFrame, cycle: int) -> pd.DataFrame:
    """Per ``n``: whether the counterbalancing is complete, and what the last step bought.

    Columns ``n, balanced, full_cycles, extra_participants, mean_power,
    power_gain_per_participant`` (mean over contrasts of the change in power from the
    previous ``n``, per added participant).
    """
    if power.empty:
        return pd.DataFrame(
            columns=[
                "n",
                "balanced",
                "full_cycles",
                "extra_participants",
                "mean_power",
                "power_gain_per_participant",
            ]
        )
    mean = power.groupby("n")["power"].mean()
    rows, previous = [], None
    for n, value in mean.items():
        n = int(n)
        gain: float | None = None if previous is None else (value - previous[1]) / (n - previous[0])
        rows.append(
            {
                "n": n,
                "balanced": n % cycle == 0,
                "full_cycles": n // cycle,
                "extra_participants": n % cycle,
                "mean_power": value,
                "power_gain_per_participant": gain,
            }
        )
        previous = (n, value)
    return pd.DataFrame(rows)


def _png(fig: Any) -> str:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=110, bbox_inches="tight")
    return base64.b64encode(buffer.getvalue()).decode("ascii")


def _power_figure(power: pd.DataFrame, folder: Path) -> Any:
    """Power against N per measure: the plan's hypotheses when it has any, else every contrast."""
    import matplotlib.pyplot as plt

    hypotheses = power[power["kind"] == "hypothesis"]
    power = hypotheses if len(hypotheses) else power
    measures = list(dict.fromkeys(power["measure"]))
    cols = min(3, max(1, len(measures)))
    rows = -(-len(measures) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
    for ax, measure in zip(axes.flat, measures, strict=False):
        part = power[power["measure"] == measure]
        for contrast, g in part.groupby("contrast", sort=False):
            below = (g["power"] - g["power_lo"]).clip(lower=0.0)
            above = (g["power_hi"] - g["power"]).clip(lower=0.0)
            ax.errorbar(
                g["n"],
                g["power"],
                yerr=[below, above],
                marker="o",
                capsize=2,
                label=contrast,
                linewidth=2.2 if contrast == "omnibus" else 1.0,
            )
        ax.axhline(0.8, color="grey", linestyle=":", linewidth=1)
        ax.set_ylim(-0.02, 1.02)
        ax.set_title(measure, fontsize=9)
        ax.set_xlabel("participants (N)")
        ax.set_ylabel("power")
        ax.legend(fontsize=6)
    for ax in list(axes.flat)[len(measures) :]:
        ax.set_visible(False)
    fig.tight_layout()
    fig.savefig(folder / "power.png", dpi=110)
    return fig


def _effects_figure(effects: pd.DataFrame, folder: Path) -> Any:
    import matplotlib.pyplot as plt

    n = int(effects["n"].max())
    part = effects[effects["n"] == n]
    measures = list(dict.fromkeys(part["measure"]))
    cols = min(3, max(1, len(measures)))
    rows = -(-len(measures) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.2 * rows), squeeze=False)
    for ax, measure in zip(axes.flat, measures, strict=False):
        m = part[(part["measure"] == measure) & (part["contrast"] != "omnibus")]
        labels = list(dict.fromkeys(m["contrast"]))
        # Finite effects only: with no spread (two participants, a measure that is the same
        # in every trial) Hedges' g is infinite, which has no box.
        data = [_finite(m.loc[m["contrast"] == c, "effect"]) for c in labels]
        if labels:
            ax.boxplot(data, orientation="horizontal", tick_labels=labels)
        ax.axvline(0.0, color="grey", linewidth=1)
        ax.set_title(f"{measure} (N = {n})", fontsize=9)
        # Pairs: Hedges' g of X − Y; the plan's hypotheses (their own rows): d_z, positive
        # in the stated direction (labkit.design.power).
        ax.set_xlabel("g (X − Y); hypothesis: d_z, + = as stated", fontsize=8)
        ax.tick_params(axis="y", labelsize=7)
    for ax in list(axes.flat)[len(measures) :]:
        ax.set_visible(False)
    fig.tight_layout()
    fig.savefig(folder / "effects.png", dpi=110)
    return fig


def _finite(values: pd.Series) -> Any:
    """The finite values of ``values``, as floats."""
    import numpy as np

    array = values.to_numpy(dtype=float)
    return array[np.isfinite(array)]


def _dropped_scales(table: pd.DataFrame | None, minimum: float) -> list[str]:
    """The report's paragraph on scales not analysed (none: nothing)."""
    if table is None or table.empty:
        return []
    names = ", ".join(
        f"{html.escape(str(s))} (mean α {g['mean_alpha'].mean():.2f})"
        for s, g in table.groupby("scale", sort=True)
    )
    return [
        f"<p><b>Scales not analysed</b> (between-person α below the plan's reliability "
        f"minimum {minimum}, so no contrast of theirs counts in power): {names}. Per N, the "
        "share of replicates that dropped each:</p>",
        _table(table),
    ]


def _table(frame: pd.DataFrame) -> str:
    return frame.to_html(index=False, float_format=lambda x: f"{x:.3g}", border=0)


def write_report(
    folder: Path,
    protocol: Protocol,
    power: pd.DataFrame,
    effects: pd.DataFrame,
    dry_run: pd.DataFrame,
    *,
    cycle: int,
    manifest: Mapping[str, Any],
    cpu_s_per_participant: float,
    validation: str,
    dropped_scales: pd.DataFrame | None = None,
) -> Path:
    """Write ``power.png``, ``effects.png`` and ``report.html`` into ``folder``; the report.

    ``validation`` is the simulated model's validation in one line
    (:func:`labkit.design.validation.headline`): the report's first line of text.
    ``dropped_scales`` (:func:`labkit.design.power.dropped_scales_table`): the scales not
    analysed for failing the plan's reliability check, said right below the title.
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    figures = []
    if not power.empty:
        for make in (_power_figure, _effects_figure):
            fig = make(power if make is _power_figure else effects, folder)
            figures.append(_png(fig))
            plt.close(fig)
    balance = balance_table(power, cycle)
    plan = protocol.analysis
    head = html.escape(f"{protocol.name} ({protocol.id}): power of the planned contrasts")
    settings = ", ".join(f"{k} = {html.escape(str(v))}" for k, v in manifest.items())
    parts = [
        f"<!doctype html><html><head><meta charset='utf-8'><title>{head}</title>"
        "<style>body{font-family:sans-serif;max-width:70em;margin:2em auto}"
        "td,th{padding:2px 8px;text-align:right}</style></head><body>",
        f"<p class='validation'><b>{html.escape(validation)}</b></p>",
        f"<h1>{head}</h1>",
        *_dropped_scales(dropped_scales, plan.reliability_min),
        f"<p>Run: {settings}. Mean CPU per simulated participant: "
        f"{cpu_s_per_participant:.2f} s.</p>",
        "<p>Each replicate is a whole simulated study (enrolment in the counterbalanced order, "
        "every condition and task through the real trial loop on the virtual clock, the "
        "questionnaire after each condition) analysed with the protocol's plan: "
        f"{html.escape(plan.aggregate_statistic)} over tasks, one-way repeated-measures ANOVA "
        f"(omnibus: Greenhouse-Geisser p), post-hoc {html.escape(plan.posthoc_test)} with "
        f"{html.escape(plan.correction)} correction, α = {plan.significance}. Power is the "
        "fraction of replicates with p &lt; α, with a 95 % Wilson interval. Every study "
        "has fresh participants: a replicate's studies of different N share none.</p>",
    ]
    if figures:
        parts.append("<h2>Power against N</h2>")
        parts.append(f"<img src='data:image/png;base64,{figures[0]}' style='max-width:100%'>")
        parts.append("<h2>Estimated effect sizes at the largest N</h2>")
        parts.append(f"<img src='data:image/png;base64,{figures[1]}' style='max-width:100%'>")
    hypotheses = power[power["kind"] == "hypothesis"]
    if len(hypotheses):
        parts += [
            "<h2>The plan's hypotheses: power in the stated direction</h2>",
            f"<p>Each hypothesis counts as supported in a replicate when its paired "
            f"{html.escape(plan.posthoc_test)} test, corrected over the family of "
            f"{len(plan.hypotheses)} hypotheses ({html.escape(plan.family_correction)}), "
            f"has p &lt; α with the mean difference in the stated direction"
            f"{' and its measure’s omnibus test is significant' if plan.gate_by_omnibus else ''}"
            ". <code>wrong_sign</code> is the fraction significant the other way: a design "
            "powered in the wrong direction shows there, not as power.</p>",
            _table(hypotheses.drop(columns=["kind"])),
        ]
    parts += [
        "<h2>Power table (every contrast; the omnibus and pairs count either direction)</h2>",
        _table(power),
        "<h2>Which way the significant effects went</h2>",
        "<p>Power counts p &lt; α in either direction. Here each pair contrast's "
        "replicates are split by the sign of the estimated effect (X − Y, Hedges' g): a "
        "contrast that is powered only in the direction opposite to the hypothesis "
        "shows as <code>significant_negative</code> or <code>significant_positive"
        "</code> where the other was expected.</p>",
        _table(direction_table(effects)),
        f"<h2>Counterbalancing: N against a full cycle of {cycle} orders</h2>",
        "<p>An N that is not a multiple of the cycle leaves some orders more frequent "
        "than others. The simulated participant has no carry-over between conditions "
        "(no learning or fatigue across blocks), so in simulation the extra "
        "participants only add power (the gain per participant below); the cost of the "
        "order confound an unbalanced N adds in real data is not in the model and is "
        "not estimated here.</p>",
        _table(balance),
        "<h2>Dry run: per task and condition</h2>",
        _table(dry_run),
        "</body></html>",
    ]
    report = folder / "report.html"
    report.write_text("\n".join(parts), "utf-8")
    return report
