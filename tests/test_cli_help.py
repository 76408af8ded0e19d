"""Every command's ``--help``, rendered as a user sees it at 80 and 120 columns: the choices of
each closed-set option are listed, the help is wrapped once (to the terminal, not also at the
source's line breaks), and ``participant withdraw`` says it stops a running session."""

from __future__ import annotations

import enum
import itertools
import typing
from collections.abc import Iterator
from typing import Any

import pytest
import typer
from typer.testing import CliRunner

from labkit.cli import app
from labkit.protocol.demographics import DEFAULT_DEMOGRAPHICS

WIDTHS = (80, 120)


def _commands(command: Any, path: tuple[str, ...] = ()) -> Iterator[tuple[tuple[str, ...], Any]]:
    yield path, command
    for name, sub in getattr(command, "commands", {}).items():
        yield from _commands(sub, (*path, name))


COMMANDS = list(_commands(typer.main.get_command(app)))
PARAMS = [pytest.param(path, command, id=" ".join(path) or "labkit") for path, command in COMMANDS]


def _help(path: tuple[str, ...], width: int) -> str:
    result = CliRunner().invoke(
        app, [*path, "--help"], env={"COLUMNS": str(width)}, terminal_width=width
    )
    assert result.exit_code == 0, result.output
    return result.output


def _choices(command: Any) -> Iterator[tuple[str, tuple[str, ...]]]:
    """Each option of ``command`` that takes one of a closed set of values, with the set."""
    for param in command.params:
        names = [n for n in param.opts if n.startswith("--")]
        if not names:
            continue
        annotation = getattr(getattr(param, "type_descriptor", None), "annotation", None)
        for kind in (annotation, *typing.get_args(annotation)):
            if isinstance(kind, type) and issubclass(kind, enum.Enum):
                yield names[0], tuple(str(member.value) for member in kind)
        # The demographic questions: the protocol checks them, the help lists the default's.
        field = DEFAULT_DEMOGRAPHICS.get(names[0][2:].replace("-", "_"))
        if field is not None and field.choices:
            yield names[0], field.choices


def _option_block(text: str, option: str) -> str:
    """The metavar and the help of ``option`` in a rendered help, each read whole.

    The metavar is read down its own column, where rich folds one wider than the column
    (``<sim|pybullet|fr`` over ``anka>``).
    """
    lines = text.splitlines()
    start = next(i for i, line in enumerate(lines) if f" {option} " in line)
    end = next(
        (
            j
            for j in range(start + 1, len(lines))
            if lines[j].lstrip("│ ").startswith("-") or lines[j].startswith("╰")
        ),
        len(lines),
    )
    rows = lines[start:end]
    first = rows[0]
    left = min(
        (i for i in (first.find(" <"), first.find(" [")) if i > first.find(option)), default=-1
    )
    metavar = ""
    if left >= 0:
        right = first.find("  ", left + 1)
        for row in rows:
            metavar += row[left + 1 : right].strip()
            if metavar.endswith((">", "]")):
                break
    return metavar + " " + " ".join(line.strip("│ ") for line in rows)


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize(("path", "command"), PARAMS)
def test_every_closed_set_option_lists_its_choices(path, command, width) -> None:
    text = _help(path, width)
    for option, choices in _choices(command):
        block = _option_block(text, option)
        missing = [c for c in choices if c not in block]
        assert not missing, f"{' '.join(path)} {option} does not show {missing}: {block}"


def _paragraph_lines(text: str) -> list[list[str]]:
    """The description's paragraphs (between the usage line and the first panel), as lines."""
    head = text.split("╭")[0].splitlines()
    body = [line.strip() for line in head if "Usage:" not in line]
    paragraphs: list[list[str]] = [[]]
    for line in body:
        if line:
            paragraphs[-1].append(line)
        elif paragraphs[-1]:
            paragraphs.append([])
    return [p for p in paragraphs if p]


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize(("path", "command"), PARAMS)
def test_help_is_wrapped_to_the_terminal_only(path, command, width) -> None:
    # Wrapped once, greedily: a line ends early only when the next word would not fit.
    # A line broken in the source and wrapped again would be followed by a word that fits.
    usable = width - 2  # rich's margins
    for paragraph in _paragraph_lines(_help(path, width)):
        for line, following in itertools.pairwise(paragraph):
            word = following.split()[0]
            assert len(line) + 1 + len(word) > usable, (
                f"{' '.join(path)} at {width} columns: {line!r} ends before {word!r}, which fits"
            )


def test_withdraw_says_it_stops_a_running_session() -> None:
    for width in WIDTHS:
        text = " ".join(
            " ".join(p) for p in _paragraph_lines(_help(("participant", "withdraw"), width))
        )
        assert "stop their running session" in text, text


def test_the_checks_see_the_closed_sets() -> None:
    # The parametrised checks above look at these options (a check that found none would pass
    # without looking).
    found = {
        (" ".join(path), option) for path, command in COMMANDS for option, _ in _choices(command)
    }
    assert {
        ("participant add", "--robot-experience"),
        ("participant add", "--handedness"),
        ("export", "--format"),
        ("devices check", "--joystick"),
    } <= found
