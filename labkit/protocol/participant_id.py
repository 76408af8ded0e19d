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

A pattern cannot tell ``JohnSmith`` from ``P07``, so :func:`name_likeness` says when an id
looks like a person's name, by this heuristic: an id **with a digit never does** (``P01``,
``S12``, ``pilot3``, ``sub-04``); otherwise it is split into words at ``_``, ``-`` and where a
lower-case letter is followed by a capital, and it looks like a name when

* it is two or three words of two or more letters each, each capitalised in a CamelCase id
  (``JohnSmith``, ``MariaGarcia``, ``AnneMarieLee``), or in any case around ``_`` / ``-``
  (``Jane_Doe``, ``jane-doe``, ``john_smith``), or
* it is one capitalised word of three or more letters (``Maria``, ``Smith``),

unless one of its words is study vocabulary (:data:`STUDY_WORDS`: ``Pilot``, ``TestRun``,
``demo_user``, ...). Enrolment warns about such an id, or refuses it when the protocol says
``enrolment.name_like_ids: refuse``.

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
>>> name_likeness("JohnSmith")
'it reads as the name John Smith'
>>> name_likeness("P01") is None and name_likeness("pilot3") is None
True
"""

from __future__ import annotations

import re

from labkit.errors import StudyError

__all__ = [
    "DEFAULT_ID_PATTERN",
    "SAFE_ID",
    "STUDY_WORDS",
    "ParticipantIdError",
    "check_participant_id",
    "id_key",
    "name_likeness",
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


#: Words of study ids that are not names: an id with one of them never looks like a name.
STUDY_WORDS = frozenset(
    {
        "pilot",
        "test",
        "testing",
        "trial",
        "demo",
        "dummy",
        "sim",
        "simulated",
        "practice",
        "control",
        "sub",
        "subj",
        "subject",
        "participant",
        "user",
        "session",
        "group",
        "run",
        "study",
        "lab",
        "rig",
        "robot",
        "example",
        "sample",
        "anon",
        "anonymous",
        "unknown",
        "extra",
        "spare",
        "backup",
        "dry",
        "warmup",
    }
)
_WORD = re.compile(r"[A-Z]?[a-z]+|[A-Z]+(?![a-z])")
_CAPITALISED = re.compile(r"[A-Z][a-z]+")


def name_likeness(code: str) -> str | None:
    """Why ``code`` looks like a person's name, or ``None`` when it does not (the heuristic
    of the module docstring)."""
    if any(ch.isdigit() for ch in code) or not code.isascii():
        return None
    parts = [p for p in re.split(r"[_-]", code) if p]
    separated = len(parts) > 1
    words = [w for part in parts for w in _WORD.findall(part)]
    if "".join(words) != "".join(parts):  # something other than letters: not a plain name
        return None
    if any(w.lower() in STUDY_WORDS for w in words):
        return None
    if separated and len(parts) in (2, 3) and all(len(p) >= 2 and p.isalpha() for p in parts):
        shown = " ".join(p[:1].upper() + p[1:].lower() for p in parts)
        return f"it reads as the name {shown}"
    if not separated and 2 <= len(words) <= 3 and all(_CAPITALISED.fullmatch(w) for w in words):
        return f"it reads as the name {' '.join(words)}"
    if not separated and len(words) == 1 and len(code) >= 3 and _CAPITALISED.fullmatch(code):
        return f"it reads as the name {code}"
    return None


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
