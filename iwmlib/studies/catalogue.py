"""The paper's optimisation studies (Secs. 3-5), cached, resumable and parallel.

=================  ==========================================================  ==========
study              what                                                        paper
=================  ==========================================================  ==========
``bushes``         minimise Jm over the bushes (J1, J3 constrained): damper    Sec. 3.1,
                   bushes (G only, Y only, both), every layout for G alone     Tables 2-3
                   and Y alone, and every (G, Y) pair
``jm_all``         the three best bush pairs, each with every strut layout,    Sec. 3.2,
                   all parameters at once, for Jm                              Table 4
``strut``          every strut layout, damper bushes, for J1 and for J3        Sec. 4.1,
                                                                               Table 5
``relaxation``     the best strut layout for J1 and for J3, the Jm limit       Sec. 4.2,
                   raised 0 %, 5 %, ..., 100 %, and removed                    Figure 5
``all``            strut and both bushes at once, for J1 and for J3            Sec. 4.3,
                                                                               Table 6
``fullband``       beyond the paper: the ``bushes`` and ``jm_all`` studies     --
                   (a) minimising the full-band gap Jm_H2 with J1, J3 held,
                   (b) minimising Jm with J1, J3 and Jm_H2 held
``pareto``         beyond the paper: J1-Jm, J3-Jm, J1-J3 fronts (third index   --
                   held) of all parameters and of the strut alone, by the
                   epsilon-constraint method
``passive_bound``  beyond the paper: the best positive-real biquadratic        --
                   admittance at the bushes (Jm), the strut (J1, J3) and all
                   three locations (J1, J3): what any passive network of
                   degree <= 2 can do, against the best three-element layout
``sensitivity``    damping and inertance of the best designs varied +-20 %     Sec. 5,
                   on a grid, stiffness fixed (options: any one or two         Figs. 6-7
                   elements, any span)
``robustness``     beyond the paper: the headline optima (damper bushes, best  --
                   bush pair, all parameters for J1 and J3) re-found for
                   vehicles drawn around the reconstructed Table 1
``practical``      beyond the paper: the headlines under inertance caps, the   --
                   working space held, with non-ideal inerters
=================  ==========================================================  ==========

Where a study has many layout combinations (the bush pairs of ``bushes``,
the strut-and-bush triples of ``all``), every combination is first
*screened* with a small budget and the best few are *refined* with the full
budget (``all`` has a ``shortlist`` stage in between, which takes every
combination that screened close to the best); every stage is recorded
(``stage``), so no combination is skipped unseen. Later studies start some
members of their initial populations from earlier optima (recorded as
``start_points``): e.g. ``all`` starts from the ``strut`` optimum of its
strut layout combined with the ``bushes`` optimum of its bush pair.

Each optimisation is cached and verified by :mod:`iwmlib.studies.engine`;
a study's records are stored by :mod:`iwmlib.studies.store` under a key of
all the run's inputs, so runs with other inputs never replace each other.
A study is one entry of :data:`CATALOGUE` (adding one touches only this
module, a record group in :mod:`~iwmlib.studies.records` if it needs a new
one, and a summary function).
"""

from __future__ import annotations

import math
import os
import warnings
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._validation import check_jobs, check_seed
from ..cache import cache_key
from ..indices import BatchEvaluator, evaluate
from ..model import Design, iwm_model
from ..networks import BIQUADRATIC, LAYOUTS, biquadratic_absorber, layout_biquadratic
from ..optimise.methods import algorithm_settings
from ..optimise.problem import BIQUADRATIC_VARIABLES, INDEX_NAMES, METHODS, Problem
from ..optimise.space import biquadratic_at_bounds, design_from_record
from ..optimise.verify import CROSSCHECK_RTOL, derived_fields
from ..paper import PAPER_DEFAULT, matches_benchmark, round_significant
from ..parameters import (
    UNSPRUNG_TOTALS,
    VehicleDraw,
    VehicleParameters,
    check_draw_range,
    check_span,
    draw_vehicles,
)
from ..quantities import ELEMENT_NAMES
from ..realisation import state_space
from ..road import Road
from ..synthesis import nearest_layout, realise
from . import summary
from .cluster import check_dask, dask_from_env
from .engine import Context, default_record, staged, start_point
from .practical import run_practical
from .profiles import PROFILE_SETTINGS, PROFILES, ROBUSTNESS_SETTINGS, Profile
from .records import (
    BOUND_PROBLEMS,
    BOUND_STARTS,
    BUSHES,
    COMFORT_INDICES,
    FULLBAND_H2_HELD,
    FULLBAND_MIN_H2,
    GROUP_ALL,
    GROUP_BOUND,
    GROUP_DAMPER,
    GROUP_PAIR,
    GROUP_RELAXATION,
    GROUP_ROBUST_ALL,
    GROUP_ROBUST_DAMPER,
    GROUP_ROBUST_PAIR,
    GROUP_SINGLE,
    GROUP_STRUT,
    PARETO_ALL,
    PARETO_STRUT,
    ROBUST_HEADLINES,
    STAGE_FULL,
    STAGE_REFINE,
    STAGE_SCREEN,
    best,
    best_by_pair,
    best_damper,
    bound_layout_record,
    bound_layout_records,
    case_label,
    knee,
    nondominated,
    optimised_slots,
    pair_rank_group,
    pareto_fronts,
)
from .store import read_run, run_key, run_path, write_run

__all__ = [
    "Study",
    "CATALOGUE",
    "STUDIES",
    "PAPER_STUDIES",
    "study_closure",
    "run_inputs",
    "run_study",
    "load_study",
    "result_path",
    "summarise",
]


# --------------------------------------------------------------------------
# the studies


def _bush_records(ctx: Context, problem_of: Callable[[Mapping[str, str]], Problem], what: str = "") -> list[dict]:
    """Optimise the bushes (damper bushes, single inerter bushes, every pair), problem ``problem_of(layouts)``."""
    layouts = ctx.layouts
    default = default_record()
    full = []
    for group, slots in ((GROUP_DAMPER, ("stator_bush",)), (GROUP_DAMPER, ("rotor_bush",)), (GROUP_DAMPER, BUSHES)):
        lay = {slot: "I-1" for slot in slots}
        problem = problem_of(lay)
        full.append(
            ctx.task(
                {"case": case_label(lay), "group": group, "stage": STAGE_FULL},
                problem,
                ctx.profile.budget,
                [start_point(problem, [default])],
            )
        )
    for slot in BUSHES:
        for name in layouts:
            if name != "I-1":
                lay = {slot: name}
                full.append(
                    ctx.task(
                        {"case": case_label(lay), "group": GROUP_SINGLE, "stage": STAGE_FULL},
                        problem_of(lay),
                        ctx.profile.budget,
                    )
                )
    records = ctx.run(full, what + "damper and single bushes")
    by_case = {rec["case"]: rec for rec in records}
    specs = []
    for g in layouts:
        for y in layouts:
            if (g, y) == ("I-1", "I-1"):
                continue  # the damper pair above
            lay = {"stator_bush": g, "rotor_bush": y}
            problem = problem_of(lay)
            singles = [
                by_case.get(case_label({"stator_bush": g})),
                by_case.get(case_label({"rotor_bush": y})),
                by_case.get(case_label({slot: "I-1" for slot in BUSHES})),
            ]
            specs.append(({"case": case_label(lay), "group": GROUP_PAIR}, problem, [start_point(problem, singles)]))
    return records + staged(ctx, specs, ctx.profile.pair_stages)


