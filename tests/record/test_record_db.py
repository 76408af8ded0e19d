"""The study ledger on SQLite and PostgreSQL: migrations, transitions, commits, refusals."""

from __future__ import annotations

import hashlib
import importlib.metadata
import subprocess
import sys
from pathlib import Path

import pytest
from alembic.autogenerate import compare_metadata
from alembic.config import Config
from alembic.migration import MigrationContext
from alembic.script import ScriptDirectory
from sqlalchemy import text

from labkit.channels import BELIEF
from labkit.errors import RecordError, StudyError, TrialStateError
from labkit.record.database import MIGRATIONS, SCHEMA_HEAD, make_engine, upgrade
from labkit.record.ledger import LedgerError
from labkit.record.models import Base, ParticipantStatus, TrialState
from labkit.record.paths import file_sha256
from labkit.record.planned_trial import PlannedTrial
from labkit.record.recorder import TrialRecorder
from labkit.record.study_folder import FOLDERS, create_study, open_study


def _script():
    config = Config()
    config.set_main_option("script_location", str(MIGRATIONS))
    return ScriptDirectory.from_config(config)


def test_init_lays_out_the_folder_and_migrates_to_the_models(
    tmp_path: Path, db_url: str | None, protocol_path: Path
) -> None:
    ledger = create_study(tmp_path / "study", protocol_path, db_url=db_url)
    for sub in FOLDERS:
        assert (tmp_path / "study" / sub).is_dir()
    assert (tmp_path / "study" / "study.db").exists() == (db_url is None)
    with ledger.engine.connect() as connection:
        diff = compare_metadata(MigrationContext.configure(connection), Base.metadata)
        assert diff == []
        heads = _script().get_heads()
        assert len(heads) == 1, f"the migrations must have one head; found {heads}"
        assert (
            connection.execute(text("select version_num from alembic_version")).scalar() == heads[0]
        )
    protocol = ledger.protocol()
    raw = protocol_path.read_bytes()
    assert protocol.content == raw.decode() and protocol.sha256 == hashlib.sha256(raw).hexdigest()
    ledger.close()
    with pytest.raises(StudyError, match="not empty"):
        create_study(tmp_path / "study", protocol_path, db_url=db_url)


def test_schema_head_names_the_newest_migration() -> None:
    # upgrade() and require_current_schema() compare a database with SCHEMA_HEAD instead of
    # loading Alembic; a new migration that left it behind would never run.
    assert _script().get_heads() == [SCHEMA_HEAD], "set SCHEMA_HEAD to the new migration"


def test_a_current_study_opens_without_alembic_and_an_old_one_is_still_migrated(
    tmp_path: Path, protocol_path: Path
) -> None:
    create_study(tmp_path / "s", protocol_path).close()
    opened = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sys\nfrom labkit.record.study_folder import open_study\n"
            "open_study(sys.argv[1]).close()\nprint(sorted(m for m in sys.modules if "
            "m.split('.')[0] == 'alembic'))",
            str(tmp_path / "s"),
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    assert opened.stdout.strip() == "[]", opened.stdout
    engine = make_engine(f"sqlite:///{tmp_path / 's' / 'study.db'}")
    with engine.begin() as connection:  # as a study made by the labkit before migration 0009
        connection.execute(text("UPDATE alembic_version SET version_num = '0008'"))
        connection.execute(text("ALTER TABLE participant DROP COLUMN between_level"))
    engine.dispose()
    with pytest.raises(
        StudyError, match=r"schema revision \['0008'\], this labkit's is \['0009'\]"
    ):
        open_study(tmp_path / "s", read_only=True)  # a command that only reads changes nothing
    open_study(tmp_path / "s").close()
    engine = make_engine(f"sqlite:///{tmp_path / 's' / 'study.db'}")
    with engine.connect() as connection:
        assert connection.execute(text("SELECT version_num FROM alembic_version")).scalar() == (
            SCHEMA_HEAD
        )
        columns = {row[1] for row in connection.execute(text("PRAGMA table_info(participant)"))}
    engine.dispose()
    assert "between_level" in columns


