"""The ``fullband`` study (beyond the paper): the ``bushes`` and ``jm_all`` studies for the full-band gap.

(a) minimising the full-band gap Jm_H2 with J1, J3 held, (b) minimising Jm with J1, J3 and Jm_H2 held
(:data:`FULLBAND_PROBLEMS`); each record carries a second method's Jm_H2 (:func:`jm_h2_check`).
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping, Sequence

from ..indices import BatchEvaluator, evaluate
from ..model import iwm_model
from ..optimise import CROSSCHECK_RTOL, Problem, design_from_record
from ..parameters import VehicleParameters
from ..road import Road
from .common import Dependency, Study, all_parameter_records, bush_records
from .engine import Context
from .records import (
    ALL_PARAMETER_GROUP_PREFIX,
    BUSHES,
    FULLBAND_H2_HELD,
    FULLBAND_MIN_H2,
    GROUP_DAMPER,
    GROUP_PAIR,
    find_best,
    optimised_slots,
)
from .schema import FullbandRecord, Jm_H2Check
from .summary import summary_row

__all__ = ["STUDY", "FULLBAND_PROBLEMS", "EXACT_RTOL", "jm_h2_check", "run_fullband", "summarise_fullband"]


#: The problems of the ``fullband`` study: name -> (objective, Jm relaxation, Jm_H2 relaxation).
FULLBAND_PROBLEMS: dict[str, tuple[str, float | None, float | None]] = {
    FULLBAND_MIN_H2: ("Jm_H2", None, None),  # J1, J3 held; Jm free
    FULLBAND_H2_HELD: ("Jm", 0.0, 0.0),  # J1, J3 and Jm_H2 held
}


#: Largest relative disagreement of the exact rational H2 solve with the polynomial route's Jm_H2.
EXACT_RTOL = 1e-9


def _exact_jm_h2(design, params: VehicleParameters, road: Road) -> float:
    """Jm_H2 [m] of ``design`` by an exact rational H2 solve of its gap transfer function."""
    from ..indices.rational import h2_squared_exact

    model = iwm_model(params)
    layouts = {slot: design[slot].tree for slot in model.slots}
    values = {slot: design[slot].values for slot in model.slots}
    polys = BatchEvaluator(model, layouts, road, base=design, with_jm_h2=True).polynomials(values)
    den = polys["den"][0]
    gap = polys["gap"][0][: len(den) - 1]
    return float(road.h2_scale * math.sqrt(h2_squared_exact([gap], den)[0]))


def jm_h2_check(record: Mapping, params: VehicleParameters, road: Road) -> Jm_H2Check:
    """Jm_H2 of a record's design by a second method, against the record's (polynomial-route) value.

    The second method is the state-space route (Lyapunov equation,
    :func:`iwmlib.indices.evaluate` with ``method="state-space"``). Where it
    disagrees by more than :data:`~iwmlib.optimise.verify.CROSSCHECK_RTOL` (its
    float64 solve loses digits when the gap response nearly cancels, i.e.
    on the very designs with a tiny Jm_H2), the H2 norm of the same gap
    transfer function is also solved in exact rational arithmetic, which
    must agree to :data:`EXACT_RTOL`.

    Parameters
    ----------
    record : mapping
        A study record (:class:`~iwmlib.studies.schema.StudyRecord`) with
        its design and ``Jm_H2`` [m].
    params : VehicleParameters
        The vehicle [kg, N/m] of the record's run.
    road : Road
        The road (speed [m/s], roughness [m^3/cycle]) of the record's run.

    Returns
    -------
    Jm_H2Check
        ``method`` ("state-space"), ``Jm_H2`` [m] and ``rel_diff`` of that
        method; ``exact_Jm_H2`` [m] and ``exact_rel_diff`` where the exact
        solve was needed (else None); ``ok``: one of the two agrees.
    """
    design = design_from_record(record)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        other = evaluate(design, iwm_model(params), road, method="state-space").Jm_H2
    if other is None:  # only a model without a motor has none
        raise ValueError("the state-space route gave no Jm_H2: the model has no motor")
    value = record["Jm_H2"]
    diff = abs(other - value) / abs(value)
    exact: float | None = None
    exact_diff: float | None = None
    ok = diff <= CROSSCHECK_RTOL
    if not ok:
        exact = _exact_jm_h2(design, params, road)
        exact_diff = abs(exact - value) / abs(value)
        ok = exact_diff <= EXACT_RTOL
    return {
        "method": "state-space",
        "Jm_H2": other,
        "rel_diff": diff,
        "exact_Jm_H2": exact,
        "exact_rel_diff": exact_diff,
        "ok": bool(ok),
    }


def run_fullband(ctx: Context, dependency: Dependency) -> list[FullbandRecord]:
    """The ``fullband`` study's records (see the module docstring).

    Parameters
    ----------
    ctx : Context
        The run (:class:`~iwmlib.studies.engine.Context`): vehicle, road,
        method, seed, layouts, options, cache and workers.
    dependency : callable
        ``dependency(name) -> records``: the records of study ``name`` with
        the same inputs (the catalogue runs or reads them); unused: the study depends on no other.

    Returns
    -------
    list of dict
        Per problem, the bush and all-parameter records, each with its ``problem`` and ``Jm_H2_check``.
    """
    records: list[FullbandRecord] = []
    for name, (objective, relaxation, jm_h2) in FULLBAND_PROBLEMS.items():

        def problem_of(lay, objective=objective, relaxation=relaxation, jm_h2=jm_h2):
            return Problem(objective, dict(lay), relaxation, ctx.params, ctx.road, jm_h2_relaxation=jm_h2)

        bushes = bush_records(ctx, problem_of, f"{name}: ")
        every = all_parameter_records(ctx, bushes, problem_of, f"{name}: ")
        for rec in bushes + every:
            records.append({**rec, "problem": name, "Jm_H2_check": jm_h2_check(rec, ctx.params, ctx.road)})
    return records


def summarise_fullband(records: Sequence[FullbandRecord]) -> list[dict]:
    """For each problem of the ``fullband`` study: damper bushes, best bush pair, best all-parameter design.

    Each row gives the problem's objective; a second row gives the other gap index (Jm or Jm_H2).

    Parameters
    ----------
    records : sequence of dict
        Records of the ``fullband`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    list of dict
        Summary rows (:func:`summary_row`).
    """
    rows = []
    for problem in (FULLBAND_MIN_H2, FULLBAND_H2_HELD):
        mine = [rec for rec in records if rec.get("problem") == problem]
        if not mine:
            continue
        objective = mine[0]["objective"]
        other = "Jm" if objective == "Jm_H2" else "Jm_H2"
        for label, where in (
            ("damper G+Y", lambda r: r["group"] == GROUP_DAMPER and optimised_slots(r) == list(BUSHES)),
            ("best bush pair", {"group": GROUP_PAIR}),
            ("all parameters", lambda r: r["group"].startswith(ALL_PARAMETER_GROUP_PREFIX)),
        ):
            rec = find_best(mine, objective=objective, where=where)
            if rec:
                rows.append(summary_row(f"{problem}: {label}", rec))
                rows.append(summary_row(f"{problem}: {label} ({other})", rec, index=other))
    return rows


#: The study's entry of :data:`~iwmlib.studies.catalogue.CATALOGUE`.
STUDY = Study(
    "fullband",
    run_fullband,
    summarise_fullband,
    "beyond the paper: the bushes and all parameters for the full-band gap Jm_H2",
    beyond_paper=True,
)
