"""Erase a withdrawn participant's data: the protocol's ``enrolment.on_withdrawal: erase``.

Under most ethics approvals a participant who withdraws may ask for their data to be deleted.
:func:`erase_participant` deletes, for one withdrawn participant:

- their questionnaire answers and comments, demographics and per-trial measures (one ledger
  transaction, which also writes the tombstone: participant, erased time, counts);
- then their recordings: each trial's MCAP file and every file beside it that belongs to it
  (``<file stem>.*``: a recovered copy, a simulated participant's memory);

and records a note saying so. The participant row, their sessions, blocks and trials (what
ran, with the deleted files' hashes) stay, so the counterbalancing, ``session status`` and the
audit still account for them: ``labkit audit`` checks that no file of an erased participant is
left (``erasure_incomplete``). If the deletion is cut short (a crash), erasing again deletes
what is left; it keeps the first tombstone.
"""

from __future__ import annotations

import glob
from dataclasses import dataclass
from pathlib import Path

from labkit.clock import utc_iso
from labkit.record.ledger import Ledger

__all__ = ["ErasureReport", "erase_participant", "leftover_files"]


@dataclass(frozen=True)
class ErasureReport:
    """What :func:`erase_participant` did."""

    participant: str
    erased_utc_ns: int
    #: Trial recordings the tombstone counts (files deleted now or by an earlier erasure).
    recordings: int
    #: Questionnaire answers (items) deleted.
    answers: int
    #: Files deleted by this call, relative to the study folder.
    deleted: tuple[str, ...]


def leftover_files(folder: Path, recordings: list[str]) -> list[Path]:
    """The files of ``recordings`` (paths relative to ``folder``) still on disk: each file and
    every ``<stem>.*`` beside it (recovered copies, a simulated participant's memory)."""
    found: list[Path] = []
    for name in recordings:
        path = folder / name
        if path.is_file():
            found.append(path)
        found += sorted(
            p for p in path.parent.glob(glob.escape(path.stem) + ".*") if p.is_file() and p != path
        )
    return found


def erase_participant(ledger: Ledger, code: str) -> ErasureReport:
    """Erase withdrawn participant ``code``'s data from the study of ``ledger`` (module doc).

    Raises
    ------
    StudyError
        When the participant is unknown or not withdrawn (nothing is deleted).
    """
    tombstone, recordings = ledger.erase_participant(code)
    deleted = []
    for path in leftover_files(ledger.folder, recordings):
        path.unlink(missing_ok=True)
        deleted.append(path.relative_to(ledger.folder).as_posix())
    if deleted or not any(n.text.startswith(f"participant {code} erased") for n in ledger.notes()):
        ledger.add_note(
            f"participant {code} erased at withdrawal (the protocol's enrolment.on_withdrawal: "
            f"erase) at {utc_iso(tombstone.erased_utc_ns)}: {tombstone.recordings} "
            f"recording(s), {tombstone.answers} questionnaire answer(s), demographics and "
            "per-trial measures deleted"
        )
    return ErasureReport(
        code, tombstone.erased_utc_ns, tombstone.recordings, tombstone.answers, tuple(deleted)
    )
