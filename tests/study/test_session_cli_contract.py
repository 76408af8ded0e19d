"""What the command line promises a first-day experimenter (issue 12), through the CLI itself.

Every command's help renders; every ``--json`` output parses with the documented keys; unknown
values are argument errors that list the choices; bundled protocols go by name; an unknown
participant is named before any device is touched; enrolment refills withdrawn orders, checks
demographics, and the balance counts only those who count; a person's session refuses to start
without a real display; the timing verdict and the protocol's timing rule.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import typer
from typer.testing import CliRunner

from labkit.cli import app
from labkit.devices.display import find_display
from labkit.devices.robot.factory import robot_kinds
from labkit.preflight.timing import TimingError, judge_timing
from labkit.protocol.model import bundled_protocol, load_protocol

runner = CliRunner()


def _flat(text: str) -> str:
    """Output as one line of words: rich's wrapping and box drawing removed."""
    return " ".join("".join(" " if c in "│╭╮╰╯─" else c for c in text).split())


def _commands(group, prefix: tuple[str, ...] = ()):
    for name, command in group.commands.items():
        yield (*prefix, name)
        if getattr(command, "commands", None):  # a group (typer's own click copy)
            yield from _commands(command, (*prefix, name))


def test_every_command_help_renders():
    root = typer.main.get_command(app)
    paths = list(_commands(root))
    assert ("session", "run") in paths and ("devices", "check") in paths and len(paths) > 20
    for path in paths:
        result = runner.invoke(app, [*path, "--help"])
        assert result.exit_code == 0, (path, result.output)
        assert "Usage" in result.output, path


def test_shell_completion_is_offered():
    result = runner.invoke(app, ["--help"])
    assert "--install-completion" in result.output and "--show-completion" in result.output


def test_every_json_output_parses(enrolled_study):
    study = enrolled_study("P01")
    checked = runner.invoke(app, ["devices", "check", str(study), "--participant", "sim", "--json"])
    data = json.loads(checked.output)
    assert data["ready"] is True and checked.exit_code == 0
    for device in data["devices"]:
        assert {"device", "status", "backend", "detail"} <= set(device)
    valid = json.loads(runner.invoke(app, ["protocol", "validate", "mullen2021", "--json"]).output)
    assert valid == {"ok": True, "file": str(bundled_protocol("mullen2021")), "problems": []}
    status = json.loads(runner.invoke(app, ["session", "status", str(study), "--json"]).output)
    assert status["participants"][0]["id"] == "P01"


def test_protocol_validate_json_locates_problems(tmp_path):
    text = bundled_protocol("demo-quick").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text + "\ntiming: {deadline: {margin_ms: 5, hard_limit_ms: 1}}\n")
    result = runner.invoke(app, ["protocol", "validate", str(bad), "--json"])
    data = json.loads(result.output)
    assert result.exit_code == 2 and data["ok"] is False and data["file"] == str(bad)
    [problem] = data["problems"]
    assert problem["path"] == "timing.deadline.hard_limit_ms" and problem["line"] > 0
    assert {"expected", "found", "message"} <= set(problem)


@pytest.mark.parametrize(
    "args, choices",
    [
        (["--robot", "ur5"], "'sim', 'franka', 'pybullet'"),
        (["--joystick", "joy"], "'pygame', 'keyboard'"),
        (["--participant", "robot"], "'human', 'sim'"),
    ],
)
def test_unknown_values_are_argument_errors_listing_the_choices(enrolled_study, args, choices):
    study = enrolled_study("P01")
    result = runner.invoke(app, ["session", "run", str(study), "P01", *args])
    assert result.exit_code == 2 and choices in _flat(result.output)
    assert "Devices" not in result.output  # refused before anything was opened


def test_robot_choices_are_the_installed_backends():
    from labkit.cli._choices import _complete_robot

    assert tuple(_complete_robot("")) == robot_kinds()


def test_study_init_takes_a_bundled_protocol_by_name(tmp_path):
    result = runner.invoke(app, ["study", "init", str(tmp_path / "s"), "--protocol", "mullen2021"])
    assert result.exit_code == 0, result.output
    assert "protocol mullen2021" in result.output


def test_an_unknown_participant_is_named_before_the_devices(enrolled_study):
    study = enrolled_study("P01")
    result = runner.invoke(app, ["session", "run", str(study), "P77"])
    assert result.exit_code == 2 and "no participant 'P77'" in result.output
    assert "Devices" not in result.output


