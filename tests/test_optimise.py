"""The optimiser end to end: its input checks, known optima, constraints, reproducibility, the record.

The checks of a problem's inputs are in ``tests/optimise/test_problem.py``, the choice of the reported design in
``tests/optimise/test_verify.py``.
"""

import math

import pytest

import iwmlib
from iwmlib import Design, Road, VehicleParameters, absorber, evaluate, iwm_model
from iwmlib.optimise import (
    CROSSCHECK_RTOL,
    Bounds,
    Budget,
    Problem,
    design_from_record,
    optimise,
    start_point_from_record,
)

SMALL = Budget(population=6, generations=20, local_evaluations=300, local_starts=1)

#: A five-mass model that behaves as the 2-mass quarter car of reference-values.md:
#: ms = 250 kg, mu = 35 kg, kt = 150 kN/m, k = 60 kN/m, all other links rigid.
RIGID = 1e10
QUARTER_CAR = VehicleParameters(
    m1=20.0, m2=250.0, m31=5.0, m32=5.0, m33=5.0, k1=150e3, k2=60e3, k31=RIGID, k32=RIGID, k41=RIGID, k42=RIGID
)
QUARTER_CAR_ROAD = Road(speed=25.0, kappa=5e-7)

RECORD_KEYS = {
    "objective",
    "relaxation",
    "strut",
    "stator_bush",
    "rotor_bush",
    "J1",
    "J3",
    "Jm",
    "Jm_H2",
    "method",
    "evaluations",
    "wall_time_s",
    "seed",
    "slacks",
    "feasible",
    "improvement",
    "limits",
    "default",
    "fallback",
    "active_constraints",
    "crosscheck_rel_diff",
    "budget",
    "variables",
    "search_best",
}


# --------------------------------------------------------------------------
# inputs


def test_bad_method_seed_and_start_point():
    p = Problem("Jm", {"stator_bush": "I-1"})
    with pytest.raises(ValueError, match="unknown method 'slow'"):
        optimise(p, method="slow")
    with pytest.raises(ValueError, match="seed must be a non-negative integer"):
        optimise(p, seed=-1)
    with pytest.raises(ValueError, match="budget must be an iwmlib.optimise.Budget"):
        optimise(p, budget={"population": 3})
    with pytest.raises(ValueError, match="not a variable"):
        optimise(p, start_points=[{"strut.c": 10.0}])
    with pytest.raises(ValueError, match="must be positive"):
        optimise(p, start_points=[{"stator_bush.c": -1.0}])


# --------------------------------------------------------------------------
# known optima


@pytest.mark.parametrize("method", ["fast", "paper"])
def test_quarter_car_j1_optimum_damping(method):
    """J1 is minimised at c* = k sqrt((ms + mu) / kt) (reference-values.md); J3 is not active there."""
    problem = Problem("J1", {"strut": "I-1"}, None, QUARTER_CAR, QUARTER_CAR_ROAD)
    result = optimise(problem, method, Budget(population=8, generations=20, local_evaluations=300))
    c_star = 60e3 * math.sqrt(285.0 / 150e3)
    assert result.record["strut"]["c"] == pytest.approx(c_star, rel=2e-3)
    assert result.record["J1"] == pytest.approx(1.759967, rel=2e-6)
    assert result.record["active_constraints"] == [] and result.record["feasible"]


def test_quarter_car_j3_minimum():
    """min over c of J3 is 507.985 N (reference-values.md); J1 is not active there."""
    from scipy.optimize import minimize_scalar

    problem = Problem("J3", {"strut": "I-1"}, None, QUARTER_CAR, QUARTER_CAR_ROAD)
    result = optimise(problem, "fast", SMALL)
    # the rigid links of 1e10 N/m lower J3 by 3e-6 relative against the true 2-mass car
    assert result.record["J3"] == pytest.approx(507.985, rel=1e-5)
    model = iwm_model(QUARTER_CAR)
    scan = minimize_scalar(
        lambda lc: evaluate(Design(strut=absorber("I-1", c=10**lc)), model, QUARTER_CAR_ROAD).J3,
        bounds=(3.0, 4.0),
        method="bounded",
        options={"xatol": 1e-9},
    )
    assert result.record["J3"] == pytest.approx(scan.fun, rel=1e-10)
    assert result.record["active_constraints"] == []