def _study_bushes(ctx: Context) -> list[dict]:
    return _bush_records(ctx, lambda lay: ctx.problem("Jm", lay))


def _all_parameter_records(
    ctx: Context, bushes: Sequence[dict], problem_of: Callable[[Mapping[str, str]], Problem], what: str = ""
) -> list[dict]:
    """Every strut layout with each of the three best bush pairs of ``bushes`` (by their objective)."""
    objective = problem_of({"strut": "I-1"}).objective
    pairs = sorted(best_by_pair(bushes, GROUP_PAIR, objective).values(), key=lambda rec: rec[objective])[:3]
    default = default_record()
    tasks = []
    for rank, pair in enumerate(pairs, start=1):
        for strut in ctx.layouts:
            lay = {
                "strut": strut,
                "stator_bush": pair["stator_bush"]["layout"],
                "rotor_bush": pair["rotor_bush"]["layout"],
            }
            problem = problem_of(lay)
            labels = {"case": case_label(lay), "group": pair_rank_group(rank), "stage": STAGE_FULL}
            tasks.append(ctx.task(labels, problem, ctx.profile.budget, [start_point(problem, [pair, default])]))
    return ctx.run(tasks, what + "all parameters")


def _study_jm_all(ctx: Context) -> list[dict]:
    return _all_parameter_records(ctx, _dependency(ctx, "bushes"), lambda lay: ctx.problem("Jm", lay))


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


def jm_h2_check(record: Mapping, params: VehicleParameters, road: Road) -> dict:
    """Jm_H2 of a record's design by a second method, against the record's (polynomial-route) value.

    The second method is the state-space route (Lyapunov equation,
    :func:`iwmlib.indices.evaluate` with ``method="state-space"``). Where it
    disagrees by more than :data:`~iwmlib.optimise.verify.CROSSCHECK_RTOL` (its
    float64 solve loses digits when the gap response nearly cancels, i.e.
    on the very designs with a tiny Jm_H2), the H2 norm of the same gap
    transfer function is also solved in exact rational arithmetic, which
    must agree to :data:`EXACT_RTOL`.

    Returns
    -------
    dict
        ``method`` ("state-space"), ``Jm_H2`` [m] and ``rel_diff`` of that
        method; ``exact_Jm_H2`` [m] and ``exact_rel_diff`` where the exact
        solve was needed (else None); ``ok``: one of the two agrees.
    """
    design = design_from_record(record)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        other = evaluate(design, iwm_model(params), road, method="state-space").Jm_H2
    value = record["Jm_H2"]
    diff = abs(other - value) / abs(value)
    out = {"method": "state-space", "Jm_H2": other, "rel_diff": diff, "exact_Jm_H2": None, "exact_rel_diff": None}
    ok = diff <= CROSSCHECK_RTOL
    if not ok:
        exact = _exact_jm_h2(design, params, road)
        out["exact_Jm_H2"], out["exact_rel_diff"] = exact, abs(exact - value) / abs(value)
        ok = out["exact_rel_diff"] <= EXACT_RTOL
    out["ok"] = bool(ok)
    return out


def _study_fullband(ctx: Context) -> list[dict]:
    records = []
    for name, (objective, relaxation, jm_h2) in FULLBAND_PROBLEMS.items():

        def problem_of(lay, objective=objective, relaxation=relaxation, jm_h2=jm_h2):
            return Problem(objective, dict(lay), relaxation, ctx.params, ctx.road, jm_h2_relaxation=jm_h2)

        bushes = _bush_records(ctx, problem_of, f"{name}: ")
        every = _all_parameter_records(ctx, bushes, problem_of, f"{name}: ")
        for rec in bushes + every:
            records.append({**rec, "problem": name, "Jm_H2_check": jm_h2_check(rec, ctx.params, ctx.road)})
    return records


#: Limit factor that frees an index in effect (10^6 times its default) in the ``pareto`` study.
PARETO_FREE = 1e6


def _pareto_front(ctx: Context, design_set: str, front: str, source: dict) -> list[dict]:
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
    lay = {slot: source[slot]["layout"] for slot in optimised_slots(source)}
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
    x_end, y_end = ctx.run(ends, f"{design_set} {front}: ends")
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
    origin = {**source, **labels, "study": ctx.name, "profile": ctx.profile_name, "end": "source"}
    origin["source_study"] = source["study"]
    if swapped:  # another comfort index: the J1 optimum joins only as a design of this front's problem (x_end's limits)
        limits = {k: v for k, v in x_end["limits"].items() if v is not None}
        values = {i: source[i] for i in INDEX_NAMES}
        origin.update(derived_fields(values, source["default"], limits))
    interior = _repaired(ctx, tasks, ctx.run(tasks, f"{design_set} {front}"), [x_end, y_end, origin], x)
    records = [x_end, y_end, origin] + interior
    ok = [r["feasible"] and r["fallback"] is None for r in records]
    points = [(r[x], r[y]) for r in records]
    flags = nondominated([pt for pt, good in zip(points, ok) if good])
    it = iter(flags)
    marks = [next(it) if good else False for good in ok]
    front_idx = [i for i, m in enumerate(marks) if m]
    knee_at = front_idx[knee([points[i] for i in front_idx])] if front_idx else None
    return [
        {**rec, "minimised": x, "epsilon_index": y, "held": held, "nondominated": mark, "knee": i == knee_at}
        for i, (rec, mark) in enumerate(zip(records, marks))
    ]


def _meets(record: Mapping, limits: Mapping[str, float]) -> bool:
    """Whether a verified, feasible record's indices hold ``limits`` (then it is a design of that problem too)."""
    good = record["feasible"] and record["fallback"] is None
    return good and all(record[name] <= limit for name, limit in limits.items())


def _repaired(ctx: Context, tasks: Sequence, records: list[dict], others: Sequence[dict], x: str) -> list[dict]:
    """The front's points again where another record of the front holds a point's limits with a smaller x.

    All points run side by side, each from the front's ends, so one can
    miss a region a neighbour found (or find nothing and fall back to the
    default design). Such a point is optimised once more, started from the
    best record that holds its limits (``repaired``: True); the better of
    its two results is kept.
    """

    def better_seed(i: int, out: list[dict]) -> dict | None:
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
    for i, rec, seed in zip(where, results, seeds):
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


def _adopted(record: Mapping, seed: Mapping) -> dict:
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


def _study_pareto(ctx: Context) -> list[dict]:
    every = _dependency(ctx, "all")
    strut = _dependency(ctx, "strut")
    records = []
    for design_set, source in ((PARETO_ALL, every), (PARETO_STRUT, strut)):
        for front, (x, _, _) in pareto_fronts(ctx.options.get("comfort", "J1")).items():
            origin = best(source, objective="J1" if x == "J1_Wk" else x)  # J1_Wk: the J1 optimum's layouts
            records += _pareto_front(ctx, design_set, front, origin)
    return records


