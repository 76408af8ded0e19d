"""`labkit protocol new`: a starting protocol that is valid, renamed, and names its schema."""

from __future__ import annotations

import json
from pathlib import Path
from urllib.parse import unquote, urlparse

import jsonschema
import pytest
import yaml
from typer.testing import CliRunner

from labkit.cli import app
from labkit.protocol.authoring import SCHEMA_DIRECTIVE
from labkit.protocol.model import bundled_protocol, bundled_protocol_names

runner = CliRunner()


def _new(*args: str) -> tuple[int, str]:
    result = runner.invoke(app, ["protocol", "new", *args])
    return result.exit_code, result.output


@pytest.mark.parametrize("source", bundled_protocol_names())
def test_a_new_protocol_is_its_source_renamed_and_names_the_schema(
    tmp_path: Path, source: str
) -> None:
    target = tmp_path / "lab" / "Pilot Study.yaml"
    code, output = _new(str(target), "--from", source, "--name", "Pilot: yes")
    assert code == 0, output
    assert "valid" in output

    text = target.read_text(encoding="utf-8")
    first = text.splitlines()[0]
    assert first.startswith(SCHEMA_DIRECTIVE)
    schema_path = Path(unquote(urlparse(first.removeprefix(SCHEMA_DIRECTIVE)).path))
    schema = json.loads(schema_path.read_text(encoding="utf-8"))

    new = yaml.safe_load(text)
    old = yaml.safe_load(bundled_protocol(source).read_text(encoding="utf-8"))
    assert new["id"] == "pilot-study"
    assert new["name"] == "Pilot: yes"  # quoted, so it reads back as the string given
    assert {k: v for k, v in new.items() if k not in ("id", "name")} == {
        k: v for k, v in old.items() if k not in ("id", "name")
    }
    # What an editor does with the schema line: the file passes the schema it names.
    jsonschema.Draft202012Validator(schema).validate(new)
    # Each section the schema describes is explained by a comment above it.
    described = [k for k, p in schema["properties"].items() if "description" in p and k in new]
    lines = text.splitlines()
    for key in described:
        at = next(i for i, line in enumerate(lines) if line.startswith(f"{key}:"))
        assert lines[at - 1].startswith("#"), f"no comment above {key}"


def test_an_existing_file_is_kept_unless_forced(tmp_path: Path) -> None:
    target = tmp_path / "mine.yaml"
    target.write_text("id: mine\n", encoding="utf-8")
    code, output = _new(str(target))
    assert code == 2
    assert "exists" in output and "--force" in output
    assert target.read_text(encoding="utf-8") == "id: mine\n"

    code, output = _new(str(target), "--force")
    assert code == 0, output
    assert yaml.safe_load(target.read_text(encoding="utf-8"))["id"] == "mine"


@pytest.mark.parametrize(
    ("name", "args", "message"),
    [
        ("notes.txt", (), "ending in .yaml or .yml"),
        ("2024.yaml", (), "give one with --id"),
        ("p.yaml", ("--from", "no-such-protocol"), "no bundled protocol"),
        ("p.yaml", ("--id", "Bad Id"), "expected a protocol id matching"),
    ],
)
def test_bad_input_is_refused_with_what_to_do(
    tmp_path: Path, name: str, args: tuple[str, ...], message: str
) -> None:
    code, output = _new(str(tmp_path / name), *args)
    assert code == 2
    assert message in output
    assert "Traceback" not in output
    assert not (tmp_path / name).exists()  # nothing half made


def test_protocol_schema_prints_the_file_the_new_protocols_name(tmp_path: Path) -> None:
    result = runner.invoke(app, ["protocol", "schema", "--uri"])
    assert result.exit_code == 0
    _new(str(tmp_path / "p.yaml"))
    first = (tmp_path / "p.yaml").read_text(encoding="utf-8").splitlines()[0]
    assert first == SCHEMA_DIRECTIVE + result.output.strip()
