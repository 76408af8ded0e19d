"""The demographic questions of a protocol's enrolment and what each accepts.

A light module (no numerical libraries): the command line lists the default choices in its
help (``participant add --robot-experience [none|some|regular]``) without loading a protocol.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

from labkit.errors import ProtocolError

__all__ = ["DEFAULT_DEMOGRAPHICS", "DemographicField"]


@dataclass(frozen=True, slots=True)
class DemographicField:
    """One demographic question and what it accepts: ``choices``, an integer range, or text.

    Examples
    --------
    >>> DemographicField(choices=("left", "right", "both")).check("handedness", "Right")
    'right'
    >>> DemographicField(integer=(18, 99)).check("age", "27")
    27
    """

    choices: tuple[str, ...] = ()
    integer: tuple[int, int] | None = None

    def check(self, name: str, value: Any) -> Any:
        """``value`` as stored (a choice in its protocol spelling, an int, or the text)."""
        if self.choices:
            for choice in self.choices:
                if str(value).strip().lower() == choice.lower():
                    return choice
            raise ProtocolError(
                f"--{name.replace('_', '-')} must be one of "
                f"{', '.join(self.choices)}; got {value!r}"
            )
        if self.integer is not None:
            low, high = self.integer
            try:
                number = int(str(value).strip())
            except ValueError:
                number = None
            if number is None or not low <= number <= high:
                raise ProtocolError(
                    f"--{name.replace('_', '-')} must be a whole number from "
                    f"{low} to {high}; got {value!r}"
                )
            return number
        text = str(value).strip()
        if len(text) > 100 or not text.isprintable():
            raise ProtocolError(
                f"--{name.replace('_', '-')} must be printable text of at most "
                f"100 characters; got {len(text)} characters"
            )
        return text


_EXPERIENCE = ("none", "some", "regular")
#: The demographics asked when a protocol does not list its own.
DEFAULT_DEMOGRAPHICS: Mapping[str, DemographicField] = MappingProxyType(
    {
        "age": DemographicField(integer=(0, 130)),
        "gender": DemographicField(),
        "handedness": DemographicField(choices=("left", "right", "both")),
        "robot_experience": DemographicField(choices=_EXPERIENCE),
        "ar_experience": DemographicField(choices=_EXPERIENCE),
    }
)
