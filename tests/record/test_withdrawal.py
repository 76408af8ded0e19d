"""What a withdrawal means for the data (the protocol's ``enrolment.on_withdrawal``), as the
experimenter and the analyst meet it: ``labkit participant withdraw``, then ``labkit export``
and ``labkit audit``, on a study written through the real ledger and recorder."""

from __future__ import annotations

import importlib.util
import shutil
import sqlite3
from pathlib import Path

import pandas as pd
import pytest
from typer.testing import CliRunner

from labkit.cli import app
from labkit.protocol.model import bundled_protocol
from labkit.record.audit import audit_study
from labkit.record.study_folder import open_study

REPO = Path(__file__).resolve().parents[2]


def _builder():
    spec = importlib.util.spec_from_file_location(
        "_study_builder", REPO / "tests" / "analysis" / "study_builder.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.build_study


def _protocol(folder: Path, on_withdrawal: str) -> Path:
    """demo-quick with ``enrolment.on_withdrawal: <on_withdrawal>``."""
    path = folder / f"demo-quick-{on_withdrawal}.yaml"
    text = bundled_protocol("demo-quick").read_text(encoding="utf-8")
    path.write_text(text + f"\nenrolment:\n  on_withdrawal: {on_withdrawal}\n", encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> dict[str, Path]:
    """The synthetic study (P01 to P06, P06 excluded) under each policy, built once; each
    test works on its own copy."""
    root = tmp_path_factory.mktemp("withdrawal")
    return {
        policy: _builder()(root / policy, protocol_path=_protocol(root, policy))
        for policy in ("exclude", "keep", "erase")
    }


def _copy(built: dict[str, Path], policy: str, tmp_path: Path) -> Path:
    study = tmp_path / "study"
    shutil.copytree(built[policy], study)
    return study


def _run(*args: str) -> str:
    result = CliRunner().invoke(app, [str(a) for a in args])
    assert result.exit_code == 0, result.output
    return result.output


def _withdraw(study: Path) -> str:
    return _run("participant", "withdraw", study, "P01", "--reason", "asked to stop")


def _answers(study: Path, code: str) -> int:
    with sqlite3.connect(study / "study.db") as db:
        return db.execute(
            "SELECT count(*) FROM answer a JOIN questionnaire_response r ON r.id = a.response_id "
            "JOIN session s ON s.id = r.session_id JOIN participant p ON p.id = s.participant_id "
            "WHERE p.code = ?",
            (code,),
        ).fetchone()[0]


def test_export_after_a_withdrawal_keeps_the_rows_flagged_and_says_what_it_left_out(
    built, tmp_path
):
    study = _copy(built, "exclude", tmp_path)
    said = _withdraw(study)
    assert "their data is kept, and analysis leaves them out" in said
    answers = _answers(study, "P01")
    assert answers == 32  # 2 conditions x 16 items

    out = tmp_path / "out"
    printed = _run("export", study, "--out", out, "--include-notes")
    trials = pd.read_csv(out / "trials.csv")
    p01 = trials[trials.participant == "P01"]
    assert len(p01) == 5  # 1 practice + 4 trials, every attempt exported
    assert not p01.analysed.any() and set(p01.left_out) == {"participant withdrawn"}
    assert p01.interaction_time_s.notna().all()  # their measures are kept
    assert set(trials[trials.participant == "P06"].left_out) == {"participant excluded"}
    # the active participants' counted trials are analysed: P02-P05, 4 each
    assert trials.analysed.sum() == 16
    assert set(trials[trials.analysed].participant) == {"P02", "P03", "P04", "P05"}

    questionnaire = pd.read_csv(out / "questionnaire.csv")
    mine = questionnaire[questionnaire.participant == "P01"]
    assert len(mine) == answers and not mine.analysed.any()
    assert set(mine.left_out) == {"participant withdrawn"}
    assert questionnaire[questionnaire.participant == "P02"].analysed.all()
    comments = pd.read_csv(out / "comments.csv")
    assert list(comments.participant) == ["P01", "P01"] and not comments.analysed.any()

    # the export prints what it left out and why; the dictionary says the same
    assert "Left out of the analysis" in printed
    assert "participant withdrawn (P01): 5 trial attempts, 32 questionnaire answers" in printed
    assert "participant excluded (P06): 5 trial attempts, 32 questionnaire answers" in printed
    assert "practice: 4 trial attempts" in printed
    dictionary = (out / "data_dictionary.md").read_text()
    assert "no questionnaire answers are recorded" not in dictionary
    assert "participant withdrawn (P01): 5 trial attempts, 32 questionnaire answers" in dictionary


def test_keep_analyses_what_a_withdrawn_participant_recorded(built, tmp_path):
    study = _copy(built, "keep", tmp_path)
    assert "analysis uses what they recorded" in _withdraw(study)
    out = tmp_path / "out"
    _run("export", study, "--out", out)
    trials = pd.read_csv(out / "trials.csv")
    counted = trials[(trials.participant == "P01") & ~trials.practice]
    assert len(counted) == 4 and counted.analysed.all() and counted.left_out.isna().all()
    questionnaire = pd.read_csv(out / "questionnaire.csv")
    assert questionnaire[questionnaire.participant == "P01"].analysed.all()


def test_export_after_erase_keeps_a_tombstone_and_no_data(built, tmp_path):
    study = _copy(built, "erase", tmp_path)
    with open_study(study) as ledger:
        files = [study / t.mcap_path for t in ledger.trials("P01")]
    assert files and all(f.is_file() for f in files)
    said = _withdraw(study)
    assert "Erased P01's 5 recording(s), 32 questionnaire answer(s)" in said

    assert not any(f.exists() for f in files)
    assert _answers(study, "P01") == 0 and _answers(study, "P02") == 32
    with open_study(study) as ledger:
        assert ledger.demographics("P01") is None and ledger.demographics("P02")
        assert all(not ledger.metrics(t.id) for t in ledger.trials("P01"))
        [(code, tombstone)] = ledger.erasures().items()
        assert code == "P01" and tombstone.recordings == 5 and tombstone.answers == 32
        assert tombstone.erased_utc_ns > 0
        notes = [n.text for n in ledger.notes()]
    assert any(n.startswith("participant P01 erased at withdrawal") for n in notes)

    out = tmp_path / "out"
    printed = _run("export", study, "--out", out, "--include-demographics")
    trials = pd.read_csv(out / "trials.csv")
    p01 = trials[trials.participant == "P01"]
    assert len(p01) == 5 and not p01.analysed.any()
    assert set(p01.left_out) == {"participant erased"}
    assert p01.interaction_time_s.isna().all() and p01.distractor_play_fraction.isna().all()
    assert trials.analysed.sum() == 16
    assert "P01" not in set(pd.read_csv(out / "questionnaire.csv").participant)
    assert "P01" not in set(pd.read_csv(out / "demographics.csv").participant)
    assert "participant erased (P01): 5 trial attempts" in printed


@pytest.mark.slow
def test_audit_passes_after_erase_and_finds_a_file_left_behind(tmp_path):
    # two simulated participants' real sessions (the trial loop, the recorder, the ledger)
    from labkit.record.study_folder import create_study
    from labkit.sim import SimulatedParticipant
    from labkit.study.enrolment import enrol
    from labkit.study.session import SessionOptions, run_session

    study = tmp_path / "study"
    with create_study(study, _protocol(tmp_path, "erase")) as ledger:
        for code in ("P01", "P02"):
            enrol(ledger, code, consent=True, demographics={"age": 30})
    for seed, code in enumerate(("P01", "P02")):
        options = SessionOptions(
            participant="sim",
            clock="virtual",
            yes=True,
            familiarisation=False,
            seed=seed,
            simulated=SimulatedParticipant.from_protocol,
        )
        run_session(study, code, options)
    assert audit_study(study).ok
    with open_study(study) as ledger:
        first = ledger.trials("P01")[0]
        recorded = len(ledger.trials("P01"))
    kept = tmp_path / "kept.mcap"
    shutil.copy(study / first.mcap_path, kept)
    _withdraw(study)

    report = audit_study(study)
    assert report.ok, [p for t in report.trials for p in t.problems]
    [erased] = [p for p in report.problems if p.code == "participant_erased"]
    assert erased.severity == "info" and "P01" in erased.detail
    assert f"{recorded} recording(s)" in erased.detail
    printed = CliRunner().invoke(app, ["audit", str(study)])
    assert printed.exit_code == 0 and "OK: no errors" in printed.output, printed.output

    # an erasure cut short (a file back where it was): the audit fails, erasing again fixes it
    shutil.copy(kept, study / first.mcap_path)
    report = audit_study(study)
    assert not report.ok and "erasure_incomplete" in report.codes()
    assert CliRunner().invoke(app, ["audit", str(study)]).exit_code == 1
    _withdraw(study)
    assert not (study / first.mcap_path).exists() and audit_study(study).ok


def test_erase_refuses_a_participant_who_has_not_withdrawn(built, tmp_path):
    from labkit.errors import StudyError
    from labkit.record.erasure import erase_participant

    study = _copy(built, "erase", tmp_path)
    with open_study(study) as ledger, pytest.raises(StudyError, match="P02 is active"):
        erase_participant(ledger, "P02")
    assert _answers(study, "P02") == 32
