"""Factorial and mixed designs in the protocol: crossing, overrides and their located errors."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import design_protocols as designs
import pytest

from labkit.protocol.model import (
    Factor,
    ProtocolValidationError,
    bundled_protocol,
    load_protocol,
    validate_protocol,
)


def _problems(data: dict[str, Any], tmp_path: Path) -> list[str]:
    path = designs.write(data, tmp_path / "p.yaml")
    return [str(p) for p in validate_protocol(path)]


def test_the_worked_example_crosses_feedback_and_assistance() -> None:
    p = load_protocol(bundled_protocol("gui-haptic"))
    assert p.condition_ids == (
        "gui_haptic-low",
        "gui_haptic-high",
        "ar_haptic-low",
        "ar_haptic-high",
    )
    assert [c.name for c in p.conditions] == [
        "GUI+Haptic, Low α",
        "GUI+Haptic, High α",
        "AR+Haptic, Low α",
        "AR+Haptic, High α",
    ]
    assert p.condition("ar_haptic-low").channels == ("ar", "haptic")
    assert dict(p.condition("gui_haptic-high").levels) == {
        "feedback": "gui_haptic",
        "assistance": "high",
    }
    assert [f.id for f in p.within_factors] == ["feedback", "assistance"]
    assert all(isinstance(f, Factor) and f.kind == "within" for f in p.within_factors)
    assert p.between_factor is None and p.factor_columns == ("feedback", "assistance")
    assert p.autonomy_for("gui_haptic-low").alpha == 0.25
    assert p.autonomy_for("ar_haptic-high").alpha == 0.6
    # Everything not overridden is the protocol's.
    assert p.autonomy_for("ar_haptic-high").sigma == p.autonomy.sigma
    assert p.counterbalancing.conditions == p.condition_ids


def test_a_flat_protocol_is_one_factor_called_condition() -> None:
    p = load_protocol(bundled_protocol("mullen2021"))
    [factor] = p.within_factors
    assert (factor.id, factor.kind, factor.level_ids) == ("condition", "within", p.condition_ids)
    assert dict(p.condition("ar").levels) == {"condition": "ar"}
    assert p.between_factor is None and p.factor_columns == ()
    assert p.autonomy_for("gui") is p.autonomy and p.tasks_for("gui") == p.task_ids
    assert p.distractor_for("gui") is p.distractor


def test_the_mixed_example_has_one_between_factor() -> None:
    p = load_protocol(bundled_protocol("gui-haptic-mixed"))
    assert p.condition_ids == ("gui_haptic", "ar_haptic")
    between = p.between_factor
    assert between is not None and between.kind == "between"
    assert (between.id, between.level_ids, between.allocation) == (
        "experience",
        ("novice", "experienced"),
        "balanced",
    )
    assert p.factor_columns == ("feedback", "experience")
    assert p.factor_levels("ar_haptic", "novice") == {
        "feedback": "ar_haptic",
        "experience": "novice",
    }


def test_a_flat_condition_overrides_autonomy_tasks_and_distractor(tmp_path: Path) -> None:
    data = designs.demo_quick()
    data["conditions"][1] |= {
        "autonomy": {"alpha": 0.7, "refractory_s": 1.0},
        "tasks": ["placing"],
        "distractor": {"enabled": False},
    }
    p = load_protocol(designs.write(data, tmp_path / "p.yaml"))
    assert p.autonomy_for("ar_haptic").alpha == 0.7
    assert p.autonomy_for("ar_haptic").refractory_s == 1.0
    assert p.autonomy_for("gui").alpha == 0.4
    assert p.tasks_for("ar_haptic") == ("placing",) and p.tasks_for("gui") == p.task_ids
    assert not p.distractor_for("ar_haptic").enabled and p.distractor_for("gui").enabled


def test_two_levels_setting_one_key_is_an_error_naming_both(tmp_path: Path) -> None:
    feedback = copy.deepcopy(designs.FEEDBACK)
    feedback["levels"][1]["autonomy"] = {"alpha": 0.5}
    # Both conditions of the ar_haptic level meet an assistance level that sets alpha.
    low, high = _problems(designs.designed([feedback, designs.ASSISTANCE]), tmp_path)
    assert "design.within[1].levels[0].autonomy.alpha:" in low
    assert "feedback level 'ar_haptic' and assistance level 'low' both set it" in low
    assert "condition 'ar_haptic-low' gets autonomy.alpha from two levels" in low
    assert "design.within[1].levels[1].autonomy.alpha:" in high
    assert "feedback level 'ar_haptic' and assistance level 'high' both set it" in high
    assert "\n" not in low + high


def test_channels_of_two_levels_are_their_union(tmp_path: Path) -> None:
    assistance = copy.deepcopy(designs.ASSISTANCE)
    assistance["levels"][0]["channels"] = ["haptic"]
    p = load_protocol(
        designs.write(designs.designed([designs.FEEDBACK, assistance]), tmp_path / "p.yaml")
    )
    assert p.condition("gui-low").channels == ("gui", "haptic")
    assert p.condition("ar_haptic-low").channels == ("ar", "haptic")
    assert p.condition("gui-high").channels == ("gui",)


def test_three_within_factors_are_too_many(tmp_path: Path) -> None:
    third = {
        "id": "speed",
        "name": "Speed",
        "levels": [{"id": "slow", "name": "Slow"}, {"id": "fast", "name": "Fast"}],
    }
    [problem] = _problems(designs.designed([designs.FEEDBACK, designs.ASSISTANCE, third]), tmp_path)
    assert "design.within:" in problem
    assert "expected at most 2 within-subjects factor(s); found 3 factors" in problem


def test_a_between_factor_allows_one_within_factor(tmp_path: Path) -> None:
    data = designs.designed([designs.FEEDBACK, designs.ASSISTANCE], designs.EXPERIENCE)
    [problem] = _problems(data, tmp_path)
    assert "at most 1 within-subjects factor(s) with a between-subjects factor" in problem


def test_an_unknown_task_id_in_a_level(tmp_path: Path) -> None:
    assistance = copy.deepcopy(designs.ASSISTANCE)
    assistance["levels"][1]["tasks"] = ["sorting", "stacking"]
    [problem] = _problems(designs.designed([designs.FEEDBACK, assistance]), tmp_path)
    assert "design.within[1].levels[1].tasks[1]:" in problem
    assert "unknown task id" in problem and "'stacking'" in problem
    assert "one of the protocol's tasks: sorting, placing" in problem


def test_an_override_key_that_is_not_an_autonomy_parameter(tmp_path: Path) -> None:
    assistance = copy.deepcopy(designs.ASSISTANCE)
    assistance["levels"][0]["autonomy"] = {"gamma": 0.3}
    [problem] = _problems(designs.designed([designs.FEEDBACK, assistance]), tmp_path)
    assert "design.within[1].levels[0].autonomy.gamma:" in problem
    assert "unknown key 'gamma'" in problem and "alpha, beta" in problem
    # evidence_rate_per_s is a statement about beta, not a parameter to override
    assert "evidence_rate_per_s" not in problem


def test_an_out_of_range_override_is_located(tmp_path: Path) -> None:
    assistance = copy.deepcopy(designs.ASSISTANCE)
    assistance["levels"][1]["autonomy"] = {"alpha": 1.5}
    [problem] = _problems(designs.designed([designs.FEEDBACK, assistance]), tmp_path)
    assert "design.within[1].levels[1].autonomy.alpha:" in problem and "<= 1" in problem


def test_conditions_and_design_together_or_neither(tmp_path: Path) -> None:
    data = designs.designed([designs.FEEDBACK])
    data["conditions"] = designs.demo_quick()["conditions"]
    [problem] = _problems(data, tmp_path)
    assert "either a conditions list or a design section" in problem and "found both" in problem
    del data["conditions"], data["design"]
    [problem] = _problems(data, tmp_path)
    assert "found neither" in problem


def test_a_between_level_cannot_set_channels(tmp_path: Path) -> None:
    between = copy.deepcopy(designs.EXPERIENCE)
    between["levels"][0]["channels"] = ["gui"]
    [problem] = _problems(designs.designed([designs.FEEDBACK], between), tmp_path)
    assert "design.between.levels[0].channels:" in problem
    assert "cannot set channels" in problem


def test_a_factor_named_like_a_column_is_refused(tmp_path: Path) -> None:
    feedback = copy.deepcopy(designs.FEEDBACK) | {"id": "task"}
    [problem] = _problems(designs.designed([feedback]), tmp_path)
    assert "design.within[0].id:" in problem and "rename the factor" in problem


def test_hypotheses_name_crossed_ids(tmp_path: Path) -> None:
    data = designs.designed([designs.FEEDBACK, designs.ASSISTANCE])
    data["analysis"]["hypotheses"] = [
        {"measure": "interaction_time_s", "expect": "gui-high < gui-low"}
    ]
    p = load_protocol(designs.write(data, tmp_path / "p.yaml"))
    [h] = p.analysis.hypotheses
    assert (h.lower, h.higher) == ("gui-high", "gui-low")
    data["analysis"]["hypotheses"] = [{"measure": "interaction_time_s", "expect": "gui-high < gui"}]
    with pytest.raises(ProtocolValidationError, match="a hypothesis on an unknown condition"):
        load_protocol(designs.write(data, tmp_path / "p.yaml"))
