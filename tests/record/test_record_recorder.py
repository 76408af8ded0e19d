"""The trial recorder: round trip, schemas, failures surfaced, bounded loss on SIGKILL."""

from __future__ import annotations

import hashlib
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import orjson
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from mcap.reader import make_reader

from labkit import channels as ch
from labkit.errors import RecordError
from labkit.numeric_environment import numeric_environment
from labkit.record.mcap_scan import scan_mcap
from labkit.record.recorder import (
    METADATA_NAME,
    NUMERIC_ENVIRONMENT_NAME,
    RecorderClosedError,
    TrialRecorder,
)
from labkit.record.recover import recover


def _tick_messages(tick: int) -> list[tuple[str, dict]]:
    """One control tick's worth of schema-valid messages."""
    a_h = [0.1, 0.0, -0.05]
    return [
        (
            ch.ROBOT_STATE,
            {
                "tick": tick,
                "state": [0.3, 0.0, 0.2],
                "position_m": [0.3, 0.0, 0.2],
                "orientation_xyzw": [0, 0, 0, 1],
                "safety": "ok",
            },
        ),
        (ch.JOYSTICK, {"tick": tick, "axes": [1.0, 0.0], "buttons": [0, 1], "a_h": a_h}),
        (ch.BELIEF, {"tick": tick, "belief": [0.25] * 4, "updated": True}),
        (ch.ASSISTANCE, {"tick": tick, "a_h": a_h, "a_r": a_h, "a": a_h, "alpha": 0.4}),
        (ch.CRITICALITY, {"tick": tick, "C": 0.01, "sigma": 0.02, "critical": False}),
        (
            ch.CONTROL_TICK,
            {"tick": tick, "scheduled_ns": tick, "actual_ns": tick, "lateness_ns": 0},
        ),
    ]


def _read_back(path: Path) -> list[tuple[str, int, dict]]:
    with open(path, "rb") as f:
        reader = make_reader(f, validate_crcs=True)
        return [
            (c.topic, m.log_time, orjson.loads(m.data))
            for _, c, m in reader.iter_messages(log_time_order=False)
        ]


@pytest.mark.slow
def test_round_trip_embeds_schemas_metadata_and_every_message(
    tmp_path: Path, trial_metadata: dict
) -> None:
    path = tmp_path / "trial.mcap"
    written = []
    with TrialRecorder(path, metadata=trial_metadata, validate=True, chunk_max_bytes=4096) as rec:
        for tick in range(500):
            messages = _tick_messages(tick)
            if tick % 2:
                rec.write_many(tick * 1_000_000, messages)
            else:
                for topic, payload in messages:
                    rec.write(topic, tick * 1_000_000, payload)
            written += [(t, tick * 1_000_000, p) for t, p in messages]
        rec.write(ch.TRIAL_EVENTS, 500_000_000, orjson.dumps({"event": "end"}))
        written.append((ch.TRIAL_EVENTS, 500_000_000, {"event": "end"}))
    summary = rec.summary
    assert _read_back(path) == written
    assert summary.sha256 == hashlib.sha256(path.read_bytes()).hexdigest()
    assert summary.message_counts[ch.BELIEF] == 500 and summary.message_counts[ch.AR_SCENE] == 0
    assert summary.message_count == len(written) and summary.chunk_count > 1
    assert (summary.first_log_time_ns, summary.last_log_time_ns) == (0, 500_000_000)
    with open(path, "rb") as f:
        reader = make_reader(f, validate_crcs=True)
        summary_section = reader.get_summary()
        meta, machine = list(reader.iter_metadata())
    assert summary_section is not None and summary_section.statistics is not None
    assert summary_section.statistics.message_count == len(written)
    names = {s.name: s for s in summary_section.schemas.values()}
    for c in ch.CHANNELS.values():
        assert names[c.schema_name].data == ch.schema_bytes(c.schema_name)
        assert names[c.schema_name].encoding == "jsonschema"
    assert meta.name == METADATA_NAME
    assert meta.metadata["participant"] == "P01" and meta.metadata["seed"] == "7"
    assert meta.metadata["labkit_version"]
    # The machine's numeric environment, to explain a last-bit difference between two runs.
    assert machine.name == NUMERIC_ENVIRONMENT_NAME
    assert machine.metadata == numeric_environment() and machine.metadata["blas"]
    assert all(c.message_encoding == "json" for c in summary_section.channels.values())
    scan = scan_mcap(path)
    assert scan.complete, scan.problems
    # Every message written validates against its channel's schema.
    for topic, _, payload in written:
        ch.validate_message(topic, payload)


