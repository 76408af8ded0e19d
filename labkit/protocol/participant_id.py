"""Participant ids: what a pseudonymous id may look like, checked before it names anything.

A participant id becomes part of file names (recordings, the session lock), of messages and of
exports, so it is checked twice:

* against the protocol's ``enrolment.id_pattern`` (default :data:`DEFAULT_ID_PATTERN`, a letter
  then up to 15 letters, digits, ``_`` or ``-``), which also refuses names such as "Jane Doe";
* against :data:`SAFE_ID`, a fixed rule no protocol can loosen: ASCII letters, digits, ``_``
  and ``-`` only, at most 64 characters, starting with a letter or digit. An id that passes it
  cannot hold a path separator, ``..``, a control character, white space or a bidirectional
  override, so a file name built from it stays where it was put.

Ids are unique in a study *ignoring case* (``P01`` and ``p01`` are one person);
:func:`id_key` is the form that is compared.

Examples
--------
>>> check_participant_id("P07")
'P07'
>>> check_participant_id("../evil")
Traceback (most recent call last):
...
labkit.protocol.participant_id.ParticipantIdError: participant id '../evil' is not allowed: ...
>>> id_key("P07") == id_key("p07")
True
"""

from __future__ import annotations

import re

from labkit.errors import StudyError

__all__ = [
    "DEFAULT_ID_PATTERN",
    "SAFE_ID",
    "ParticipantIdError",
    "check_participant_id",
    "id_key",
]

#: The protocol's default ``enrolment.id_pattern``.
DEFAULT_ID_PATTERN = r"^[A-Za-z][A-Za-z0-9_-]{0,15}$"

#: The rule every id must also pass, whatever the protocol says (safe in a file name).
SAFE_ID = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]{0,63}")

_SHOWN = 40  # characters of a refused id quoted in the message


class ParticipantIdError(StudyError):
    """A participant id that does not match the protocol's pattern or is unsafe in a file name.

    Attributes
    ----------
    code : str
        The refused id.
    pattern : str
        The pattern it had to match.
    """

    def __init__(self, code: str, pattern: str, why: str) -> None:
        self.code = code
        self.pattern = pattern
        shown = repr(code) if len(code) <= _SHOWN else f"{code[:_SHOWN]!r}... ({len(code)} chars)"
        super().__init__(
            f"participant id {shown} is not allowed: {why}; use a pseudonymous "
            f"code that matches {pattern} (for example P07), never a name"
        )


def check_participant_id(code: object, pattern: str = DEFAULT_ID_PATTERN) -> str:
    """Return ``code`` when it is a valid participant id; raise :class:`ParticipantIdError`.

    Parameters
    ----------
    code : object
        The id as typed (anything that is not a ``str`` is refused).
    pattern : str
        The protocol's ``enrolment.id_pattern`` (matched against the whole id).
    """
    if not isinstance(code, str):
        raise ParticipantIdError(repr(code), pattern, f"an id is text, not {type(code).__name__}")
    if not code:
        raise ParticipantIdError(code, pattern, "it is empty")
    if SAFE_ID.fullmatch(code) is None:
        raise ParticipantIdError(code, pattern, _unsafe_reason(code))
    if re.fullmatch(pattern, code) is None:
        raise ParticipantIdError(
            code, pattern, "it does not match the protocol's enrolment.id_pattern"
        )
    return code


def id_key(code: str) -> str:
    """The form of ``code`` that uniqueness compares (case-folded)."""
    return code.casefold()


def _unsafe_reason(code: str) -> str:
    if len(code) > 64:
        return f"it has {len(code)} characters (at most 64)"
    for ch in code:
        if ch in "/\\":
            return "it contains a path separator"
        if not ch.isprintable() or ch.isspace():
            return f"it contains the character U+{ord(ch):04X} (white space or a control)"
        if not ch.isascii():
            return f"it contains the non-ASCII character U+{ord(ch):04X}"
        if not (ch.isalnum() or ch in "_-"):
            return f"it contains {ch!r} (only letters, digits, '_' and '-' are allowed)"
    return "it must start with a letter or digit"
