"""The types of an optimisation's record: what :func:`~iwmlib.optimise.optimise` returns as JSON.

A record is a plain JSON-ready dict (so that the files on disk are readable
without iwmlib) whose keys and value types are declared here once, as
TypedDicts: the type checker checks the code that builds and reads records,
and :func:`iwmlib.typecheck.type_problems` checks a record read from a cache.
Every key carries its unit; an absorber's record is
:class:`iwmlib.networks.AbsorberRecord` (re-exported here).
"""

from typing import TypedDict

from ..networks import AbsorberRecord

__all__ = ["AbsorberRecord", "DerivedFields", "ScoredRecord", "OptimisationRecord"]


class DerivedFields(TypedDict):
    """The fields of a record that follow from its indices (:func:`~iwmlib.optimise.verify.derived_fields`)."""

    limits: dict[str, float | None]  # constraint limits [SI]; None: not constrained
    slacks: dict[str, float]  # limit minus value [SI]
    active_constraints: list[str]
    feasible: bool
    improvement: dict[str, float]  # change against the default [%]


class ScoredRecord(DerivedFields):
    """A design with its indices, scored against the default design and a problem's limits."""

    objective: str  # "J1", "J3", "Jm", ... (an index of iwmlib.optimise.INDEX_NAMES)
    strut: AbsorberRecord
    stator_bush: AbsorberRecord
    rotor_bush: AbsorberRecord
    J1: float  # body acceleration [m/s^2]
    J3: float  # tyre load [N]
    Jm: float  # gap deformation, 0-25 Hz [m]
    Jm_H2: float  # gap deformation, full band [m]
    J1_Wk: float  # body acceleration weighted by ISO 2631-1 Wk [m/s^2]
    J2: float  # strut deflection [m]
    default: dict[str, float]  # indices of the default design [SI]
    variables: list[str]  # "slot.symbol" names of the optimised values
    fallback: str | None  # "default" if no candidate held the constraints


class OptimisationRecord(ScoredRecord):
    """What :func:`iwmlib.optimise.optimise` returns (``result.record``)."""

    relaxation: float | None  # Jm limit raised by this fraction; None: Jm unconstrained
    search_best: float | None  # objective of the best verified candidate [SI]; None: none verified
    crosscheck_rel_diff: float  # polynomial vs state-space route [relative]
    crosscheck_ok: bool
    method: str  # "fast" or "paper"
    budget: dict[str, int]
    seed: int
    start_points: int  # number of start points given
    evaluations: int
    global_evaluations: int
    wall_time_s: float  # [s]
    params: dict[str, float]  # vehicle [kg, N/m]
    road: dict[str, float]  # speed [m/s], kappa [m^3/cycle]
    bounds: dict[str, list[float]]  # search bounds [N/m, N s/m, kg]
    schema: str  # optimiser schema (iwmlib.optimise.SCHEMA_VERSION)
