"""The analysis step shared by ``labkit analyze`` and ``labkit demo``: run the plan, report."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from labkit.cli._common import console

__all__ = ["analyse_and_report"]


def analyse_and_report(study: Path, out: Path | None, *, as_json: bool = False) -> Any:
    """Run the study's analysis plan, write its report and figures, print the main table.

    Returns the report's files (``analysis.report.ReportFiles``).
    """
    import typer

    from analysis.pipeline import analyse_study
    from analysis.report import main_table, tables_json, write_report

    result = analyse_study(study)
    files = write_report(result, out or Path(study) / "reports" / "analysis")
    if as_json:
        typer.echo(tables_json(result))
        return files
    # typer.echo, not rich: the table is wider than rich's default 80 columns would wrap.
    typer.echo(main_table(result).round(4).to_string(index=False))
    console.print(f"report: {files.html}", markup=False, highlight=False)
    return files
