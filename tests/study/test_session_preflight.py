"""The checks before a session refuse in one place: a script calling ``run_session`` is refused
what ``labkit session run`` is refused, with the same message (issue 24, item 3)."""

from __future__ import annotations

import numpy as np
import pytest
from typer.testing import CliRunner

from labkit.cli import app
from labkit.errors import StudyError
from labkit.preflight import (
    DEVICES_NOT_READY,
    DeviceCheck,
    PreflightError,
    PreflightResult,
    TimingError,
    judge_timing,
    run_preflight,
)
from labkit.protocol.model import bundled_protocol, load_protocol
from labkit.record.study_folder import open_study
from labkit.sim import SimulatedParticipant
from labkit.study.session import SessionOptions, run_session

PROTOCOL = load_protocol(bundled_protocol("demo-quick"))
SIM = SessionOptions(
    participant="sim", simulated=SimulatedParticipant.from_protocol, yes=True, familiarisation=False
)
WALL_SIM = SessionOptions(
    participant="sim",
    simulated=SimulatedParticipant.from_protocol,
    yes=True,
    familiarisation=False,
    clock="wall",
    realtime=False,
)


def _nothing_ran(study) -> bool:
    with open_study(study) as ledger:
        return not ledger.sessions("P01")


def _failing_timing():
    lateness = np.full(3000, 100_000)
    lateness[1000:1012] = 3_000_000  # 12 ticks later than 2 ms within 1 s
    return judge_timing(lateness, 1000.0, PROTOCOL.timing, realtime=False)


def test_a_wall_clock_session_needs_the_checks_first(enrolled_study):
    study = enrolled_study("P01")
    with pytest.raises(PreflightError, match=r"labkit\.preflight\.run_preflight"):
        run_session(study, "P01", WALL_SIM)
    assert _nothing_ran(study)


def test_a_device_not_ready_refuses_the_session_as_the_cli_does(enrolled_study, monkeypatch):
    study = enrolled_study("P01")
    broken = PreflightResult((DeviceCheck("robot", False, False, "no answer", "franka"),))
    with pytest.raises(PreflightError) as refused:
        run_session(study, "P01", SIM, preflight=broken)
    assert str(refused.value).startswith(DEVICES_NOT_READY)
    assert _nothing_ran(study)
    # The command line prints the same refusal (a person with no display the eye can see).
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    result = CliRunner().invoke(
        app, ["session", "run", str(study), "P01", "--joystick", "keyboard"]
    )
    assert result.exit_code == 2 and DEVICES_NOT_READY in " ".join(result.output.split())
    assert "Measuring this PC" not in result.output  # no timing run on a PC that cannot start
    assert _nothing_ran(study)


def test_a_failing_timing_refuses_unless_accepted(enrolled_study):
    study = enrolled_study("P01")
    ready = run_preflight(PROTOCOL, SIM)
    assert ready.devices_ready and ready.timing is None and not ready.timing_needed
    slow = PreflightResult(ready.devices, _failing_timing(), timing_needed=True)
    assert not slow.ready
    with pytest.raises(TimingError, match="--accept-timing"):
        run_session(study, "P01", WALL_SIM, preflight=slow)
    assert _nothing_ran(study)
    accepted = PreflightResult(
        ready.devices, _failing_timing(), timing_needed=True, accept_timing=True
    )
    timing = accepted.require()
    assert timing is not None and timing.accepted and not accepted.ready
    missing = PreflightResult(ready.devices, timing_needed=True)
    with pytest.raises(PreflightError, match="timing check"):
        missing.require()


def test_a_checked_simulated_session_runs_and_the_json_keeps_its_keys(enrolled_study):
    study = enrolled_study("P01")
    checked = run_preflight(PROTOCOL, SIM)
    assert set(checked.as_dict()) == {"ready", "devices", "timing"}
    outcome = run_session(study, "P01", SIM, preflight=checked)
    assert outcome.finished and outcome.trials_aborted == 0


def test_the_live_rule_is_stated_once(enrolled_study):
    study = enrolled_study("P01")
    with pytest.raises(StudyError) as by_options:
        SessionOptions(
            participant="sim", simulated=SimulatedParticipant.from_protocol, live=object()
        )  # any live link: the clock alone decides
    result = CliRunner().invoke(
        app, ["session", "run", str(study), "P01", "--participant", "sim", "--live", "0"]
    )
    assert result.exit_code == 2 and str(by_options.value) in " ".join(result.output.split())
    assert "Devices" not in result.output  # refused before a server or a device was opened


def test_a_stall_counts_in_the_time_the_timing_check_ran():
    # Walking issue 25: "Measuring this PC's control loop for 3 s ..." then "Timing NOT OK: 1 s
    # of the 1 kHz loop": the loop skips the grid ticks a stall passed over, and only the
    # ticks run were counted. Here 3 s: 1281 ticks run and 1719 skipped after one 1.7 s stall.
    lateness = np.full(1281, 100_000)
    lateness[640] = 1_719_400_000
    check = judge_timing(lateness, 1000.0, PROTOCOL.timing, realtime=False, skipped=1719)
    assert check.ticks == 1281 and check.seconds == 3.0
    said = check.summary()
    assert said.startswith("Timing NOT OK: 3 s of the 1 kHz loop on this PC"), said
    assert "stopped the robot at its first breach: one tick 1719.4 ms late" in said, said
