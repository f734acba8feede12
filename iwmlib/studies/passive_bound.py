"""The ``passive_bound`` study (beyond the paper): what any passive network of degree <= 2 can do.

The best positive-real biquadratic admittance at the bushes (Jm), the strut (J1, J3) and all three
locations (J1, J3), against the best three-element layout of the ``bushes``, ``strut`` and ``all``
studies, realised as springs, dampers and inerters.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any, cast

from ..indices import evaluate
from ..model import iwm_model
from ..networks import BIQUADRATIC, biquadratic_absorber, layout_biquadratic
from ..optimise import BIQUADRATIC_VARIABLES, INDEX_NAMES, biquadratic_at_bounds, derived_fields, design_from_record
from ..quantities import percent_change
from ..synthesis import nearest_layout, realise
from .common import Dependency, Study
from .engine import Context, default_record, start_point
from .records import (
    BOUND_PROBLEMS,
    BOUND_STARTS,
    GROUP_BOUND,
    STAGE_FULL,
    bound_layout_record,
    bound_layout_records,
    bound_record,
    case_label,
)
from .schema import BoundRecord, StudyRecord, absorber_at, index_value
from .summary import summary_row

__all__ = ["STUDY", "SNAP_RTOL", "BOUND_SEARCHES", "run_passive_bound", "summarise_passive_bound"]


def _as_biquadratic(record: Mapping, slots: Sequence[str]):
    """The design of ``record`` with the absorbers of ``slots`` converted exactly to biquadratics."""
    design = design_from_record(record)
    return design.replace(**{slot: biquadratic_absorber(*layout_biquadratic(design[slot])) for slot in slots})


def _rescored(record: Mapping, design, indices: Mapping[str, float]) -> dict:
    """``record`` with another design of the same problem and its (verified) indices [SI].

    Every index is replaced, and what follows from the indices (slacks,
    active constraints, feasibility, percent changes) derived again
    (:func:`~iwmlib.optimise.derived_fields`) against the record's limits.
    """
    limits = {i: v for i, v in record["limits"].items() if v is not None}
    derived = derived_fields(indices, record["default"], limits)
    return {
        **record,
        **design.as_record(),
        **{i: indices[i] for i in INDEX_NAMES},
        "slacks": derived["slacks"],
        "active_constraints": derived["active_constraints"],
        "feasible": derived["feasible"],
        "improvement": derived["improvement"],
        "fallback": None,
    }


def _realisations(record: Mapping, slots: Sequence[str]) -> dict[str, dict]:
    """Each biquadratic of ``record`` realised as springs, dampers and inerters (or why not)."""
    out = {}
    for slot in slots:
        num, den = record[slot]["num"], record[slot]["den"]
        try:
            out[slot] = realise(num, den).as_record()
        except ArithmeticError as exc:
            out[slot] = {"error": str(exc)}
        out[slot]["nearest_layout"] = nearest_layout(num, den) if den[1] > 0 else None
    return out


def _bound_result(
    ctx: Context, name: str, record: StudyRecord, layout: StudyRecord, searches: dict[str, float | None]
) -> BoundRecord:
    """The bound of one problem: the search's optimum, or the exactly converted layout optimum if that is better.

    ``searches`` is the verified optimum of each search [SI] (None: none verified).
    """
    objective, slots, _ = BOUND_PROBLEMS[name]
    model = iwm_model(ctx.params)
    converted = _as_biquadratic(layout, slots)
    as_layout = evaluate(design_from_record(layout), model, ctx.road, noted=ctx.noted).as_dict()
    as_biquadratic = evaluate(converted, model, ctx.road, noted=ctx.noted).as_dict()
    check = max(abs(as_biquadratic[i] / as_layout[i] - 1.0) for i in ("J1", "J3", "Jm"))
    searched = index_value(record, objective) if record["fallback"] is None and record["feasible"] else None
    out: dict[str, Any] = dict(record)
    out["bound_source"] = "search"
    if searched is None or searched > as_biquadratic[objective]:
        rescored = _rescored(record, converted, as_biquadratic)
        if rescored["feasible"]:
            out = {**rescored, "bound_source": "best layout"}
    bound = out[objective]
    realised = _snapped(ctx, out, slots, bound)
    result = {
        **out,
        "bound": bound,
        "search_value": searched,
        "best_layout": index_value(layout, objective),
        "best_layout_case": layout["case"],
        "best_layout_key": layout.get("key"),
        "best_layout_design": {slot: dict(absorber_at(layout, slot)) for slot in slots},
        "gap_percent": percent_change(bound, index_value(layout, objective)),
        "layout_check_rel_diff": check,
        **realised,
        "searches": searches,
    }
    return cast(BoundRecord, result)  # checked as such when stored (iwmlib.studies.schema.to_json)


#: Largest relative worsening of the bound accepted when coefficients at their search bounds are set to 0.
SNAP_RTOL = 1e-7


def _snapped(ctx: Context, record: Mapping, slots: Sequence[str], bound: float) -> dict:
    """The realised design: the bound's quantities near their search bounds set to 0 where that keeps it.

    Quantities within a factor 100 of their lower search bound
    (:func:`~iwmlib.optimise.biquadratic_at_bounds`) are tried at 0 one by
    one (greedily, location by location): each is kept at 0 if the design
    then holds every limit and its objective stays within
    :data:`SNAP_RTOL` of the bound. Zeros remove elements of negligible
    size from the realisation.

    Returns
    -------
    dict
        ``realised_design`` ({slot: absorber record}), ``realised_value``
        [SI], ``zeroed`` ({slot: quantities set to 0}) and ``realisation``
        ({slot: realisation record or {"error": ...}}).
    """
    objective = record["objective"]
    model = iwm_model(ctx.params)
    limits = {i: v for i, v in record["limits"].items() if v is not None}
    design = design_from_record(record)
    value = bound
    zeroed: dict[str, list[str]] = {slot: [] for slot in slots}
    for slot in slots:
        original = record[slot]
        for sym in BIQUADRATIC_VARIABLES:
            trial = zeroed[slot] + [sym]
            num, den, done = biquadratic_at_bounds(original["num"], original["den"], trial)
            if done != trial:
                continue
            candidate = design.replace(**{slot: biquadratic_absorber(num, den)})
            indices = evaluate(candidate, model, ctx.road, noted=ctx.noted).as_dict()
            if all(indices[i] <= v for i, v in limits.items()) and indices[objective] <= bound * (1.0 + SNAP_RTOL):
                design, value, zeroed[slot] = candidate, indices[objective], trial
    chosen = design.as_record()
    return {
        "realised_design": {slot: absorber_at(chosen, slot) for slot in slots},
        "realised_value": value,
        "zeroed": zeroed,
        "realisation": _realisations(chosen, slots),
    }


#: The two searches of each bound: started from the best layouts (and the default), or from the default alone.
BOUND_SEARCHES: tuple[str, ...] = ("seeded", "free")


def _search_value(record: Mapping) -> float:
    """Objective of a search record's verified optimum (inf if it fell back to the default design)."""
    ok = record["fallback"] is None and record["feasible"]
    return record[record["objective"]] if ok else math.inf


