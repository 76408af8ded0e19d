"""Designed variants of demo-quick for the design tests: a 2x2 within design and a mixed one.

demo-quick's tasks are short (each trial ends within 10 s of simulated time), so a simulated
session of these protocols takes seconds. Imported by path (``importlib``) by the tests that use
it, as tests/analysis/study_builder.py is.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import yaml

from labkit.protocol.model import bundled_protocol

FEEDBACK = {
    "id": "feedback",
    "name": "Feedback",
    "levels": [
        {"id": "gui", "name": "GUI", "channels": ["gui"]},
        {"id": "ar_haptic", "name": "AR+Haptic", "channels": ["ar", "haptic"]},
    ],
}
ASSISTANCE = {
    "id": "assistance",
    "name": "Assistance",
    "levels": [
        {"id": "low", "name": "Low", "autonomy": {"alpha": 0.1}},
        {"id": "high", "name": "High", "autonomy": {"alpha": 0.9}},
    ],
}
EXPERIENCE = {
    "id": "experience",
    "name": "Operator experience",
    "allocation": "balanced",
    "levels": [{"id": "novice", "name": "Novice"}, {"id": "expert", "name": "Expert"}],
}


def demo_quick() -> dict[str, Any]:
    """demo-quick's document."""
    data: dict[str, Any] = yaml.safe_load(bundled_protocol("demo-quick").read_text("utf-8"))
    return data


def designed(within: list[dict[str, Any]], between: dict[str, Any] | None = None) -> dict[str, Any]:
    """demo-quick with ``design:`` in place of its conditions (and no hypotheses, which name
    demo-quick's flat condition ids)."""
    data = demo_quick()
    del data["conditions"]
    data["counterbalancing"].pop("conditions", None)
    data["counterbalancing"]["seed"] = 11
    data["analysis"].pop("hypotheses", None)
    design: dict[str, Any] = {"within": copy.deepcopy(within)}
    if between is not None:
        design["between"] = copy.deepcopy(between)
    ordered: dict[str, Any] = {}
    for key, value in data.items():
        ordered[key] = value
        if key == "control_rate_hz":
            ordered["design"] = design
    return ordered


def write(data: dict[str, Any], path: Path) -> Path:
    """``data`` as a protocol file at ``path``."""
    path.write_text(yaml.safe_dump(data, sort_keys=False, allow_unicode=True), "utf-8")
    return path


def two_by_two(path: Path) -> Path:
    """feedback {gui, ar_haptic} x assistance {low: alpha 0.1, high: alpha 0.9}."""
    return write(designed([FEEDBACK, ASSISTANCE]), path)


def mixed(path: Path) -> Path:
    """experience {novice, expert} (between) x feedback {gui, ar_haptic} (within)."""
    return write(designed([FEEDBACK], EXPERIENCE), path)