@settings(max_examples=25, deadline=None)
@given(
    st.lists(
        st.tuples(
            st.sampled_from([ch.BELIEF, ch.TRIAL_EVENTS]),
            st.integers(0, 2**62),
            st.text(max_size=30),
        ),
        max_size=40,
    )
)
def test_any_sequence_round_trips(
    tmp_path_factory: pytest.TempPathFactory, items: list[tuple[str, int, str]]
) -> None:
    path = tmp_path_factory.mktemp("rt") / "t.mcap"
    meta = dict(
        study="s",
        participant="p",
        session=1,
        condition="gui",
        task="placing",
        trial=1,
        protocol_sha256="0",
        seed=0,
    )
    with TrialRecorder(path, metadata=meta, chunk_max_bytes=256) as rec:
        for topic, t, text in items:
            rec.write(topic, t, {"note": text})
    assert _read_back(path) == [(topic, t, {"note": text}) for topic, t, text in items]
    assert scan_mcap(path).complete


def test_refusals(tmp_path: Path, trial_metadata: dict) -> None:
    path = tmp_path / "t.mcap"
    path.write_bytes(b"precious")
    with pytest.raises(RecordError, match="never overwritten"):
        TrialRecorder(path, metadata=trial_metadata)
    assert path.read_bytes() == b"precious"
    with pytest.raises(RecordError, match="lacks participant"):
        TrialRecorder(
            tmp_path / "u.mcap",
            metadata={k: v for k, v in trial_metadata.items() if k != "participant"},
        )
    with pytest.raises(ch.UnknownTopicError):
        TrialRecorder(tmp_path / "w.mcap", metadata=trial_metadata, topics=["/bogus"])
    assert not (tmp_path / "w.mcap").exists()
    rec = TrialRecorder(tmp_path / "v.mcap", metadata=trial_metadata, topics=[ch.BELIEF])
    with pytest.raises(ch.UnknownTopicError, match="/no/such"):
        rec.write("/no/such", 0, {})
    with pytest.raises(RecordError, match="not declared"):
        rec.write(ch.JOYSTICK, 0, {})
    rec.close()
    with pytest.raises(RecorderClosedError):
        rec.write(ch.BELIEF, 0, {"tick": 0, "belief": [1.0], "updated": False})


def test_a_recording_takes_its_name_only_once_its_start_is_written(
    tmp_path: Path, trial_metadata: dict, monkeypatch: pytest.MonkeyPatch
) -> None:
    import labkit.record.recorder as recorder_module

    path = tmp_path / "t.mcap"
    seen = []
    publish = recorder_module.publish_new

    def watched(tmp: Path, final: Path) -> None:
        start = scan_mcap(tmp)  # what is on disk under the temporary name at that moment
        seen.append(
            (
                final.exists(),
                start.header is not None,
                len(start.channels),
                dict(start.metadata).get("labkit.trial", {}).get("participant"),
            )
        )
        publish(tmp, final)

    monkeypatch.setattr(recorder_module, "publish_new", watched)
    with TrialRecorder(path, metadata=trial_metadata) as rec:
        rec.write(ch.TRIAL_EVENTS, 1, {"event": "start", "tick": 0})
    assert seen == [(False, True, len(ch.CHANNELS), trial_metadata["participant"])]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.mcap"]
    assert scan_mcap(path).complete


_KILLED_AT_THE_START = textwrap.dedent("""
    import os, signal, sys
    import labkit.record.recorder as recorder
    from labkit.record.recorder import TrialRecorder

    recorder.publish_new = lambda tmp, final: os.kill(os.getpid(), signal.SIGKILL)
    TrialRecorder(sys.argv[1], metadata={
        "study": "s", "participant": "P01", "session": 1, "condition": "gui", "task": "t",
        "trial": 1, "protocol_sha256": "0" * 64, "seed": 1})
""")


def test_a_kill_before_the_start_is_whole_leaves_no_file_under_the_trials_name(
    tmp_path: Path,
) -> None:
    path = tmp_path / "t.mcap"
    child = subprocess.run(
        [sys.executable, "-c", _KILLED_AT_THE_START, str(path)], timeout=60, check=False
    )
    assert child.returncode == -signal.SIGKILL
    assert not path.exists()
    (left,) = tmp_path.iterdir()  # only the temporary start, which resume clears
    assert left.name.startswith(".t.mcap.") and left.name.endswith(".tmp")


