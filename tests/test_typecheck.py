"""iwmlib.typecheck: JSON data checked against TypedDicts, lists, dicts, unions and scalars."""

from typing import Any, Literal, NotRequired, TypedDict

import pytest

from iwmlib.typecheck import MAX_PROBLEMS, check_type, type_problems


class Inner(TypedDict):
    value: float
    unit: NotRequired[str]


class Outer(TypedDict):
    name: str
    count: int
    flag: bool
    inner: Inner
    items: list[Inner]
    table: dict[str, list[float]]
    maybe: float | None
    kind: Literal["a", "b"]
    anything: Any


GOOD = {
    "name": "x",
    "count": 3,
    "flag": False,
    "inner": {"value": 1.5},
    "items": [{"value": 2, "unit": "m"}],
    "table": {"J1": [1.0, 2.0]},
    "maybe": None,
    "kind": "a",
    "anything": object(),
}


def test_conforming_data_has_no_problem():
    assert type_problems(GOOD, Outer) == []
    check_type(GOOD, Outer)


@pytest.mark.parametrize(
    "change, expected",
    [
        ({"name": 1}, "value['name']: expected str, got int 1"),
        ({"count": 1.0}, "value['count']: expected int, got float 1.0"),
        ({"count": True}, "value['count']: expected int, got bool True"),
        ({"flag": 1}, "value['flag']: expected bool, got int 1"),
        ({"inner": {"value": "1"}}, "value['inner']['value']: expected float, got str '1'"),
        ({"inner": {"value": True}}, "value['inner']['value']: expected float, got bool True"),
        ({"items": [{"value": 1.0, "extra": 0}]}, "value['items'][0]: unknown key 'extra' (Inner has no such key)"),
        ({"items": {"value": 1.0}}, "value['items']: expected a list, got dict {'value': 1.0}"),
        ({"table": {"J1": [1.0, None]}}, "value['table']['J1'][1]: expected float, got NoneType None"),
        ({"maybe": "x"}, "value['maybe']: expected float | NoneType, got str 'x'"),
        ({"kind": "c"}, "value['kind']: expected one of ['a', 'b'], got str 'c'"),
    ],
)
def test_each_kind_of_mismatch_is_named_with_its_path(change, expected):
    assert type_problems({**GOOD, **change}, Outer) == [expected]


def test_missing_keys_are_listed_and_not_required_keys_may_be_absent():
    data = {k: v for k, v in GOOD.items() if k not in ("count", "flag")}
    assert type_problems(data, Outer) == [
        "value: missing key 'count' (Outer)",
        "value: missing key 'flag' (Outer)",
    ]


def test_floats_accept_ints_and_the_json_form_of_non_finite_values():
    for value in (1, 1.0, float("inf"), "inf", "-inf", "nan"):
        assert type_problems(value, float) == []
    assert type_problems("1.0", float) == ["value: expected float, got str '1.0'"]


def test_a_union_of_object_types_reports_the_closest_one():
    class Other(TypedDict):
        other: str

    problems = type_problems({"value": "x"}, Inner | Other, "r")
    assert problems == ["r['value']: expected float, got str 'x'"]


def test_problems_are_capped():
    problems = type_problems([str(i) for i in range(50)], list[float])
    assert len(problems) == MAX_PROBLEMS


def test_check_type_raises_with_every_problem():
    with pytest.raises(ValueError, match=r"point does not conform to its type: point: missing key 'value'"):
        check_type({}, Inner, "point")


def test_an_unsupported_annotation_is_a_type_error():
    with pytest.raises(TypeError, match="cannot check"):
        type_problems(1, complex)


def test_the_fast_check_agrees_with_the_detailed_one():
    """type_problems answers the common case by a compiled yes/no check; both must agree on every kind of data."""
    import numpy as np

    from iwmlib.typecheck import _conforms, _problems

    cases = [GOOD, {**GOOD, "count": True}, {**GOOD, "items": [{"value": 1.0, "extra": 0}]}, {**GOOD, "maybe": "x"}]
    cases += [
        {**GOOD, "kind": "c"},
        {**GOOD, "table": {"J1": ["inf", 2]}},
        {k: v for k, v in GOOD.items() if k != "flag"},
    ]
    for data in cases:
        detailed: list[str] = []
        _problems(data, Outer, "value", detailed)
        assert _conforms(Outer)(data) == (not detailed), data
    # data the fast check does not know (a numpy float, a Mapping that is not a dict) is left to the detailed one
    assert type_problems({"value": np.float64(1.5)}, Inner) == []
