"""The fit report of ``labkit fit-model``: Markdown with its figure beside it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from labkit.design.fit import FIT_MEASURES, NEED_DRIVEN_FITTED, FitResult
from labkit.design.validation import DIRECTION_RATE, headline

__all__ = ["write_fit_report"]


def _figure(result: FitResult, folder: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    table = result.moments
    fig, axes = plt.subplots(
        2, len(FIT_MEASURES), figsize=(3.2 * len(FIT_MEASURES), 5.6), squeeze=False
    )
    for col, measure in enumerate(FIT_MEASURES):
        for row, statistic in enumerate(("mean", "sd")):
            ax = axes[row][col]
            part = table[(table["measure"] == measure) & (table["statistic"] == statistic)]
            x = np.arange(len(part))
            ax.errorbar(
                x - 0.1,
                part["observed"],
                yerr=1.96 * part["observed_se"],
                fmt="o",
                label="observed ±1.96 SE",
            )
            ax.plot(x + 0.1, part["simulated"], "s", label="simulated (fit)")
            ax.set_xticks(x, part["condition"], rotation=30, fontsize=7)
            ax.set_title(f"{measure}: {statistic}", fontsize=8)
            if row == 0 and col == 0:
                ax.legend(fontsize=6)
    fig.tight_layout()
    path = folder / "fit.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _markdown(frame: pd.DataFrame) -> str:
    columns = list(frame.columns)
    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    for row in frame.itertuples(index=False):
        cells = [f"{v:.3g}" if isinstance(v, float) else str(v) for v in row]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def write_fit_report(
    result: FitResult, folder: Path, *, study: str, budget: int, wall_s: float
) -> Path:
    """Write ``fit.md`` and ``fit.png`` into ``folder``; the Markdown file.

    Its first line is the model's validation (:func:`labkit.design.validation.headline`).
    """
    folder.mkdir(parents=True, exist_ok=True)
    figure = _figure(result, folder)
    params = pd.DataFrame(
        [
            {
                "parameter": s.name,
                "unit": NEED_DRIVEN_FITTED.get(s.name, ("", ""))[0],
                "range": (
                    f"{result.spread[s.name].min:g}-{result.spread[s.name].max:g}"
                    if s.name in result.spread
                    else ""
                ),
                "estimate": result.estimate.get(s.name, np.nan),
                "se": s.se,
                "status": s.status,
                "reason": s.reason,
                "source of the range": NEED_DRIVEN_FITTED.get(s.name, ("", ""))[1],
            }
            for s in result.identification
        ]
    )
    validation = result.validation
    moments = result.moments
    floored = moments[moments["se_used"] != moments["observed_se"]]
    counted = int((moments["observed"].notna() & (moments["se_used"] > 0)).sum())
    parts = [
        headline(validation, "the fit ran no validation"),
        "",
        f"# Fit of the simulated participant to {study}",
        "",
        "## Validation",
        "",
    ]
    if validation is not None:
        parts += [
            f"- In-sample J = {validation.j:.1f} over {validation.moments} moments; its null "
            f"distribution from {validation.bootstrap} studies of the observed size simulated "
            f"at the estimate (fresh participants, J of each against the fitted moments): "
            f"median {np.nanmedian(result.bootstrap_j):.1f}, observed at the "
            f"{validation.j_percentile:.0f}th percentile, p = {validation.j_p:.3g}.",
            (
                f"- Held-out J = {validation.heldout_j:.1f} (mean over {validation.folds} "
                f"folds; each fold fitted on the other participants with a reduced budget of "
                f"{result.fold_budget} simulated studies): "
                f"{validation.heldout_percentile:.0f}th percentile of the same studies cut to "
                f"the fold's size, p = {validation.heldout_p:.3g}."
                if validation.folds
                else "- No held-out check (fewer than 4 participants, or --folds 0)."
            ),
            f"- The paper's directions (the protocol's `analysis.hypotheses`), share of the "
            f"{validation.bootstrap} simulated studies in which each holds (reproduced at "
            f"≥ {DIRECTION_RATE:.0%}):",
            "",
            _markdown(
                pd.DataFrame(
                    [
                        {
                            "hypothesis": d.text,
                            "measure": d.measure,
                            "simulated": d.rate,
                            "observed holds": "—" if d.observed is None else str(d.observed),
                            "reproduced": "yes" if d.reproduced else "no",
                        }
                        for d in validation.directions
                    ],
                    columns=["hypothesis", "measure", "simulated", "observed holds", "reproduced"],
                )
            ),
            "",
        ]
    parts += [
        "## The fit",
        "",
        f"Protocol `{result.protocol_id}` (sha256 {result.protocol_sha256[:12]}…, the one "
        "simulated); simulated method of moments (labkit.design.fit), "
        f"budget {budget} simulated studies, {result.evaluations} run for the main fit "
        f"(its best point and Jacobian included), {wall_s:.0f} s wall. Objective J = "
        f"{result.objective:.1f} over {counted} moments (a perfect model averages J ≈ 1 per "
        f"moment); {len(floored)} of them had a zero SE and count with its floor (see "
        "`labkit.design.fit.floor_se`)"
        + (": " + ", ".join(_moment_names(floored)) if len(floored) else "")
        + ".",
        "",
        "## Parameters (population means; `spread_factor` scales every between-participant SD)",
        "",
        _markdown(params),
        "",
        "Standard errors (asymptotic SMM covariance, forward-difference Jacobian) are given only "
        "for identified interior parameters; one at (or within 1 % of) a bound, that moves no "
        "moment, or whose effect is collinear with others' has none, and its reason says which "
        "(labkit.design.identification).",
        "",
        "## Observed vs simulated, per condition and measure",
        "",
        f"![observed vs simulated]({figure.name})",
        "",
        _markdown(
            moments[
                [
                    "condition",
                    "measure",
                    "statistic",
                    "observed",
                    "observed_se",
                    "se_used",
                    "simulated",
                    "z",
                ]
            ]
        ),
        "",
    ]
    if len(result.heldout):
        parts += [
            "## Held-out folds",
            "",
            "J of each fold's fit on its training participants and on the held-out ones (`test`).",
            "",
            _markdown(result.heldout),
            "",
        ]
    parts += ["## What the model does not reproduce", ""]
    parts += [f"- {m}" for m in result.messages] or ["- nothing beyond 3 SE"]
    path = folder / "fit.md"
    path.write_text("\n".join(parts) + "\n", "utf-8")
    return path


def _moment_names(rows: pd.DataFrame) -> list[str]:
    return [f"{r.condition} {r.measure} {r.statistic}" for r in rows.itertuples(index=False)]