def _check_comfort(options: Mapping, study: str, known: Sequence[str] = ()) -> dict:
    """The ``comfort`` option (the comfort index, J1 or J1_Wk): checked; other options must be in ``known``."""
    unknown = [key for key in options if key not in ("comfort", *known)]
    if unknown:
        names = ", ".join(("comfort", *known))
        raise ValueError(f"unknown option {unknown[0]!r} of study {study!r}; its options: {names}")
    comfort = options.get("comfort", "J1")
    if comfort not in COMFORT_INDICES:
        raise ValueError(f"comfort must be one of {', '.join(COMFORT_INDICES)}, got {comfort!r}")
    return {"comfort": comfort} if comfort != "J1" else {}


def _check_pareto_options(options: Mapping, profile: Profile, params: VehicleParameters | None = None) -> dict:
    """The pareto study's option ``comfort``: ``"J1"`` (default) or ``"J1_Wk"`` (ISO 2631-1 weighted) in place of J1."""
    return _check_comfort(options, "pareto")


def _study_strut(ctx: Context) -> list[dict]:
    default = default_record()
    tasks = []
    for objective in ("J1", "J3"):
        for strut in ctx.layouts:
            problem = ctx.problem(objective, {"strut": strut})
            labels = {"case": case_label({"strut": strut}), "group": GROUP_STRUT, "stage": STAGE_FULL}
            tasks.append(ctx.task(labels, problem, ctx.profile.budget, [start_point(problem, [default])]))
    return ctx.run(tasks, "strut layouts")


def _study_relaxation(ctx: Context) -> list[dict]:
    strut = _dependency(ctx, "strut")
    tasks = []
    for objective in ("J1", "J3"):
        start = best(strut, objective=objective)
        lay = {"strut": start["strut"]["layout"]}
        for relaxation in ctx.profile.relaxations:
            problem = ctx.problem(objective, lay, relaxation)
            labels = {"case": case_label(lay), "group": GROUP_RELAXATION, "stage": STAGE_FULL}
            tasks.append(ctx.task(labels, problem, ctx.profile.budget, [start_point(problem, [start])]))
    return ctx.run(tasks, "Jm relaxation")


def _study_all(ctx: Context) -> list[dict]:
    pair_best = best_by_pair(_dependency(ctx, "bushes"))
    strut = _dependency(ctx, "strut")
    strut_best = {(rec["objective"], rec["strut"]["layout"]): rec for rec in strut}
    default = default_record()
    specs = []
    for objective in ("J1", "J3"):
        for h in ctx.layouts:
            for g in ctx.layouts:
                for y in ctx.layouts:
                    lay = {"strut": h, "stator_bush": g, "rotor_bush": y}
                    problem = ctx.problem(objective, lay)
                    sources = [strut_best.get((objective, h)), pair_best.get((g, y)), default]
                    specs.append(
                        ({"case": case_label(lay), "group": GROUP_ALL}, problem, [start_point(problem, sources)])
                    )
    return staged(ctx, specs, ctx.profile.all_stages)


