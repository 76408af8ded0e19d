"""A whole Haptic trial on the wall clock with ``--wristband`` on the emulated firmware's pty.

The session runs as an experimenter runs it (``labkit session run ... --participant sim
--clock wall --wristband PORT``, a subprocess); the far end is the AVR image under simavr. Every
delivered prompt must have its ACK and DONE recorded, ``labkit audit`` must pass (and fail when
``/wristband/frames`` is missing), and a device reset mid-trial marks the trial degraded without
stopping it. The CLI's ``wristband ping`` and ``devices check`` run against the Python twin.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import threading
import time
from pathlib import Path

import pandas as pd
import pytest
from mcap.reader import make_reader
from mcap.writer import Writer
from typer.testing import CliRunner
from wristband_rig import Emulator, emulator_fixture

from labkit.cli import app
from labkit.devices.wristband_twin import PtyTwin
from labkit.preflight.devices import check_devices
from labkit.protocol.model import load_protocol
from labkit.record.export import export_study
from labkit.record.study_folder import open_study

PROTOCOL = Path(__file__).with_name("wristband_haptic.yaml")
runner = CliRunner()

pytestmark = [pytest.mark.external, pytest.mark.timeout(300)]


def _cli(*args: str, timeout: float = 240) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, SDL_VIDEODRIVER="dummy", SDL_AUDIODRIVER="dummy", COLUMNS="200")
    return subprocess.run(
        [sys.executable, "-m", "labkit", *args],
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
        check=False,
    )


def _study(folder: Path) -> Path:
    study = folder / "study"
    assert (
        runner.invoke(app, ["study", "init", str(study), "--protocol", str(PROTOCOL)]).exit_code
        == 0
    )
    assert runner.invoke(app, ["participant", "add", str(study), "P01", "--consent"]).exit_code == 0
    return study


def _run_session(study: Path, port: Path) -> subprocess.CompletedProcess[str]:
    # SCHED_FIFO (--realtime, the default) where permitted: the emulator takes most of a core.
    # --accept-timing: this shared machine may miss the deadline rule in the start-up timing
    # check, which is not what this test is about (the trial's own rule still applies).
    return _cli(
        "session",
        "run",
        str(study),
        "P01",
        "--participant",
        "sim",
        "--clock",
        "wall",
        "--wristband",
        str(port),
        "--yes",
        "--no-familiarisation",
        "--accept-timing",
    )


def _messages(path: Path, topic: str) -> list[tuple[int, dict]]:
    with path.open("rb") as f:
        return [
            (m.log_time, json.loads(m.data))
            for _, _, m in make_reader(f).iter_messages(topics=[topic])
        ]


def _complete_trial_file(study: Path) -> Path:
    with open_study(study) as ledger:
        trials = [t for t in ledger.trials("P01") if t.state.value == "complete"]
        assert len(trials) == 1, [(t.id, t.state, t.abort_reason) for t in ledger.trials("P01")]
        return study / str(trials[0].mcap_path)


@pytest.fixture
def emulator(tmp_path: Path):
    yield from emulator_fixture(tmp_path)


def _strip_frames(src: Path, dst: Path) -> None:
    """A copy of an MCAP file without the /wristband/frames messages (channel kept)."""
    with src.open("rb") as f_in, dst.open("wb") as f_out:
        reader = make_reader(f_in)
        summary = reader.get_summary()
        assert summary is not None
        writer = Writer(f_out)
        writer.start(profile=reader.get_header().profile, library="test")
        schema_ids = {
            sid: writer.register_schema(s.name, s.encoding, s.data)
            for sid, s in summary.schemas.items()
        }
        channel_ids = {
            cid: writer.register_channel(
                c.topic, c.message_encoding, schema_ids[c.schema_id], c.metadata
            )
            for cid, c in summary.channels.items()
        }
        for record in reader.iter_metadata():
            writer.add_metadata(record.name, record.metadata)
        for _, channel, message in reader.iter_messages():
            if channel.topic != "/wristband/frames":
                writer.add_message(
                    channel_ids[channel.id],
                    message.log_time,
                    message.data,
                    message.publish_time,
                    message.sequence,
                )
        writer.finish()


@pytest.mark.slow
def test_haptic_trial_on_the_emulated_wristband(emulator: Emulator, tmp_path: Path):
    study = _study(tmp_path)
    run = _run_session(study, emulator.link)
    assert run.returncode == 0, run.stdout + run.stderr
    path = _complete_trial_file(study)
    prompts = [p for _, p in _messages(path, "/autonomy/prompt")]
    delivered = {p["seq"] for p in prompts if p["event"] == "decided" and p["delivered"]}
    assert delivered, "the trial delivered no prompt: nothing was tested"
    # Each delivered prompt is acknowledged, then either plays to its end or is pre-empted by
    # the next one or by the trial's end: on a loaded machine the emulator runs slower than
    # real time, so a pattern may still be playing when the next prompt comes or the trial
    # ends (which outcome is a matter of speed). Every prompt's life ends in the file.
    finished = 0
    for seq in delivered:
        ends = [p for p in prompts if p["seq"] == seq and p["event"] == "preempted"]
        events = [p["event"] for p in prompts if p["seq"] == seq]
        if events == ["decided", "preempted"]:  # decided as the trial ended, before its ACK
            assert ends[0]["detail"].startswith("trial_end:"), ends
            continue
        assert events[:2] == ["decided", "acknowledged"], (seq, events)
        assert events[2:] in (["finished"], ["preempted"]), (seq, events)
        finished += events[2:] == ["finished"]
        ack = next(p for p in prompts if p["seq"] == seq and p["event"] == "acknowledged")
        assert ack["ack"] is True and ack["ack_latency_ns"] > 0
    frames = [f for _, f in _messages(path, "/wristband/frames")]
    commands = [(f["direction"], f["command"]) for f in frames]
    assert commands.count(("tx", "PLAY")) == len(delivered)
    assert commands.count(("rx", "ACK")) >= len(delivered)
    assert commands.count(("rx", "DONE")) == finished  # the device reports each pattern's end
    assert all(f["ok"] for f in frames)
    with open_study(study) as ledger:
        assert ledger.sessions("P01")[0].wristband == str(emulator.link)
        assert not any(t.degraded for t in ledger.trials("P01"))
    with path.open("rb") as f:
        meta = {m.name: m.metadata for m in make_reader(f).iter_metadata()}["labkit.trial"]
    assert meta["wristband"] == str(emulator.link)

    audit = _cli("audit", str(study), "--json")
    found = [p for t in json.loads(audit.stdout)["trials"] for p in t["problems"]]
    # Only control-tick gaps may show: a wall-clock trial beside the emulator on this loaded
    # 2-core machine can miss a 20-period stretch, which the audit rightly calls an error.
    assert all(p["code"] == "gap" for p in found), found
    assert audit.returncode == (1 if any(p["severity"] == "error" for p in found) else 0)
    # Without its frames the same trial fails the audit: a haptic condition on a serial
    # wristband must record what went over the link.
    stripped = tmp_path / "stripped"
    shutil.copytree(study, stripped)
    target = stripped / path.relative_to(study)
    _strip_frames(path, target)
    audit = _cli("audit", str(stripped), "--json")
    assert audit.returncode == 1
    problems = [p for t in json.loads(audit.stdout)["trials"] for p in t["problems"]]
    assert any(
        p["code"] == "missing_channel" and "/wristband/frames" in p["detail"] for p in problems
    ), problems


@pytest.mark.slow
def test_a_device_reset_mid_trial_degrades_the_trial_but_never_stops_it(
    emulator: Emulator, tmp_path: Path
):
    study = _study(tmp_path)

    # Reset the emulated device once the trial is under way (its first prompt sent).
    def reset_when_playing() -> None:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            trace = emulator.trace_path.read_text() if emulator.trace_path.exists() else ""
            if " tighten 1" in trace:
                time.sleep(0.05)
                emulator.reset()
                return
            time.sleep(0.05)

    resetter = threading.Thread(target=reset_when_playing, daemon=True)
    resetter.start()
    run = _run_session(study, emulator.link)
    resetter.join(timeout=5)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "degraded" in run.stdout
    with open_study(study) as ledger:
        trials = ledger.trials("P01")
        degraded = [t for t in trials if t.degraded]
        assert degraded, [(t.id, t.state, t.degraded) for t in trials]
        faults = [f for f in ledger.faults() if f.device == "wristband"]
        # The reset degrades the trial it came in. On a busy machine an earlier trial may be
        # degraded too (its control loop fell behind), so the reset's trial need not be the first.
        resets = [f for f in faults if f.code == "device_reset"]
        assert resets and {f.trial_id for f in resets} <= {t.id for t in degraded}, (
            [(f.code, f.trial_id) for f in faults],
            [t.id for t in degraded],
        )
        complete = [t for t in trials if t.state.value == "complete"]
    # The robot never stopped for it: the degraded trial ran to its protocol end.
    assert complete and complete[0].end_reason == "goal_reached"
    exported = export_study(study, tmp_path / "out")
    table = pd.read_csv(next(p for p in exported if p.name == "trials.csv"))
    assert "degraded" in table.columns
    by_id = dict(zip(table.trial_id, table.degraded, strict=True))
    assert all(by_id[t.id] for t in degraded if t.id in by_id)


@pytest.mark.slow
def test_wristband_ping_cli_against_the_twin(tmp_path: Path):
    with PtyTwin() as twin:
        result = runner.invoke(app, ["wristband", "ping", twin.path, "--json"])
        assert result.exit_code == 0, result.output
        report = json.loads(result.output)
        assert report["firmware"] == "1.0.0-twin" and report["protocol"] == 1
        assert report["motors"] == 6 and report["ping_ms"] > 0
        played = runner.invoke(
            app, ["wristband", "ping", f"{twin.path}@115200", "--pattern", "test", "--json"]
        )
        assert played.exit_code == 0, played.output
        report = json.loads(played.output)
        assert report["done"] is True and report["ack_latency_ms"] > 0
        text = runner.invoke(app, ["wristband", "ping", twin.path])
        assert "firmware 1.0.0-twin (twin), protocol 1, 6 motors" in text.output
        bad = runner.invoke(app, ["wristband", "ping", twin.path, "--pattern", "spin"])
        assert bad.exit_code == 2 and "no wristband pattern 'spin'" in bad.output
    absent = runner.invoke(app, ["wristband", "ping", str(tmp_path / "nope")])
    assert absent.exit_code == 2
    assert "cannot open the wristband port" in absent.output
    assert "Traceback" not in absent.output


@pytest.mark.slow
def test_devices_check_names_the_firmware_and_plays_test(tmp_path: Path):
    with PtyTwin() as twin:
        result = runner.invoke(
            app,
            [
                "devices",
                "check",
                "--protocol",
                str(PROTOCOL),
                "--participant",
                "sim",
                "--wristband",
                twin.path,
                "--play-test",
            ],
        )
        assert result.exit_code == 0, result.output
        assert twin.twin is not None and [p[1] for p in twin.twin.played] == ["test"]
        # The table wraps its cells; the same check from the library, unwrapped:
        check = next(
            c
            for c in check_devices(
                load_protocol(PROTOCOL), participant="sim", wristband=twin.path, play_test=True
            )
            if c.device == "wristband"
        )
        assert check.ready and not check.simulated
        assert check.detail.startswith(f"firmware 1.0.0-twin (twin) on {twin.path}, protocol 1")
        assert "test pattern played" in check.detail
    result = runner.invoke(
        app,
        [
            "devices",
            "check",
            "--protocol",
            str(PROTOCOL),
            "--participant",
            "sim",
            "--wristband",
            str(tmp_path / "gone"),
        ],
    )
    assert result.exit_code == 2  # not ready: the CLI's error exit
    assert "Traceback" not in result.output


def test_serial_wristband_needs_the_wall_clock(tmp_path: Path):
    study = _study(tmp_path)
    result = runner.invoke(
        app,
        [
            "session",
            "run",
            str(study),
            "P01",
            "--participant",
            "sim",
            "--wristband",
            "/dev/rfcomm0",
            "--yes",
        ],
    )
    assert result.exit_code == 2
    assert "--clock wall" in result.output
