"""Counterbalancing and allocation of factorial and mixed designs, enrolled in a real ledger.

The crossed conditions of a 2x2 design are counterbalanced with a 4-row Williams square; with a
between factor, participants are allocated by permuted blocks and the square's row is counted
within each group, so each group is balanced on its own.
"""

from __future__ import annotations

import itertools
from collections import Counter
from collections.abc import Sequence
from pathlib import Path

import design_protocols as designs
import pytest

from labkit.errors import StudyError
from labkit.protocol.model import load_protocol
from labkit.record.study_folder import create_study
from labkit.study.allocation import between_level, slot
from labkit.study.counterbalance import condition_order
from labkit.study.enrolment import enrol, set_status
from labkit.study.status import study_status


def _positions(orders: Sequence[Sequence[str]]) -> Counter[tuple[str, int]]:
    return Counter((c, k) for order in orders for k, c in enumerate(order))


def _neighbours(orders: Sequence[Sequence[str]]) -> Counter[tuple[str, str]]:
    return Counter(pair for order in orders for pair in itertools.pairwise(order))


def _enrol(folder: Path, protocol_path: Path, n: int) -> list[list[str]]:
    with create_study(folder, protocol_path) as ledger:
        return [
            list(enrol(ledger, f"P{i + 1:02d}", consent=True).condition_order) for i in range(n)
        ]


def test_a_two_by_two_is_one_four_row_williams_square(tmp_path: Path) -> None:
    protocol_path = designs.two_by_two(tmp_path / "2x2.yaml")
    conditions = load_protocol(protocol_path).condition_ids
    orders = _enrol(tmp_path / "study", protocol_path, 8)
    assert len({tuple(o) for o in orders[:4]}) == 4 and orders[4:] == orders[:4]
    for square in (orders[:4], orders[4:]):
        # Each crossed condition at each position once ...
        assert set(_positions(square)) == {(c, k) for c in conditions for k in range(4)}
        assert set(_positions(square).values()) == {1}
        # ... and each ordered pair of different conditions adjacent once.
        assert set(_neighbours(square)) == set(itertools.permutations(conditions, 2))
        assert set(_neighbours(square).values()) == {1}


def test_permuted_blocks_keep_the_groups_within_one(tmp_path: Path) -> None:
    levels = ("novice", "expert", "mid")
    groups = [between_level(levels, i, seed=4) for i in range(30)]
    for b in range(0, 30, 3):
        assert sorted(groups[b : b + 3]) == sorted(levels)  # each block holds each level once
    for n in range(31):
        counts = Counter(groups[:n])
        assert (
            max(counts.values(), default=0) - min((counts[level] for level in levels), default=0)
            <= 1
        )
    assert groups == [between_level(levels, i, seed=4) for i in range(30)]  # seeded
    assert groups != [between_level(levels, i, seed=5) for i in range(30)]


def test_each_group_of_a_mixed_design_is_balanced_on_its_own(tmp_path: Path) -> None:
    protocol_path = designs.mixed(tmp_path / "mixed.yaml")
    protocol = load_protocol(protocol_path)
    with create_study(tmp_path / "study", protocol_path) as ledger:
        people = [enrol(ledger, f"P{i + 1:02d}", consent=True) for i in range(16)]
        status = study_status(ledger)
    groups = Counter(p.between_level for p in people)
    assert groups == {"novice": 8, "expert": 8}
    for level in ("novice", "expert"):
        orders = [list(p.condition_order) for p in people if p.between_level == level]
        # the group's k-th member takes the square's row k ...
        assert orders == [condition_order(list(protocol.condition_ids), k) for k in range(8)]
        # ... so it is four whole 2-row squares: each condition first and second equally often
        assert set(_positions(orders).values()) == {4}
        assert set(_neighbours(orders).values()) == {4}
    # the ledger's levels are the allocation's, and status shows them
    assert [p.between_level for p in people] == [
        slot(protocol.between_factor.level_ids, i, seed=11)[0] for i in range(16)
    ]
    assert [row["group"] for row in status["participants"]] == [p.between_level for p in people]
    assert status["balanced"], status["balance_note"]
    assert "experience: 8 novice, 8 expert" in status["balance_note"]


def test_unequal_groups_are_not_balanced(tmp_path: Path) -> None:
    protocol_path = designs.mixed(tmp_path / "mixed.yaml")
    with create_study(tmp_path / "study", protocol_path) as ledger:
        for i in range(3):
            enrol(ledger, f"P{i + 1:02d}", consent=True)
        status = study_status(ledger)
    assert not status["balanced"]
    assert "in every group of equal size" in status["balance_note"]


def test_a_replacement_takes_the_withdrawn_participants_level_and_order(tmp_path: Path) -> None:
    protocol_path = designs.mixed(tmp_path / "mixed.yaml")
    with create_study(tmp_path / "study", protocol_path) as ledger:
        first = [enrol(ledger, f"P{i + 1:02d}", consent=True) for i in range(4)]
        set_status(ledger, "P02", "withdrawn", "asked to stop")
        replacement = enrol(ledger, "P05", consent=True)
        fresh = enrol(ledger, "P06", consent=True)
    gone = first[1]
    assert replacement.replaces_id == gone.id
    assert replacement.between_level == gone.between_level
    assert list(replacement.condition_order) == list(gone.condition_order)
    # The replacement took no slot: the next fresh enrolment gets the fifth fresh slot.
    levels = ("novice", "expert")
    assert fresh.between_level == between_level(levels, 4, seed=11)


def test_a_flat_protocol_allocates_no_level(tmp_path: Path) -> None:
    with create_study(
        tmp_path / "study", designs.write(designs.demo_quick(), tmp_path / "q.yaml")
    ) as ledger:
        people = [enrol(ledger, f"P{i + 1:02d}", consent=True) for i in range(3)]
        status = study_status(ledger)
    assert [p.between_level for p in people] == [None, None, None]
    assert [row["group"] for row in status["participants"]] == [None, None, None]
    # the orders are the flat Williams rows by enrolment index, as before
    assert [list(p.condition_order) for p in people] == [
        ["gui", "ar_haptic"],
        ["ar_haptic", "gui"],
        ["gui", "ar_haptic"],
    ]


def test_a_negative_index_is_refused() -> None:
    with pytest.raises(StudyError, match="an enrolment index is >= 0"):
        between_level(("a", "b"), -1, seed=0)


def test_enrolment_and_status_show_the_group(tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from labkit.cli import app

    runner = CliRunner()
    folder = tmp_path / "study"
    protocol = designs.mixed(tmp_path / "mixed.yaml")
    assert (
        runner.invoke(app, ["study", "init", str(folder), "--protocol", str(protocol)]).exit_code
        == 0
    )
    added = runner.invoke(app, ["participant", "add", str(folder), "P01", "--consent"])
    assert added.exit_code == 0, added.output
    level = between_level(("novice", "expert"), 0, seed=11)
    assert f"; group: {level}" in added.output
    shown = runner.invoke(app, ["session", "status", str(folder)])
    assert shown.exit_code == 0, shown.output
    assert f"P01 — active — group {level} — order" in shown.output
