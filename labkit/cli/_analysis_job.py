"""The analysis step shared by ``labkit analyze`` and ``labkit demo``: run the plan, report."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from labkit.cli._common import console

__all__ = ["analyze_and_report"]


def analyze_and_report(
    study: Path,
    out: Path | None,
    *,
    as_json: bool = False,
    include_notes: bool = False,
    min_cell: int = 5,
    anonymise: bool = False,
) -> Any:
    """Run the study's analysis plan, write its report and figures, print the main tables.

    The console shows, per measure, the condition means, F with its df and the
    Greenhouse–Geisser corrected p, then the post-hoc pairs with the plan's corrected p; for
    a two-way or mixed design one row per measure × effect (both main effects and their
    interaction), then the planned pairs with the level each simple effect is taken at.
    Returns the report's files (``analysis.report.ReportFiles``). ``anonymise`` shows every
    participant by the pseudonym the anonymised export gives them. The progress goes to
    stderr with ``--json`` (stdout is the JSON), else to the console.
    """
    import typer

    from analysis.hypotheses import hypotheses_summary
    from analysis.pipeline import analyze_study
    from analysis.report import (
        hypotheses_console_table,
        main_table,
        posthoc_console_table,
        tables_json,
        write_report,
    )
    from analysis.table_format import console_table
    from labkit.cli._common import err_console
    from labkit.cli._progress import counted_progress

    progress_console = err_console if as_json else console

    pseudonyms = None
    if anonymise:
        from labkit.record.pseudonyms import study_pseudonyms

        pseudonyms = study_pseudonyms(study)
    # One count: the trials read and the statistics (analyze_study's steps), then the report.
    with counted_progress(progress_console, "analysis (trials, statistics, report)") as update:
        steps = [1]

        def analysed(done: int, total: int) -> None:
            steps[0] = total + 1
            update(done, steps[0])

        result = analyze_study(
            study,
            include_notes=include_notes,
            min_cell=min_cell,
            pseudonyms=pseudonyms,
            on_progress=analysed,
        )
        files = write_report(result, out or Path(study) / "reports" / "analysis")
        update(steps[0], steps[0])
    if as_json:
        typer.echo(tables_json(result))
        return files
    if result.context.get("simulated"):
        typer.echo("SIMULATED DATA (simulated participants): not measured on people.")
    # typer.echo, not rich: the table is wider than rich's default 80 columns would wrap. The
    # cells are the report's (console_table formats them as the HTML and Markdown do).
    typer.echo(console_table(main_table(result)))
    for message in result.messages:  # what was skipped or averaged, and why
        typer.echo(f"note: {message}")
    pairs = posthoc_console_table(result)
    if len(pairs):
        typer.echo("")
        typer.echo(console_table(pairs))
    if len(result.hypotheses):
        typer.echo("")
        typer.echo(console_table(hypotheses_console_table(result)))
        typer.echo(hypotheses_summary(result.hypotheses))
    console.print(f"report: {files.html}", markup=False, highlight=False)
    return files
