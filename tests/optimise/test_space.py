"""iwmlib.optimise.space: the biquadratic coordinates, designs from records and start points."""

import numpy as np
import pytest

from iwmlib import Design
from iwmlib.networks import absorber, layout_biquadratic
from iwmlib.optimise.problem import BIQUADRATIC_BOUNDS, Problem
from iwmlib.optimise.search import _Search
from iwmlib.optimise.space import (
    biquadratic_at_bounds,
    biquadratic_start_point,
    biquadratic_values,
    design_from_record,
    start_point_from_record,
)


def test_a_layout_converts_to_itself():
    """A layout's start point of a biquadratic search is that layout (its zeros at the lower bounds, d1 = 1)."""
    ab = absorber("III-2", k=2e4, c=3000.0, b=150.0)
    point = biquadratic_start_point(ab, "strut")
    assert all(BIQUADRATIC_BOUNDS[key.split(".")[1]][0] <= v for key, v in point.items())
    search = _Search(Problem("J1", {"strut": "biquadratic"}))
    x = np.log10([point[name] for name in search.problem.variables])
    num, den = layout_biquadratic(ab)
    got = dict(zip(search.names, search.element_values(x)[0]))
    expected = np.concatenate([num, den]) / den[1]
    assert [got[f"strut.{sym}"] for sym in ("a2", "a1", "a0", "d2", "d1", "d0")] == pytest.approx(expected, rel=1e-12)
    assert biquadratic_values({"a2": 1.0, "a0": 4.0, "d2": 1.0, "d0": 1.0, "e": 0.5})["a1"] == 1.5


def test_quantities_near_their_bounds_are_set_to_zero():
    num, den, zeroed = biquadratic_at_bounds([2e-6, 5000.0, 2e-4], [2e-10, 1.0, 2e-7])
    assert zeroed == ["a2", "a0", "d2", "d0"]
    assert num == [0.0, 5000.0, 0.0] and den == [0.0, 1.0, 0.0]
    assert biquadratic_at_bounds([1.0, 2.0, 3.0], [1.0, 0.0, 1.0]) == ([1.0, 2.0, 3.0], [1.0, 0.0, 1.0], [])


def test_a_record_round_trips_to_its_design_and_start_point():
    design = Design(strut=absorber("III-2", k=2e4, c=3000.0, b=150.0))
    record = design.as_record()
    assert design_from_record(record) == design
    assert start_point_from_record(record, Problem("J1", {"strut": "III-2"})) == {
        "strut.c": 3000.0,
        "strut.k": 20000.0,
        "strut.b": 150.0,
    }
    assert start_point_from_record(record, Problem("J1", {"strut": "III-3"})) == {}
    with pytest.raises(ValueError, match="needs exactly 'num' and 'den'"):
        design_from_record({**record, "strut": {"layout": "biquadratic", "num": [1.0, 1.0, 1.0]}})