def _factors(span: float, grid: int) -> list[float]:
    """``grid`` factors evenly spaced over ``1 - span ... 1 + span`` (1.0 exactly in the middle)."""
    factors = [float(f) for f in np.linspace(1.0 - span, 1.0 + span, grid)]
    if grid % 2:
        factors[grid // 2] = 1.0
    return factors


#: Largest ``grid`` of the sensitivity study (points per axis: 201 x 201 designs per case, about a second).
SENSITIVITY_MAX_GRID = 201
#: Largest counts of the robustness study's options (each vehicle costs about 19 optimisations).
ROBUSTNESS_MAX = {"vehicles": 1000, "consistent": 1000, "candidates": 1_000_000}


def _check_sensitivity_options(options: Mapping, profile: Profile, params: VehicleParameters | None = None) -> dict:
    """The sensitivity study's options, checked and resolved (they enter the run key).

    ``elements``: one or two of ``"k"``, ``"c"``, ``"b"`` (grid rows, then
    columns); ``span``: relative variation, 0 < span < 1 (0.2 = +-20 %; the
    profile's ``spread`` by default); ``grid``: odd number of points per
    axis, 3 to :data:`SENSITIVITY_MAX_GRID` (the profile's by default).
    """
    unknown = [key for key in options if key not in ("elements", "span", "grid")]
    if unknown:
        raise ValueError(f"unknown option {unknown[0]!r} of study 'sensitivity'; its options: elements, span, grid")
    elements = options.get("elements", ("c", "b"))
    if isinstance(elements, str):
        elements = [part.strip() for part in elements.split(",") if part.strip()]
    if not isinstance(elements, Iterable) or not all(isinstance(e, str) for e in elements):
        raise ValueError(f"elements must be one or two of {', '.join(ELEMENT_NAMES)}, got {elements!r}")
    elements = list(dict.fromkeys(elements))
    if not 1 <= len(elements) <= 2 or any(e not in ELEMENT_NAMES for e in elements):
        raise ValueError(f"elements must be one or two of {', '.join(ELEMENT_NAMES)}, got {elements!r}")
    span = options.get("span")
    span = profile.spread if span is None else span
    if isinstance(span, bool) or not isinstance(span, (int, float)) or not 0.0 < span < 1.0:
        raise ValueError(f"span must be a number with 0 < span < 1 (0.2 = +-20 %), got {span!r}")
    grid = options.get("grid")
    grid = profile.grid if grid is None else grid
    if isinstance(grid, bool) or not isinstance(grid, int) or not 3 <= grid <= SENSITIVITY_MAX_GRID or grid % 2 == 0:
        raise ValueError(
            f"grid must be an odd integer from 3 to {SENSITIVITY_MAX_GRID} (points per axis), got {grid!r}"
        )
    return {"elements": elements, "span": float(span), "grid": int(grid)}


def _sensitivity_case(ctx: Context, case: str, record: dict, slot: str, index: str) -> dict:
    """Vary the chosen elements of ``slot`` of ``record``'s design on the grid.

    The grid's rows vary ``elements[0]``, its columns ``elements[1]`` (or
    nothing: one column); an element the absorber does not have is not
    varied (its axis is ``[1.0]``).
    """
    options = ctx.options
    design = design_from_record(record)
    absorber = design[slot]
    factors = _factors(options["span"], options["grid"])
    axes = list(options["elements"]) + [None] * (2 - len(options["elements"]))
    axis_factors = [factors if element in absorber.values else [1.0] for element in axes]
    evaluator = BatchEvaluator(iwm_model(ctx.params), {slot: absorber.name}, ctx.road, base=design)
    rows_f, cols_f = np.meshgrid(np.array(axis_factors[0]), np.array(axis_factors[1]), indexing="ij")
    columns = []
    for name in evaluator.parameter_names:
        symbol = name.split(".")[1]
        scale = np.ones_like(rows_f)
        if symbol == axes[0]:
            scale = scale * rows_f
        if symbol == axes[1]:
            scale = scale * cols_f
        columns.append(absorber.values[symbol] * scale.ravel())
    result = evaluator(np.column_stack(columns))
    shape = rows_f.shape
    grids = {name: getattr(result, name).reshape(shape).tolist() for name in ("J1", "J3", "Jm")}
    grid = np.array(grids[index])
    default = record["default"][index]
    worst = float(grid.max())
    optimum = float(record[index])
    where = np.unravel_index(int(grid.argmax()), shape)
    varied = {element: axis_factors[i] for i, element in enumerate(axes) if element is not None}
    return {
        "study": ctx.name,
        "case": case,
        "profile": ctx.profile_name,
        "index": index,
        "slot": slot,
        "source_study": record["study"],
        "source_case": record["case"],
        "strut": record["strut"],
        "stator_bush": record["stator_bush"],
        "rotor_bush": record["rotor_bush"],
        "elements": list(options["elements"]),
        "span": options["span"],
        "factors": factors,
        "row_factors": axis_factors[0],
        "column_factors": axis_factors[1],
        "element_factors": varied,
        "grid": grids[index],
        "grids": grids,
        "optimum": optimum,
        "default": default,
        "worst": worst,
        "worst_factors": {element: varied[element][where[i]] for i, element in enumerate(axes) if element},
        "worst_change_percent": 100.0 * (worst / optimum - 1.0),
        "improvement_vs_default_percent": 100.0 * (worst / default - 1.0),
        "optimum_improvement_percent": 100.0 * (optimum / default - 1.0),
        "limits": record["limits"],
        "worst_constraint_ratio": {
            name: float(np.max(np.array(grids[name])) / limit)
            for name, limit in record["limits"].items()
            if limit and name in grids
        },
    }


def _study_sensitivity(ctx: Context) -> list[dict]:
    every = _dependency(ctx, "all")
    bushes = _dependency(ctx, "bushes")
    records = [
        _sensitivity_case(ctx, "strut-J1", best(every, objective="J1"), "strut", "J1"),
        _sensitivity_case(ctx, "strut-J3", best(every, objective="J3"), "strut", "J3"),
    ]
    top = best(bushes, objective="Jm")
    for case, slot in (("G-Jm", "stator_bush"), ("Y-Jm", "rotor_bush")):
        records.append(_sensitivity_case(ctx, case, top, slot, "Jm"))
    return records


# --------------------------------------------------------------------------
# passive_bound (beyond the paper)


def _as_biquadratic(record: Mapping, slots: Sequence[str]):
    """The design of ``record`` with the absorbers of ``slots`` converted exactly to biquadratics."""
    design = design_from_record(record)
    return design.replace(**{slot: biquadratic_absorber(*layout_biquadratic(design[slot])) for slot in slots})


def _rescored(record: Mapping, design, indices: Mapping[str, float]) -> dict:
    """``record`` with another design of the same problem and its (verified) indices."""
    limits = {i: v for i, v in record["limits"].items() if v is not None}
    slacks = {i: limit - indices[i] for i, limit in limits.items()}
    default = record["default"]
    return {
        **record,
        **design.as_record(),
        **{i: indices[i] for i in ("J1", "J3", "Jm", "Jm_H2")},
        "slacks": slacks,
        "active_constraints": [i for i, s in slacks.items() if s <= 1e-4 * limits[i]],
        "feasible": all(s >= 0.0 for s in slacks.values()),
        "improvement": {i: 100.0 * (indices[i] / default[i] - 1.0) for i in ("J1", "J3", "Jm", "Jm_H2")},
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


def _bound_result(ctx: Context, name: str, record: dict, layout: Mapping) -> dict:
    """The bound of one problem: the search's optimum, or the exactly converted layout optimum if that is better."""
    objective, slots, _ = BOUND_PROBLEMS[name]
    model = iwm_model(ctx.params)
    converted = _as_biquadratic(layout, slots)
    as_layout = evaluate(design_from_record(layout), model, ctx.road).as_dict()
    as_biquadratic = evaluate(converted, model, ctx.road).as_dict()
    check = max(abs(as_biquadratic[i] / as_layout[i] - 1.0) for i in ("J1", "J3", "Jm"))
    searched = record[objective] if record["fallback"] is None and record["feasible"] else None
    out = dict(record)
    out["bound_source"] = "search"
    if searched is None or searched > as_biquadratic[objective]:
        rescored = _rescored(record, converted, as_biquadratic)
        if rescored["feasible"]:
            out = {**rescored, "bound_source": "best layout"}
    bound = out[objective]
    realised = _snapped(ctx, out, slots, bound)
    return {
        **out,
        "bound": bound,
        "search_value": searched,
        "best_layout": layout[objective],
        "best_layout_case": layout["case"],
        "best_layout_key": layout.get("key"),
        "best_layout_design": {slot: dict(layout[slot]) for slot in slots},
        "gap_percent": 100.0 * (bound / layout[objective] - 1.0),
        "layout_check_rel_diff": check,
        **realised,
    }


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
            indices = evaluate(candidate, model, ctx.road).as_dict()
            if all(indices[i] <= v for i, v in limits.items()) and indices[objective] <= bound * (1.0 + SNAP_RTOL):
                design, value, zeroed[slot] = candidate, indices[objective], trial
    chosen = design.as_record()
    return {
        "realised_design": {slot: chosen[slot] for slot in slots},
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


def _study_passive_bound(ctx: Context) -> list[dict]:
    """Each bound by two searches: one started from the best layouts, one free (a seeded population tends to stay
    on the layout's face of the positive-real set); the better verified optimum is the search's result."""
    sources = {study: _dependency(ctx, study) for study in ("bushes", "strut", "all")}
    tasks, layouts = [], []
    for name, (objective, slots, study) in BOUND_PROBLEMS.items():
        layout = bound_layout_record(sources[study], objective, slots)
        lay = {slot: BIQUADRATIC for slot in slots}
        problem = ctx.problem(objective, lay)
        labels = {"case": case_label(lay), "group": GROUP_BOUND, "stage": STAGE_FULL, "problem": name}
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
        searches = {rec["search"]: _search_value(rec) for rec in pair}
        searches = {k: (v if math.isfinite(v) else None) for k, v in searches.items()}
        out.append({**_bound_result(ctx, name, chosen, layout), "searches": searches})
    return out


# robustness (beyond the paper): the headline optima for vehicles drawn around the reconstructed Table 1

#: Relative widening of the Eq. 7 rounding windows in the fast pre-filter of candidate draws.
_EQ7_PREFILTER_RTOL = 1e-4
#: Candidate draws evaluated per batch while looking for Eq. 7-consistent vehicles.
_EQ7_CHUNK = 500


def _check_robustness_options(options: Mapping, profile: Profile, params: VehicleParameters | None = None) -> dict:
    """The robustness study's options, checked and resolved (they enter the run key).

    ``vehicles``: random draws (>= 1); ``consistent``: further draws kept
    because they reproduce Eq. 7 at two digits (>= 0); ``candidates``: at
    most this many further draws tried for them (>= 1); ``span``: relative
    half-width of the log-uniform factors, 0 < span < 1; ``draw_seed``:
    seed of the draws (>= 0); ``unsprung_total``: ``"kept"`` (the four
    unsprung masses rescaled to their stated total) or ``"free"``. Defaults
    from :data:`~iwmlib.studies.profiles.ROBUSTNESS_SETTINGS`.
    """
    known = ("vehicles", "consistent", "candidates", "span", "draw_seed", "unsprung_total")
    comfort = _check_comfort(options, "robustness", known)
    settings = ROBUSTNESS_SETTINGS[next(name for name, p in PROFILE_SETTINGS.items() if p is profile)]

    def count(name: str, default: int, low: int) -> int:
        value = options.get(name)
        value = default if value is None else value
        high = ROBUSTNESS_MAX[name]
        if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
            raise ValueError(f"{name} must be an integer from {low} to {high}, got {value!r}")
        return int(value)

    span = options.get("span")
    total = options.get("unsprung_total", "kept")
    if total not in UNSPRUNG_TOTALS:
        raise ValueError(f"unsprung_total must be one of {', '.join(UNSPRUNG_TOTALS)}, got {total!r}")
    seed = options.get("draw_seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"draw_seed must be a non-negative integer, got {seed!r}")
    resolved = {
        "vehicles": count("vehicles", settings.vehicles, 1),
        "consistent": count("consistent", settings.consistent, 0),
        "candidates": count("candidates", settings.candidates, 1),
        "span": check_span(settings.span if span is None else span),
        "draw_seed": int(seed),
        "unsprung_total": total,
    }
    check_draw_range(params or VehicleParameters(), resolved["span"], total)
    return {**resolved, **comfort}


def _may_match_benchmark(indices: Mapping[str, float]) -> bool:
    """Whether indices [SI] from a fast route could round to Eq. 7 (each index's window widened a little).

    Only the indices given are checked (a first pass may check J1 and J3 alone).
    """
    return all(
        any(
            round_significant(indices[name] * (1.0 + e), 2) == round_significant(value, 2)
            for e in (-_EQ7_PREFILTER_RTOL, 0.0, _EQ7_PREFILTER_RTOL)
        )
        for name, value in PAPER_DEFAULT.items()
        if name in indices
    )


def _eq7_consistent(params: VehicleParameters, road: Road) -> bool:
    """Whether the default design of ``params`` reproduces Eq. 7 at two digits (polynomial route)."""
    return matches_benchmark(evaluate(Design(), iwm_model(params), road).as_dict())


def _robustness_vehicles(ctx: Context) -> list[tuple[VehicleDraw, str, bool]]:
    """(draw, sample, Eq. 7-consistent) of the base vehicle, the random draws and the Eq. 7 draws.

    The Eq. 7 draws continue the random stream after the random draws: each
    candidate is pre-filtered by the state-space route and confirmed by the
    polynomial route; at most ``candidates`` are tried. Which draws the
    search kept is cached under a key of its inputs (the search takes
    seconds); on a read, the draws are drawn again and every kept one is
    confirmed again by the polynomial route.
    """
    opts = ctx.options
    n = opts["vehicles"]

    def stream(count: int) -> list[VehicleDraw]:
        return draw_vehicles(count, opts["span"], opts["draw_seed"], ctx.params, opts["unsprung_total"])

    base = VehicleDraw(0, ctx.params, {})
    out = [(base, "nominal", _eq7_consistent(ctx.params, ctx.road))]
    out += [(d, "random", _eq7_consistent(d.params, ctx.road)) for d in stream(n)]
    key = cache_key({"robustness_eq7_draws": run_inputs(ctx), "prefilter_rtol": _EQ7_PREFILTER_RTOL})
    kept = ctx.cache.get(key)
    if isinstance(kept, list) and kept and all(isinstance(i, int) and i > n for i in kept):
        draws = stream(max(kept))
        found = [draws[i - 1] for i in kept]
        if len(found) == min(opts["consistent"], len(kept)) and all(_eq7_consistent(d.params, ctx.road) for d in found):
            return out + [(d, "eq7", True) for d in found]
    found: list[VehicleDraw] = []
    tried = 0
    while len(found) < opts["consistent"] and tried < opts["candidates"]:
        chunk = min(_EQ7_CHUNK, opts["candidates"] - tried)
        for draw in stream(n + tried + chunk)[n + tried :]:
            if len(found) < opts["consistent"] and _may_match_fast(draw.params, ctx.road):
                if _eq7_consistent(draw.params, ctx.road):
                    found.append(draw)
        tried += chunk
    if found:
        ctx.cache.put(key, [d.index for d in found])
    return out + [(d, "eq7", True) for d in found]


def _may_match_fast(params: VehicleParameters, road: Road) -> bool:
    """The pre-filter of :func:`_robustness_vehicles`: the state-space route's indices of the default design.

    J1 and J3 first, from the Lyapunov solve alone (about 2 ms; most draws
    fall outside the narrow J3 window), and only then Jm, which needs the
    frequency response (about 15 ms).
    """
    model = iwm_model(params)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        h2 = state_space(model, Design()).h2_squared()
        first = {"J1": h2["acceleration"], "J3": h2["tyre_force"]}
        if not all(v >= 0.0 for v in first.values()):
            return False
        if not _may_match_benchmark({name: road.h2_scale * math.sqrt(v) for name, v in first.items()}):
            return False
        indices = evaluate(Design(), model, road, method="state-space").as_dict()
    return _may_match_benchmark(indices)


#: The index each headline of the robustness study minimises.
ROBUST_OBJECTIVES: dict[str, str] = {headline: index for headline, (_, index, _) in ROBUST_HEADLINES.items()}


def _robust_labels(ctx: Context, draw: VehicleDraw, sample: str, eq7: bool, headline: str, lay, group, stage) -> dict:
    return {
        "case": case_label(lay),
        "group": group,
        "stage": stage,
        "headline": headline,
        "draw": draw.index,
        "sample": sample,
        "eq7_consistent": eq7,
        "factors": dict(draw.factors),
        "span": ctx.options["span"],
        "unsprung_total": ctx.options["unsprung_total"],
    }


def _base_pair_ranking(bushes: Sequence[dict], layouts: Sequence[str]) -> list[tuple[str, str]]:
    """Every (G, Y) bush layout pair but the damper pair, best first by the base vehicle's Jm (``bushes`` study)."""
    found = best_by_pair(bushes, GROUP_PAIR)
    pairs = [(g, y) for g in layouts for y in layouts if (g, y) != ("I-1", "I-1")]
    return sorted(pairs, key=lambda pair: found[pair]["Jm"] if pair in found else math.inf)


def _robust_all_refine(ctx: Context, tasks: Sequence, records: Sequence[dict], sources: Mapping[str, dict]) -> list:
    """Refining tasks of the ``all_refine`` vehicles with the smallest all-parameter gain, per objective."""
    settings = ROBUSTNESS_SETTINGS[ctx.profile_name]
    refine = []
    for objective in ("J1", "J3"):
        headline = f"all parameters, {objective}"
        mine = [i for i, rec in enumerate(records) if tasks[i].labels["headline"] == headline]
        gain = [records[i]["improvement"][records[i]["objective"]] for i in mine]  # the comfort option: J1_Wk
        worst = [mine[j] for j in sorted(range(len(mine)), key=lambda j: gain[j], reverse=True)[: settings.all_refine]]
        for i in worst:
            problem = tasks[i].problem
            points = [start_point(problem, [records[i]]), start_point(problem, [sources[headline]])]
            labels = {**tasks[i].labels, "stage": STAGE_REFINE}
            refine.append(ctx.task(labels, problem, settings.all_refine_budget, points))
    return refine


def _study_robustness(ctx: Context) -> list[dict]:
    """Per vehicle: both damper bushes, the bush pairs (screened, the best refined), all parameters for J1, J3.

    Every optimisation of a drawn vehicle starts from the base vehicle's
    optimum of the same layouts (``bushes`` and ``all`` studies); its limits
    are that vehicle's own default indices. The base vehicle and the first
    ``full_screen_draws`` random draws screen every bush pair, the others
    the ``shortlist`` pairs best for the base vehicle (each pair record
    carries its ``base_rank``, so the first ones check the shortlist).
    All-parameter designs keep the base vehicle's best layouts for J1 and
    for J3 (their values are re-optimised, their layouts not searched again);
    the ``all_refine`` vehicles with the smallest gain are refined again
    with a larger budget.
    """
    settings = ROBUSTNESS_SETTINGS[ctx.profile_name]
    comfort = ctx.options.get("comfort", "J1")
    bushes = _dependency(ctx, "bushes")
    every = _dependency(ctx, "all")
    pair_sources = best_by_pair(bushes, GROUP_PAIR)
    ranking = _base_pair_ranking(bushes, ctx.layouts)
    sources = {
        "damper bushes, Jm": best_damper(bushes, BUSHES),
        **{f"all parameters, {objective}": best(every, objective=objective) for objective in ("J1", "J3")},
    }
    groups = {"damper bushes, Jm": GROUP_ROBUST_DAMPER}
    budgets = {"damper bushes, Jm": settings.damper}
    first: list = []
    screens: list[list[int]] = []
    vehicles = _robustness_vehicles(ctx)
    for draw, sample, eq7 in vehicles:

        def task(headline, objective, lay, group, stage, budget, starts, extra=None, draw=draw, sample=sample, eq7=eq7):
            if objective == "J1" and comfort != "J1":  # the comfort option: that index in place of J1, J1 free
                objective, factors = comfort, {"J1": PARETO_FREE}
            else:
                factors = None
            problem = Problem(objective, dict(lay), 0.0, draw.params, ctx.road, limit_factors=factors)
            labels = {**_robust_labels(ctx, draw, sample, eq7, headline, lay, group, stage), **(extra or {})}
            return ctx.task(labels, problem, budget, [start_point(problem, [src]) for src in starts])

        for headline, source in sources.items():
            objective = ROBUST_OBJECTIVES[headline]
            lay = {slot: source[slot]["layout"] for slot in optimised_slots(source)}
            group, budget = groups.get(headline, GROUP_ROBUST_ALL), budgets.get(headline, settings.all_parameters)
            first.append(task(headline, objective, lay, group, STAGE_FULL, budget, [source, default_record()]))
        every_pair = sample == "nominal" or (sample == "random" and draw.index <= settings.full_screen_draws)
        screened = ranking if every_pair or settings.shortlist is None else ranking[: settings.shortlist]
        screens.append([])
        for g, y in screened:
            lay = {"stator_bush": g, "rotor_bush": y}
            extra = {"base_rank": ranking.index((g, y)) + 1, "every_pair": every_pair}
            screens[-1].append(len(first))
            starts = [pair_sources.get((g, y)), default_record()]
            first.append(
                task(
                    "best bush pair, Jm",
                    "Jm",
                    lay,
                    GROUP_ROBUST_PAIR,
                    STAGE_SCREEN,
                    settings.pair_screen,
                    starts,
                    extra,
                )
            )
    records = ctx.run(first, f"{len(vehicles)} vehicles: damper bushes, all parameters, pair screen")
    refine = _robust_all_refine(ctx, first, records, sources)
    for mine in screens:
        ranked = sorted((i for i in mine if records[i]["feasible"]), key=lambda i: records[i]["Jm"])
        for i in ranked[: settings.refine_pairs]:
            screened = first[i]
            lay = screened.problem.layouts
            source = pair_sources.get((lay["stator_bush"], lay["rotor_bush"]))
            points = [start_point(screened.problem, [records[i]]), start_point(screened.problem, [source])]
            labels = {**screened.labels, "stage": STAGE_REFINE}
            refine.append(ctx.task(labels, screened.problem, settings.pair_refine, points))
    return records + ctx.run(refine, f"{len(vehicles)} vehicles: refine the best pairs and the smallest gains")


@dataclass(frozen=True)
class Study:
    """One study of the catalogue.

    Attributes
    ----------
    name : str
        Name used by :func:`run_study` and ``iwm optimise``.
    run : callable
        ``run(ctx) -> records``.
    summary : callable
        ``summary(records) -> rows`` (see :mod:`iwmlib.studies.summary`).
    description : str
        What it does, and where in the paper.
    options : callable, optional
        ``options(given, profile, params) -> resolved``: checks the study's own
        options (:func:`run_study`'s ``options``) and fills in their
        defaults; the resolved options enter the run key. None: the study
        takes no options.
    beyond_paper : bool
        True for a study the paper does not make (its chapter is in the
        book's part "Beyond the paper").
    depends : tuple of str
        The studies whose records it reads (run first, with the same inputs).
    """

    name: str
    run: Callable[[Context], list[dict]]
    summary: Callable[[Sequence[Mapping]], list[dict]]
    description: str
    options: Callable[[Mapping, Profile, VehicleParameters | None], dict] | None = None
    beyond_paper: bool = False
    depends: tuple[str, ...] = ()


#: The studies, in dependency order.
CATALOGUE: dict[str, Study] = {
    study.name: study
    for study in (
        Study("bushes", _study_bushes, summary.summarise_bushes, "bushes for Jm (Sec. 3.1, Tables 2-3)"),
        Study(
            "jm_all",
            _study_jm_all,
            summary.summarise_jm_all,
            "all parameters for Jm (Sec. 3.2, Table 4)",
            depends=("bushes",),
        ),
        Study("strut", _study_strut, summary.summarise_strut, "strut layouts for J1 and J3 (Sec. 4.1, Table 5)"),
        Study(
            "relaxation",
            _study_relaxation,
            summary.summarise_relaxation,
            "Jm limit relaxed (Sec. 4.2, Fig. 5)",
            depends=("strut",),
        ),
        Study(
            "all",
            _study_all,
            summary.summarise_all,
            "all parameters for J1 and J3 (Sec. 4.3, Table 6)",
            depends=("bushes", "strut"),
        ),
        Study(
            "sensitivity",
            _study_sensitivity,
            summary.summarise_sensitivity,
            "grids of +-span of any one or two elements; +-20 % of damping and inertance (Sec. 5, Figs. 6-7)",
            _check_sensitivity_options,
            depends=("all", "bushes"),
        ),
        Study(
            "fullband",
            _study_fullband,
            summary.summarise_fullband,
            "beyond the paper: the bushes and all parameters for the full-band gap Jm_H2",
            beyond_paper=True,
        ),
        Study(
            "pareto",
            _study_pareto,
            summary.summarise_pareto,
            "beyond the paper: J1-Jm, J3-Jm and J1-J3 fronts, all parameters and the strut alone",
            _check_pareto_options,
            beyond_paper=True,
            depends=("all", "strut"),
        ),
        Study(
            "passive_bound",
            _study_passive_bound,
            summary.summarise_passive_bound,
            "beyond the paper: the best positive-real biquadratic admittances against the best layouts",
            beyond_paper=True,
            depends=("bushes", "strut", "all"),
        ),
        Study(
            "robustness",
            _study_robustness,
            summary.summarise_robustness,
            "beyond the paper: the headline optima re-found for vehicles drawn around the reconstructed Table 1",
            _check_robustness_options,
            beyond_paper=True,
            depends=("bushes", "all"),
        ),
        Study(
            "practical",
            lambda ctx: run_practical(ctx, lambda name: _dependency(ctx, name)),
            summary.summarise_practical,
            "beyond the paper: the headline optima with the inertance capped (10 to 10000 kg), the working space "
            "held, and non-ideal inerters",
            beyond_paper=True,
            depends=("bushes", "jm_all", "all"),
        ),
    )
}
#: Study names, in dependency order.
STUDIES: tuple[str, ...] = tuple(CATALOGUE)
#: The studies of the paper itself (Secs. 3-5), in dependency order.
PAPER_STUDIES: tuple[str, ...] = tuple(name for name, study in CATALOGUE.items() if not study.beyond_paper)


def study_closure(names: Iterable[str]) -> tuple[str, ...]:
    """The studies ``names`` and every study they depend on, in dependency order.

    Parameters
    ----------
    names : iterable of str
        Study names, each one of :data:`STUDIES`.

    Returns
    -------
    tuple of str
        The closure, in the order of :data:`STUDIES`.

    Raises
    ------
    ValueError
        For an unknown study.

    Examples
    --------
    >>> study_closure(["sensitivity"])
    ('bushes', 'strut', 'all', 'sensitivity')
    """
    wanted: set[str] = set()
    todo = list(names)
    while todo:
        name = todo.pop()
        _check_name(name)
        if name not in wanted:
            wanted.add(name)
            todo += CATALOGUE[name].depends
    return tuple(name for name in STUDIES if name in wanted)


def _check_name(name: str) -> None:
    if name not in CATALOGUE:
        raise ValueError(f"unknown study {name!r}; known: {', '.join(STUDIES)}")


def _check_layouts(layouts: Sequence[str] | None, profile: Profile) -> tuple[str, ...]:
    if layouts is None:
        return profile.layouts
    if isinstance(layouts, str) or not isinstance(layouts, Iterable):
        raise ValueError(f"layouts must be a sequence of layout names, got {layouts!r}")
    names = tuple(dict.fromkeys(layouts))
    if not names:
        raise ValueError("layouts must name at least one layout")
    for name in names:
        if name not in LAYOUTS:
            raise ValueError(f"unknown layout {name!r}; known: {', '.join(LAYOUTS)}")
    return names


def _check_options(name: str, options: Mapping | None, profile: Profile, params: VehicleParameters | None) -> dict:
    """A study's options, checked and resolved; {} for a study that takes none."""
    if options is not None and not isinstance(options, Mapping):
        raise ValueError(f"options must be a mapping of option name to value, got {options!r}")
    check = CATALOGUE[name].options
    if check is None:
        if options:
            raise ValueError(f"study {name!r} takes no options, got {', '.join(options)}")
        return {}
    return check(dict(options or {}), profile, params)


def run_inputs(ctx: Context) -> dict:
    """Everything that determines a study run's records (the key of its result file).

    Parameters
    ----------
    ctx : Context
        The run's context (:class:`~iwmlib.studies.engine.Context`): study,
        profile, vehicle, road, method, seed, layouts and options.

    Returns
    -------
    dict
        JSON-ready inputs: ``study``, ``profile``, ``params`` [kg, N/m] and
        their ``overrides`` of Table 1, ``road`` (speed [m/s], kappa
        [m^3/cycle]), ``method``, ``seed``, ``layouts``, the optimiser's
        ``algorithm`` settings, a hash of the profile's ``settings`` and
        any ``options``; :func:`iwmlib.studies.store.run_key` hashes it.
    """
    defaults = VehicleParameters().as_dict()
    params = ctx.params.as_dict()
    return {
        "study": ctx.name,
        "profile": ctx.profile_name,
        "params": params,
        "overrides": {k: v for k, v in params.items() if v != defaults[k]},
        "road": {"speed": ctx.road.speed, "kappa": ctx.road.kappa},
        "method": ctx.method,
        "seed": ctx.seed,
        "layouts": list(ctx.layouts),
        "algorithm": algorithm_settings(),
        "settings": cache_key([repr(ctx.profile), repr(ROBUSTNESS_SETTINGS.get(ctx.profile_name))]),
        **({"options": dict(ctx.options)} if ctx.options else {}),
    }


def _context(
    name: str,
    profile: str,
    params: VehicleParameters | None,
    road: Road | None,
    method: str | None,
    seed: int,
    n_jobs: int | None,
    results_dir: str | os.PathLike,
    progress: bool,
    layouts: Sequence[str] | None,
    options: Mapping | None = None,
    dask=None,
) -> Context:
    _check_name(name)
    if profile not in PROFILES:
        raise ValueError(f"unknown profile {profile!r}; use one of: {', '.join(PROFILES)}")
    method = "fast" if method is None else method
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; use one of: {', '.join(METHODS)}")
    if params is not None and not isinstance(params, VehicleParameters):
        raise ValueError(f"params must be a VehicleParameters, got {type(params).__name__}")
    if road is not None and not isinstance(road, Road):
        raise ValueError(f"road must be a Road, got {type(road).__name__}")
    return Context(
        name=name,
        profile_name=profile,
        params=params or VehicleParameters(),
        road=road or Road(),
        method=method,
        seed=check_seed(seed),
        n_jobs=check_jobs(n_jobs),
        results_dir=Path(results_dir),
        progress=progress,
        layouts=_check_layouts(layouts, PROFILE_SETTINGS[profile]),
        options=_check_options(name, options, PROFILE_SETTINGS[profile], params),
        dask=dask_from_env() if dask is None else check_dask(dask),
    )


def _dependency(ctx: Context, name: str) -> list[dict]:
    """Records of study ``name`` with the inputs of ``ctx`` (from the cache where possible)."""
    return run_study(
        name,
        ctx.profile_name,
        params=ctx.params,
        road=ctx.road,
        method=ctx.method,
        seed=ctx.seed,
        n_jobs=ctx.n_jobs,
        results_dir=ctx.results_dir,
        progress=ctx.progress,
        layouts=ctx.layouts,
        dask=ctx.dask,
    )


def run_study(
    name: str,
    profile: str = "quick",
    *,
    params: VehicleParameters | None = None,
    road: Road | None = None,
    method: str | None = None,
    seed: int = 0,
    n_jobs: int | None = None,
    results_dir: str | os.PathLike = "results",
    progress: bool = True,
    layouts: Sequence[str] | None = None,
    options: Mapping | None = None,
    dask=None,
) -> list[dict]:
    """Run (or resume, or read from the cache) one study.

    Parameters
    ----------
    name : str
        One of :data:`STUDIES`.
    profile : {"quick", "full"}
        Budgets and layout subsets (:data:`~iwmlib.studies.profiles.PROFILE_SETTINGS`).
    params : VehicleParameters, optional
        Vehicle; the reconstructed Table 1 by default.
    road : Road, optional
        Speed [m/s] and roughness [m^3/cycle]; the paper's road by default.
    method : {"fast", "paper"}, optional
        Optimisation method (``"fast"`` by default).
    seed : int
        Seed of every optimisation of the study.
    n_jobs : int, optional
        Parallel workers (joblib); all CPUs by default, 1 runs in-process.
    results_dir : str or path
        Where the run's file (``<study>/<key>.json``) and ``cache/`` are written.
    progress : bool
        Show progress bars (tqdm).
    layouts : sequence of str, optional
        Override of the profile's layout subset (for every location, and
        for the studies this one depends on).
    options : mapping, optional
        The study's own options (they enter the run key; the studies it
        depends on run with theirs at their defaults). ``sensitivity``:
        ``elements`` (one or two of ``"k"``, ``"c"``, ``"b"``; default
        ``["c", "b"]``), ``span`` (relative variation, 0 < span < 1;
        default the profile's ``spread``, 0.2) and ``grid`` (odd points per
        axis; default the profile's).
        ``robustness``: ``vehicles`` (random draws, >= 1), ``consistent``
        (further draws kept because they reproduce Eq. 7, >= 0),
        ``candidates`` (at most this many further draws tried), ``span``
        (0 < span < 1; default 0.15), ``draw_seed``, ``unsprung_total``
        (``"kept"`` or ``"free"``); defaults from
        :data:`~iwmlib.studies.profiles.ROBUSTNESS_SETTINGS`.
    dask : str or distributed.Client, optional
        Run the optimisations on a Dask cluster instead of joblib's
        processes: ``"local"`` (a ``LocalCluster`` of this machine), the
        address of a running ``dask scheduler`` (``"tcp://HOST:PORT"``) or
        a client (see :mod:`~iwmlib.studies.cluster`). By default the
        environment variable ``IWM_DASK`` is read (unset: joblib). The
        records do not depend on where they were computed, and the cache
        is written by this process.

    Returns
    -------
    list of dict
        The study's records (:class:`~iwmlib.studies.records.StudyRecord`,
        or :class:`~iwmlib.studies.records.SensitivityRecord` for
        ``sensitivity``).

    Raises
    ------
    ValueError
        For an unknown study, profile, method or layout, or a bad seed,
        number of jobs, option or Dask address.
    OSError
        If the results directory cannot be written and something had to be
        computed or stored, or the Dask scheduler cannot be reached.
    """
    ctx = _context(name, profile, params, road, method, seed, n_jobs, results_dir, progress, layouts, options, dask)
    # a path that cannot be a directory fails here, not after the work
    ctx.results_dir.mkdir(parents=True, exist_ok=True)
    records = CATALOGUE[name].run(ctx)
    ctx.record_ledger()
    ctx.report_recomputed()
    write_run(ctx.results_dir, name, run_inputs(ctx), records)
    return records


def load_study(
    name: str,
    profile: str = "quick",
    *,
    params: VehicleParameters | None = None,
    road: Road | None = None,
    method: str | None = None,
    seed: int = 0,
    results_dir: str | os.PathLike = "results",
    layouts: Sequence[str] | None = None,
    options: Mapping | None = None,
) -> list[dict]:
    """Records of the stored run of a study with exactly these inputs (see :func:`run_study`).

    Nothing is computed: the run must have been stored by :func:`run_study`.

    Parameters
    ----------
    name : str
        One of :data:`STUDIES`.
    profile : {"quick", "full"}, default "quick"
        Budgets and layout subsets (:data:`~iwmlib.studies.profiles.PROFILE_SETTINGS`).
    params : VehicleParameters, optional
        Vehicle [kg, N/m]; the reconstructed Table 1 by default.
    road : Road, optional
        Speed [m/s] and roughness [m^3/cycle]; the paper's road by default.
    method : {"fast", "paper"}, optional
        Optimisation method (``"fast"`` by default).
    seed : int, default 0
        Seed of every optimisation of the study.
    results_dir : str or path, default "results"
        Where the run was stored.
    layouts : sequence of str, optional
        Override of the profile's layout subset, as given to :func:`run_study`.
    options : mapping, optional
        The study's own options, as given to :func:`run_study`.

    Returns
    -------
    list of dict
        The study's records, as :func:`run_study` returns them.

    Raises
    ------
    ValueError
        For an unknown study or bad inputs.
    FileNotFoundError
        If no run with these inputs is stored in ``results_dir``.
    """
    ctx = _context(name, profile, params, road, method, seed, 1, results_dir, False, layouts, options)
    inputs = run_inputs(ctx)
    records = read_run(ctx.results_dir, name, inputs)
    if records is None:
        raise FileNotFoundError(
            f"no stored run of study {name!r} with these inputs in {results_dir} "
            f"(key {run_key(inputs)}; see `iwm results`, or run it with run_study)"
        )
    return records


def result_path(
    name: str,
    profile: str = "quick",
    *,
    params: VehicleParameters | None = None,
    road: Road | None = None,
    method: str | None = None,
    seed: int = 0,
    results_dir: str | os.PathLike = "results",
    layouts: Sequence[str] | None = None,
    options: Mapping | None = None,
) -> Path:
    """Where :func:`run_study` stores the run of study ``name`` with these inputs.

    Returns ``<results_dir>/<study>/<key>.json`` (see :mod:`iwmlib.studies.store`).

    Parameters
    ----------
    name : str
        One of :data:`STUDIES`.
    profile : {"quick", "full"}, default "quick"
        Budgets and layout subsets (:data:`~iwmlib.studies.profiles.PROFILE_SETTINGS`).
    params : VehicleParameters, optional
        Vehicle [kg, N/m]; the reconstructed Table 1 by default.
    road : Road, optional
        Speed [m/s] and roughness [m^3/cycle]; the paper's road by default.
    method : {"fast", "paper"}, optional
        Optimisation method (``"fast"`` by default).
    seed : int, default 0
        Seed of every optimisation of the study.
    results_dir : str or path, default "results"
        The results directory.
    layouts : sequence of str, optional
        Override of the profile's layout subset.
    options : mapping, optional
        The study's own options.

    Returns
    -------
    Path
        The path (the file need not exist).

    Raises
    ------
    ValueError
        For an unknown study or bad inputs.
    """
    ctx = _context(name, profile, params, road, method, seed, 1, results_dir, False, layouts, options)
    return run_path(ctx.results_dir, name, run_key(run_inputs(ctx)))


def summarise(name: str, records: Sequence[Mapping]) -> list[dict]:
    """Summary rows of a study's best results (see :mod:`iwmlib.studies.summary`).

    Parameters
    ----------
    name : str
        One of :data:`STUDIES`; its ``Study.summary`` function makes the rows.
    records : sequence of dict
        Records of that study (:func:`run_study` or :func:`load_study`).

    Returns
    -------
    list of dict
        Summary rows of the study's best results (:func:`iwmlib.studies.summary.summary_row`).

    Raises
    ------
    ValueError
        For an unknown study.
    """
    _check_name(name)
    return CATALOGUE[name].summary(records)
