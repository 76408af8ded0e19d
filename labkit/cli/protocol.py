"""`labkit protocol`: check a study protocol and show what it defines."""

from __future__ import annotations

import json

import typer
from rich.console import Console

from labkit.cli._common import EXIT_ERROR, console, err_console, handle_errors, protocol_file

__all__ = ["register"]


def say(target: Console, text: str) -> None:
    """Print ``text`` verbatim: no markup, no highlighting, no wrapping (lines stay greppable)."""
    target.print(text, markup=False, highlight=False, soft_wrap=True)


def register(app: typer.Typer) -> None:
    """Add the ``protocol`` commands to ``app``."""
    sub = typer.Typer(help="Validate and inspect study protocols (YAML).", no_args_is_help=True)
    app.add_typer(sub, name="protocol")

    @sub.command("validate")
    @handle_errors
    def validate(
        file: str = typer.Argument(
            ..., help="The protocol YAML file to check, or the name of a bundled one."
        ),
        as_json: bool = typer.Option(
            False,
            "--json",
            help='Print {"ok": bool, "file", "problems": [{"path", "line", '
            '"expected", "found", "message"}]}.',
        ),
    ) -> None:
        """Check a protocol file; print each located problem and exit 2 if there are any."""
        from labkit.protocol.model import validate_protocol

        path = protocol_file(file)
        problems = validate_protocol(path)
        if as_json:
            typer.echo(
                json.dumps(
                    {
                        "ok": not problems,
                        "file": str(path),
                        "problems": [
                            {
                                "path": p.key_path,
                                "line": p.line,
                                "expected": p.expected,
                                "found": p.found,
                                "message": p.message,
                            }
                            for p in problems
                        ],
                    },
                    indent=2,
                )
            )
            if problems:
                raise typer.Exit(EXIT_ERROR)
            return
        for problem in problems:
            say(err_console, str(problem))
        if problems:
            say(err_console, f"{file}: {len(problems)} problem(s)")
            raise typer.Exit(EXIT_ERROR)
        say(console, f"{file}: valid")

    @sub.command("show")
    @handle_errors
    def show(
        file: str = typer.Argument(
            ..., help="A protocol YAML file, or the name of a bundled one (mullen2021, demo-quick)."
        ),
    ) -> None:
        """Summarise a protocol: conditions, tasks, autonomy parameters and its hash."""
        from labkit.protocol.model import load_protocol

        p = load_protocol(protocol_file(file))
        a = p.autonomy
        say(console, f"{p.id} v{p.version}: {p.name}")
        say(console, f"  sha256 {p.sha256}")
        say(
            console,
            f"  control {p.control_rate_hz:g} Hz; alpha {a.alpha:g}, beta {a.beta:g} per "
            f"update = {a.evidence_rate_per_s:g} per s, horizon {a.horizon_s:g} s, max speed "
            f"{a.max_speed:g} m/s, sigma {a.sigma:g}, refractory {a.refractory_s:g} s",
        )
        for c in p.conditions:
            say(console, f"  condition {c.id} ({c.name}): {', '.join(c.channels) or 'none'}")
        for t in p.tasks:
            say(
                console,
                f"  task {t.id} ({t.name}): state {','.join(t.state)}; {len(t.goals)} "
                f"{'moving ' if t.moving_goals else ''}goals, true {t.true_goal}; prompts "
                f"{', '.join(t.prompt_ids)}; limit {t.time_limit_s:g} s",
            )
        q = p.questionnaire
        say(
            console,
            f"  questionnaire: {len(q.items)} items in {len(q.scales)} scales "
            f"({', '.join(s.id for s in q.scales)})",
        )
