"""`labkit export`, `labkit analyze`, `labkit import`: a study folder to files and reports."""

from __future__ import annotations

from pathlib import Path

import typer

from labkit.cli._choices import ExportFormat
from labkit.cli._common import console, handle_errors

__all__ = ["register"]


def register(app: typer.Typer) -> None:
    """Add ``export``, ``analyze`` and the ``import`` group to ``app``."""

    @app.command("export")
    @handle_errors
    def export(
        study: Path = typer.Argument(..., help="The study folder."),
        fmt: ExportFormat = typer.Option(ExportFormat.CSV, "--format", help="File format."),
        out: Path | None = typer.Option(
            None, "--out", help="Output folder (default: the study's exports/)."
        ),
        per_condition: bool = typer.Option(
            False, "--per-condition", help="Also write one file per condition."
        ),
        samples: bool = typer.Option(
            False, "--samples", help="Also write the per-tick, prompt and frame streams."
        ),
        include_demographics: bool = typer.Option(
            False, "--include-demographics", help="Also write demographics (off by default)."
        ),
        include_notes: bool = typer.Option(
            False,
            "--include-notes",
            help="Also write the questionnaires' free-text comments and the experimenter's "
            "notes, each to its own file (off by default; never with --anonymise).",
        ),
        anonymise: bool = typer.Option(
            False,
            "--anonymise",
            help="Replace participant codes by pseudonyms (the key stays in the study "
            "folder's pseudonyms.json), and leave out notes, comments and exact timestamps "
            "(start times become minutes from the participant's first trial).",
        ),
    ) -> None:
        """Export one row per trial attempt with its measures, the questionnaire answers, and
        a Frictionless Data Package (datapackage.json) with a Markdown data dictionary."""
        from labkit.cli._progress import counted_progress
        from labkit.record.export import export_study

        left_out: list[str] = []
        with counted_progress(console, "export (trials read, files)") as update:
            paths = export_study(
                study,
                out or study / "exports",
                fmt=fmt.value,
                per_condition=per_condition,
                samples=samples,
                include_demographics=include_demographics,
                include_notes=include_notes,
                anonymise=anonymise,
                report=left_out.append,
                on_progress=update,
            )
        if left_out:
            console.print(
                "Left out of the analysis (the rows are exported, analysed = false):",
                markup=False,
                highlight=False,
            )
            for line in left_out:
                console.print(f"  {line}", markup=False, highlight=False)
        if include_notes and anonymise:
            console.print(
                "--anonymise leaves out notes and comments (asked for with --include-notes)",
                markup=False,
                highlight=False,
            )
        for path in paths:
            console.print(str(path), markup=False, highlight=False)

    @app.command("analyze")
    @handle_errors
    def analyze(
        study: Path = typer.Argument(..., help="The study folder."),
        out: Path | None = typer.Option(
            None, "--out", help="Report folder (default: the study's reports/analysis)."
        ),
        as_json: bool = typer.Option(False, "--json", help="Print every table as JSON."),
        include_notes: bool = typer.Option(
            False,
            "--include-notes",
            help="Quote the experimenter's notes and deviations in the report (they may "
            "identify a participant; off by default).",
        ),
        min_cell: int = typer.Option(
            5,
            "--min-cell",
            min=1,
            help="Smallest demographic count the report shows; smaller cells read '< N'.",
        ),
        anonymise: bool = typer.Option(
            False,
            "--anonymise",
            help="Show participants by the pseudonyms of `labkit export --anonymise`, "
            "in the notes' text too.",
        ),
    ) -> None:
        """Run the protocol's analysis plan; write the HTML/Markdown report and figures."""
        from labkit.cli._analysis_job import analyze_and_report

        analyze_and_report(
            study,
            out,
            as_json=as_json,
            include_notes=include_notes,
            min_cell=min_cell,
            anonymise=anonymise,
        )

    importers = typer.Typer(
        help="Import other studies' data as labkit studies.", no_args_is_help=True
    )
    app.add_typer(importers, name="import")

    @importers.command("mullen2021")
    @handle_errors
    def mullen2021(
        src: Path = typer.Argument(..., help="The original study's users/ folder."),
        study: Path = typer.Argument(
            ...,
            help="The new (or empty) study folder, e.g. studies/mullen2021 (git ignores studies/).",
        ),
        protocol: Path | None = typer.Option(
            None, "--protocol", help="Protocol (default: protocols/mullen2021-original.yaml)."
        ),
        only: list[str] | None = typer.Option(
            None, "--only", help="Import only this source folder (repeatable), e.g. user1."
        ),
    ) -> None:
        """Import the raw logs of Mullen et al. (RA-L 2021) into a new labkit study."""
        from labkit.record.importers import import_mullen2021

        report = import_mullen2021(
            src,
            study,
            protocol_path=protocol,
            participants=only or None,
            progress=lambda line: console.print(line, markup=False, highlight=False),
        )
        for name, reason in report.skipped.items():
            console.print(f"skipped {name}: {reason}", markup=False, highlight=False)
        console.print(
            f"imported {len(report.participants)} participants, {report.trials} "
            f"trials, {report.messages} messages into {report.study}",
            markup=False,
            highlight=False,
        )
