"""A JSON Schema compiled once into nested Python checks: *is this instance valid?*, fast.

jsonschema's validator walks the schema anew for every instance and makes a new validator
object for each subschema it descends into (``Validator.evolve``): about 230 µs for one
``/autonomy/belief`` message, so checking each message of one simulated session took 13 of
its 16 CPU-seconds. :func:`compile_schema` turns a schema into closures once; the check of a
message is then a few dictionary and ``isinstance`` tests.

It answers only *valid or not*, for JSON values as :func:`orjson.loads` returns them (``dict``,
``list``, ``str``, ``int``, ``float``, ``bool``, ``None``), with draft 2020-12's meaning of
each keyword it knows: ``type`` (a name or a list; an integer is an ``int`` that is not a
``bool``, or an integral ``float``; a number is an ``int`` or ``float`` that is not a
``bool``); ``enum`` of scalars, compared as jsonschema compares them (``1`` equals ``1.0``,
never ``True``); ``minimum``, ``maximum``, ``exclusiveMinimum``, ``exclusiveMaximum`` on
numbers only; ``minLength``, ``maxLength`` (code points) and ``pattern`` (``re.search``) on
strings only; ``items`` (a schema for every element), ``minItems``, ``maxItems`` on arrays
only; ``properties``, ``required`` and ``additionalProperties`` (a boolean or a schema, for
the keys ``properties`` does not name) on objects only. Annotations (``title``,
``description``, ``$id``, ``contentEncoding``...) and words that are no keyword of the draft
(``version``) assert nothing, as in jsonschema. A schema with any other assertion keyword
(``$ref``, ``allOf``, ``const``, an ``enum`` listing an array...) is not compiled:
:func:`compile_schema` returns ``None`` and the caller keeps jsonschema for it. The errors of
an invalid instance are jsonschema's to describe.

Examples
--------
>>> check = compile_schema({"type": "object", "properties": {"tick": {"type": "integer",
...     "minimum": 0}}, "required": ["tick"], "additionalProperties": False})
>>> check({"tick": 3}), check({"tick": 3.0}), check({"tick": -1}), check({"tick": True})
(True, True, False, False)
>>> check({}), check({"tick": 1, "extra": 0}), check([1])
(False, False, False)
>>> compile_schema({"allOf": [{"type": "string"}]}) is None
True
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from typing import cast

__all__ = ["Check", "compile_schema"]

#: ``check(instance) -> valid``.
Check = Callable[[object], bool]

#: Draft 2020-12's assertion and applicator keywords (jsonschema's ``VALIDATORS`` of
#: ``Draft202012Validator``); a schema using one this module does not compile is refused.
DRAFT_2020_12_KEYWORDS = frozenset(
    {
        "$dynamicRef",
        "$ref",
        "additionalProperties",
        "allOf",
        "anyOf",
        "const",
        "contains",
        "dependentRequired",
        "dependentSchemas",
        "enum",
        "exclusiveMaximum",
        "exclusiveMinimum",
        "format",
        "if",
        "items",
        "maxContains",
        "maxItems",
        "maxLength",
        "maxProperties",
        "maximum",
        "minContains",
        "minItems",
        "minLength",
        "minProperties",
        "minimum",
        "multipleOf",
        "not",
        "oneOf",
        "pattern",
        "patternProperties",
        "prefixItems",
        "properties",
        "propertyNames",
        "required",
        "type",
        "unevaluatedItems",
        "unevaluatedProperties",
        "uniqueItems",
    }
)
_COMPILED = frozenset(
    {
        "additionalProperties",
        "enum",
        "exclusiveMaximum",
        "exclusiveMinimum",
        "items",
        "maxItems",
        "maxLength",
        "maximum",
        "minItems",
        "minLength",
        "minimum",
        "pattern",
        "properties",
        "required",
        "type",
    }
)


class _NotCompiledError(Exception):
    """The schema uses a keyword (or a form of one) this module does not compile."""


def _is_integer(x: object) -> bool:
    return (type(x) is int) or (type(x) is float and x.is_integer())


def _is_number(x: object) -> bool:
    return type(x) is int or type(x) is float


_TYPES: dict[str, Check] = {
    "null": lambda x: x is None,
    "boolean": lambda x: type(x) is bool,
    "integer": _is_integer,
    "number": _is_number,
    "string": lambda x: type(x) is str,
    "array": lambda x: type(x) is list,
    "object": lambda x: type(x) is dict,
}


#: The JSON scalars, which an ``enum`` compiled here may list.
_SCALARS = (str, int, float, bool, type(None))


def _enum_key(value: object) -> tuple[str, object]:
    """What jsonschema's ``enum`` compares: a string only with an equal string, a number with
    an equal number (``1`` is ``1.0``) but never with a boolean, a boolean with itself."""
    kind = "number" if type(value) in (int, float) else type(value).__name__
    return (kind, value)


def _number(schema: Mapping[str, object], key: str) -> float:
    value = schema[key]
    if type(value) not in (int, float):
        raise _NotCompiledError(f"{key}: {value!r}")
    return cast(float, value)


def _compile(schema: object) -> Check:
    if schema is True:
        return lambda x: True
    if schema is False:
        return lambda x: False
    if not isinstance(schema, Mapping):
        raise _NotCompiledError(repr(schema))
    unknown = (DRAFT_2020_12_KEYWORDS & schema.keys()) - _COMPILED
    if unknown:
        raise _NotCompiledError(", ".join(sorted(unknown)))
    checks: list[Check] = []
    if "type" in schema:
        names = schema["type"]
        names = [names] if isinstance(names, str) else names
        if not isinstance(names, list) or not all(n in _TYPES for n in names):
            raise _NotCompiledError(f"type: {names!r}")
        tests = [_TYPES[n] for n in names]
        checks.append(tests[0] if len(tests) == 1 else lambda x: any(t(x) for t in tests))
    if "enum" in schema:
        values = schema["enum"]
        if not isinstance(values, list) or not all(type(v) in _SCALARS for v in values):
            raise _NotCompiledError(f"enum: {values!r}")
        allowed = frozenset(_enum_key(v) for v in values)
        checks.append(lambda x: type(x) in _SCALARS and _enum_key(x) in allowed)
    checks += _number_checks(schema) + _string_checks(schema) + _array_checks(schema)
    checks += _object_checks(schema)
    if not checks:
        return lambda x: True
    if len(checks) == 1:
        return checks[0]
    return lambda x: all(check(x) for check in checks)


def _number_checks(schema: Mapping[str, object]) -> list[Check]:
    checks: list[Check] = []
    if "minimum" in schema:
        low = _number(schema, "minimum")
        checks.append(lambda x: not _is_number(x) or x >= low)  # type: ignore[operator]
    if "maximum" in schema:
        high = _number(schema, "maximum")
        checks.append(lambda x: not _is_number(x) or x <= high)  # type: ignore[operator]
    if "exclusiveMinimum" in schema:
        above = _number(schema, "exclusiveMinimum")
        checks.append(lambda x: not _is_number(x) or x > above)  # type: ignore[operator]
    if "exclusiveMaximum" in schema:
        below = _number(schema, "exclusiveMaximum")
        checks.append(lambda x: not _is_number(x) or x < below)  # type: ignore[operator]
    return checks


def _string_checks(schema: Mapping[str, object]) -> list[Check]:
    checks: list[Check] = []
    if "minLength" in schema:
        shortest = _number(schema, "minLength")
        checks.append(lambda x: type(x) is not str or len(x) >= shortest)
    if "maxLength" in schema:
        longest = _number(schema, "maxLength")
        checks.append(lambda x: type(x) is not str or len(x) <= longest)
    if "pattern" in schema:
        pattern = schema["pattern"]
        if not isinstance(pattern, str):
            raise _NotCompiledError(f"pattern: {pattern!r}")
        search = re.compile(pattern).search
        checks.append(lambda x: type(x) is not str or search(x) is not None)
    return checks


def _array_checks(schema: Mapping[str, object]) -> list[Check]:
    checks: list[Check] = []
    if "items" in schema:
        item = _compile(schema["items"])
        checks.append(lambda x: type(x) is not list or all(item(v) for v in x))
    if "minItems" in schema:
        fewest = _number(schema, "minItems")
        checks.append(lambda x: type(x) is not list or len(x) >= fewest)
    if "maxItems" in schema:
        most = _number(schema, "maxItems")
        checks.append(lambda x: type(x) is not list or len(x) <= most)
    return checks


def _object_checks(schema: Mapping[str, object]) -> list[Check]:
    checks: list[Check] = []
    properties = schema.get("properties", {})
    if not isinstance(properties, Mapping):
        raise _NotCompiledError(f"properties: {properties!r}")
    named = {str(k): _compile(v) for k, v in properties.items()}
    if named:
        items = list(named.items())
        checks.append(
            lambda x: type(x) is not dict or all(c(x[k]) for k, c in items if k in x)  # type: ignore[index]
        )
    if "required" in schema:
        required = schema["required"]
        if not isinstance(required, list) or not all(isinstance(k, str) for k in required):
            raise _NotCompiledError(f"required: {required!r}")
        checks.append(lambda x: type(x) is not dict or all(k in x for k in required))
    if "additionalProperties" in schema:
        other = _compile(schema["additionalProperties"])
        checks.append(
            lambda x: type(x) is not dict or all(other(v) for k, v in x.items() if k not in named)  # type: ignore[attr-defined]
        )
    return checks


def compile_schema(schema: Mapping[str, object]) -> Check | None:
    """``check(instance) -> valid`` for ``schema`` (see the module), or ``None`` when the
    schema uses a keyword this module does not compile."""
    try:
        return _compile(schema)
    except _NotCompiledError:
        return None
