"""Path traversal and hostile participant ids (issue 11, first finding), through the CLI.

The issue found ``participant add S '../evil'`` and ``session run S '../evil'`` writing
recordings outside ``recordings/`` (and with ``../../x/P9`` outside the study), and ids such
as ``a/b``, 10,000 characters, a newline, ``\\x01``, U+202E, ``.`` and a leading space
accepted. Each is refused here with one line, and nothing is written outside the study.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from faultkit import assert_one_line_error, labkit, labkit_in_process, new_quick_study

from labkit.errors import RecordError, StudyError
from labkit.protocol.model import bundled_protocol, validate_protocol
from labkit.protocol.participant_id import ParticipantIdError, check_participant_id
from labkit.record.paths import inside
from labkit.record.study_folder import open_study

# The ids (through the CLI), then more for the library's check.
HOSTILE = [
    "../evil",
    "../../x/P9",
    "a/b",
    "P" * 10_000,
    "P0\n1",
    "P\x01",
    "P\u202e1",
    ".",
    " P01",
    "Jane Doe",
]
MORE = ["..", "P01.mcap", "ünï", "P01\\x", "", "1abc", "P" * 17, "P\t1", "P\x00"]


@pytest.fixture()
def quick_study(tmp_path: Path) -> Path:
    return new_quick_study(tmp_path)


def _tree(root: Path) -> set[str]:
    return {p.relative_to(root).as_posix() for p in root.rglob("*")}


@pytest.mark.slow
def test_hostile_ids_are_refused_by_participant_add_and_session_run(tmp_path: Path):
    quick_study = new_quick_study(tmp_path, enrolled=("P01",))
    root = quick_study.parent
    before = _tree(root)
    # One id of each command through a real `labkit` process (its exit status, its stderr, no
    # traceback, as a person meets them); every id through the same commands in this process.
    for run, ids in ((labkit, HOSTILE[:1]), (labkit_in_process, HOSTILE)):
        for code in ids:
            line = assert_one_line_error(run("participant", "add", quick_study, code, "--consent"))
            assert "not allowed" in line or "empty" in line, line
            assert len(line) < 400, line  # a 10,000-character id is not echoed whole
    for run, ids in ((labkit, HOSTILE[1:2]), (labkit_in_process, HOSTILE[:3])):
        for code in ids:
            assert_one_line_error(
                run("session", "run", quick_study, code, "--participant", "sim", "--yes")
            )
    # Unique ignoring case: p01 is P01.
    assert_one_line_error(
        labkit_in_process("participant", "add", quick_study, "p01", "--consent"),
        "already enrolled as 'P01'",
    )
    with open_study(quick_study) as ledger:
        assert [p.code for p in ledger.participants()] == ["P01"]
    assert _tree(root) == before  # no recording, lock or folder appeared anywhere


@pytest.mark.slow
def test_protocol_id_pattern_is_enforced(tmp_path: Path):
    text = bundled_protocol("demo-quick").read_text()
    protocol = tmp_path / "site.yaml"
    protocol.write_text(text + "\nenrolment:\n  id_pattern: '^S[0-9]{3}$'\n")
    assert validate_protocol(protocol) == []
    study = tmp_path / "S"
    assert labkit("study", "init", study, "--protocol", protocol).returncode == 0
    # The study through a real `labkit` process, the ids through the same commands in this one.
    assert_one_line_error(
        labkit_in_process("participant", "add", study, "P01", "--consent"), "^S[0-9]{3}$"
    )
    assert labkit_in_process("participant", "add", study, "S001", "--consent").returncode == 0

    broken = tmp_path / "broken.yaml"
    broken.write_text(text + "\nenrolment:\n  id_pattern: '^S[0-9'\n")
    problems = validate_protocol(broken)
    assert len(problems) == 1 and problems[0].key_path == "enrolment.id_pattern"
    assert_one_line_error(labkit_in_process("study", "init", tmp_path / "T", "--protocol", broken))
    assert not (tmp_path / "T").exists()


@pytest.mark.slow
def test_file_names_are_checked_inside_the_library_too(quick_study: Path):
    """A caller that skips enrolment (a script, an importer) is stopped by the ledger."""
    with open_study(quick_study) as ledger:
        with pytest.raises(ParticipantIdError):
            ledger.add_participant("../evil", consent=True, condition_order=["gui"])
        with pytest.raises(StudyError, match="ignore case"):
            ledger.add_participant("q1", consent=True, condition_order=["gui"])
            ledger.add_participant("Q1", consent=True, condition_order=["gui"])
    for parts in (("recordings", "../../x.mcap"), ("/etc/passwd",), ("recordings", "..")):
        with pytest.raises(RecordError, match="outside the study folder"):
            inside(quick_study, *parts)
    for code in HOSTILE + MORE:
        with pytest.raises(ParticipantIdError):
            check_participant_id(code)
    assert check_participant_id("P-07_b") == "P-07_b"
    settings = json.loads((quick_study / "study.json").read_text())
    assert settings["study"] == "S"