def test_a_message_it_cannot_encode_is_dropped_counted_and_recorded_not_fatal(
    tmp_path: Path, trial_metadata: dict
) -> None:
    path = tmp_path / "t.mcap"
    rec = TrialRecorder(path, metadata=trial_metadata, chunk_max_age_s=0.01)
    rec.write(ch.TRIAL_EVENTS, 0, {"event": "start"})
    # An integer beyond 64 bits (a hostile client's 1e20 as an int), and a value not JSON.
    rec.write(ch.AR_RENDERED, 1, {"frame_log_time_ns": 10**20, "received_ns": 1})
    rec.write_many(2, [(ch.BELIEF, {"tick": 1, "belief": [2**64], "updated": True})])
    rec.write(ch.TRIAL_EVENTS, 3, {"event": object()})
    for tick in range(4, 200):
        rec.write_many(tick, _tick_messages(tick))
    rec.write(ch.TRIAL_EVENTS, 200, {"event": "end"})
    summary = rec.close()
    assert summary.dropped_counts == {ch.AR_RENDERED: 1, ch.BELIEF: 1, ch.TRIAL_EVENTS: 1}
    back = _read_back(path)
    kept = [m for m in back if m[0] != ch.DEVICE_STATUS]
    assert len(kept) == 2 + 196 * len(_tick_messages(0))
    assert [m[2]["event"] for m in kept if m[0] == ch.TRIAL_EVENTS] == ["start", "end"]
    faults = [m[2] for m in back if m[0] == ch.DEVICE_STATUS]
    assert sorted(f["faults"][0]["detail"].split(" message")[0] for f in faults) == [
        f"dropped a {topic}" for topic in sorted((ch.AR_RENDERED, ch.BELIEF, ch.TRIAL_EVENTS))
    ]
    for fault in faults:
        ch.validate_message(ch.DEVICE_STATUS, fault)
        assert fault["device"] == "recorder" and fault["faults"][0]["code"] == "unencodable_message"


_UNWRITABLE = textwrap.dedent("""
    import resource, signal, sys
    from labkit.record.recorder import RecorderFailedError, TrialRecorder
    # A file that may not grow past 256 KiB: the writer's next write fails (EFBIG), as on a
    # full or failing disk. SIGXFSZ would kill the process instead: ignored here.
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    resource.setrlimit(resource.RLIMIT_FSIZE, (256 * 1024, 256 * 1024))
    meta = dict(study="s", participant="P01", session=1, condition="gui", task="placing",
                trial=1, protocol_sha256="0" * 64, seed=7)
    rec = TrialRecorder(sys.argv[1], metadata=meta, chunk_max_bytes=16 * 1024, compression="")
    tick = 0
    try:
        while tick < 10_000_000:
            rec.write("/autonomy/criticality",
                      tick, {"tick": tick, "C": 0.0, "sigma": 0.1, "critical": False})
            tick += 1
        print("never failed", flush=True)
    except RecorderFailedError as error:
        print("failed", tick, error, flush=True)
    try:
        rec.close()
    except RecorderFailedError as error:
        print("close failed", error, flush=True)
""")


