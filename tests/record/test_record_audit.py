"""`labkit audit` names every way a study can be damaged; `labkit recover` and `study init`."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from sqlalchemy import text
from typer.testing import CliRunner

from labkit import channels as ch
from labkit.cli import app
from labkit.record.audit import PROBLEM_CODES, audit_study
from labkit.record.ledger import Ledger
from labkit.record.mcap_writer import McapWriter
from labkit.record.models import Trial
from labkit.record.planned_trial import PlannedTrial
from labkit.record.recorder import TrialRecorder
from labkit.record.study_folder import create_study, open_study

RATE_HZ = 1000.0
PERIOD_NS = 1_000_000
EMPTY_SCENE = {"deletions": [], "entities": []}


def _record(
    ledger: Ledger,
    trial: Trial,
    *,
    ticks: int = 300,
    skip: range = range(0),
    backwards_at: int | None = None,
    sha256: str = "",
    end_event: bool = True,
) -> None:
    """Run ``trial`` through the ledger, recording every required channel at 1 kHz."""
    path = ledger.folder / "recordings" / f"trial-{trial.id}.mcap"
    ledger.trial_running(trial.id, path, nominal_rate_hz=RATE_HZ)
    participant = next(p.code for p in ledger.participants())
    meta = dict(
        study=ledger.study().name,
        participant=participant,
        session=trial.session_id,
        condition=trial.condition,
        task=trial.task,
        trial=trial.id,
        protocol_sha256=sha256 or ledger.protocol().sha256,
        seed=1,
    )
    t0 = 1_609_459_200_000_000_000
    with TrialRecorder(path, metadata=meta, validate=True) as rec:
        rec.write(ch.CLOCK_ANCHOR, t0, {"clock": "virtual", "anchor_utc_ns": t0})
        rec.write(ch.TRIAL_EVENTS, t0, {"event": "start", "tick": 0})
        for tick in range(ticks):
            if tick in skip:
                continue
            t = t0 + tick * PERIOD_NS
            if tick == backwards_at:
                t -= 5 * PERIOD_NS
            a = [0.1, 0.0, 0.0]
            rec.write_many(
                t,
                [
                    (
                        ch.CONTROL_TICK,
                        {"tick": tick, "scheduled_ns": t, "actual_ns": t, "lateness_ns": 0},
                    ),
                    (ch.ROBOT_STATE, {"tick": tick, "state": [0, 0, 0], "position_m": [0, 0, 0]}),
                    (ch.JOYSTICK, {"tick": tick, "axes": [1.0], "buttons": [0], "a_h": a}),
                    (ch.BELIEF, {"tick": tick, "belief": [0.5, 0.5], "updated": True}),
                    (ch.ASSISTANCE, {"tick": tick, "a_h": a, "a_r": a, "a": a, "alpha": 0.4}),
                    (ch.CRITICALITY, {"tick": tick, "C": 0.0, "sigma": 0.1, "critical": False}),
                    (
                        ch.GUI_STATE,
                        {
                            "tick": tick,
                            "shown": trial.condition == "gui",
                            "belief": [0.5, 0.5],
                            "alert": False,
                        },
                    ),
                    (ch.AR_SCENE, EMPTY_SCENE),
                ],
            )
        if end_event:
            rec.write(ch.TRIAL_EVENTS, t0 + ticks * PERIOD_NS, {"event": "end"})
    ledger.trial_complete(
        trial.id, rec.summary, {"interaction_time_s": 0.3}, end_reason="goal_reached"
    )


@pytest.fixture
def study(tmp_path: Path, protocol_path: Path) -> Path:
    """A clean study: one participant, eight complete trials, one still planned."""
    folder = tmp_path / "study"
    with create_study(folder, protocol_path) as ledger:
        ledger.add_participant("P01", consent=True, condition_order=["gui", "ar"])
        session = ledger.start_session(
            "P01", seed=1, clock_kind="virtual", robot_backend="kinematic"
        )
        plan = [PlannedTrial(0, "gui", "placing")] * 5 + [PlannedTrial(1, "ar", "sorting")] * 4
        trials = ledger.plan_trials(session.id, plan)
        for trial in trials[:8]:
            _record(ledger, trial)
    return folder


def _codes_by_trial(folder: Path) -> dict[int | None, set[str]]:
    report = audit_study(folder)
    found: dict[int | None, set[str]] = {
        t.trial: {p.code for p in t.problems} for t in report.trials
    }
    found[None] = {p.code for p in report.problems}
    return found


@pytest.mark.slow
def test_a_clean_study_passes(study: Path) -> None:
    report = audit_study(study)
    assert report.ok, report.as_dict()
    assert report.codes() == set()
    assert len(report.trials) == 9
    assert report.trials[0].channels[ch.CONTROL_TICK] == 300


@pytest.mark.slow
def test_audit_names_each_kind_of_damage(study: Path, tmp_path: Path) -> None:
    ledger = open_study(study)
    trials = ledger.trials()
    files = {t.id: study / t.mcap_path for t in trials if t.mcap_path}
    ids = [t.id for t in trials]

    # 1: flip a byte inside a chunk.
    data = bytearray(files[ids[0]].read_bytes())
    data[len(data) // 2] ^= 0xFF
    files[ids[0]].write_bytes(bytes(data))
    # 2: truncate.
    files[ids[1]].write_bytes(files[ids[1]].read_bytes()[:-5000])
    # 3: delete.
    files[ids[2]].unlink()
    # 4: swap two trials' files.
    swap = tmp_path / "swap.mcap"
    shutil.move(files[ids[3]], swap)
    shutil.move(files[ids[4]], files[ids[3]])
    shutil.move(swap, files[ids[4]])
    # 5: drop a channel (rewrite the file without /autonomy/belief).
    _drop_topic(files[ids[5]], ch.BELIEF)
    # 6: edit a count in the database.
    with ledger.engine.begin() as connection:
        counts = dict(trials[6].message_counts)
        counts[ch.JOYSTICK] += 1
        connection.execute(
            text("UPDATE trial SET message_counts = :c WHERE id = :i"),
            {"c": json.dumps(counts), "i": ids[6]},
        )
        # 7: a complete trial that lost its hash (state and ledger disagree).
        connection.execute(text("UPDATE trial SET sha256 = NULL WHERE id = :i"), {"i": ids[7]})
        # 8: edit the stored protocol.
        connection.execute(text("UPDATE protocol SET content = content || '# edited'"))
    # 9: a file nobody refers to.
    (study / "recordings" / "stray.mcap").write_bytes(b"")
    ledger.close()

    found = _codes_by_trial(study)
    assert {"invalid_mcap", "hash_mismatch"} <= found[ids[0]]
    assert {"invalid_mcap", "hash_mismatch"} <= found[ids[1]]
    assert found[ids[2]] == {"missing_file"}
    assert {"hash_mismatch", "metadata_mismatch"} <= found[ids[3]]
    assert {"hash_mismatch", "metadata_mismatch"} <= found[ids[4]]
    assert {"missing_channel", "count_mismatch"} <= found[ids[5]]
    assert found[ids[6]] == {"count_mismatch"}
    assert found[ids[7]] == {"state_inconsistent"}
    assert found[ids[8]] == set()  # still planned: nothing to check
    assert found[None] == {"protocol_mismatch", "orphan_file"}

    result = CliRunner().invoke(app, ["audit", str(study), "--json"])
    assert result.exit_code == 1
    document = json.loads(result.stdout)
    assert document["ok"] is False
    by_trial = {t["trial"]: t for t in document["trials"]}
    assert {p["code"] for p in by_trial[ids[2]]["problems"]} == {"missing_file"}
    assert all(p["code"] in PROBLEM_CODES for t in document["trials"] for p in t["problems"])
    assert set(by_trial[ids[6]]) == {"trial", "file", "state", "ok", "problems", "channels"}
    table = CliRunner().invoke(app, ["audit", str(study), "--trial", str(ids[2])])
    assert table.exit_code == 1 and "missing_file" in table.stdout


def _drop_topic(path: Path, topic: str) -> None:
    from labkit.record.mcap_scan import scan_mcap

    batches: list = []
    scan = scan_mcap(path, on_messages=batches.append)
    path.unlink()
    with open(path, "wb") as f:
        w = McapWriter(f)
        sids = {k: w.add_schema(*v) for k, v in scan.schemas.items()}
        cids = {k: w.add_channel(c.topic, sids[c.schema_id]) for k, c in scan.channels.items()}
        for name, values in scan.metadata:
            w.add_metadata(name, values)
        for batch in batches:
            w.add_messages(
                [(cids[c], t, d) for c, t, d in batch if scan.channels[c].topic != topic]
            )
        w.finish()


@pytest.mark.slow
def test_gaps_backward_time_and_protocol_of_a_file(tmp_path: Path, protocol_path: Path) -> None:
    folder = tmp_path / "study"
    with create_study(folder, protocol_path) as ledger:
        ledger.add_participant("P01", consent=True, condition_order=["gui"])
        session = ledger.start_session("P01", seed=1, clock_kind="wall", robot_backend="kinematic")
        trials = ledger.plan_trials(session.id, [PlannedTrial(0, "gui", "placing")] * 6)
        _record(ledger, trials[0], ticks=1000, skip=range(100, 102))  # a 3-period gap
        _record(ledger, trials[1], ticks=1000, skip=range(100, 130))  # past the watchdog
        _record(ledger, trials[2], backwards_at=50)
        _record(ledger, trials[3], sha256="f" * 64)
        ledger.trial_running(trials[4].id, folder / "recordings" / "never-written.mcap")
        _record(ledger, trials[5], end_event=False)  # "complete", yet the file never ended
    report = audit_study(folder)
    by_trial = {t.trial: t for t in report.trials}
    [gap] = by_trial[trials[0].id].problems
    assert (gap.code, gap.severity) == ("gap", "warning") and "longest 3.0 periods" in gap.detail
    assert by_trial[trials[0].id].ok
    [big] = by_trial[trials[1].id].problems
    assert (big.code, big.severity) == ("gap", "error")
    assert "non_monotonic" in {p.code for p in by_trial[trials[2].id].problems}
    assert {p.code for p in by_trial[trials[3].id].problems} == {"protocol_mismatch"}
    assert {p.code for p in by_trial[trials[4].id].problems} == {
        "trial_interrupted",
        "missing_file",
    }
    [ended] = by_trial[trials[5].id].problems
    assert ended.code == "state_inconsistent" and "no end event" in ended.detail


@pytest.mark.slow
def test_recover_and_study_init_commands(study: Path, tmp_path: Path, protocol_path: Path) -> None:
    ledger = open_study(study)
    trial = ledger.trials()[0]
    ledger.close()
    source = study / trial.mcap_path
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(source.read_bytes()[: source.stat().st_size // 2])
    result = CliRunner().invoke(app, ["recover", str(cut)])
    assert result.exit_code == 0, result.output
    assert "recovered" in result.stdout and "cut short" in result.stdout
    assert (tmp_path / "cut.mcap.recovered.mcap").is_file()
    again = CliRunner().invoke(app, ["recover", str(cut)])
    assert again.exit_code == 2 and "never overwrites" in " ".join(again.output.split())

    created = CliRunner().invoke(
        app, ["study", "init", str(tmp_path / "new"), "--protocol", str(protocol_path)]
    )
    assert created.exit_code == 0, created.output
    assert "sha256" in created.stdout
    assert {"study.db", "study.json", "recordings", "exports", "reports"} <= {
        p.name for p in (tmp_path / "new").iterdir()
    }
    # The same init again (say, after it was interrupted) completes and changes nothing;
    # another study in that folder is refused.
    again = CliRunner().invoke(
        app, ["study", "init", str(tmp_path / "new"), "--protocol", str(protocol_path)]
    )
    assert again.exit_code == 0 and "already exists, unchanged" in again.stdout
    refused = CliRunner().invoke(
        app,
        [
            "study",
            "init",
            str(tmp_path / "new"),
            "--protocol",
            str(protocol_path),
            "--name",
            "other",
        ],
    )
    assert refused.exit_code == 2 and "another study" in " ".join(refused.output.split())


def test_audit_reads_a_study_on_any_backend(
    tmp_path: Path, protocol_path: Path, db_url: str | None
) -> None:
    folder = tmp_path / "study"
    with create_study(folder, protocol_path, db_url=db_url) as ledger:
        ledger.add_participant("P01", consent=True, condition_order=["ar"])
        session = ledger.start_session(
            "P01", seed=1, clock_kind="virtual", robot_backend="kinematic"
        )
        [trial] = ledger.plan_trials(session.id, [PlannedTrial(0, "ar", "placing")])
        _record(ledger, trial, ticks=50)
    report = audit_study(folder)
    assert report.ok and report.codes() == set()
    (folder / trial_path(folder)).unlink()
    assert audit_study(folder).codes() == {"missing_file"}


def trial_path(folder: Path) -> str:
    with open_study(folder) as ledger:
        [trial] = ledger.trials()
        return str(trial.mcap_path)


def test_an_interrupted_trial_recovered_and_aborted_passes(
    tmp_path: Path, protocol_path: Path
) -> None:
    from labkit.record.recover import recover

    folder = tmp_path / "study"
    with create_study(folder, protocol_path) as ledger:
        ledger.add_participant("P01", consent=True, condition_order=["gui"])
        session = ledger.start_session(
            "P01", seed=1, clock_kind="virtual", robot_backend="kinematic"
        )
        [trial] = ledger.plan_trials(session.id, [PlannedTrial(0, "gui", "placing")])
        _record(ledger, trial, ticks=400)
    # Pretend the process was killed mid-trial: the file lost its tail, the ledger says running.
    with open_study(folder) as ledger, ledger.engine.begin() as connection:
        connection.execute(
            text(
                "UPDATE trial SET state = 'running', sha256 = NULL, "
                "message_counts = NULL WHERE id = :i"
            ),
            {"i": trial.id},
        )
        path = folder / ledger.trial(trial.id).mcap_path
    path.write_bytes(path.read_bytes()[: path.stat().st_size * 2 // 3])
    assert "trial_interrupted" in audit_study(folder).codes()
    with open_study(folder) as ledger:  # what the session runner does when it resumes
        report = recover(path)
        ledger.trial_aborted(trial.id, "interrupted", end_reason="crash", summary=report)
    audit = audit_study(folder)
    [aborted] = [t for t in audit.trials if t.trial == trial.id]
    assert aborted.problems == [] and aborted.file.endswith(".recovered.mcap")
    assert audit.problems == []  # the recovered copy is no orphan
