"""labkit's code fingerprint: what a resumed simulation or fit is checked against."""

from __future__ import annotations

from pathlib import Path

import pytest

import labkit.source_fingerprint as fingerprint
from labkit.design import fit_cache
from labkit.design.fit_cache import FitCache
from labkit.design.task import ParticipantTask
from labkit.sim import SimulatedParticipant


@pytest.fixture
def tree(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    """A stand-in package folder, hashed in place of labkit's own."""
    (tmp_path / "sim").mkdir()
    (tmp_path / "a.py").write_text("x = 1\n")
    (tmp_path / "sim" / "b.py").write_text("y = 2\n")
    (tmp_path / "notes.txt").write_text("not code\n")
    monkeypatch.setattr(fingerprint, "_PACKAGE", tmp_path)

    def digest() -> str:
        fingerprint.source_sha256.cache_clear()
        return fingerprint.source_sha256()

    yield tmp_path, digest
    fingerprint.source_sha256.cache_clear()


def test_one_changed_byte_or_name_of_code_changes_it_and_nothing_else_does(tree) -> None:
    folder, digest = tree
    first = digest()
    assert digest() == first  # the same tree, the same hash
    (folder / "notes.txt").write_text("edited\n")
    assert digest() == first  # not code
    (folder / "sim" / "b.py").write_text("y = 3\n")
    edited = digest()
    assert edited != first
    (folder / "sim" / "b.py").rename(folder / "sim" / "c.py")
    assert digest() != edited  # the same bytes under another name
    # a file's bytes cannot pass for its neighbour's name: lengths delimit each part
    (folder / "sim" / "c.py").unlink()
    (folder / "a.py").write_text("x = 1\n")
    (folder / "sim" / "b.py").write_text("")
    one = digest()
    (folder / "sim" / "b.py").unlink()
    (folder / "a.py").write_text("x = 1\n" + "sim/b.py")
    assert digest() != one


def test_a_fit_s_kept_participant_is_not_reused_by_other_code(monkeypatch) -> None:
    task = ParticipantTask("id: p\n", SimulatedParticipant.from_protocol, 1, 0, 2)
    before = FitCache.key(task)
    assert FitCache.key(task) == before
    monkeypatch.setattr(fit_cache, "source_sha256", lambda: "0" * 64)
    assert FitCache.key(task) != before
