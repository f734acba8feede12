"""iwmlib.optimise.verify: the reported design is verified independently, never worse than the default."""

import iwmlib.optimise.verify as verify
from iwmlib import Design
from iwmlib.optimise import Budget, Problem, optimise
from iwmlib.optimise.verify import derived_fields

SMALL = Budget(population=6, generations=20, local_evaluations=300, local_starts=1)


def test_infeasible_best_is_never_reported(monkeypatch):
    """If the independent check rejects the optimum, the default design is reported."""
    real = verify._verify

    def reject(problem, design, limits):
        indices, disagreement, ok = real(problem, design, limits)
        return indices, disagreement, ok and design == Design()

    monkeypatch.setattr(verify, "_verify", reject)
    rec = optimise(Problem("Jm", {"stator_bush": "I-1", "rotor_bush": "I-1"}), "fast", SMALL).record
    assert rec["fallback"] == "default" and rec["feasible"]
    assert rec["improvement"]["Jm"] == 0.0 and rec["stator_bush"] == {"layout": "I-1", "c": 1000.0}


def test_never_worse_than_the_default():
    """A search too short to beat the default reports the default design, and says so."""
    problem = Problem("Jm", {"stator_bush": "I-1", "rotor_bush": "I-1"})
    rec = optimise(problem, "paper", Budget(population=4, generations=2, local_evaluations=10)).record
    assert rec["fallback"] == "default" and rec["improvement"]["Jm"] == 0.0
    assert rec["search_best"] is None or rec["search_best"] > rec["default"]["Jm"]


def test_derived_fields_of_an_unconstrained_record():
    """No limits: nothing active, feasible; the improvement is per index, in %."""
    default = {"J1": 1.5, "J3": 900.0, "Jm": 2e-6, "Jm_H2": 6e-6, "J1_Wk": 1.2, "J2": 0.004}
    fields = derived_fields({**default, "J3": 450.0}, default, {})
    assert fields["limits"] == {"J1": None, "J3": None, "Jm": None}
    assert fields["slacks"] == {} and fields["active_constraints"] == [] and fields["feasible"]
    assert fields["improvement"]["J3"] == -50.0 and fields["improvement"]["J1"] == 0.0
