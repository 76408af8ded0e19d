"""A wristband that is gone: before a trial opens it, or while a trial runs (issue 27, items 7-8).

Real sessions on the wall clock (``run_session``, as ``labkit session run`` calls it) with the
simulated participant and a serial wristband: labkit's wire twin on a real pty, which the test
closes at a chosen moment through the experimenter's side of the session (its UI), the way a
wristband that is switched off or walks out of Bluetooth range vanishes.
"""

from __future__ import annotations

import contextlib
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from labkit.cli import app
from labkit.devices.wristband_twin import PtyTwin
from labkit.errors import DeviceError
from labkit.preflight import PreflightResult
from labkit.preflight.devices import check_devices
from labkit.protocol.model import load_protocol
from labkit.record.audit import audit_study
from labkit.record.models import TrialState
from labkit.record.study_folder import open_study
from labkit.sim import SimulatedParticipant
from labkit.study.session import SessionOptions, run_session
from labkit.study.session_ui import QuietUI

PROTOCOL_PATH = Path(__file__).with_name("wristband_haptic.yaml")
PROTOCOL = load_protocol(PROTOCOL_PATH)

pytestmark = [pytest.mark.timeout(300), pytest.mark.slow]


def _study(folder: Path) -> Path:
    study = folder / "study"
    runner = CliRunner()
    init = runner.invoke(app, ["study", "init", str(study), "--protocol", str(PROTOCOL_PATH)])
    assert init.exit_code == 0, init.output
    add = runner.invoke(app, ["participant", "add", str(study), "P01", "--consent"])
    assert add.exit_code == 0, add.output
    return study


def _options(port: Path) -> SessionOptions:
    return SessionOptions(
        participant="sim",
        simulated=SimulatedParticipant.from_protocol,
        yes=True,
        familiarisation=False,
        clock="wall",
        # SCHED_FIFO where permitted, as `labkit session run` does: this shared machine may
        # otherwise miss the trial's deadline rule, which is not what these tests are about.
        realtime=True,
        wristband=str(port),
    )


def _cleared(options: SessionOptions) -> PreflightResult:
    """The devices checked for real (the twin answers); this PC's timing is not the subject."""
    devices = tuple(
        check_devices(PROTOCOL, participant="sim", wristband=options.wristband or "sim")
    )
    assert all(c.ready for c in devices), devices
    return PreflightResult(devices)


class _VanishBeforeTrial(QuietUI):
    """Confirms the trial, but the wristband vanishes between the check and the trial."""

    def __init__(self, twin: PtyTwin) -> None:
        self.twin = twin

    def confirm_trial(self, trial, *, practice):  # type: ignore[no-untyped-def]
        self.twin.stop()
        return True


class _VanishAsTrialStarts(QuietUI):
    """The wristband vanishes once the trial's devices are open, before its first tick: the
    whole trial runs with the link down (and the driver trying to reconnect)."""

    def __init__(self, twin: PtyTwin) -> None:
        self.twin = twin

    def watch_trial(self, trial, loop):  # type: ignore[no-untyped-def]
        band = loop.devices.wristband
        self.twin.stop()
        deadline = time.monotonic() + 60
        while band.connected:  # the driver's I/O thread notices the pty close
            assert time.monotonic() < deadline, "the driver never saw the device vanish"
            time.sleep(0.01)
        return contextlib.nullcontext()


def test_a_wristband_gone_before_the_trial_is_said_to_be_gone_and_the_same_call_resumes(
    tmp_path: Path,
):
    study = _study(tmp_path)
    link = tmp_path / "band"
    twin = PtyTwin(link=link).start()
    options = _options(link)
    cleared = _cleared(options)
    with pytest.raises(DeviceError) as gone:
        run_session(study, "P01", options, _VanishBeforeTrial(twin), preflight=cleared)
    message = str(gone.value)
    assert "the device is gone" in message and str(link) in message, message
    assert "lock" not in message and "\n" not in message
    with open_study(study) as ledger:
        trials = ledger.trials("P01")
        # Not started: no trial left running, no empty file behind.
        assert all(t.state in (TrialState.PLANNED, TrialState.ABORTED) for t in trials), [
            (t.id, t.state) for t in trials
        ]
        assert not any(t.state is TrialState.RUNNING for t in trials)
    assert not list((study / "recordings").rglob("*.mcap"))
    assert audit_study(study).ok
    # The device is back at the same path: the same call resumes and completes the trial.
    with PtyTwin(link=link) as back:
        outcome = run_session(study, "P01", options, QuietUI(), preflight=_cleared(options))
        assert back.twin is not None
    assert outcome.finished and outcome.resumed
    with open_study(study) as ledger:
        states = [t.state for t in ledger.trials("P01")]
    assert states[-1] is TrialState.COMPLETE and TrialState.RUNNING not in states, states


def test_a_trial_with_its_link_down_is_degraded_and_passes_the_audit(tmp_path: Path):
    study = _study(tmp_path)
    link = tmp_path / "band"
    twin = PtyTwin(link=link).start()
    try:
        options = _options(link)
        outcome = run_session(
            study, "P01", options, _VanishAsTrialStarts(twin), preflight=_cleared(options)
        )
    finally:
        twin.stop()
    assert outcome.finished
    with open_study(study) as ledger:
        trials = ledger.trials("P01")
        # One complete trial (an attempt before it may have aborted on this loaded machine,
        # a missed deadline say: the session reruns it, which is not what is tested here).
        (trial,) = [t for t in trials if t.state is TrialState.COMPLETE]
        codes = {f.code for f in ledger.faults() if f.trial_id == trial.id}
    assert trial.state is TrialState.COMPLETE and trial.degraded
    assert codes & {"link_lost", "link_down"}, codes
    assert (trial.message_counts or {}).get("/wristband/frames", 0) == 0
    report = audit_study(study)
    problems = [p for t in report.trials for p in t.problems]
    frames = [p for p in problems if "/wristband/frames" in p.detail]
    assert frames and all(p.severity == "warning" for p in frames), frames
    assert "link was down" in frames[0].detail
    # Only that warning, and the control-tick gaps a loaded 2-core machine may show.
    assert all(p.code in ("missing_channel", "gap") for p in problems), problems
    assert not any(p.severity == "error" and p.code == "missing_channel" for p in problems)
