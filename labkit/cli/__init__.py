"""The ``labkit`` command line: a thin layer over the library.

Each area registers its commands from its own module (``register(app)``); a command parses its
options, calls one library function and maps :class:`~labkit.errors.LabkitError` to a clean
exit (see :func:`labkit.cli._common.handle_errors`). Heavy libraries are imported inside the
commands so that ``labkit --help`` stays fast.
"""

from __future__ import annotations

import importlib

import typer

from labkit import __version__

__all__ = ["app", "main"]

app = typer.Typer(
    name="labkit",
    help="Run, record and analyse shared-autonomy human-robot-interaction user studies.",
    no_args_is_help=True,
    add_completion=True,
    pretty_exceptions_show_locals=False,
)

#: Modules of ``labkit.cli`` that register commands, in the order ``--help`` lists them.
COMMAND_MODULES = (
    "demo",
    "design",
    "study",
    "participant",
    "session",
    "devices",
    "wristband",
    "live",
    "protocol",
    "plugins",
    "record",
    "analysis",
    "bench",
)


def _version(value: bool) -> None:
    if value:
        typer.echo(f"labkit {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: bool = typer.Option(
        False, "--version", callback=_version, is_eager=True, help="Print the version and exit."
    ),
) -> None:
    """Run, record and analyse shared-autonomy human-robot-interaction user studies."""


for _name in COMMAND_MODULES:
    importlib.import_module(f"labkit.cli.{_name}").register(app)


def main() -> None:
    """Entry point of the ``labkit`` console script."""
    app()
