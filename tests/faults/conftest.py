"""The fault tests' fixtures (their helpers are in ``faultkit.py``)."""

from __future__ import annotations

from pathlib import Path

import pytest
from faultkit import labkit

from labkit.spec.protocol import bundled_protocol


@pytest.fixture()
def quick_study(tmp_path: Path) -> Path:
    """A new study of the bundled quick demo protocol, made by ``labkit study init``."""
    folder = tmp_path / "S"
    proc = labkit("study", "init", folder, "--protocol", bundled_protocol("demo-quick"))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return folder
