"""The ``labkit`` command line: a thin layer over the library.

Each area registers its commands from its own module (``register(app)``); a command parses its
options, calls one library function and maps :class:`~labkit.errors.LabkitError` to a clean
exit (see :func:`labkit.cli._common.handle_errors`). Heavy libraries are imported inside the
commands so that ``labkit --help`` stays fast.
"""

from __future__ import annotations

import importlib
import inspect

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


def _one_line_paragraphs(text: str) -> str:
    """A docstring's paragraphs, each joined into one line.

    Typer joins the lines of a help text's first paragraph but keeps the source's line breaks
    in the others, which rich then wraps again at the terminal's width (ragged lines at 80
    columns, short ones at 120). Joined, every paragraph is wrapped once, to the terminal.
    """
    return "\n\n".join(" ".join(part.split()) for part in inspect.cleandoc(text).split("\n\n"))


def _unwrap_help(group: typer.Typer) -> None:
    """Give every command of ``group`` (and of its subgroups) its docstring as one-line
    paragraphs (:func:`_one_line_paragraphs`), unless it was given a ``help=``."""
    for command in group.registered_commands:
        if command.help is None and command.callback is not None and command.callback.__doc__:
            command.help = _one_line_paragraphs(command.callback.__doc__)
    for sub in group.registered_groups:
        if sub.typer_instance is not None:
            _unwrap_help(sub.typer_instance)


for _name in COMMAND_MODULES:
    importlib.import_module(f"labkit.cli.{_name}").register(app)
_unwrap_help(app)


def main() -> None:
    """Entry point of the ``labkit`` console script."""
    app()