def run_passive_bound(ctx: Context, dependency: Dependency) -> list[BoundRecord]:
    """Each bound by two searches: one started from the best layouts, one free.

    A seeded population tends to stay on the layout's face of the positive-real set; the better
    verified optimum is the search's result.

    Parameters
    ----------
    ctx : Context
        The run (:class:`~iwmlib.studies.engine.Context`): vehicle, road,
        method, seed, layouts, options, cache and workers.
    dependency : callable
        ``dependency(name) -> records``: the records of study ``name`` with
        the same inputs (the catalogue runs or reads them); here ``bushes``, ``strut``, ``all``.

    Returns
    -------
    list of dict
        One record per problem of :data:`~iwmlib.studies.records.BOUND_PROBLEMS`.
    """
    sources = {study: dependency(study) for study in ("bushes", "strut", "all")}
    tasks, layouts = [], []
    for name, (objective, slots, study) in BOUND_PROBLEMS.items():
        layout = bound_layout_record(sources[study], objective, slots)
        lay = {slot: BIQUADRATIC for slot in slots}
        problem = ctx.problem(objective, lay)
        labels: dict[str, Any] = {"case": case_label(lay), "group": GROUP_BOUND, "stage": STAGE_FULL, "problem": name}
        labels["locations"] = list(slots)
        seeded = bound_layout_records(sources[study], objective, slots, BOUND_STARTS) + [default_record()]
        for search, starts in zip(BOUND_SEARCHES, (seeded, [default_record()])):
            points = [start_point(problem, [rec]) for rec in starts]
            tasks.append(ctx.task({**labels, "search": search}, problem, ctx.profile.budget, points))
        layouts.append(layout)
    records = ctx.run(tasks, "biquadratic bounds")
    out = []
    for i, (name, layout) in enumerate(zip(BOUND_PROBLEMS, layouts)):
        pair = records[2 * i : 2 * i + 2]
        chosen = min(pair, key=_search_value)
        values = {search: _search_value(rec) for search, rec in zip(BOUND_SEARCHES, pair)}  # the tasks' order
        searches = {k: (v if math.isfinite(v) else None) for k, v in values.items()}
        out.append(_bound_result(ctx, name, chosen, layout, searches))
    return out


def summarise_passive_bound(records: Sequence[BoundRecord]) -> list[dict]:
    """For each problem of ``passive_bound``: the best three-element layout, then the biquadratic bound.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``passive_bound`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    list of dict
        Summary rows (:func:`summary_row`).
    """
    rows = []
    for problem in BOUND_PROBLEMS:
        try:
            rec = bound_record(records, problem)
        except ValueError:
            continue
        objective = rec["objective"]
        default = rec["default"][objective]
        rows.append(
            {
                "label": f"{problem}: best layout",
                "case": rec["best_layout_case"],
                "index": objective,
                "value": rec["best_layout"],
                "default": default,
                "change_percent": percent_change(rec["best_layout"], default),
                "paper_percent": None,
                "active": "-",
            }
        )
        row = summary_row(f"{problem}: PR biquadratic", rec)
        row["active"] = f"{row['active']}; gap {rec['gap_percent']:+.2f} %"
        rows.append(row)
    return rows


#: The study's entry of :data:`~iwmlib.studies.catalogue.CATALOGUE`.
STUDY = Study(
    "passive_bound",
    run_passive_bound,
    summarise_passive_bound,
    "beyond the paper: the best positive-real biquadratic admittances against the best layouts",
    beyond_paper=True,
    depends=("bushes", "strut", "all"),
)
