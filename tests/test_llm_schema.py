"""The JSON Schema subset validator and JSON extraction from model text."""

from __future__ import annotations

import json
from typing import Any

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from scaleplan.llm.schema import NoJSONError, check_schema, extract_json, validate

STEP = {
    "type": "object",
    "required": ["robot", "action", "args"],
    "additionalProperties": False,
    "properties": {
        "robot": {"type": "integer", "minimum": 1, "maximum": 9},
        "action": {"enum": ["PickupObject", "PutObject", "OpenObject"]},
        "args": {"type": "array", "items": {"type": "string", "minLength": 1}, "minItems": 1, "maxItems": 2},
        "note": {"type": ["string", "null"]},
    },
}
PLAN = {"type": "object", "required": ["steps"], "properties": {"steps": {"type": "array", "items": STEP}}}


def test_good_plan_passes() -> None:
    plan = {"steps": [{"robot": 1, "action": "PickupObject", "args": ["Apple"], "note": None}]}
    assert validate(plan, PLAN) == []
    assert validate({"steps": []}, PLAN) == []


@pytest.mark.parametrize(
    ("value", "error"),
    [
        ({}, "$: missing required property 'steps'"),
        ({"steps": {}}, "$.steps: expected array, got object"),
        ({"steps": [{"robot": 1, "action": "Fly", "args": ["A"]}]}, "$.steps[0].action: 'Fly' is not one of"),
        ({"steps": [{"robot": 0, "action": "PutObject", "args": ["A"]}]}, "$.steps[0].robot: must be at least 1"),
        ({"steps": [{"robot": 10, "action": "PutObject", "args": ["A"]}]}, "$.steps[0].robot: must be at most 9"),
        ({"steps": [{"robot": True, "action": "PutObject", "args": ["A"]}]}, "expected integer, got boolean true"),
        ({"steps": [{"robot": 1.5, "action": "PutObject", "args": ["A"]}]}, "expected integer, got number 1.5"),
        ({"steps": [{"robot": 1, "action": "PutObject", "args": []}]}, "must have at least 1 item(s), got 0"),
        ({"steps": [{"robot": 1, "action": "PutObject", "args": ["A", "B", "C"]}]}, "at most 2 item(s)"),
        ({"steps": [{"robot": 1, "action": "PutObject", "args": [""]}]}, "$.steps[0].args[0]: must have at least 1"),
        ({"steps": [{"robot": 1, "action": "PutObject", "args": ["A"], "x": 1}]}, "unexpected property 'x'"),
        ({"steps": [{"robot": 1, "action": "PutObject", "args": ["A"], "note": 3}]}, "expected string or null"),
    ],
)
def test_violations_name_the_place(value: Any, error: str) -> None:
    errors = validate(value, PLAN)
    assert len(errors) == 1 and error in errors[0], errors


def test_integer_accepts_integral_float_and_const() -> None:
    assert validate(2.0, {"type": "integer"}) == []
    assert validate("on", {"const": "on"}) == []
    assert validate(1, {"const": True}) == ["$: must be true, got 1"]


@pytest.mark.parametrize(
    "schema",
    [
        {"type": "tuple"},
        {"type": []},
        {"properties": []},
        {"required": "robot"},
        {"minItems": -1},
        {"minimum": "0"},
        {"enum": "abc"},
        {"$ref": "#/x"},
        {"items": {"anyOf": []}},
        {"additionalProperties": False, "required": ["a"], "properties": {}},
    ],
)
def test_bad_or_unsupported_schemas_are_rejected(schema: dict[str, Any]) -> None:
    with pytest.raises(ValueError, match="schema #"):
        check_schema(schema)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ('{"a": 1}', {"a": 1}),
        ("  [1, 2]  ", [1, 2]),
        ('Sure!\n```json\n{"a": {"b": [1]}}\n```\nDone.', {"a": {"b": [1]}}),
        ('I pick {this one} and then {"a": 2} trailing', {"a": 2}),
        ('"a plain string"', "a plain string"),
    ],
)
def test_extract_json(text: str, expected: Any) -> None:
    assert extract_json(text) == expected


def test_extract_json_respects_the_root_type() -> None:
    assert extract_json('steps [1] then {"a": 1}', root="object") == {"a": 1}
    assert extract_json('steps [1] then {"a": 1}', root="array") == [1]


@pytest.mark.parametrize(
    ("text", "error"),
    [
        ("", "empty"),
        ("no json here", "holds no JSON"),
        ('{"a": [1, 2], "b": [3', "cut off"),
        ('{"a": "unfinished', "cut off"),
        ("{oops}", "not valid JSON"),
    ],
)
def test_extract_json_errors(text: str, error: str) -> None:
    with pytest.raises(NoJSONError, match=error):
        extract_json(text)


JSON_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False, allow_infinity=False) | st.text(max_size=8),
    lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=6), children, max_size=4),
    max_leaves=20,
)


@settings(max_examples=150, deadline=None)
@given(JSON_VALUES)
def test_validate_never_crashes_on_any_json(value: Any) -> None:
    errors = validate(value, PLAN)
    assert all(isinstance(e, str) and e.startswith("$") for e in errors)
    assert (errors == []) == (validate(json.loads(json.dumps(value)), PLAN) == [])


@settings(max_examples=150, deadline=None)
@given(st.text(max_size=60))
def test_extract_json_on_junk_returns_or_raises_our_error(text: str) -> None:
    try:
        value = extract_json(text)
    except NoJSONError as exc:
        assert str(exc).startswith("the answer")
    else:  # what came back was written in the text, not made up
        assert any(_parses_to(text[i:j], value) for i in range(len(text)) for j in range(i + 1, len(text) + 1))


def _parses_to(text: str, value: Any) -> bool:
    try:
        return bool(json.loads(text) == value)
    except ValueError:
        return False


@settings(max_examples=100, deadline=None)
@given(st.dictionaries(st.text(max_size=6), JSON_VALUES, max_size=4), st.text(alphabet="abc .:\n", max_size=20))
def test_extract_json_finds_an_object_in_prose(value: dict[str, Any], prose: str) -> None:
    assert extract_json(f"{prose}{json.dumps(value)}{prose}", root="object") == value
