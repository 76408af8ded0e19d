"""Protocol validation: every failure kind gives a located, specific problem; the shipped pass."""

from __future__ import annotations

import hashlib
from pathlib import Path

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from labkit.protocol.model import (
    ProtocolValidationError,
    bundled_protocol,
    load_protocol,
    validate_protocol,
)
from labkit.protocol.schema import ProtocolProblem, check_protocol_text

REPO = Path(__file__).resolve().parents[2]
DEMO = REPO / "protocols" / "demo-quick.yaml"


def edited(tmp_path: Path, old: str, new: str, source: Path = DEMO) -> Path:
    """A copy of ``source`` with the one occurrence of ``old`` replaced by ``new``."""
    text = source.read_text()
    assert text.count(old) == 1, f"test setup: {old!r} must occur once"
    path = tmp_path / "p.yaml"
    path.write_text(text.replace(old, new))
    return path


def line_of(path: Path, needle: str) -> int:
    """1-based line of the first line containing ``needle``."""
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if needle in line)


@pytest.mark.parametrize("name", ["mullen2021", "demo-quick", "gui-haptic", "gui-haptic-mixed"])
def test_shipped_protocols_validate(name: str) -> None:
    assert validate_protocol(REPO / "protocols" / f"{name}.yaml") == []
    protocol = load_protocol(bundled_protocol(name))
    assert protocol.autonomy.alpha == 0.4 and protocol.autonomy.beta == 0.1
    assert protocol.control_rate_hz == 1000


def test_sha256_and_text_are_the_files() -> None:
    path = bundled_protocol("mullen2021")
    protocol = load_protocol(path)
    assert protocol.sha256 == hashlib.sha256(path.read_bytes()).hexdigest()
    assert protocol.text == path.read_text()


def test_unknown_key(tmp_path: Path) -> None:
    path = edited(tmp_path, "  max_speed: 0.1\n", "  max_speed: 0.1\n  sigmaa: 1\n")
    [problem] = validate_protocol(path)
    assert problem.key_path == "autonomy.sigmaa"
    assert problem.line == line_of(path, "sigmaa")
    assert "unknown key" in problem.message and "sigma" in problem.expected


def test_missing_section(tmp_path: Path) -> None:
    text = DEMO.read_text()
    start = text.index("\ndistractor:")
    end = text.index("\nfamiliarisation:")
    path = tmp_path / "p.yaml"
    path.write_text(text[:start] + text[end:])
    [problem] = validate_protocol(path)
    assert problem.key_path == "" and "'distractor'" in problem.message
    assert problem.line == line_of(path, "id: demo-quick")  # the top-level mapping


def test_each_missing_section_is_reported_once(tmp_path: Path) -> None:
    path = tmp_path / "p.yaml"
    path.write_text("id: x\nname: X\n")
    problems = validate_protocol(path)
    messages = [p.message for p in problems]
    assert len(messages) == len(set(messages))
    assert any("'tasks'" in m for m in messages) and any("'autonomy'" in m for m in messages)


def test_wrong_type(tmp_path: Path) -> None:
    path = edited(tmp_path, "  alpha: 0.4\n", "  alpha: high\n")
    [problem] = validate_protocol(path)
    assert problem.key_path == "autonomy.alpha"
    assert problem.line == line_of(path, "alpha: high")
    assert problem.expected == "a number" and "string 'high'" in problem.found


def test_out_of_range_number(tmp_path: Path) -> None:
    path = edited(tmp_path, "  alpha: 0.4\n", "  alpha: 1.4\n")
    [problem] = validate_protocol(path)
    assert problem.key_path == "autonomy.alpha"
    assert problem.expected == "a number <= 1" and "1.4" in problem.found


@pytest.mark.parametrize("value", [".nan", ".inf", "-.inf"])
def test_non_finite_numbers(tmp_path: Path, value: str) -> None:
    path = edited(tmp_path, "  alpha: 0.4\n", f"  alpha: {value}\n")
    [problem] = validate_protocol(path)
    assert problem.key_path == "autonomy.alpha" and problem.expected == "a finite number"


