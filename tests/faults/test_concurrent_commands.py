"""Two commands at once on one study (issue 27, items 17 and 18), as real processes.

The issue found two ``participant add`` of different ids at once failing one of them with the
database's ``UNIQUE constraint failed: participant.study_id, participant.enrolment_index``
(both had read the same next enrolment index), and two ``study init`` of one path at once
failing the loser with ``cannot migrate the study database ... unable to open database file``
(the other had removed its half-made folder as a stale one). Each pair is started at the same
instant (:func:`faultkit.labkit_at_once`) and repeated, since a race is not lost every time.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from faultkit import assert_one_line_error, labkit_at_once_rounds, new_quick_study

from labkit.record.study_folder import open_study
from labkit.study.counterbalance import condition_order
from labkit.study.enrolment import study_protocol

ROUNDS = 4


def _sequential_orders(study: Path, n: int) -> list[list[str]]:
    """The orders ``n`` enrolments one after another get (no withdrawals)."""
    with open_study(study) as ledger:
        protocol = study_protocol(ledger)
    scheme = protocol.counterbalancing
    conditions = list(scheme.conditions or protocol.condition_ids)
    return [
        condition_order(conditions, row, scheme.scheme, seed=scheme.seed or 0) for row in range(n)
    ]


@pytest.mark.slow
def test_two_enrolments_at_once_both_succeed(tmp_path: Path) -> None:
    study = new_quick_study(tmp_path)
    rounds = labkit_at_once_rounds(
        [
            [
                ["participant", "add", study, f"A{r}", "--consent"],
                ["participant", "add", study, f"B{r}", "--consent"],
            ]
            for r in range(ROUNDS)
        ],
        tmp_path / "races",
    )
    for done in rounds:
        for proc in done:
            out = proc.stdout + proc.stderr
            assert proc.returncode == 0, out
            assert "Enrolled" in out and "UNIQUE" not in out, out
    with open_study(study) as ledger:
        people = ledger.participants()
    assert sorted(p.code for p in people) == sorted(f"{x}{r}" for r in range(ROUNDS) for x in "AB")
    # one enrolment index each, none skipped, and the counterbalancing as if one after another
    assert [p.enrolment_index for p in people] == list(range(2 * ROUNDS))
    assert [list(p.condition_order) for p in people] == _sequential_orders(study, 2 * ROUNDS)


@pytest.mark.slow
def test_two_ids_differing_only_in_case_at_once_get_the_ignore_case_message(
    tmp_path: Path,
) -> None:
    study = new_quick_study(tmp_path)
    rounds = labkit_at_once_rounds(
        [
            [
                ["participant", "add", study, f"P{r:02d}", "--consent"],
                ["participant", "add", study, f"p{r:02d}", "--consent"],
            ]
            for r in range(ROUNDS)
        ],
        tmp_path / "races",
    )
    for done in rounds:
        ok = [p for p in done if p.returncode == 0]
        refused = [p for p in done if p.returncode != 0]
        assert len(ok) == 1 and len(refused) == 1, [p.stdout + p.stderr for p in done]
        line = assert_one_line_error(refused[0], "already enrolled", "(ids ignore case)")
        assert "UNIQUE" not in line and "database" not in line, line
    with open_study(study) as ledger:
        assert [p.enrolment_index for p in ledger.participants()] == list(range(ROUNDS))


@pytest.mark.slow
def test_two_study_inits_of_one_path_at_once(tmp_path: Path) -> None:
    folders = [tmp_path / "studies" / f"s{r}" for r in range(ROUNDS)]
    rounds = labkit_at_once_rounds(
        [[["study", "init", folder, "--protocol", "demo-quick"]] * 2 for folder in folders],
        tmp_path / "races",
    )
    for folder, done in zip(folders, rounds, strict=True):
        outs = [p.stdout + p.stderr for p in done]
        assert all("cannot migrate" not in o and "OperationalError" not in o for o in outs), outs
        created = [p for p in done if p.returncode == 0 and "created study" in p.stdout]
        assert len(created) == 1, outs
        for proc in done:
            if proc is created[0]:
                continue
            if proc.returncode == 0:  # it came after the other had finished: the same study
                assert "study already exists, unchanged" in proc.stdout, proc.stdout
            else:
                assert_one_line_error(proc, "another `labkit study init`", str(folder))
        with open_study(folder) as ledger:
            assert ledger.study().name == folder.name
        # no half-made folder is left beside it
        assert sorted(p.name for p in folder.parent.iterdir() if p.name.startswith(".")) == []