def test_sqlite_uses_wal_and_the_synchronous_setting(tmp_path: Path, protocol_path: Path) -> None:
    create_study(tmp_path / "s", protocol_path).close()
    for setting, code in (("NORMAL", 1), ("FULL", 2)):
        ledger = open_study(tmp_path / "s", synchronous=setting)
        with ledger.engine.connect() as connection:
            assert connection.execute(text("PRAGMA journal_mode")).scalar() == "wal"
            assert connection.execute(text("PRAGMA synchronous")).scalar() == code
        ledger.close()


def test_a_participants_trials_run_abort_retry_and_complete(
    tmp_path: Path, db_url: str | None, protocol_path: Path, trial_metadata: dict
) -> None:
    folder = tmp_path / "study"
    ledger = create_study(folder, protocol_path, db_url=db_url)
    # A second, independent connection sees every change as soon as the call returns.
    observer = open_study(folder)

    p1 = ledger.add_participant(
        "P01",
        consent=True,
        condition_order=["gui", "ar"],
        demographics={"age_years": 31, "handedness": "left"},
    )
    p2 = ledger.add_participant("P02", consent=False, condition_order=["ar", "gui"])
    assert (p1.enrolment_index, p2.enrolment_index) == (0, 1)
    assert observer.demographics("P01") == {"age_years": 31, "handedness": "left"}
    assert observer.demographics("P02") is None
    with pytest.raises(StudyError, match="already enrolled"):
        ledger.add_participant("P01", consent=True, condition_order=["gui"])
    with pytest.raises(StudyError, match="not consented"):
        ledger.start_session("P02", seed=1, clock_kind="wall", robot_backend="kinematic")

    session = ledger.start_session(
        "P01",
        seed=2**40 + 3,
        clock_kind="virtual",
        robot_backend="kinematic",
        clock_anchor_utc_ns=10**18,
    )
    plan = [
        PlannedTrial(0, "gui", "placing", True),
        PlannedTrial(0, "gui", "placing"),
        PlannedTrial(1, "ar", "sorting"),
    ]
    trials = ledger.plan_trials(session.id, plan)
    assert [t.position for t in trials] == [0, 1, 2]
    assert [(b.position, b.condition) for b in observer.blocks(session.id)] == [
        (0, "gui"),
        (1, "ar"),
    ]
    with pytest.raises(StudyError, match="cannot join"):
        ledger.plan_trials(session.id, [PlannedTrial(1, "gui", "placing")])

    first = observer.next_unfinished_trial("P01")
    assert first is not None and first.id == trials[0].id and first.practice
    with pytest.raises(StudyError, match="needs its file's summary"):
        ledger.trial_complete(first.id, None, end_reason="goal_reached")
    mcap = folder / "recordings" / "t1.mcap"
    ledger.trial_running(first.id, mcap, nominal_rate_hz=1000.0)
    running = observer.trial(first.id)
    assert running.state is TrialState.RUNNING and running.mcap_path == "recordings/t1.mcap"
    assert running.started_utc_ns is not None and running.nominal_rate_hz == 1000.0

    # The process "dies": the running trial is what is unfinished; abort it and rerun.
    assert observer.next_unfinished_trial("P01").id == first.id
    rerun = ledger.trial_aborted(
        first.id, "interrupted: process ended during the trial", end_reason="crash"
    )
    assert rerun is not None
    assert (rerun.attempt, rerun.retry_of_id, rerun.position) == (2, first.id, 0)
    aborted = observer.trial(first.id)
    assert aborted.state is TrialState.ABORTED and aborted.abort_reason.startswith("interrupted")
    assert aborted.end_reason == "crash"
    with pytest.raises(TrialStateError, match="aborted; it can become running only from planned"):
        ledger.trial_running(first.id, mcap)
    assert observer.next_unfinished_trial("P01").id == rerun.id

    mcap2 = folder / "recordings" / "t1-2.mcap"
    ledger.trial_running(rerun.id, mcap2, nominal_rate_hz=1000.0)
    with TrialRecorder(mcap2, metadata=trial_metadata) as recorder:
        recorder.write(BELIEF, 5, {"tick": 0, "belief": [1.0], "updated": False})
    summary = recorder.summary
    with pytest.raises(TrialStateError, match="planned; it can become complete only from running"):
        ledger.trial_complete(trials[2].id, summary, end_reason="goal_reached")
    with pytest.raises(StudyError, match="is aborted, not complete"):
        ledger.trial_complete(rerun.id, summary, end_reason="stop_button")
    with pytest.raises(StudyError, match="end_reason must be one of goal_reached"):
        ledger.trial_complete(rerun.id, summary, end_reason="finished")
    ledger.trial_complete(
        rerun.id, summary, {"interaction_time_s": 1.5, "score": None}, end_reason="time_limit"
    )
    done = observer.trial(rerun.id)
    assert done.state is TrialState.COMPLETE and done.sha256 == file_sha256(mcap2)
    assert done.end_reason == "time_limit"
    assert done.message_counts[BELIEF] == 1 and done.first_log_time_ns == 5
    assert observer.metrics(rerun.id) == {"interaction_time_s": 1.5, "score": None}
    with pytest.raises(LedgerError, match="refused"):
        ledger.set_metrics(rerun.id, {"interaction_time_s": 2.0})  # never overwritten
    assert observer.next_unfinished_trial("P01").id == trials[1].id
    history = [(t.position, t.attempt, t.state) for t in observer.trials("P01")]
    assert history[:2] == [(0, 1, TrialState.ABORTED), (0, 2, TrialState.COMPLETE)]

    ledger.add_answers(
        session.id,
        "post_condition",
        {"intent_1": 7, "prompt_1": 1},
        block_position=0,
        comment="the bars were easy to read",
    )
    for bad in (0, 8, 3.5, True):
        with pytest.raises(StudyError, match="integer 1-7"):
            ledger.add_answers(session.id, "post_condition", {"intent_1": bad})
    [(response, answers)] = observer.answers(session.id)
    assert answers == {"intent_1": 7, "prompt_1": 1}
    assert response.comment == "the bars were easy to read"

    ledger.add_note("participant sneezed", session_id=session.id, trial_id=rerun.id)
    ledger.add_note("familiarisation cut to 3 min", kind="deviation", session_id=session.id)
    assert [n.kind for n in observer.notes()] == ["note", "deviation"]
    ledger.add_fault(
        "wristband",
        "heartbeat_lost",
        detail="no heartbeat for 0.5 s",
        session_id=session.id,
        trial_id=rerun.id,
        log_time_ns=123,
    )
    assert [(f.device, f.code) for f in observer.faults(session.id)] == [
        ("wristband", "heartbeat_lost")
    ]

    provenance = ledger.record_provenance(session_id=session.id, seeds={"session": 7})
    assert provenance.packages["sqlalchemy"] == importlib.metadata.version("sqlalchemy")
    assert provenance.git_commit is None or len(provenance.git_commit) == 40
    assert observer.provenance()[0].seeds == {"session": 7}

    with pytest.raises(StudyError, match="needs a reason"):
        ledger.set_participant_status("P01", "withdrawn")
    ledger.set_participant_status("P01", ParticipantStatus.WITHDRAWN, "asked to stop")
    assert observer.participant("P01").status is ParticipantStatus.WITHDRAWN
    with pytest.raises(StudyError, match="withdrawn"):
        ledger.start_session("P01", seed=1, clock_kind="wall", robot_backend="kinematic")
    ledger.end_session(session.id)
    assert observer.sessions("P01")[0].ended_utc_ns is not None
    ledger.close()
    observer.close()


