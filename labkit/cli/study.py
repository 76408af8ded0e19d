"""`labkit study`: create a study folder (its layout, database and protocol)."""

from __future__ import annotations

from pathlib import Path

import typer

from labkit.cli._common import console, handle_errors, protocol_file

__all__ = ["register"]


def register(app: typer.Typer) -> None:
    """Add the ``study`` commands to ``app``."""
    sub = typer.Typer(help="Create and inspect study folders.", no_args_is_help=True)
    app.add_typer(sub, name="study")

    @sub.command("init")
    @handle_errors
    def init(
        folder: Path = typer.Argument(..., help="The new (or empty) study folder."),
        protocol: str = typer.Option(
            ...,
            "--protocol",
            help="The study's protocol: a YAML file, or the name of a "
            "bundled one (mullen2021, demo-quick).",
        ),
        db: str | None = typer.Option(
            None,
            "--db",
            help="SQLAlchemy URL of the database (default: SQLite study.db in "
            "the folder), e.g. postgresql+psycopg://user@host/db.",
        ),
        name: str | None = typer.Option(None, "--name", help="Study name (default: folder's)."),
    ) -> None:
        """Create a study: study.db, recordings/, exports/, reports/, the protocol and its hash.

        The study is built in a hidden folder and renamed into place when complete, so an
        interrupted init leaves nothing half-made; running it again completes it (and says so
        when the same study already exists).
        """
        from labkit.record.study_folder import create_study

        with create_study(
            folder, protocol_file(protocol), db_url=db, name=name, exist_ok=True
        ) as ledger:
            stored = ledger.protocol()
            study = ledger.study()
            existed = ledger.existed
        what = "study already exists, unchanged:" if existed else "created study"
        console.print(f"{what} {study.name!r} in {folder}", markup=False, highlight=False)
        console.print(
            f"  protocol {stored.name} sha256 {stored.sha256}", markup=False, highlight=False
        )
        console.print(f"  database {db or folder / 'study.db'}", markup=False, highlight=False)
