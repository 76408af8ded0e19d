"""Fixtures of the person-facing session tests: a person's ``session run`` in a real pty."""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest


@pytest.fixture
def lenient_protocol(tmp_path: Path) -> Path:
    """demo-quick with a deadline rule no stall of a shared CI machine trips and a time limit
    (120 s) no slow start of a window, a key press or a stopping command reaches: a test that
    stops a person's running trial must find it still running (a deadline_missed abort or the
    9.5 s limit just before the stop would leave the session waiting for a choice, with no
    trial to stop)."""
    import yaml

    from labkit.protocol.model import bundled_protocol

    data = yaml.safe_load(bundled_protocol("demo-quick").read_text("utf-8"))
    data.setdefault("timing", {})["deadline"] = {"max_late": 100000, "hard_limit_ms": 10000}
    for task in data["tasks"]:
        task["end"]["time_limit_s"] = 120
    path = tmp_path / "demo-quick-lenient.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), "utf-8")
    return path


@pytest.fixture
def terminal_questionnaire(tmp_path: Path) -> Path:
    """demo-quick with ``questionnaire.where: terminal``: a person answers at the experimenter's
    terminal (the default is their own screen), for the tests that type the answers there."""
    import yaml

    from labkit.protocol.model import bundled_protocol

    data = yaml.safe_load(bundled_protocol("demo-quick").read_text("utf-8"))
    data["questionnaire"]["where"] = "terminal"
    path = tmp_path / "demo-quick-terminal-questionnaire.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False), "utf-8")
    return path


@pytest.fixture
def person_session(x_display) -> Callable[..., tuple[Any, dict[str, str]]]:
    """``person_session(study)``: P01's ``labkit session run`` in a pseudo-terminal (pexpect),
    the keyboard fallback in its window on the private X server, the wall clock with
    ``--accept-timing``, no familiarisation, the simulated headset and wristband allowed
    (``--allow-simulated ar,haptic``); returns the child and its environment. With
    ``screen_report``, the participant's screen writes what it shows there
    (``LABKIT_SCREEN_REPORT``)."""
    pexpect = pytest.importorskip("pexpect")

    def spawn(study: Path, screen_report: Path | None = None) -> tuple[Any, dict[str, str]]:
        env = x_display.env()
        env.update(TERM="dumb", COLUMNS="200")
        if screen_report is not None:
            env["LABKIT_SCREEN_REPORT"] = str(screen_report)
        child = pexpect.spawn(
            sys.executable,
            [
                "-m",
                "labkit",
                "session",
                "run",
                str(study),
                "P01",
                "--joystick",
                "keyboard",
                "--no-familiarisation",
                "--accept-timing",
                # This machine has no headset or wristband: their twins, allowed and recorded.
                "--allow-simulated",
                "ar,haptic",
            ],
            env=env,
            encoding="utf-8",
            timeout=90,
            dimensions=(60, 200),
        )
        return child, env

    return spawn


@pytest.fixture
def edited_original(tmp_path: Path) -> Callable[[str, str], Path]:
    """``edit(old, new)``: a copy of mullen2021-original whose first ``old`` is ``new`` (the
    text must hold ``old``), for the tests that check one bad value is one clear problem."""
    from labkit.protocol.model import bundled_protocol

    def edit(old: str, new: str) -> Path:
        text = bundled_protocol("mullen2021-original").read_text()
        assert old in text, old
        path = tmp_path / "edited.yaml"
        path.write_text(text.replace(old, new, 1))
        return path

    return edit