def test_damper_bushes_reproduce_the_paper():
    """Both bush dampers for Jm: -82.5 % with J1 active; one alone: no improvement."""
    both = optimise(Problem("Jm", {"stator_bush": "I-1", "rotor_bush": "I-1"}), "fast", SMALL).record
    assert round(both["improvement"]["Jm"], 1) == -82.5
    assert both["active_constraints"] == ["J1"] and both["fallback"] is None
    one = optimise(Problem("Jm", {"rotor_bush": "I-1"}), "fast", SMALL).record
    assert one["improvement"]["Jm"] == pytest.approx(0.0, abs=1e-6)
    assert one["feasible"]


def test_paper_cascade_matches_fast_on_damper_bushes():
    problem = Problem("Jm", {"stator_bush": "I-1", "rotor_bush": "I-1"})
    paper = optimise(problem, "paper", Budget(population=6, generations=15, local_evaluations=200)).record
    assert paper["method"] == "paper"
    assert paper["improvement"]["Jm"] == pytest.approx(-82.48, abs=0.02)


@pytest.mark.parametrize("method", ["fast", "paper"])
def test_reproducible(method):
    problem = Problem("J3", {"strut": "III-2"})
    budget = Budget(population=4, generations=5, local_evaluations=60)
    a, b = (optimise(problem, method, budget, seed=3).record for _ in range(2))
    a.pop("wall_time_s"), b.pop("wall_time_s")
    assert a == b


# --------------------------------------------------------------------------
# the reported result


@pytest.mark.parametrize(
    "objective, layouts, relaxation",
    [
        ("Jm", {"stator_bush": "III-5", "rotor_bush": "III-3"}, 0.0),
        ("J1", {"strut": "III-4"}, 0.0),
        ("J3", {"strut": "III-7", "rotor_bush": "III-1"}, 0.3),
        ("J1", {"strut": "III-6", "stator_bush": "III-8"}, None),
    ],
)
def test_reported_result_meets_constraints_independently(objective, layouts, relaxation):
    problem = Problem(objective, layouts, relaxation)
    res = optimise(problem, "fast", Budget(population=4, generations=6, local_evaluations=100))
    rec = res.record
    default = iwmlib.default_indices()
    for method in ("polynomial", "state-space"):
        again = evaluate(res.design, iwm_model(), Road(), method=method)
        for index in problem.constraints:
            limit = getattr(default, index) * (1 + relaxation if index == "Jm" else 1)
            assert getattr(again, index) <= limit * (1 + 1e-9)
            if method == "polynomial":
                assert getattr(again, index) <= limit
    assert rec["feasible"] and all(s >= 0 for s in rec["slacks"].values())
    assert set(rec["slacks"]) == set(problem.constraints)
    assert rec["crosscheck_rel_diff"] < CROSSCHECK_RTOL
    assert rec[objective] == getattr(evaluate(res.design), objective)


