"""`labkit simulate` on the command line: a dry run's table, the power table, clean errors."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
from typer.testing import CliRunner

from labkit.cli import app


@pytest.mark.slow
def test_a_dry_run_reports_durations_prompts_and_critical_states(tmp_path: Path) -> None:
    out = tmp_path / "dry"
    result = CliRunner().invoke(
        app,
        [
            "simulate",
            "demo-quick",
            "--participants",
            "2",
            "--replicates",
            "1",
            "--workers",
            "1",
            "--record",
            "1",
            "--out",
            str(out),
        ],
    )
    assert result.exit_code == 0, result.output
    assert "Dry run, per task and condition" in result.output
    # Short headings, each explained, so that a row fits an 80-column terminal; the CSV keeps
    # the full names.
    lines = result.output.splitlines()
    head = lines.index("Dry run, per task and condition:") + 1
    heading = lines[head]
    assert heading.split()[:3] == ["task", "condition", "n"], heading
    assert "mean s" in heading and "at limit" in heading and heading.endswith("critical")
    assert all(len(line) <= 80 for line in lines[head : head + 5]), lines[head : head + 5]
    assert "at limit: trials that ran to the time limit" in result.output
    dry = pd.read_csv(out / "dry_run.csv")
    assert len(dry) == 4 and (dry["duration_mean_s"] > 0).all()
    # --record 1: one participant's four trials kept as MCAP files, read back
    from mcap.reader import make_reader

    files = sorted((out / "recordings").glob("*.mcap"))
    assert len(files) == 4
    with open(files[0], "rb") as handle:
        topics = {channel.topic for channel in make_reader(handle).get_summary().channels.values()}
    assert {"/autonomy/belief", "/joystick", "/trial/events"} <= topics
    again = CliRunner().invoke(
        app,
        [
            "simulate",
            "demo-quick",
            "--participants",
            "2",
            "--replicates",
            "1",
            "--workers",
            "1",
            "--record",
            "1",
            "--out",
            str(out),
        ],
    )
    assert again.exit_code == 0 and "0 participants simulated now, 2 found done" in again.output


def test_bad_arguments_exit_two_with_one_line(tmp_path: Path) -> None:
    result = CliRunner().invoke(
        app, ["simulate", "demo-quick", "--participants", "8,x", "--out", str(tmp_path / "x")]
    )
    assert result.exit_code == 2
    assert "comma-separated whole numbers" in result.output and "Traceback" not in result.output
    bad = tmp_path / "params.yaml"
    bad.write_text("format: something-else\n")
    result = CliRunner().invoke(
        app, ["simulate", "demo-quick", "--params", str(bad), "--out", str(tmp_path / "y")]
    )
    assert result.exit_code == 2 and "not a simulated-participant parameters file" in result.output


@pytest.mark.slow
def test_the_design_benchmark_prints_cpu_per_participant() -> None:
    result = CliRunner().invoke(app, ["bench", "design", "--quick"])
    assert result.exit_code == 0, result.output
    assert "CPU per participant, s" in result.output and "CPU per tick, us" in result.output
    share = next(
        line
        for line in result.output.splitlines()
        if line.startswith("ticks run in the quiet stretch")
    )
    assert 0 < int(share.split()[-1].rstrip("%")) <= 100
    # Every stage is split out (µs a tick, share), and the trials are listed with their ticks.
    _, split = result.output.split("CPU per tick by stage")
    rows = {line[:52].strip(): line[52:].split() for line in split.splitlines()[1:]}
    assert set(rows) == {
        "inference",
        "robot twin",
        "task geometry",
        "feedback",
        "distractor",
        "participant",
        "scheduler",
        "loop",
    }
    assert float(rows["inference"][0]) > 0 and rows["inference"][1].endswith("%")
    assert "ar_haptic, placing" in result.output and "goal_reached" in result.output
