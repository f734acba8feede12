"""iwmlib.optimise.problem: the inputs of an optimisation (bounds, budget, problem) and its limits."""

import pytest

from iwmlib.optimise.problem import Bounds, Budget, Problem, problem_limits


def test_bounds_defaults():
    b = Bounds()
    assert b.k == (1e2, 1e8) and b.c == (1e1, 1e6) and b.b == (1e-1, 1e5)
    assert b.log10("c") == (1.0, 6.0)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"k": (0.0, 1e8)}, "lower bound of k must be positive"),
        ({"c": (-1.0, 10.0)}, "lower bound of c must be positive"),
        ({"b": (1.0, float("inf"))}, "upper bound of b must be finite"),
        ({"b": (1.0, float("nan"))}, "upper bound of b must be finite"),
        ({"c": (1e3, 1e3)}, "need low < high"),
        ({"k": (1e6, 1e3)}, "need low < high"),
        ({"k": (1.0, 2.0, 3.0)}, "must be a pair"),
        ({"k": 5.0}, "must be a pair"),
        ({"c": ("a", 1.0)}, "must be a number"),
    ],
)
def test_bad_bounds(kwargs, message):
    with pytest.raises(ValueError, match=message):
        Bounds(**kwargs)


@pytest.mark.parametrize("field", ["population", "generations", "local_evaluations", "local_starts"])
@pytest.mark.parametrize("value", [0, -3, 2.5, True, "10"])
def test_bad_budget(field, value):
    with pytest.raises(ValueError, match=f"budget {field} must be a positive integer"):
        Budget(**{field: value})


@pytest.mark.parametrize(
    "args, kwargs, message",
    [
        (("J4", {"strut": "I-1"}), {}, "unknown objective 'J4'"),
        (("J1", {"wheel": "I-1"}), {}, "unknown absorber location 'wheel'"),
        (("J1", {"strut": "III-9"}), {}, "unknown layout 'III-9'"),
        (("J1", {}), {}, "non-empty mapping"),
        (("J1", {"strut": "I-1"}), {"relaxation": -0.1}, "relaxation must be a finite number >= 0"),
        (("J1", {"strut": "I-1"}), {"relaxation": float("nan")}, "relaxation must be a finite number >= 0"),
        (("J1", {"strut": "I-1"}), {"relaxation": "a lot"}, "relaxation must be a number"),
        (("Jm", {"strut": "I-1"}), {"relaxation": 0.5}, "must be 0 when the objective is Jm"),
        (("Jm", {"strut": "I-1"}), {"relaxation": None}, "must be 0 when the objective is Jm"),
        (("J1", {"strut": "I-1"}), {"params": {"m1": 3}}, "params must be a VehicleParameters"),
        (("J1", {"strut": "I-1"}), {"jm_h2_relaxation": -1.0}, "jm_h2_relaxation must be a finite number >= 0"),
        (("J1", {"strut": "I-1"}), {"jm_h2_relaxation": True}, "jm_h2_relaxation must be a finite number"),
        (("Jm_H2", {"strut": "I-1"}), {"jm_h2_relaxation": 0.0}, "must be None when the objective is Jm_H2"),
        (("J1", {"strut": "I-1"}), {"limit_factors": {"J1": 0.5}}, "'J1' is not an index other than the objective"),
        (("J1", {"strut": "I-1"}), {"limit_factors": {"Jm": 0.0}}, "the factor of Jm must be a positive finite"),
        (("J1", {"strut": "I-1"}), {"limit_factors": [("Jm", 1.0)]}, "limit_factors must be a mapping"),
    ],
)
def test_bad_problem(args, kwargs, message):
    with pytest.raises(ValueError, match=message):
        Problem(*args, **kwargs)


def test_problem_variables_fix_the_parallel_spring():
    p = Problem("Jm", {"rotor_bush": "III-8", "stator_bush": "III-1", "strut": "III-2"})
    assert list(p.layouts) == ["strut", "stator_bush", "rotor_bush"]  # SLOTS order
    assert p.fixed == {"stator_bush.k": 0.0, "rotor_bush.k": 0.0}
    assert "stator_bush.k" not in p.variables and "strut.k" in p.variables
    assert p.constraints == ("J1", "J3")
    assert Problem("J1", {"strut": "I-1"}, None).constraints == ("J3",)
    assert Problem("J3", {"strut": "I-1"}, 0.2).constraints == ("J1", "Jm")


def test_limits_follow_the_default_indices():
    """Jm raised by the relaxation, Jm_H2 by its own, a limit factor replacing the default limit."""
    default = {"J1": 1.5, "J3": 900.0, "Jm": 2e-6, "Jm_H2": 6e-6, "J1_Wk": 1.2, "J2": 0.004}
    problem = Problem("J1", {"strut": "III-2"}, relaxation=0.5, jm_h2_relaxation=0.25, limit_factors={"J3": 0.8})
    limits = problem_limits(problem, default)
    assert limits == {"J3": 0.8 * 900.0, "Jm": 2e-6 * 1.5, "Jm_H2": 6e-6 * 1.25}
    assert list(limits) == list(problem.constraints)
    assert problem_limits(Problem("J3", {"strut": "I-1"}, None), default) == {"J1": 1.5}
    assert Budget.default("fast") == Budget()
    with pytest.raises(ValueError, match="unknown method"):
        Budget.default("slow")