def test_open_refuses_a_folder_that_is_not_a_study(tmp_path: Path) -> None:
    with pytest.raises(StudyError, match="not a study folder"):
        open_study(tmp_path)


def test_an_unreachable_database_is_a_clean_error_that_leaves_no_half_study(
    tmp_path: Path, protocol_path: Path
) -> None:
    folder = tmp_path / "study"
    url = "postgresql+psycopg://nobody@127.0.0.1:1/none?connect_timeout=2"
    with pytest.raises(RecordError, match="cannot migrate"):
        create_study(folder, protocol_path, db_url=url)
    assert not folder.exists()
    create_study(folder, protocol_path).close()  # the folder is free for a real attempt


def test_migration_0002_fills_end_reason_from_the_abort_text(
    tmp_path: Path, protocol_path: Path
) -> None:
    """A study made before ``trial.end_reason`` existed gets it from what its rows say (and
    the later migrations run on a ledger with data, foreign keys on)."""
    # A ledger at revision 0001 (before end_reason), with five trials.
    engine = make_engine(f"sqlite:///{tmp_path / 'old.db'}")
    upgrade(engine, "0001")
    with engine.begin() as connection:
        for sql in (
            "INSERT INTO protocol VALUES (1, '0', 'p', 'x', 0)",
            "INSERT INTO study VALUES (1, 's', 1, 0, '0')",
            "INSERT INTO participant (id, study_id, code, enrolment_index, status, consent, "
            "condition_order, created_utc_ns) VALUES (1, 1, 'P01', 0, 'active', 1, '[]', 0)",
            "INSERT INTO session (id, participant_id, seed, clock_kind, robot_backend, "
            "started_utc_ns) VALUES (1, 1, 0, 'virtual', 'sim', 0)",
            "INSERT INTO block VALUES (1, 1, 0, 'gui')",
        ):
            connection.execute(text(sql))
        for position in range(5):
            connection.execute(
                text(
                    "INSERT INTO trial (session_id, block_id, position, attempt, condition, task, "
                    "practice, state, planned_utc_ns) VALUES (1, 1, :p, 1, 'gui', 'placing', 0, "
                    "'planned', 0)"
                ),
                {"p": position},
            )
        reasons = [
            "interrupted: the session process ended during the trial (crash)",
            "interrupted by the experimenter (Ctrl-C)",
            "deadline_missed: 11 ticks later than 2.0 ms within 1000 ms",
            "robot fault",
            None,
        ]
        for position, reason in enumerate(reasons):
            state = "aborted" if reason else "complete"
            connection.execute(
                text("UPDATE trial SET state = :s, abort_reason = :r WHERE position = :p"),
                {"s": state, "r": reason, "p": position},
            )
    upgrade(engine)
    with engine.connect() as connection:
        got = connection.execute(text("SELECT end_reason FROM trial ORDER BY position")).all()
    engine.dispose()
    assert [r[0] for r in got] == ["crash", "interrupted", "deadline_missed", "error", None]