def test_prior_length_differs_from_goals(tmp_path: Path) -> None:
    path = edited(tmp_path, "prior: [0.25, 0.25, 0.25, 0.25]", "prior: [0.5, 0.5]")
    [problem] = validate_protocol(path)
    assert problem.key_path == "tasks[1].prior"
    assert problem.line == line_of(path, "prior: [0.5, 0.5]")
    assert "4 entries" in problem.expected and "2 entries" in problem.found


def test_prior_not_summing_to_one(tmp_path: Path) -> None:
    path = edited(tmp_path, "prior: [0.25, 0.25, 0.25, 0.25]", "prior: [0.25, 0.25, 0.25, 0.5]")
    [problem] = validate_protocol(path)
    assert problem.key_path == "tasks[1].prior" and "1.25" in problem.found


def test_unknown_prompt_id(tmp_path: Path) -> None:
    path = edited(
        tmp_path,
        "      left_right:\n        responses: [[0, 0.1, 0, 0, 0, 0]",
        "      sideways:\n        responses: [[0, 0.1, 0, 0, 0, 0]",
    )
    [problem] = validate_protocol(path)
    assert problem.key_path == "tasks[1].prompts.sideways"
    assert problem.line == line_of(path, "sideways:")
    assert "unknown prompt id" in problem.message


def test_unknown_condition_id(tmp_path: Path) -> None:
    path = edited(tmp_path, "conditions: [gui, ar_haptic]", "conditions: [gui, ar_hapticc]")
    [problem] = validate_protocol(path)
    assert problem.key_path == "counterbalancing.conditions[1]"
    assert "ar_hapticc" in problem.found and "ar_haptic" in problem.expected


def test_published_values_come_from_the_protocol_file() -> None:
    original = load_protocol(REPO / "protocols" / "mullen2021-original.yaml")
    # The authors' plotting script: intent under AR+Haptic, mean 6.70, SD 0.422.
    assert original.analysis.published_likert["intent"]["ar_haptic"] == (6.70, 0.422)
    assert set(original.analysis.published_likert) == {s.id for s in original.questionnaire.scales}
    # the original game's score is a measure of its own, in its own unit
    assert original.analysis.distractor_measure == "distractor_points_per_s"
    assert load_protocol(DEMO).analysis.distractor_measure == "distractor_play_fraction"
    assert not load_protocol(DEMO).analysis.published_likert  # labkit's own protocols: none


def test_published_values_of_unknown_scales_and_conditions(tmp_path: Path) -> None:
    source = REPO / "protocols" / "mullen2021-original.yaml"
    path = edited(tmp_path, "      prefer: {gui: [4.90", "      liking: {guii: [4.90", source)
    problems = validate_protocol(path)
    assert [p.key_path for p in problems] == [
        "analysis.published.likert.liking",
        "analysis.published.likert.liking.guii",
    ]
    assert all(p.line == line_of(path, "liking:") for p in problems)


def test_duplicate_ids(tmp_path: Path) -> None:
    path = edited(tmp_path, "{id: ar_haptic, name: AR+Haptic", "{id: gui, name: AR+Haptic")
    problems = validate_protocol(path)
    duplicate = [p for p in problems if "duplicate condition id" in p.message]
    assert len(duplicate) == 1 and duplicate[0].key_path == "conditions[1].id"
    assert duplicate[0].line == line_of(path, "{id: gui, name: AR+Haptic")


def test_duplicate_yaml_key(tmp_path: Path) -> None:
    path = edited(tmp_path, "  beta: 0.1\n", "  beta: 0.1\n  beta: 0.2\n")
    [problem] = validate_protocol(path)
    assert problem.key_path == "autonomy.beta" and problem.line == line_of(path, "beta: 0.2")


def test_empty_file(tmp_path: Path) -> None:
    path = tmp_path / "empty.yaml"
    path.write_text("  \n")
    [problem] = validate_protocol(path)
    assert problem.file == str(path) and "empty" in problem.message


@pytest.mark.parametrize("text", ["id: [unclosed\n", "a: b\n c: d\n"])
def test_non_yaml_file(tmp_path: Path, text: str) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    [problem] = validate_protocol(path)
    assert "not valid YAML" in problem.message and problem.line >= 1


