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


# --------------------------------------------------------------------------
# queries of several records (chapters 12 and 13)


def _robust(draw, headline, value, sample="random", eq7=False, g="I-1", y="I-1", **extra):
    """A robustness record: ``value`` the index and its change [%] (the default is 100)."""
    from iwmlib.studies.records import ROBUST_HEADLINES

    index = ROBUST_HEADLINES[headline][1]
    return {
        "draw": draw,
        "headline": headline,
        "feasible": True,
        "objective": index,
        index: value,
        "improvement": {index: value - 100.0},
        "sample": sample,
        "eq7_consistent": eq7,
        "stator_bush": {"layout": g},
        "rotor_bush": {"layout": y},
        "case": f"G={g}, Y={y}",
        **extra,
    }


def _pair_records():
    pair = "best bush pair, Jm"
    return [
        _robust(0, pair, 5.0, sample="nominal", g="III-1"),
        _robust(1, pair, 3.0, g="III-1", eq7=True),
        _robust(1, pair, 2.0, g="III-2", eq7=True),  # the better pair of draw 1
        _robust(2, pair, 4.0, g="III-2"),
        _robust(3, pair, 6.0, g="III-1", sample="eq7", eq7=True),
        _robust(4, pair, 1.0, g="III-2", eq7=True),
        _robust(4, pair, 0.5, g="III-3", eq7=True, feasible=False),  # infeasible: never a winner
    ]


def test_bound_records_in_the_order_of_the_problems():
    from iwmlib.studies.records import BOUND_PROBLEMS, GROUP_BOUND, bound_records

    records = [{"problem": p, "group": GROUP_BOUND, "bound": i} for i, p in enumerate(reversed(BOUND_PROBLEMS))]
    records.append({"problem": "strut, J1", "group": "other", "bound": -1})
    found = bound_records(records)
    assert list(found) == list(BOUND_PROBLEMS)
    assert found["strut, J1"]["bound"] == len(BOUND_PROBLEMS) - 1 - list(BOUND_PROBLEMS).index("strut, J1")
    with pytest.raises(ValueError):
        bound_records(records[1:])


def test_robust_vehicles_one_record_per_draw():
    from iwmlib.studies.records import robust_vehicles

    vehicles = robust_vehicles(_pair_records())
    assert list(vehicles) == [0, 1, 2, 3, 4]
    assert vehicles[3]["sample"] == "eq7" and vehicles[1]["stator_bush"]["layout"] == "III-2"


def test_robust_headline_changes_by_sample():
    from iwmlib.studies.records import robust_headline_changes

    changes = robust_headline_changes(_pair_records())["best bush pair, Jm"]
    # by hand: the best feasible record of each drawn vehicle (base vehicle left out)
    assert changes["all draws"] == [2.0 - 100, 4.0 - 100, 1.0 - 100]  # draws 1, 2, 4 are random
    assert changes["Eq. 7-consistent"] == [2.0 - 100, 6.0 - 100, 1.0 - 100]  # draws 1, 3, 4


def test_robust_pair_winners_counts_and_medians():
    from iwmlib.studies.records import robust_pair_winners

    winners = robust_pair_winners(_pair_records())
    # by hand: draw 1 -> III-2 (2.0), 2 -> III-2 (4.0), 3 -> III-1 (6.0), 4 -> III-2 (1.0)
    assert list(winners) == ["G=III-2, Y=I-1", "G=III-1, Y=I-1"]
    assert winners["G=III-2, Y=I-1"] == {"draws": 3, "eq7": 2, "median_change": float(np.median([-98, -96, -99]))}
    assert winners["G=III-1, Y=I-1"] == {"draws": 1, "eq7": 1, "median_change": -94.0}


def test_robust_drivers_the_largest_correlation_in_magnitude():
    from iwmlib.studies.records import robust_drivers

    nan = float("nan")
    drivers = robust_drivers({"a": {"m1": 0.3, "k1": -0.8, "k31": 0.5}, "b": {"m1": nan, "k1": 0.1}, "c": {"m1": nan}})
    assert drivers["a"] == ("k1", -0.8) and drivers["b"] == ("k1", 0.1)
    assert drivers["c"][0] == "m1" and np.isnan(drivers["c"][1])