def test_migration_0007_gives_old_sessions_the_twin_and_old_trials_no_fault(
    tmp_path: Path, protocol_path: Path
) -> None:
    """A study made before ``session.wristband`` and ``trial.degraded`` gets ``sim`` and
    ``false``; the ledger then stores a port and marks a degraded trial."""
    ledger = create_study(tmp_path / "study", protocol_path)
    ledger.add_participant("P01", consent=True, condition_order=["gui"])
    session = ledger.start_session("P01", seed=1, clock_kind="virtual", robot_backend="sim")
    ledger.plan_trials(session.id, [PlannedTrial(0, "gui", "sorting")])
    ledger.close()
    engine = make_engine(f"sqlite:///{tmp_path / 'study' / 'study.db'}")
    with engine.begin() as connection:  # back to the schema of revision 0006
        connection.execute(text("ALTER TABLE participant DROP COLUMN between_level"))  # 0009's
        connection.execute(text("DROP TABLE erasure"))  # revision 0008's
        connection.execute(text("ALTER TABLE trial DROP COLUMN degraded"))
        connection.execute(text("ALTER TABLE session DROP COLUMN wristband"))
        connection.execute(text("UPDATE alembic_version SET version_num = '0006'"))
    upgrade(engine)
    with engine.connect() as connection:
        assert connection.execute(text("SELECT wristband FROM session")).all() == [("sim",)]
        assert connection.execute(text("SELECT degraded FROM trial")).all() == [(0,)]
    engine.dispose()
    ledger = open_study(tmp_path / "study")
    try:
        ledger.add_participant("P02", consent=True, condition_order=["gui"])
        second = ledger.start_session(
            "P02", seed=2, clock_kind="wall", robot_backend="sim", wristband="/dev/rfcomm0@115200"
        )
        assert ledger.sessions("P02")[0].wristband == "/dev/rfcomm0@115200"
        trial = ledger.plan_trials(second.id, [PlannedTrial(0, "gui", "sorting")])[0]
        assert not ledger.trial(trial.id).degraded
        ledger.mark_degraded(trial.id)
        assert ledger.trial(trial.id).degraded
    finally:
        ledger.close()


