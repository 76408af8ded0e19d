"""The fit report of ``labkit fit-model``: Markdown with its figure beside it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from labkit.design.fit import FIT_MEASURES, FitResult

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
    """Write ``fit.md`` and ``fit.png`` into ``folder``; the Markdown file."""
    folder.mkdir(parents=True, exist_ok=True)
    figure = _figure(result, folder)
    params = pd.DataFrame(
        [
            {"parameter": k, "estimate": v, "se": result.stderr.get(k, np.nan)}
            for k, v in result.estimate.items()
        ]
    )
    parts = [
        f"# Fit of the simulated participant to {study}",
        "",
        f"Protocol `{result.protocol_id}` (sha256 {result.protocol_sha256[:12]}…, the one "
        "simulated); simulated method of moments (labkit.design.fit), "
        f"budget {budget} simulated studies, {result.evaluations} run in all (held-out fit "
        f"and standard errors included), {wall_s:.0f} s wall. Objective J = "
        f"{result.objective:.1f} over {int(result.moments['observed'].notna().sum())} "
        "moments (a perfect model averages J ≈ 1 per moment).",
        "",
        "## Parameters (population means; `spread_factor` scales every between-participant SD)",
        "",
        _markdown(params),
        "",
        "Standard errors: asymptotic SMM covariance from a forward-difference Jacobian; "
        "a parameter the moments barely move has a huge or undefined SE (not identified).",
        "",
        "## Observed vs simulated, per condition and measure",
        "",
        f"![observed vs simulated]({figure.name})",
        "",
        _markdown(
            result.moments[
                ["condition", "measure", "statistic", "observed", "observed_se", "simulated", "z"]
            ]
        ),
        "",
    ]
    if len(result.heldout):
        held = result.heldout
        parts += [
            "## Held-out check",
            "",
            f"Fitted on {', '.join(held.attrs.get('train', []))}; predicting "
            f"{', '.join(held.attrs.get('test', []))}. J per moment, in sample vs held out: "
            f"{np.nanmean(held['train_terms']):.2f} vs {np.nanmean(held['heldout_terms']):.2f}.",
            "",
            _markdown(held),
            "",
        ]
    parts += ["## What the model does not reproduce", ""]
    parts += [f"- {m}" for m in result.messages] or ["- nothing beyond 3 SE"]
    path = folder / "fit.md"
    path.write_text("\n".join(parts) + "\n", "utf-8")
    return path
