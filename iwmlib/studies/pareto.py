"""The ``pareto`` study (beyond the paper): J1-Jm, J3-Jm and J1-J3 fronts by the epsilon-constraint method.

The fronts (the third index held) of all parameters (the layouts of the ``all`` optima) and of the strut
alone (the ``strut`` optima's); option ``comfort``: J1_Wk in place of J1.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any, cast

import numpy as np

from ..optimise import INDEX_NAMES, Problem, derived_fields, design_from_record
from ..parameters import VehicleParameters
from .common import PARETO_FREE, Dependency, Study, check_comfort
from .engine import Context, default_record, start_point
from .profiles import Profile
from .records import (
    PARETO_ALL,
    PARETO_STRUT,
    STAGE_FULL,
    best,
    case_label,
    knee,
    nondominated,
    optimised_slots,
    pareto_front,
    pareto_fronts,
    record_fronts,
)
from .schema import ParetoRecord, StudyRecord, absorber_at, index_value
from .summary import summary_row

__all__ = ["STUDY", "check_pareto_options", "run_pareto", "summarise_pareto"]


def _pareto_front(ctx: Context, design_set: str, front: str, source: StudyRecord) -> list[ParetoRecord]:
    """One front by the epsilon-constraint method, the layouts those of ``source``.

    Its two ends first (x minimised with y free; y minimised with x free;
    the third index held at its default in both), then x minimised with
    y <= epsilon for ``front_points`` epsilons spaced geometrically between
    the ends, each started from both ends. The record of ``source`` itself
    (``end: "source"``, a verified optimum of x with y and the third index
    held at their defaults) joins them. Every record is marked
    ``nondominated`` (in (x, y), among the feasible records of the front)
    and the knee of the nondominated ones ``knee``.
    """
    comfort = ctx.options.get("comfort", "J1")
    x, y, held = pareto_fronts(comfort)[front]
    lay = {slot: absorber_at(source, slot)["layout"] for slot in optimised_slots(source)}
    # with another comfort index, J1 is free and that index takes its place (held where J1 was)
    swapped = {"J1": PARETO_FREE, **({comfort: 1.0} if held == comfort else {})} if comfort != "J1" else {}

    def problem(objective: str, factors: Mapping[str, float]) -> Problem:
        factors = {**swapped, **factors}
        factors.pop(objective, None)
        return Problem(objective, lay, 0.0, ctx.params, ctx.road, limit_factors=factors)

    labels = {"case": case_label(lay), "group": f"pareto {design_set}", "stage": STAGE_FULL, "front": front}
    labels["design_set"] = design_set
    ends = []
    for objective, other in ((x, y), (y, x)):
        p = problem(objective, {other: PARETO_FREE})
        ends.append(
            ctx.task({**labels, "end": objective}, p, ctx.profile.budget, [start_point(p, [source, default_record()])])
        )
    # the front's records are read by the indices x and y, known at run time: as plain dicts here
    x_end, y_end = (cast("dict[str, Any]", rec) for rec in ctx.run(ends, f"{design_set} {front}: ends"))
    lo, hi = y_end[y], x_end[y]
    default = x_end["default"][y]
    tasks = []
    if hi > lo:
        for eps in np.geomspace(lo, hi, ctx.profile.front_points + 2)[1:-1]:
            p = problem(x, {y: float(eps / default)})
            tasks.append(
                ctx.task(
                    {**labels, "end": None},
                    p,
                    ctx.profile.front_budgets.get(design_set, ctx.profile.budget),
                    [start_point(p, [y_end, x_end, source])],
                )
            )
    # the single-objective optimum the layouts came from is a verified design of the same problem class too
    origin: dict[str, Any] = {**source, **labels, "study": ctx.name, "profile": ctx.profile_name, "end": "source"}
    origin["source_study"] = source["study"]
    if swapped:  # another comfort index: the J1 optimum joins only as a design of this front's problem (x_end's limits)
        limits = {k: v for k, v in x_end["limits"].items() if v is not None}
        values = {i: index_value(source, i) for i in INDEX_NAMES}
        origin.update(derived_fields(values, source["default"], limits))
    interior = _repaired(
        ctx, tasks, [dict(r) for r in ctx.run(tasks, f"{design_set} {front}")], [x_end, y_end, origin], x
    )
    records = [x_end, y_end, origin] + interior
    ok = [r["feasible"] and r["fallback"] is None for r in records]
    points = [(r[x], r[y]) for r in records]
    flags = nondominated([pt for pt, good in zip(points, ok) if good])
    it = iter(flags)
    marks = [next(it) if good else False for good in ok]
    front_idx = [i for i, m in enumerate(marks) if m]
    knee_at = front_idx[knee([points[i] for i in front_idx])] if front_idx else None
    marked = [
        {**rec, "minimised": x, "epsilon_index": y, "held": held, "nondominated": mark, "knee": i == knee_at}
        for i, (rec, mark) in enumerate(zip(records, marks))
    ]
    return cast("list[ParetoRecord]", marked)  # checked as such when stored (iwmlib.studies.schema.to_json)


def _meets(record: Mapping, limits: Mapping[str, float]) -> bool:
    """Whether a verified, feasible record's indices hold ``limits`` (then it is a design of that problem too)."""
    good = record["feasible"] and record["fallback"] is None
    return good and all(record[name] <= limit for name, limit in limits.items())


