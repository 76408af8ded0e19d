"""`labkit recover` and `labkit audit`: repair a damaged trial file; check a whole study."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from labkit.cli._common import console, handle_errors

__all__ = ["register"]


def _span(first_ns: int | None, last_ns: int | None) -> str:
    if first_ns is None or last_ns is None:
        return "no messages"
    return f"log_time {first_ns} .. {last_ns} ns ({(last_ns - first_ns) / 1e9:.3f} s)"


def register(app: typer.Typer) -> None:
    """Add ``recover`` and ``audit`` to ``app``."""

    @app.command("recover")
    @handle_errors
    def recover(
        file: Path = typer.Argument(..., help="A truncated or damaged MCAP file (not modified)."),
        out: Path | None = typer.Option(
            None, "--out", help="Where to write the rebuilt file (default FILE.recovered.mcap)."
        ),
    ) -> None:
        """Rebuild a complete, indexed MCAP from a damaged one, keeping every intact message."""
        from labkit.record.recover import recover as run

        report = run(file, out)

        def say(text: str) -> None:
            console.print(text, markup=False, highlight=False, soft_wrap=True)

        if report.complete_before:
            say(f"{file} was already complete and valid; copied to {report.output}")
        span = _span(report.first_log_time_ns, report.last_log_time_ns)
        say(f"recovered {report.message_count} messages, {span}")
        for topic, count in report.message_counts.items():
            say(f"  {topic:<24} {count}")
        for start_ns, end_ns, detail in report.lost_chunks:
            say(f"lost a chunk spanning {_span(start_ns, end_ns)}: {detail}")
        if report.unreadable_bytes:
            say(f"could not read {report.unreadable_bytes} bytes")
        for problem in report.problems:
            say(f"  problem: {problem}")
        say(f"wrote {report.output} (sha256 {report.sha256})")

    @app.command("audit")
    @handle_errors
    def audit(
        study: Path = typer.Argument(..., help="The study folder."),
        trial: int | None = typer.Option(None, "--trial", help="Audit only this trial id."),
        as_json: bool = typer.Option(False, "--json", help="Print the findings as JSON."),
    ) -> None:
        """Check every trial's file against the ledger and protocol; exit 1 on any error."""
        from rich.table import Table

        from labkit.record.audit import audit_study

        report = audit_study(study, trial_id=trial)
        if as_json:
            typer.echo(json.dumps(report.as_dict(), indent=2))
        else:
            table = Table(title=f"audit of {report.study}")
            for column in ("trial", "state", "file", "messages", "findings"):
                table.add_column(column)
            for p in report.problems:
                table.add_row("study", "", "", "", f"{p.severity} {p.code}: {p.detail}")
            for t in report.trials:
                findings = "\n".join(f"{p.severity} {p.code}: {p.detail}" for p in t.problems)
                table.add_row(
                    str(t.trial),
                    t.state or "",
                    t.file or "",
                    str(sum(t.channels.values())),
                    findings or "ok",
                )
            console.print(table)
            console.print("OK: no errors" if report.ok else "ERRORS found", markup=False)
        if not report.ok:
            raise typer.Exit(1)
