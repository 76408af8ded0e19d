"""Fixtures of the person-facing session tests: a person's ``session run`` in a real pty."""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest


@pytest.fixture
def person_session(x_display) -> Callable[[Path], tuple[Any, dict[str, str]]]:
    """``person_session(study)``: P01's ``labkit session run`` in a pseudo-terminal (pexpect),
    the keyboard fallback in its window on the private X server, the wall clock with
    ``--accept-timing``, no familiarisation; returns the child and its environment."""
    pexpect = pytest.importorskip("pexpect")

    def spawn(study: Path) -> tuple[Any, dict[str, str]]:
        env = x_display.env()
        env.update(TERM="dumb", COLUMNS="200")
        child = pexpect.spawn(sys.executable, ["-m", "labkit", "session", "run", str(study),
                                               "P01", "--joystick", "keyboard",
                                               "--no-familiarisation", "--accept-timing"],
                              env=env, encoding="utf-8", timeout=90, dimensions=(60, 200))
        return child, env

    return spawn
