"""Simulated-participant parameters out of their domain are refused in one line, by every entry
point (``simulate --params``, ``demo --sim-params``, ``session run --sim-params`` and the
protocol's own ``simulated_participant`` section), before anything runs or is recorded."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from labkit.cli import app
from labkit.protocol.model import bundled_protocol
from labkit.protocol.sim_domains import DOMAINS
from labkit.record.study_folder import create_study, open_study
from labkit.sim.params import ParticipantParams
from labkit.study.enrolment import enrol

QUICK = bundled_protocol("demo-quick")

#: (entry written into the file, parameter, field and value the line must name)
BAD = [
    ("rationality: {mean: .nan, sd: 3, min: 4, max: 25}", "rationality.mean is nan"),
    ("rationality: {mean: .inf, sd: 3, min: 4, max: 25}", "rationality.mean is inf"),
    ("rationality: {mean: inf, sd: 3, min: 4, max: 25}", "rationality.mean is 'inf'"),
    ("rationality: {mean: 1e300, sd: 3, min: 4, max: 25}", "rationality.mean is 1e+300"),
    ("rationality: {mean: 1e300, sd: 3, min: 4, max: 1e300}", "rationality.max is 1e+300"),
    ("decision_interval_s: {mean: 0, sd: 0, min: 0, max: 0}", "decision_interval_s.min is 0.0"),
    ("glance_rate_hz: {mean: -0.2, sd: 0.05, min: -1, max: 0.5}", "glance_rate_hz.min is -1.0"),
    ("glance_rate_with_alerts_hz: {mean: -0.1, sd: 0, min: -0.1, max: -0.1}", "hz.min is -0.1"),
    ("deflection: {mean: 0.9, sd: .nan, min: 0.8, max: 1}", "deflection.sd is nan"),
    ("distractor_skill: {mean: 0.8, sd: 0.1, min: 0.4, max: 1.5}", "distractor_skill.max is 1.5"),
]


def _file(tmp_path: Path, entry: str) -> Path:
    path = tmp_path / "params.yaml"
    path.write_text(f"format: labkit-sim-params/1\nsimulated_participant:\n  {entry}\n")
    return path


def _one_line_refusal(output: str, names: str) -> None:
    assert "Traceback" not in output and "Probabilities contain NaN" not in output, output
    lines = [line for line in output.splitlines() if line.strip()]
    assert len(lines) == 1, output
    assert names in lines[0] and "expected" in lines[0], output


def test_the_domains_cover_every_parameter_of_the_model() -> None:
    assert set(DOMAINS) == {f for f in ParticipantParams.__dataclass_fields__}


@pytest.mark.parametrize(("entry", "names"), BAD, ids=[n for _, n in BAD])
def test_simulate_refuses_a_parameter_out_of_its_domain(
    tmp_path: Path, entry: str, names: str
) -> None:
    out = tmp_path / "power"
    result = CliRunner().invoke(
        app,
        [
            "simulate",
            "demo-quick",
            "--params",
            str(_file(tmp_path, entry)),
            "-n",
            "2",
            "-r",
            "1",
            "--workers",
            "1",
            "--out",
            str(out),
        ],
        terminal_width=400,
    )
    assert result.exit_code == 2, result.output
    _one_line_refusal(result.output, names)
    assert not out.exists()  # nothing ran


def test_the_line_gives_the_allowed_range(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    path = _file(tmp_path, "decision_interval_s: {mean: 0, sd: 0, min: 0, max: 0}")
    result = CliRunner().invoke(app, ["demo", "--quick", "--sim-params", str(path)])
    assert result.exit_code == 2
    assert "expected a decision interval in seconds, in (0, 5]" in result.output.replace("\n", "")


def test_demo_refuses_them_before_it_runs(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    path = _file(tmp_path, "glance_rate_hz: {mean: -0.2, sd: 0.05, min: -1, max: 0.5}")
    out = tmp_path / "demo-out"
    result = CliRunner().invoke(
        app,
        ["demo", "--quick", "--participants", "2", "--sim-params", str(path), "--out", str(out)],
        terminal_width=400,
    )
    assert result.exit_code == 2, result.output
    _one_line_refusal(result.output, "glance_rate_hz.min is -1.0")
    assert not out.exists()


def test_session_run_refuses_them_and_records_nothing(tmp_path: Path) -> None:
    folder = tmp_path / "study"
    with create_study(folder, QUICK) as ledger:
        enrol(ledger, "P01", consent=True)
    path = _file(tmp_path, "rationality: {mean: .nan, sd: 3, min: 4, max: 25}")
    result = CliRunner().invoke(
        app,
        [
            "session",
            "run",
            str(folder),
            "P01",
            "--participant",
            "sim",
            "--yes",
            "--no-familiarisation",
            "--sim-params",
            str(path),
        ],
        terminal_width=400,
    )
    assert result.exit_code == 2, result.output
    _one_line_refusal(result.output, "rationality.mean is nan")
    with open_study(folder) as ledger:
        assert ledger.sessions("P01") == []


def test_a_sound_file_still_runs(tmp_path: Path) -> None:
    path = _file(tmp_path, "glance_rate_with_alerts_hz: {mean: 0.0, sd: 0.0, min: 0.0, max: 0.1}")
    result = CliRunner().invoke(
        app,
        [
            "simulate",
            "demo-quick",
            "--params",
            str(path),
            "-n",
            "2",
            "-r",
            "1",
            "--workers",
            "1",
            "--out",
            str(tmp_path / "ok"),
        ],
    )
    assert result.exit_code == 0, result.output


def test_protocol_validate_applies_the_same_check(tmp_path: Path) -> None:
    data = yaml.safe_load(QUICK.read_text("utf-8"))
    data["simulated_participant"]["decision_interval_s"] = {
        "mean": 0.0,
        "sd": 0.0,
        "min": 0.0,
        "max": 0.1,
    }
    data["simulated_participant"]["rationality"]["mean"] = 1e300
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    result = CliRunner().invoke(app, ["protocol", "validate", str(path)], terminal_width=400)
    assert result.exit_code != 0, result.output
    assert "simulated_participant.decision_interval_s.min" in result.output
    assert "a decision interval in seconds, in (0, 5]" in result.output
    assert "simulated_participant.rationality.mean" in result.output
    assert "a mean inside its own [min, max] = [4, 25]" in result.output
    assert "Traceback" not in result.output
