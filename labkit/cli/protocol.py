"""`labkit protocol`: check a study protocol and show what it defines."""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

import typer
from rich.console import Console

from labkit.cli._common import EXIT_ERROR, console, err_console, handle_errors, protocol_file
from labkit.errors import ProtocolError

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
        for f in (*p.within_factors, p.between_factor) if p.design_within else ():
            if f is not None:
                levels = ", ".join(f"{level.id} ({level.name})" for level in f.levels)
                say(console, f"  {f.kind} factor {f.id} ({f.name}): {levels}")
        for c in p.conditions:
            sets = [f"{k} {v:g}" for k, v in c.autonomy_overrides]
            sets += [f"tasks {', '.join(c.task_ids)}"] if c.task_ids is not None else []
            sets += [f"distractor {k} {v}" for k, v in c.distractor_overrides]
            extra = f"; {'; '.join(sets)}" if sets else ""
            say(
                console,
                f"  condition {c.id} ({c.name}): {', '.join(c.channels) or 'none'}{extra}",
            )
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
            f"({', '.join(s.id for s in q.scales)})"
            + (f"; instruments {', '.join(q.instrument_ids)}" if q.instrument_ids else ""),
        )

    @sub.command("new")
    @handle_errors
    def new(
        file: Path = typer.Argument(..., help="The protocol file to write, e.g. my-study.yaml."),
        source: str = typer.Option(
            "demo-quick",
            "--from",
            help="The protocol to start from: a bundled name (demo-quick, mullen2021, "
            "mullen2021-original) or a YAML file.",
        ),
        protocol_id: str = typer.Option(
            "", "--id", help="The new protocol's id (default: from the file's name)."
        ),
        name: str = typer.Option("", "--name", help="The new protocol's name (default: its id)."),
        force: bool = typer.Option(False, "--force", help="Replace FILE if it exists."),
    ) -> None:
        """Write a starting protocol for a new study, named for it and checked.

        The file is a copy of the --from protocol with the new id and name, a comment above
        each section saying what it is, and a first line naming the protocol JSON Schema, so
        an editor with YAML support completes and checks the keys.
        """
        from labkit.bundled import schema_file
        from labkit.protocol.authoring import protocol_id_from_stem, starting_protocol
        from labkit.protocol.model import validate_protocol
        from labkit.protocol.schema import protocol_schema
        from labkit.record.atomic import write_atomic

        if file.suffix not in (".yaml", ".yml"):
            raise ProtocolError(
                f"expected a protocol file ending in .yaml or .yml, found {str(file)!r}; "
                f"give e.g. {file.with_suffix('.yaml')}"
            )
        if file.exists() and not force:
            raise ProtocolError(f"{file} exists; give another name, or --force to replace it")
        new_id = protocol_id or protocol_id_from_stem(file.stem)
        if not new_id:
            raise ProtocolError(
                f"cannot make a protocol id from the file name {file.name!r}; give one "
                f"with --id (a lowercase letter, then letters, digits, '-' or '_')"
            )
        id_pattern = protocol_schema()["properties"]["id"]["pattern"]
        if not re.fullmatch(id_pattern, new_id):
            raise ProtocolError(
                f"expected a protocol id matching {id_pattern} (a lowercase letter, then "
                f"letters, digits, '-' or '_'), found {new_id!r}; give another with --id"
            )
        source_path = protocol_file(source)
        try:
            source_text = source_path.read_text(encoding="utf-8")
        except OSError as error:
            raise ProtocolError(
                f"cannot read the protocol to start from, {source_path}: {error.strerror}"
            ) from None
        descriptions = {
            key: prop["description"]
            for key, prop in protocol_schema()["properties"].items()
            if isinstance(prop, dict) and isinstance(prop.get("description"), str)
        }
        text = starting_protocol(
            source_text,
            new_id=new_id,
            new_name=name or new_id,
            schema_uri=schema_file("protocol.schema").resolve().as_uri(),
            source=source,
            descriptions=descriptions,
        )
        file.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(file, text.encode("utf-8"))
        problems = validate_protocol(file)
        for problem in problems:
            say(err_console, str(problem))
        if problems:
            say(err_console, f"wrote {file}, but it has {len(problems)} problem(s): fix them")
            raise typer.Exit(EXIT_ERROR)
        say(console, f"wrote {file} (protocol {new_id}, from {source}): valid")
        quoted = shlex.quote(str(file))
        say(console, "next: edit it, then")
        say(console, f"  labkit protocol validate {quoted}")
        say(console, f"  labkit study init pilot-study --protocol {quoted}")
        say(console, "  labkit participant add pilot-study S01 --consent")
        say(console, "  labkit session run pilot-study S01 --participant sim")

    @sub.command("schema")
    @handle_errors
    def schema(
        as_uri: bool = typer.Option(False, "--uri", help="Print a file:// URI, not a path."),
    ) -> None:
        """Print where the protocol JSON Schema is, for an editor's YAML settings.

        A protocol whose first line is ``# yaml-language-server: $schema=<this>`` is
        completed and checked by editors with YAML support (`labkit protocol new` writes it).
        """
        from labkit.bundled import schema_file

        path = schema_file("protocol.schema").resolve()
        say(console, path.as_uri() if as_uri else str(path))
