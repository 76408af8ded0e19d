"""Pseudonyms for anonymised exports and reports, and the key to them kept in the study folder.

A participant code is already meant to be pseudonymous (``P07``), but the lab knows whose it
is, and a careless one is a name (``JohnSmith``). ``labkit export --anonymise`` and ``labkit
analyze --anonymise`` therefore replace each code by a pseudonym drawn at random for exports
(``anon-3f9c2a``): it says nothing about the code, the person or the enrolment order.

The key, code → pseudonym, is :data:`PSEUDONYM_FILE` in the study folder, beside
``study.json``, and never in an export. It is made the first time it is needed and only grows:
a participant keeps their pseudonym in every later export and report, so two anonymised
exports of one study can be joined, and a new participant gets a new one. It is written
atomically under a lock (``locks/pseudonyms.lock``), so two exports at once agree. Deleting it
breaks the link to earlier exports; labkit then draws new pseudonyms.

Examples
--------
>>> import tempfile, pathlib
>>> study = pathlib.Path(tempfile.mkdtemp())
>>> key = study_pseudonyms(study, ["P01", "JohnSmith"])
>>> sorted(key) == ["JohnSmith", "P01"] and key["P01"].startswith("anon-")
True
>>> study_pseudonyms(study, ["P01"]) == {"P01": key["P01"]}
True
>>> pseudonymise_text("[JohnSmith] fire alarm; johnsmith left early", key) == (
...     f"[{key['JohnSmith']}] fire alarm; {key['JohnSmith']} left early")
True
"""

from __future__ import annotations

import fcntl
import json
import os
import re
import secrets
from collections.abc import Iterable, Mapping
from pathlib import Path

from labkit.errors import RecordError
from labkit.protocol.participant_id import id_key
from labkit.record.atomic import write_atomic
from labkit.record.study_folder import open_study

__all__ = ["PSEUDONYM_FILE", "PSEUDONYM_PREFIX", "pseudonymise_text", "study_pseudonyms"]

#: The key's file in the study folder (never written into an export).
PSEUDONYM_FILE = "pseudonyms.json"
#: What every pseudonym starts with (then six random hex digits).
PSEUDONYM_PREFIX = "anon-"
_FORMAT = "labkit-pseudonyms/1"


def _read_key(path: Path) -> dict[str, str]:
    """The stored key (case-folded code → pseudonym); empty when there is none yet."""
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        return {}
    except OSError as error:
        raise RecordError(f"cannot read {path}: {error.strerror or error}") from None
    try:
        data = json.loads(raw.decode("utf-8"))
        key = data["pseudonyms"] if data.get("format") == _FORMAT else None
    except (UnicodeDecodeError, ValueError, AttributeError, KeyError, TypeError):
        key = None
    if not isinstance(key, dict) or not all(
        isinstance(k, str) and isinstance(v, str) for k, v in key.items()
    ):
        raise RecordError(
            f"{path} is damaged (expected {{'format': '{_FORMAT}', 'pseudonyms': {{code: "
            f"pseudonym}}}}); restore it from a backup to keep the pseudonyms of earlier "
            f"exports, or remove it to draw new ones"
        )
    return key


def study_pseudonyms(
    folder: str | os.PathLike[str], codes: Iterable[str] | None = None
) -> dict[str, str]:
    """Each of ``codes`` → its pseudonym in the study ``folder`` (drawn and stored if new).

    ``codes`` defaults to every participant of the study, as its ledger lists them. Codes are
    matched ignoring case, as participant ids are (``P01`` and ``p01`` are one person).

    Raises
    ------
    RecordError
        When the key cannot be read (damaged) or written.
    """
    folder = Path(folder)
    if codes is None:
        with open_study(folder, read_only=True) as ledger:
            codes = [p.code for p in ledger.participants()]
    codes = list(codes)
    path = folder / PSEUDONYM_FILE
    try:
        (folder / "locks").mkdir(exist_ok=True)
        lock = os.open(folder / "locks" / "pseudonyms.lock", os.O_RDWR | os.O_CREAT, 0o644)
    except OSError as error:
        raise RecordError(f"cannot lock {path}: {error.strerror or error}") from None
    try:
        fcntl.flock(lock, fcntl.LOCK_EX)  # another export drawing pseudonyms now: wait
        key = _read_key(path)
        taken = set(key.values())
        new = False
        for code in codes:
            if id_key(code) in key:
                continue
            pseudonym = PSEUDONYM_PREFIX + secrets.token_hex(3)
            while pseudonym in taken:
                pseudonym = PSEUDONYM_PREFIX + secrets.token_hex(3)
            key[id_key(code)] = pseudonym
            taken.add(pseudonym)
            new = True
        if new:
            text = json.dumps({"format": _FORMAT, "pseudonyms": key}, indent=1, sort_keys=True)
            try:
                write_atomic(path, (text + "\n").encode("utf-8"))
            except OSError as error:
                raise RecordError(f"cannot write {path}: {error.strerror or error}") from None
    finally:
        os.close(lock)
    return {code: key[id_key(code)] for code in codes}


def pseudonymise_text(text: str, pseudonyms: Mapping[str, str]) -> str:
    """``text`` with every whole-word occurrence of a code (ignoring case) replaced by its
    pseudonym: an experimenter's note names the participant (``[P01] fire alarm``)."""
    if not pseudonyms or not text:
        return text
    by_key = {id_key(code): pseudonym for code, pseudonym in pseudonyms.items()}
    # A code is letters, digits, '_' and '-'; one of those on either side makes it part of a
    # longer word, not the code. Longer codes first, so none is cut short by a shorter one.
    alternatives = "|".join(re.escape(c) for c in sorted(by_key, key=len, reverse=True))
    pattern = re.compile(rf"(?<![A-Za-z0-9_-])(?:{alternatives})(?![A-Za-z0-9_-])", re.IGNORECASE)
    return pattern.sub(lambda m: by_key[id_key(m.group(0))], text)
