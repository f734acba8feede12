"""iwmlib.optimise.record: the record optimise() returns is exactly its declared type."""

from typing import get_type_hints

from iwmlib.networks import AbsorberRecord
from iwmlib.optimise import Budget, Problem, derived_fields, optimise
from iwmlib.optimise.record import DerivedFields, OptimisationRecord, ScoredRecord
from iwmlib.typecheck import type_problems


def test_an_optimisation_record_conforms_to_its_type_key_for_key():
    problem = Problem("Jm", {"stator_bush": "III-3"})
    record = optimise(problem, budget=Budget(population=4, generations=3, local_evaluations=40, local_starts=1)).record
    assert type_problems(record, OptimisationRecord) == []
    assert set(record) == set(get_type_hints(OptimisationRecord))  # every key declared, every declared key there


def test_derived_fields_are_their_type():
    default = {"J1": 1.5, "J3": 900.0, "Jm": 2e-6, "Jm_H2": 6e-6, "J1_Wk": 1.2, "J2": 0.004}
    fields = derived_fields({**default, "J1": 1.2}, default, {"J3": 900.0})
    assert type_problems(fields, DerivedFields) == []
    assert set(fields) == set(get_type_hints(DerivedFields))


def test_the_types_build_on_each_other():
    derived, scored = set(get_type_hints(DerivedFields)), set(get_type_hints(ScoredRecord))
    assert derived < scored < set(get_type_hints(OptimisationRecord))
    assert get_type_hints(ScoredRecord)["strut"] is AbsorberRecord