def _repaired(
    ctx: Context, tasks: Sequence, records: list[dict[str, Any]], others: Sequence[dict[str, Any]], x: str
) -> list[dict[str, Any]]:
    """The front's points again where another record of the front holds a point's limits with a smaller x.

    All points run side by side, each from the front's ends, so one can
    miss a region a neighbour found (or find nothing and fall back to the
    default design). Such a point is optimised once more, started from the
    best record that holds its limits (``repaired``: True); the better of
    its two results is kept.
    """

    def better_seed(i: int, out: list[dict[str, Any]]) -> dict[str, Any] | None:
        rec = out[i]
        limits = {k: v for k, v in rec["limits"].items() if v is not None}
        mine = rec[x] if rec["feasible"] and rec["fallback"] is None else math.inf
        better = [r for r in [*others, *out] if r is not rec and _meets(r, limits) and r[x] < mine * (1.0 - 1e-9)]
        return min(better, key=lambda r: r[x]) if better else None

    out = list(records)
    again, where, seeds = [], [], []
    for i, task in enumerate(tasks):
        seed = better_seed(i, out)
        if seed is not None:
            points = [start_point(task.problem, [seed]), *task.start_points]
            again.append(ctx.task({**task.labels, "repaired": True}, task.problem, task.budget, points))
            where.append(i)
            seeds.append(seed)
    results = ctx.run(again, "front points started again from a better neighbour") if again else []
    for i, result, seed in zip(where, results, seeds):
        rec = dict(result)
        if not (rec["feasible"] and rec["fallback"] is None and rec[x] <= seed[x]):
            rec = _adopted(rec, seed)  # the neighbour's design is a verified design of this point's problem
        out[i] = rec
    changed = True
    while changed:  # a repaired point may now hold another's limits: adopt (no optimisation) until none does
        changed = False
        for i in range(len(out)):
            seed = better_seed(i, out)
            if seed is not None:
                out[i], changed = _adopted(out[i], seed), True
    return out


def _adopted(record: Mapping[str, Any], seed: Mapping[str, Any]) -> dict[str, Any]:
    """``record`` (a front point) holding the design and indices of ``seed``, which meets its limits.

    The derived fields follow from the seed's indices and the point's own
    limits; ``adopted`` names where the design came from.
    """
    limits = {k: v for k, v in record["limits"].items() if v is not None}
    values = {i: seed[i] for i in INDEX_NAMES}
    design = design_from_record(seed).as_record()
    return {
        **record,
        **design,
        **values,
        **derived_fields(values, record["default"], limits),
        "fallback": None,
        "crosscheck_rel_diff": seed["crosscheck_rel_diff"],
        "crosscheck_ok": seed["crosscheck_ok"],
        "adopted": {"end": seed.get("end"), "limits": seed["limits"]},
    }


def run_pareto(ctx: Context, dependency: Dependency) -> list[ParetoRecord]:
    """The ``pareto`` study's records (see the module docstring).

    Parameters
    ----------
    ctx : Context
        The run (:class:`~iwmlib.studies.engine.Context`): vehicle, road,
        method, seed, layouts, options, cache and workers.
    dependency : callable
        ``dependency(name) -> records``: the records of study ``name`` with
        the same inputs (the catalogue runs or reads them); here ``all``, ``strut``.

    Returns
    -------
    list of dict
        Per design set and front: its ends, the single-objective source and the interior points.
    """
    every = dependency("all")
    strut = dependency("strut")
    records: list[ParetoRecord] = []
    for design_set, source in ((PARETO_ALL, every), (PARETO_STRUT, strut)):
        for front, (x, _, _) in pareto_fronts(ctx.options.get("comfort", "J1")).items():
            origin = best(source, objective="J1" if x == "J1_Wk" else x)  # J1_Wk: the J1 optimum's layouts
            records += _pareto_front(ctx, design_set, front, origin)
    return records


def check_pareto_options(options: Mapping, profile: Profile, params: VehicleParameters | None = None) -> dict:
    """The pareto study's option ``comfort``: ``"J1"`` (default) or ``"J1_Wk"`` (ISO 2631-1 weighted) in place of J1.

    Parameters
    ----------
    options : mapping
        The options as given.
    profile : Profile
        The run's profile (unused).
    params : VehicleParameters, optional
        The run's vehicle (unused).

    Returns
    -------
    dict
        ``{"comfort": "J1_Wk"}``, or {} for J1.

    Raises
    ------
    ValueError
        For an unknown option or comfort index.
    """
    return check_comfort(options, "pareto")


def summarise_pareto(records: Sequence[ParetoRecord]) -> list[dict]:
    """The two ends and the knee of each front of the ``pareto`` study (both indices of each).

    Parameters
    ----------
    records : sequence of dict
        Records of the ``pareto`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    list of dict
        Summary rows (:func:`summary_row`).
    """
    rows = []
    fronts = record_fronts(records)
    for design_set in (PARETO_ALL, PARETO_STRUT):
        for front, (x, y, _) in fronts.items():
            mine = pareto_front(records, front, design_set)
            if not mine:
                continue
            picks = (("lowest " + x, mine[0]), ("knee", next(r for r in mine if r["knee"])), ("lowest " + y, mine[-1]))
            for label, rec in picks:
                for index in (x, y):
                    rows.append(summary_row(f"{design_set} {front}: {label} ({index})", rec, index=index))
    return rows


#: The study's entry of :data:`~iwmlib.studies.catalogue.CATALOGUE`.
STUDY = Study(
    "pareto",
    run_pareto,
    summarise_pareto,
    "beyond the paper: J1-Jm, J3-Jm and J1-J3 fronts, all parameters and the strut alone",
    check_pareto_options,
    beyond_paper=True,
    depends=("all", "strut"),
)
