"""iwmlib.studies.engine: start points, warnings merged by category, the default record."""

import warnings

from iwmlib.indices import IllConditionedWarning
from iwmlib.optimise import Problem
from iwmlib.studies.engine import default_record, merge_warnings, start_point


def test_start_point_takes_each_variable_from_the_first_record_that_has_it():
    problem = Problem("J1", {"strut": "III-2", "stator_bush": "I-1"})
    first = {"strut": {"layout": "III-2", "c": 2000.0, "b": 50.0}}
    second = {"strut": {"layout": "III-2", "c": 9.0, "b": 9.0}, "stator_bush": {"layout": "I-1", "c": 700.0}}
    point = start_point(problem, [None, first, second])
    assert point["strut.c"] == 2000.0 and point["strut.b"] == 50.0 and point["stator_bush.c"] == 700.0


def test_the_default_record_is_the_benchmark_dampers():
    rec = default_record()
    assert {slot: r["layout"] for slot, r in rec.items()} == dict.fromkeys(
        ("strut", "stator_bush", "rotor_bush"), "I-1"
    )
    assert rec["strut"]["c"] == 5000.0


def test_warnings_merge_by_category_counting_designs():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        warnings.warn(IllConditionedWarning("a", 3, 1e-8), stacklevel=1)
        warnings.warn(IllConditionedWarning("b", 2, 4e-8), stacklevel=1)
        warnings.warn(RuntimeWarning("c"), stacklevel=1)
    merged = merge_warnings([], caught)
    by = {m["category"]: m for m in merged}
    assert by["IllConditionedWarning"]["count"] == 5 and by["IllConditionedWarning"]["bound"] == 4e-8
    assert by["RuntimeWarning"]["count"] == 1 and by["RuntimeWarning"]["bound"] is None
    assert merge_warnings(merged, []) == merged
