"""`labkit protocol validate|show`: exit codes and located messages, never a traceback."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from labkit.cli import app

REPO = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("name", ["mullen2021.yaml", "demo-quick.yaml"])
def test_validate_shipped_protocols_exit_zero(name: str) -> None:
    result = CliRunner().invoke(app, ["protocol", "validate", str(REPO / "protocols" / name)])
    assert result.exit_code == 0, result.output
    assert "valid" in result.output


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ("", "the file is empty"),
        ("id: [oops\n", "not valid YAML"),
        ("- 1\n- 2\n", "must be a mapping"),
        ("id: x\nname: y\n", "missing required key 'version'"),
    ],
)
def test_validate_bad_files_exit_two_with_located_message(
    tmp_path: Path, text: str, needle: str
) -> None:
    path = tmp_path / "p.yaml"
    path.write_text(text)
    result = CliRunner().invoke(app, ["protocol", "validate", str(path)])
    assert result.exit_code == 2
    assert needle in result.output and str(path) in result.output
    assert "Traceback" not in result.output
    assert isinstance(result.exception, SystemExit)  # a clean exit, not an escaped error


def test_validate_reports_line_and_key_path(tmp_path: Path) -> None:
    text = (REPO / "protocols" / "demo-quick.yaml").read_text()
    path = tmp_path / "p.yaml"
    path.write_text(text.replace("  alpha: 0.4\n", "  alpha: -3\n"))
    line = next(i for i, s in enumerate(path.read_text().splitlines(), 1) if "alpha: -3" in s)
    result = CliRunner().invoke(app, ["protocol", "validate", str(path)])
    assert result.exit_code == 2
    assert f"{path}:{line}: autonomy.alpha: number out of range" in result.output
    assert "expected a number >= 0; found integer -3" in result.output


def test_show_bundled_protocol_by_name() -> None:
    result = CliRunner().invoke(app, ["protocol", "show", "mullen2021"])
    assert result.exit_code == 0, result.output
    assert "task avoiding (Avoiding)" in result.output and "100 per s" in result.output


def test_show_unknown_name_is_a_clean_error() -> None:
    result = CliRunner().invoke(app, ["protocol", "show", "nonexistent"])
    assert result.exit_code == 2 and "no bundled protocol" in result.output