def test_no_message_points_at_an_option_that_does_not_exist():
    from labkit.devices import joystick

    with open(joystick.__file__) as f:
        source = f.read()
    assert "--joystick-index" not in source and "--joystick-name" not in source


@pytest.mark.slow
def test_withdrawn_orders_are_refilled_and_the_balance_counts_who_counts(enrolled_study):
    study = enrolled_study("P01", "P02", "P03")
    assert (
        runner.invoke(
            app, ["participant", "withdraw", str(study), "P01", "--reason", "felt unwell"]
        ).exit_code
        == 0
    )
    added = runner.invoke(app, ["participant", "add", str(study), "P04", "--consent"])
    assert "replacing withdrawn P01" in added.output
    data = json.loads(runner.invoke(app, ["session", "status", str(study), "--json"]).output)
    people = {p["id"]: p for p in data["participants"]}
    assert people["P04"]["order"] == people["P01"]["order"]
    assert people["P04"]["replaces"] == "P01" and not people["P01"]["counted"]
    # P02, P03, P04 count: 3 of a 2-order design is not balanced; the note says who is out.
    assert (
        data["balanced"] is False and "1 withdrawn or excluded not counted" in data["balance_note"]
    )
    runner.invoke(app, ["participant", "add", str(study), "P05", "--consent"])
    data = json.loads(runner.invoke(app, ["session", "status", str(study), "--json"]).output)
    assert data["balanced"] is True  # P02..P05: both orders twice
    fifth = {p["id"]: p for p in data["participants"]}["P05"]
    assert fifth["replaces"] is None and fifth["order"] == people["P02"]["order"]


@pytest.mark.parametrize(
    "option, value, message",
    [
        ("--handedness", "ambi", "--handedness must be one of left, right, both; got 'ambi'"),
        ("--robot-experience", "maybe", "--robot-experience must be one of none, some, regular"),
    ],
)
@pytest.mark.slow
def test_demographics_off_the_protocol_list_are_refused(enrolled_study, option, value, message):
    study = enrolled_study("P01")
    result = runner.invoke(
        app, ["participant", "add", str(study), "P02", "--consent", option, value]
    )
    assert result.exit_code == 2 and message in _flat(result.output)
    status = json.loads(runner.invoke(app, ["session", "status", str(study), "--json"]).output)
    assert [p["id"] for p in status["participants"]] == ["P01"]  # nothing half-enrolled


def test_a_person_needs_a_real_display(enrolled_study, monkeypatch):
    study = enrolled_study("P01")
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    result = runner.invoke(app, ["session", "run", str(study), "P01", "--joystick", "keyboard"])
    text = _flat(result.output)
    assert (
        result.exit_code == 2 and "SDL_VIDEODRIVER=dummy draws into a window no one can see" in text
    )
    monkeypatch.delenv("SDL_VIDEODRIVER")
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    result = runner.invoke(
        app, ["devices", "check", str(study), "--joystick", "keyboard", "--no-timing", "--json"]
    )
    data = json.loads(result.output)
    screen = next(d for d in data["devices"] if d["device"] == "distractor screen")
    assert data["ready"] is False and screen["status"] == "not ready"
    assert "neither DISPLAY nor WAYLAND_DISPLAY is set" in screen["detail"]
    headless = json.loads(
        runner.invoke(
            app, ["devices", "check", str(study), "--participant", "sim", "--json"]
        ).output
    )
    assert headless["ready"] and "headless" in json.dumps(headless)


def test_xvfb_counts_as_a_display(x_display):
    found = find_display(x_display.env())
    assert found.ready and found.kind == "x11" and x_display.display in found.detail
    assert not find_display({**x_display.env(), "SDL_VIDEODRIVER": "dummy"}).ready
    assert not find_display({"DISPLAY": ":987"}).ready


def test_the_timing_verdict_follows_the_protocols_rule():
    timing = load_protocol(bundled_protocol("mullen2021")).timing
    quiet = np.full(3000, 100_000)
    assert judge_timing(quiet, 1000.0, timing, realtime=False).ok
    stalls = quiet.copy()
    stalls[1000:1012] = 3_000_000  # 12 ticks later than 2 ms within 1 s: more than 10
    verdict = judge_timing(stalls, 1000.0, timing, realtime=False)
    assert not verdict.ok and verdict.late == 12 and "11 ticks later" in verdict.reason
    with pytest.raises(TimingError, match="--accept-timing"):
        verdict.require(accept=False)
    assert verdict.require(accept=True).accepted