def test_migration_0008_gives_an_old_study_an_empty_erasure_table(
    tmp_path: Path, protocol_path: Path
) -> None:
    """A study made before ``erasure`` gets the table, empty; a withdrawn participant's data
    can then be erased, leaving one tombstone."""
    ledger = create_study(tmp_path / "study", protocol_path)
    ledger.add_participant("P01", consent=True, condition_order=["gui"])
    ledger.close()
    engine = make_engine(f"sqlite:///{tmp_path / 'study' / 'study.db'}")
    with engine.begin() as connection:  # back to the schema of revision 0007
        connection.execute(text("ALTER TABLE participant DROP COLUMN between_level"))  # 0009's
        connection.execute(text("DROP TABLE erasure"))
        connection.execute(text("UPDATE alembic_version SET version_num = '0007'"))
    upgrade(engine)
    with engine.connect() as connection:
        assert connection.execute(text("SELECT count(*) FROM erasure")).scalar() == 0
    engine.dispose()
    ledger = open_study(tmp_path / "study")
    try:
        ledger.set_participant_status("P01", "withdrawn", "asked to")
        tombstone, files = ledger.erase_participant("P01")
        assert files == [] and tombstone.answers == 0
        assert list(ledger.erasures()) == ["P01"]
        again, _ = ledger.erase_participant("P01")
        assert again.erased_utc_ns == tombstone.erased_utc_ns  # the first tombstone stays
    finally:
        ledger.close()


def test_migration_0009_gives_old_participants_no_between_level(
    tmp_path: Path, protocol_path: Path
) -> None:
    """A study made before ``participant.between_level`` gets ``NULL`` for everyone enrolled;
    a participant enrolled afterwards keeps the level given."""
    ledger = create_study(tmp_path / "study", protocol_path)
    ledger.add_participant("P01", consent=True, condition_order=["gui"])
    ledger.close()
    engine = make_engine(f"sqlite:///{tmp_path / 'study' / 'study.db'}")
    with engine.begin() as connection:  # back to the schema of revision 0008
        connection.execute(text("ALTER TABLE participant DROP COLUMN between_level"))
        connection.execute(text("UPDATE alembic_version SET version_num = '0008'"))
    upgrade(engine)
    with engine.connect() as connection:
        got = connection.execute(text("SELECT code, between_level FROM participant")).all()
    engine.dispose()
    assert got == [("P01", None)]
    ledger = open_study(tmp_path / "study")
    try:
        ledger.add_participant("P02", consent=True, condition_order=["gui"], between_level="novice")
        assert [p.between_level for p in ledger.participants()] == [None, "novice"]
    finally:
        ledger.close()
