"""Checking what a live client sends, field by field: its type and its range, before use.

A client on the lab network is not trusted to send what the page would. JSON allows integers of
any size and floats up to 1.8e308, while a recorded message holds 64-bit integers and physically
meaningful numbers: a field outside its range is refused here, with one line naming the field,
what was expected and what came, so nothing a client sends can fail the recorder later.

Examples
--------
>>> integer_field({"n": "42"}, "n", 0, 100), integer_field({"n": 7}, "n", 0, 100)
(42, 7)
>>> integer_field({"n": 1e20}, "n", 0, INT64_MAX)
Traceback (most recent call last):
...
labkit.live.client_input.ClientInputError: n must be an integer (or a string of its digits) ...
>>> number_field({"x": None}, "x", -1.0, 1.0, optional=True) is None
True
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping

__all__ = ["INT64_MAX", "ClientInputError", "integer_field", "number_field"]

#: The largest integer a recorded message may hold (MCAP readers and JSON Schema's ``integer``
#: as labkit records it are signed 64-bit).
INT64_MAX = 2**63 - 1
# An integer as a string of decimal digits; more than 19 digits cannot be in range, so a long
# string is refused before int() parses it.
_DIGITS = re.compile(r"-?[0-9]{1,19}")


class ClientInputError(ValueError):
    """A field a client sent is missing, of the wrong type or out of its range."""


def _shown(value: object) -> str:
    return f"{value!r:.40}"


def integer_field(message: Mapping[str, object], name: str, low: int, high: int) -> int:
    """``message[name]`` as an integer in ``[low, high]``: a JSON integer or a string of its
    decimal digits (the page sends 64-bit times as strings, which JavaScript's numbers cannot
    hold); booleans and floats are refused."""
    if name not in message:
        raise ClientInputError(f"{name} is missing; expected an integer in [{low}, {high}]")
    value = message[name]
    number: int | None = None
    if isinstance(value, int) and not isinstance(value, bool):
        number = value
    elif isinstance(value, str) and _DIGITS.fullmatch(value):
        number = int(value)
    if number is None:
        raise ClientInputError(
            f"{name} must be an integer (or a string of its digits) in [{low}, {high}]; "
            f"got {_shown(value)}"
        )
    if not low <= number <= high:
        raise ClientInputError(f"{name} must be in [{low}, {high}]; got {number}")
    return number


def number_field(
    message: Mapping[str, object], name: str, low: float, high: float, *, optional: bool = False
) -> float | None:
    """``message[name]`` as a finite number in ``[low, high]`` (``None`` when ``optional`` and
    absent or null)."""
    value = message.get(name)
    if value is None:
        if optional:
            return None
        raise ClientInputError(f"{name} is missing; expected a number in [{low:g}, {high:g}]")
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ClientInputError(
            f"{name} must be a number in [{low:g}, {high:g}]; got {_shown(value)}"
        )
    number = float(value) if isinstance(value, float) or abs(value) < 2**53 else math.inf
    if not (math.isfinite(number) and low <= number <= high):
        raise ClientInputError(f"{name} must be a number in [{low:g}, {high:g}]; got {value!r:.40}")
    return number