def test_a_writer_that_cannot_write_fails_the_trial_and_keeps_what_came_before(
    tmp_path: Path,
) -> None:
    path = tmp_path / "t.mcap"
    run = subprocess.run(
        [sys.executable, "-c", _UNWRITABLE, str(path)],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("failed "), run.stdout + run.stderr
    assert "close failed" in run.stdout and "recover" in run.stdout
    written = int(run.stdout.split()[1])
    assert path.stat().st_size <= 256 * 1024
    kept = recover(path, tmp_path / "recovered.mcap")
    ticks = [m[2]["tick"] for m in _read_back(tmp_path / "recovered.mcap")]
    # What reached the file is whole and in order, from the first tick on.
    assert ticks == list(range(len(ticks))) and len(ticks) <= written
    # Every chunk closed before the limit is kept: 256 KiB hold about 2,000 of these messages
    # (with their indexes), and at most the last 16 KiB chunk is lost.
    assert len(ticks) >= 1_500, len(ticks)
    assert sum(kept.message_counts.values()) == len(ticks)


def test_validate_reports_a_payload_that_breaks_its_schema(
    tmp_path: Path, trial_metadata: dict
) -> None:
    rec = TrialRecorder(tmp_path / "t.mcap", metadata=trial_metadata, validate=True)
    rec.write(ch.CRITICALITY, 0, {"tick": 0, "C": -1.0, "sigma": 0.1, "critical": False})
    with pytest.raises(ch.MessageValidationError, match=r"C: -1\.0 is less than the minimum"):
        rec.close()


_KILLED_WRITER = textwrap.dedent("""
    import sys, time
    from labkit.record.recorder import TrialRecorder
    meta = dict(study="s", participant="P01", session=1, condition="gui", task="placing",
                trial=1, protocol_sha256="0" * 64, seed=7)
    rec = TrialRecorder(sys.argv[1], metadata=meta, chunk_max_age_s=float(sys.argv[2]))
    pause_after = int(sys.argv[3]) if len(sys.argv) > 3 else -1
    period_ns = 1_000_000
    next_ns = time.time_ns()
    tick = 0
    while True:  # a 1 kHz loop writing 5 messages a tick, stamped with the wall clock
        if tick == pause_after:  # then it stops writing, as a trial waiting for a person
            print("paused", flush=True)
            time.sleep(3600)
        now = time.time_ns()
        rec.write_many(now, [
            ("/control/tick", {"tick": tick, "scheduled_ns": next_ns, "actual_ns": now,
                               "lateness_ns": now - next_ns}),
            ("/autonomy/belief", {"tick": tick, "belief": [0.25] * 4, "updated": True}),
            ("/autonomy/criticality", {"tick": tick, "C": 0.0, "sigma": 0.1,
                                       "critical": False}),
            ("/joystick", {"tick": tick, "axes": [0.0, 1.0], "buttons": [0], "a_h": [0, 0.1]}),
            ("/robot/state", {"tick": tick, "state": [0.1, 0.2], "position_m": [0.1, 0.2, 0]}),
        ])
        tick += 1
        next_ns += period_ns
        while time.time_ns() < next_ns:
            time.sleep(0.0002)
""")


@pytest.mark.slow
def test_sigkill_mid_write_loses_only_the_open_chunk_and_recover_keeps_the_rest(
    tmp_path: Path,
) -> None:
    """A kill at an arbitrary moment of a 1 kHz writer; how much it loses in wall time (the
    design's ~0.1 s, more on a loaded machine) is measured by ``labkit bench recorder``."""
    path = tmp_path / "killed.mcap"
    child = subprocess.Popen([sys.executable, "-c", _KILLED_WRITER, str(path), "0.1"])
    try:
        deadline = time.monotonic() + 30
        while (not path.exists() or path.stat().st_size < 40_000) and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(0.73)  # kill at an arbitrary moment between chunk closes
        killed_at_ns = time.time_ns()
        os.kill(child.pid, signal.SIGKILL)
    finally:
        child.wait(timeout=60)
    assert child.returncode == -signal.SIGKILL
    before = hashlib.sha256(path.read_bytes()).hexdigest()

    report = recover(path)
    assert hashlib.sha256(path.read_bytes()).hexdigest() == before  # the original is untouched
    assert not report.complete_before and report.message_count > 0
    lost_window_s = (killed_at_ns - report.last_log_time_ns) / 1e9
    print(
        f"SIGKILL lost window: {lost_window_s * 1000:.0f} ms ({report.message_count} messages kept)"
    )
    assert lost_window_s >= 0
    counts = report.message_counts
    assert len({counts[t] for t in (ch.CONTROL_TICK, ch.BELIEF, ch.ROBOT_STATE)}) == 1
    # The rebuilt file is complete and indexed: the mcap package's seeking reader reads it.
    rebuilt = scan_mcap(report.output)
    assert rebuilt.complete, rebuilt.problems
    assert len(_read_back(report.output)) == report.message_count


@pytest.mark.slow
def test_a_writer_that_goes_quiet_closes_its_chunk_by_age_so_a_kill_loses_nothing(
    tmp_path: Path,
) -> None:
    """The bound on a SIGKILL's loss, without timing: once the loop stops writing, the open
    chunk (far below ``chunk_max_bytes``) reaches the file by its age alone."""
    path = tmp_path / "quiet.mcap"
    ticks = 300  # 1,500 messages: a fraction of a 1 MiB chunk
    child = subprocess.Popen(
        [sys.executable, "-c", _KILLED_WRITER, str(path), "0.1", str(ticks)],
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert child.stdout is not None and child.stdout.readline() == "paused\n"
        deadline = time.monotonic() + 60  # generous: a hang fails, a loaded machine does not
        while sum(scan_mcap(path).counts.values()) < 5 * ticks:
            assert time.monotonic() < deadline, "the quiet writer never closed its chunk"
            time.sleep(0.05)
        os.kill(child.pid, signal.SIGKILL)
    finally:
        child.kill()
        child.wait(timeout=60)
    report = recover(path)
    assert not report.complete_before and report.message_count == 5 * ticks
