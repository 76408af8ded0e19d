"""The type of a JSON value, for payloads whose shape is genuinely free.

Payloads with a known shape (ledger rows, trial summaries, provenance, settings) have their own
``TypedDict``; :data:`JsonValue` is for the rest: what a JSON column or a JSON file may hold.
It is a type alias only, with nothing to run.
"""

from __future__ import annotations

from typing import TypeAlias

__all__ = ["JsonObject", "JsonValue"]

#: Any JSON value: a string, number, boolean, null, array or object.
JsonValue: TypeAlias = str | int | float | bool | list["JsonValue"] | dict[str, "JsonValue"] | None
#: A JSON object.
JsonObject: TypeAlias = dict[str, JsonValue]
