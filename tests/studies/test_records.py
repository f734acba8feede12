"""iwmlib.studies.records: queries over study records (best, fronts, distributions)."""

import numpy as np
import pytest

from iwmlib.studies.records import best, case_label, find_best, knee, nondominated, robust_distribution


def _rec(objective, value, feasible=True, **extra):
    return {"objective": objective, objective: value, "feasible": feasible, **extra}


def test_best_is_the_lowest_feasible_of_its_objective():
    records = [_rec("J1", 1.2), _rec("J1", 1.0, feasible=False), _rec("J1", 1.1, group="a"), _rec("J3", 0.5)]
    assert best(records, objective="J1")["J1"] == 1.1
    assert best(records, objective="J1", where={"group": "a"})["J1"] == 1.1
    with pytest.raises(ValueError):
        best(records)  # mixed objectives
    assert find_best(records, objective="J1", where={"group": "b"}) is None


def test_nondominated_against_brute_force():
    rng = np.random.default_rng(5)
    points = rng.random((40, 2)).round(2).tolist()
    brute = [not any(q[0] <= p[0] and q[1] <= p[1] and (q[0] < p[0] or q[1] < p[1]) for q in points) for p in points]
    assert nondominated(points) == brute


def test_knee_is_the_point_farthest_below_the_chord():
    assert knee([(0.0, 1.0), (0.2, 0.3), (0.6, 0.1), (1.0, 0.0)]) == 1


def test_distribution_quartiles():
    assert robust_distribution([5, 1, 4, 2, 3]) == {"n": 5, "min": 1.0, "q1": 2.0, "median": 3.0, "q3": 4.0, "max": 5.0}
    assert robust_distribution([])["median"] is None


def test_case_label_names_the_variable_locations_in_order():
    assert case_label({"rotor_bush": "I-1", "strut": "III-2"}) == "H=III-2, Y=I-1"
