"""``labkit plugins list``: the installed feedback channels and robot backends."""

from __future__ import annotations

import json

import typer

from labkit.cli._common import EXIT_ERROR, console, err_console

__all__ = ["register"]


def register(app: typer.Typer) -> None:
    """Add the ``plugins`` commands to ``app``."""
    sub = typer.Typer(
        help="The installed plugins (entry points labkit.channels, labkit.robots).",
        no_args_is_help=True,
    )
    app.add_typer(sub, name="plugins")

    @sub.command("list")
    def list_(
        as_json: bool = typer.Option(
            False,
            "--json",
            help='Print [{"name", "kind", "package", "version", "module", "target", "loads", '
            '"error"}].',
        ),
    ) -> None:
        """List every installed plugin, labkit's own included, loading each to check it.

        A plugin that fails to import is listed with its error and the others still load;
        the exit status is then 2.
        """
        from labkit.plugins import plugin_rows

        rows = plugin_rows()
        if as_json:
            typer.echo(json.dumps([row.as_dict() for row in rows], indent=2))
        else:
            cells = [
                (r.info.kind, r.info.name, f"{r.info.package} {r.info.version}", r.info.target)
                for r in rows
            ]
            widths = [max(len(c[i]) for c in cells) for i in range(3)] if cells else [0, 0, 0]
            for kind, name, package, target in cells:
                line = f"{kind:<{widths[0]}}  {name:<{widths[1]}}  {package:<{widths[2]}}  {target}"
                console.print(line, markup=False, highlight=False, soft_wrap=True)
            for row in rows:
                if row.error:
                    err_console.print(
                        f"error: {row.error}", markup=False, highlight=False, soft_wrap=True
                    )
        if any(row.error for row in rows):
            raise typer.Exit(EXIT_ERROR)
