"""The compiled schema check (labkit.compiled_schema) says *valid* exactly when jsonschema does.

Each channel's schema is compiled, and instances drawn from the schema itself (every field
present or missing, values at and past each bound, wrong types, strings off the enum, extra
keys, arbitrary JSON anywhere) are judged by both; they must agree on every one, and the draws
must include valid and invalid instances, so both answers are exercised.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import jsonschema
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from labkit import channels as ch
from labkit.compiled_schema import compile_schema

_LEAVES = (
    st.none()
    | st.booleans()
    | st.integers(-3, 3)
    | st.floats(allow_nan=False, allow_infinity=False)
    | st.text(max_size=3)
)
#: Some JSON value that no schema shaped, as orjson.loads returns it.
ANY_JSON = (
    _LEAVES
    | st.lists(_LEAVES, max_size=3)
    | st.dictionaries(st.text(max_size=3), _LEAVES, max_size=2)
)


def _bounded(schema: Mapping[str, object], integral: bool, valid: bool) -> st.SearchStrategy:
    """Numbers inside ``schema``'s bounds or (``valid`` false) also at and past each bound,
    integral floats among them."""
    lows = [float(schema[k]) for k in ("minimum", "exclusiveMinimum") if k in schema]  # type: ignore[arg-type]
    low = max(lows, default=-1000.0) + ("exclusiveMinimum" in schema)
    high = float(schema.get("maximum", low + 1000.0))  # type: ignore[arg-type]
    inside: st.SearchStrategy = st.floats(low, high)
    if integral:
        whole = st.integers(math.ceil(low), math.floor(high))
        inside = whole | whole.map(float)
    if valid:
        return inside
    edges = [b + d for b in (low, high) for d in (-1.0, -0.5, 0.0, 0.5, 1.0)]
    return inside | st.sampled_from([*edges, *(math.floor(e) for e in edges)])


def instances(schema: object, valid: bool = False) -> st.SearchStrategy:
    """JSON values shaped by ``schema``: all valid with ``valid``; else also values past a
    bound, of another type, off the enum, short of a key, with a key too many, or any JSON."""
    if not isinstance(schema, Mapping):
        return ANY_JSON
    kinds: list[st.SearchStrategy] = []
    types = schema.get("type", [])
    if "enum" in schema:
        enum = list(schema["enum"])
        if valid:
            return st.sampled_from(enum)
        kinds.append(st.sampled_from([*enum, "not-one-of-them", 7, 1.0, True, None]))
    for kind in [types] if isinstance(types, str) else types:
        if kind == "object":
            properties = schema.get("properties", {})
            required = set(schema.get("required", []))
            whole = st.fixed_dictionaries(
                {k: instances(v, True) for k, v in properties.items() if k in required},
                optional={
                    k: instances(v, True) for k, v in properties.items() if k not in required
                },
            )
            kinds.append(whole)
            if not valid and properties:
                # One property off (its own value one defect away), a key missing or extra.
                one_off = st.one_of(
                    [st.tuples(st.just(k), instances(v)) for k, v in properties.items()]
                )
                kinds.append(st.builds(lambda d, kv: {**d, kv[0]: kv[1]}, whole, one_off))
                kinds.append(
                    st.builds(
                        lambda d, k: {x: v for x, v in d.items() if x != k},
                        whole,
                        st.sampled_from(sorted(properties)),
                    )
                )
                extra = st.tuples(st.sampled_from(["extra", *properties]), ANY_JSON)
                kinds.append(st.builds(lambda d, kv: {**d, kv[0]: kv[1]}, whole, extra))
        elif kind == "array":
            low = int(schema.get("minItems", 0))
            high = int(schema.get("maxItems", low + 3))
            items = schema.get("items", True)
            whole = st.lists(instances(items, True), min_size=low, max_size=high)
            kinds.append(whole)
            if not valid:  # one element off, one short of minItems, or one past maxItems
                kinds.append(
                    st.builds(lambda xs, x: [*xs[1:], x], whole.filter(len), instances(items))
                )
                kinds.append(st.lists(instances(items, True), min_size=high + 1, max_size=high + 1))
                short = max(0, low - 1)
                kinds.append(st.lists(instances(items, True), min_size=short, max_size=short))
        elif kind in ("number", "integer"):
            kinds.append(_bounded(schema, kind == "integer", valid))
        elif kind == "string":
            if "pattern" in schema:
                kinds.append(st.from_regex(schema["pattern"], fullmatch=valid))
            else:
                longest = int(schema.get("maxLength", 5))
                kinds.append(st.text(max_size=longest + (0 if valid else 2)))
        elif kind == "boolean":
            kinds.append(st.booleans())
        elif kind == "null":
            kinds.append(st.none())
    if not valid:
        kinds += [instances(schema, valid=True), ANY_JSON]
    return st.one_of(*kinds) if kinds else ANY_JSON


@pytest.mark.parametrize("topic", sorted(ch.CHANNELS))
def test_every_channel_schema_compiles_and_agrees_with_jsonschema(topic: str) -> None:
    schema = ch.schema_for(topic)
    check = compile_schema(schema)
    assert check is not None, f"{topic}: its schema uses a keyword the compiled check lacks"
    validator = jsonschema.Draft202012Validator(schema)
    seen: set[bool] = set()

    @settings(max_examples=100, derandomize=True, database=None)
    @given(instances(schema, valid=True) | instances(schema))
    def agrees(instance: object) -> None:
        valid = validator.is_valid(instance)
        assert check(instance) is valid, (instance, list(validator.iter_errors(instance)))
        seen.add(valid)

    agrees()
    assert seen == {True, False}


@pytest.mark.parametrize(
    ("schema", "instance", "valid"),
    [
        ({"type": "integer"}, 2.0, True),
        ({"type": "integer"}, 2.5, False),
        ({"type": "integer"}, True, False),
        ({"type": "number"}, False, False),
        ({"type": ["number", "null"]}, None, True),
        ({"minimum": 0}, "not a number", True),
        ({"minimum": 0}, True, True),  # a bool is no number: the bound does not apply
        ({"exclusiveMinimum": 0}, 0, False),
        ({"enum": ["a", "b"]}, "c", False),
        ({"enum": [0, 1]}, 1.0, True),
        ({"enum": [0, 1]}, True, False),
        ({"enum": [True, None]}, 1, False),
        ({"enum": [True, None]}, None, True),
        ({"enum": ["1"]}, 1, False),
        ({"pattern": "^x"}, "yx", False),
        ({"pattern": "x"}, "yx", True),  # re.search, not a full match
        ({"maxLength": 2}, "abc", False),
        ({"items": {"type": "string"}, "minItems": 1}, [], False),
        ({"maxItems": 1}, [1, 2], False),
        ({"minLength": 2}, "a", False),
        ({"properties": {"a": {"type": "string"}}, "additionalProperties": False}, {"b": 1}, False),
        ({"additionalProperties": {"type": "integer"}}, {"b": 1}, True),
        ({"required": ["a"]}, [1], True),  # required constrains objects only
        ({"title": "t", "version": 1, "contentEncoding": "base64"}, "%%", True),
    ],
)
def test_each_keyword_means_what_jsonschema_says(schema, instance, valid) -> None:
    check = compile_schema(schema)
    assert check is not None
    assert jsonschema.Draft202012Validator(schema).is_valid(instance) is valid
    assert check(instance) is valid


@pytest.mark.parametrize(
    "schema",
    [
        {"allOf": [{"type": "string"}]},
        {"$ref": "#/$defs/x", "$defs": {"x": {}}},
        {"enum": [[1], "a"]},  # an array in an enum
        {"properties": {"a": {"const": 1}}},
        {"type": "string", "format": "date"},
    ],
)
def test_a_schema_with_other_keywords_is_left_to_jsonschema(schema) -> None:
    assert compile_schema(schema) is None


def test_an_invalid_message_is_still_described_by_jsonschema() -> None:
    with pytest.raises(ch.MessageValidationError, match=r"tick: -1 is less than the minimum"):
        ch.validate_message(ch.CRITICALITY, {"tick": -1, "C": 0.0, "sigma": 0.01, "critical": True})