def test_not_a_mapping_and_binary(tmp_path: Path) -> None:
    listing = tmp_path / "list.yaml"
    listing.write_text("- a\n- b\n")
    [problem] = validate_protocol(listing)
    assert "must be a mapping" in problem.message
    binary = tmp_path / "bin.yaml"
    binary.write_bytes(b"\x89PNG\xff\xfe")
    [problem] = validate_protocol(binary)
    assert "UTF-8" in problem.expected


def test_missing_file_is_a_problem_not_a_traceback(tmp_path: Path) -> None:
    [problem] = validate_protocol(tmp_path / "nope.yaml")
    assert problem.expected == "a readable file"


def test_response_vector_length(tmp_path: Path) -> None:
    path = edited(
        tmp_path, "responses: [[0, 0, 0.1], [0, 0, -0.1]]", "responses: [[0, 0, 0.1], [0, -0.1]]"
    )
    [problem] = validate_protocol(path)
    assert problem.key_path == "tasks[0].prompts.up_down.responses[1]"
    assert problem.expected.startswith("3 numbers")


def test_circular_prompt_needs_orientation(tmp_path: Path) -> None:
    path = edited(
        tmp_path,
        "      left_right:\n        responses: [[0, 0.1, 0], [0, -0.1, 0]]\n",
        "      circular:\n        responses: [[0, 0.1, 0], [0, -0.1, 0]]\n",
    )
    [problem] = validate_protocol(path)
    assert problem.key_path == "tasks[0].prompts.circular"


def test_true_goal_must_name_a_goal(tmp_path: Path) -> None:
    path = edited(tmp_path, "true_goal: back_upright", "true_goal: back_uprite")
    [problem] = validate_protocol(path)
    assert problem.key_path == "tasks[1].true_goal" and "back_upright" in problem.expected


def test_evidence_rate_must_match(tmp_path: Path) -> None:
    path = edited(tmp_path, "evidence_rate_per_s: 100", "evidence_rate_per_s: 1")
    [problem] = validate_protocol(path)
    assert problem.key_path == "autonomy.evidence_rate_per_s" and "100" in problem.expected


def test_load_raises_with_every_problem(tmp_path: Path) -> None:
    path = edited(tmp_path, "  alpha: 0.4\n  beta: 0.1\n", "  alpha: 2\n  beta: -1\n")
    with pytest.raises(ProtocolValidationError) as info:
        load_protocol(path)
    assert [p.key_path for p in info.value.problems] == ["autonomy.alpha", "autonomy.beta"]
    assert f"{path}:" in str(info.value)


def test_problem_string_has_file_line_path_expected_found(tmp_path: Path) -> None:
    path = edited(tmp_path, "  alpha: 0.4\n", "  alpha: 1.4\n")
    [problem] = validate_protocol(path)
    text = str(problem)
    assert text.startswith(f"{path}:{problem.line}: autonomy.alpha:")
    assert "expected a number <= 1" in text and "found number 1.4" in text


def test_every_schema_property_is_documented_in_mullen2021() -> None:
    # The full protocol uses every top-level section the schema knows, but design: (the
    # alternative to its conditions), which the worked example gui-haptic uses in their place.
    schema = yaml.safe_load((REPO / "data_schema" / "protocol.schema.json").read_text())
    data = yaml.safe_load((REPO / "protocols" / "mullen2021.yaml").read_text())
    assert set(schema["properties"]) - {"design"} == set(data)
    example = yaml.safe_load((REPO / "protocols" / "gui-haptic.yaml").read_text())
    assert set(schema["properties"]) - {"conditions"} == set(example)


@settings(max_examples=60, deadline=None)
@given(st.text(max_size=200))
def test_arbitrary_text_never_raises(text: str) -> None:
    _, problems = check_protocol_text(text, "fuzz.yaml")
    assert all(isinstance(p, ProtocolProblem) for p in problems)


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_a_mangled_protocol_gives_problems_not_tracebacks(data: st.DataObject) -> None:
    lines = DEMO.read_text().splitlines()
    i = data.draw(st.integers(0, len(lines) - 1))
    replacement = data.draw(st.sampled_from(["", "  x: 1", "- 3", "  id: [", "prior: 7"]))
    text = "\n".join([*lines[:i], replacement, *lines[i + 1 :]])
    _, problems = check_protocol_text(text, "mangled.yaml")
    assert all(p.file == "mangled.yaml" for p in problems)
