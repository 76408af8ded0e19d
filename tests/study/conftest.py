"""Fixtures of the study tests: a study folder made as an experimenter makes one."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import pytest
from typer.testing import CliRunner

from labkit.cli import app
from labkit.spec.protocol import bundled_protocol


@pytest.fixture
def enrolled_study(tmp_path: Path) -> Callable[..., Path]:
    """``enrolled_study(*codes, protocol="demo-quick")``: ``study init`` then ``participant
    add CODE --consent`` for each code, through the command line; returns the folder."""

    def make(*codes: str, protocol: str = "demo-quick") -> Path:
        study = tmp_path / "study"
        runner = CliRunner()
        made = runner.invoke(app, ["study", "init", str(study), "--protocol",
                                   str(bundled_protocol(protocol))])
        assert made.exit_code == 0, made.output
        for code in codes or ("P01",):
            added = runner.invoke(app, ["participant", "add", str(study), code, "--consent"])
            assert added.exit_code == 0, added.output
        return study

    return make