def test_full_band_gap_as_objective_and_as_constraint():
    """Jm_H2 can be minimised (J1, J3 held; Jm free with relaxation=None) and held (jm_h2_relaxation)."""
    default = iwmlib.default_indices()
    bushes = {"stator_bush": "I-1", "rotor_bush": "I-1"}
    minimised = Problem("Jm_H2", bushes, None)
    assert minimised.constraints == ("J1", "J3")
    rec = optimise(minimised, "fast", SMALL).record
    assert rec["objective"] == "Jm_H2" and rec["Jm_H2"] < default.Jm_H2 and rec["feasible"]
    assert rec["limits"] == {"J1": default.J1, "J3": default.J3, "Jm": None}
    held = Problem("Jm", bushes, jm_h2_relaxation=0.0)
    assert held.constraints == ("J1", "J3", "Jm_H2") and held.as_dict()["jm_h2_relaxation"] == 0.0
    rec = optimise(held, "fast", SMALL).record
    assert rec["limits"]["Jm_H2"] == default.Jm_H2 and rec["Jm_H2"] <= default.Jm_H2 and rec["feasible"]
    assert rec["crosscheck_rel_diff"] < CROSSCHECK_RTOL
    # the paper's problems keep their inputs, hence their cache keys
    assert "jm_h2_relaxation" not in Problem("Jm", bushes).as_dict()
    assert "limit_factors" not in Problem("Jm", bushes).as_dict()


def test_limit_factors_set_epsilon_constraints():
    default = iwmlib.default_indices()
    problem = Problem("J1", {"strut": "III-4"}, None, limit_factors={"Jm": 1.05})
    assert problem.constraints == ("J3", "Jm")
    rec = optimise(problem, "fast", SMALL).record
    assert rec["limits"]["Jm"] == pytest.approx(1.05 * default.Jm, rel=1e-15) and rec["Jm"] <= rec["limits"]["Jm"]
    assert rec["feasible"] and rec["fallback"] is None and rec["J3"] <= default.J3
    # a limit the strut alone cannot reach: the default design is reported, and marked infeasible
    rec = optimise(Problem("J1", {"strut": "III-4"}, limit_factors={"Jm": 0.5}), "fast", SMALL).record
    assert rec["fallback"] == "default" and not rec["feasible"]


def test_record_format():
    problem = Problem("J3", {"strut": "III-1", "rotor_bush": "III-2"}, None)
    res = optimise(problem, "fast", Budget(population=3, generations=3, local_evaluations=40))
    rec = res.record
    assert RECORD_KEYS <= set(rec)
    assert rec["relaxation"] is None and rec["limits"]["Jm"] is None and rec["limits"]["J3"] is None
    assert rec["strut"]["layout"] == "III-1" and set(rec["strut"]) == {"layout", "k", "c", "b"}
    assert rec["strut"]["k"] == 0.0
    assert set(rec["rotor_bush"]) == {"layout", "c", "k", "b"}
    assert rec["stator_bush"] == {"layout": "I-1", "c": 1000.0}
    assert rec["Jm_H2"] > rec["Jm"] > 0
    assert design_from_record(rec) == res.design
    assert start_point_from_record(rec, problem) == {
        "strut.c": rec["strut"]["c"],
        "strut.b": rec["strut"]["b"],
        **{f"rotor_bush.{s}": rec["rotor_bush"][s] for s in ("c", "k", "b")},
    }
    import json

    json.dumps(rec, allow_nan=False)  # JSON-ready


def test_start_points_are_used():
    """A start point at the known optimum is kept (the result is at least as good)."""
    problem = Problem("Jm", {"stator_bush": "I-1", "rotor_bush": "I-1"})
    found = optimise(problem, "fast", SMALL).record
    tiny = Budget(population=2, generations=1, local_evaluations=1)
    rec = optimise(problem, "fast", tiny, start_points=[start_point_from_record(found, problem)]).record
    # the start point passes through log10 and back: equal to an ulp or two of its values
    assert rec["start_points"] == 1 and rec["Jm"] <= found["Jm"] * (1 + 1e-12)
    assert optimise(problem, "fast", tiny).record["Jm"] > found["Jm"] * (1 + 1e-12)


def test_bounds_are_respected():
    bounds = Bounds(c=(2e3, 3e3))
    rec = optimise(Problem("Jm", {"stator_bush": "I-1", "rotor_bush": "I-1"}, bounds=bounds), "fast", SMALL).record
    for slot in ("stator_bush", "rotor_bush"):
        assert 2e3 <= rec[slot]["c"] <= 3e3 or rec["fallback"] == "default"
