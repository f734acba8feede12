"""The reported result: independent re-evaluation of the search's best, the choice, the record; :func:`optimise`.

The best candidate of the search is evaluated again by the polynomial
route (a fresh evaluator) and cross-checked with the state-space route
(:func:`crosscheck`); a point that fails a limit there is never reported,
and the default design is reported when no candidate passes or the best is
worse than it. :func:`derived_fields` are the fields of a record that
follow from its indices.
"""

from __future__ import annotations

import math
import time
import warnings
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import numpy as np

from .._validation import check_seed
from ..indices import Indices, evaluate
from ..model import Design
from ..networks import absorber
from ..quantities import RIDE_INDICES, percent_change
from .methods import _METHODS, SCHEMA_VERSION
from .problem import _PAPER_INDICES, DEFAULT_BUDGETS, INDEX_NAMES, Budget, Problem, _check_method
from .record import DerivedFields, OptimisationRecord
from .search import _Search, _thread_pools
from .space import _check_start_points

__all__ = [
    "CROSSCHECK_RTOL",
    "ACTIVE_RTOL",
    "OptimisationResult",
    "optimise",
    "derived_fields",
    "crosscheck",
]

#: Largest relative disagreement expected between the polynomial and the
#: state-space evaluation of a reported design (recorded as ``crosscheck_ok``;
#: a larger one gives a warning). Feasibility is judged by the polynomial
#: route: it agrees with the tests' independent quadrature oracle to ~1e-14,
#: whereas the float64 Lyapunov solve of the state-space route loses digits
#: on stiff designs (a spring of 1e8 N/m with an inertance of 0.1 kg: J1 off
#: by up to ~4e-6).
CROSSCHECK_RTOL = 1e-5

#: A constraint whose relative slack is below this is reported as active.
ACTIVE_RTOL = 1e-4


@dataclass(frozen=True)
class OptimisationResult:
    """Outcome of :func:`optimise`.

    Attributes
    ----------
    record : OptimisationRecord
        JSON-ready summary (of type
        :class:`~iwmlib.optimise.record.OptimisationRecord`): the problem (objective, relaxation, one entry
        per location ``{"layout": ..., symbol: value}``), the indices
        ``J1`` [m/s^2], ``J3`` [N], ``Jm`` and ``Jm_H2`` [m] of the
        independently re-evaluated design, ``default``, ``limits``,
        ``slacks`` (limit - value), ``active_constraints``, ``feasible``,
        ``improvement`` (% change from the default per index), ``method``,
        ``budget``, ``seed``, ``evaluations``, ``wall_time_s``,
        ``fallback`` (None, or ``"default"`` when the default design is
        reported because the search found no verified candidate better
        than it), ``search_best`` (objective value of the best verified
        candidate of the search, None if none) and ``crosscheck_rel_diff``.
    design : Design
        The reported design.
    """

    record: OptimisationRecord
    design: Design


def _design_of(search: _Search, x: np.ndarray) -> Design:
    values = search.element_values(x[None, :])[0]
    by_slot: dict[str, dict[str, float]] = {}
    for name, value in zip(search.names, values):
        slot, sym = name.split(".")
        by_slot.setdefault(slot, {})[sym] = float(value)
    absorbers = {slot: absorber(search.problem.network_layouts[slot], **vals) for slot, vals in by_slot.items()}
    return search.problem.base.replace(**absorbers)


def crosscheck(problem: Problem, design: Design, indices: Mapping[str, float]) -> float:
    """Largest relative disagreement of the state-space route with ``indices`` (the polynomial route's) [-].

    Over J1, J3, Jm, and Jm_H2 where the problem constrains or minimises
    it; ``inf`` if one is not finite. Where the state-space route cannot
    vouch for a design it returns the polynomial route's value (see
    :func:`iwmlib.indices.evaluate`), and the disagreement is then 0.

    Parameters
    ----------
    problem : Problem
        Gives the vehicle model, the road and the indices compared (its
        objective and constraints; J1_Wk and J2 where used).
    design : Design
        The design evaluated by the state-space route.
    indices : mapping of str to float
        The design's indices by the polynomial route (``Indices.as_dict()``):
        J1 [m/s^2], J3 [N], Jm and Jm_H2 [m], J1_Wk [m/s^2], J2 [m].

    Returns
    -------
    float
        ``max |state-space - indices| / |indices|`` over the indices
        compared [-].
    """
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        other = evaluate(design, problem.model(), problem.road, method="state-space")
    used = (problem.objective, *problem.constraints)
    checked = _PAPER_INDICES + tuple(i for i in ("Jm_H2", *RIDE_INDICES) if i in used)
    diffs = [abs(getattr(other, i) - indices[i]) / abs(indices[i]) for i in checked]
    return max(diffs) if all(math.isfinite(d) for d in diffs) else math.inf


def _verify(problem: Problem, design: Design, limits: Mapping[str, float]) -> tuple[Indices, float, bool]:
    """Independent re-evaluation: (indices, state-space disagreement, meets every limit)."""
    exact = evaluate(design, problem.model(), problem.road, method="polynomial")
    disagreement = crosscheck(problem, design, exact.as_dict())
    used = (problem.objective, *problem.constraints)
    checked = _PAPER_INDICES + tuple(i for i in ("Jm_H2", *RIDE_INDICES) if i in used)
    ok = all(math.isfinite(getattr(exact, i)) for i in checked)
    ok = ok and all(getattr(exact, i) <= limit for i, limit in limits.items())
    return exact, disagreement, ok


def _choose(problem: Problem, search: _Search):
    """The reported design: the best verified candidate, or the default design.

    The default design (always feasible: the limits are its own indices, or
    above) is reported when the search found no candidate that passes the
    independent check, or only candidates worse than the default.

    Returns (design, indices, disagreement, fallback, found) with ``found``
    the objective value of the best verified candidate (None if none).
    """
    found = None
    if search.best_x is not None:
        design = _design_of(search, search.best_x)
        indices, disagreement, ok = _verify(problem, design, search.limits)
        if ok:
            found = getattr(indices, problem.objective)
            if found <= search.default[problem.objective]:
                return design, indices, disagreement, None, found
    design = Design()
    indices, disagreement, _ = _verify(problem, design, search.limits)
    return design, indices, disagreement, "default", found


def derived_fields(
    values: Mapping[str, float], default: Mapping[str, float], limits: Mapping[str, float]
) -> DerivedFields:
    """The fields of a record that follow from its indices ``values`` [SI], the default's and the limits.

    ``limits`` (every paper index, None where unconstrained, and Jm_H2 if
    constrained), ``slacks`` (limit - value), ``active_constraints``,
    ``feasible`` and ``improvement`` (% change from the default per index).
    A cached record's are recomputed from its verified indices
    (:func:`iwmlib.studies.engine.cache_problem`), never trusted.

    Parameters
    ----------
    values : mapping of str to float
        The record's indices: J1 [m/s^2], J3 [N], Jm and Jm_H2 [m], J1_Wk
        [m/s^2] and J2 [m] (every one of :data:`~iwmlib.optimise.problem.INDEX_NAMES`).
    default : mapping of str to float
        The same indices of the default design.
    limits : mapping of str to float
        Limit of each constrained index (:func:`problem_limits`).

    Returns
    -------
    DerivedFields
        ``{"limits", "slacks", "active_constraints", "feasible",
        "improvement"}`` as described above
        (:class:`~iwmlib.optimise.record.DerivedFields`).

    Examples
    --------
    >>> default = {"J1": 1.5, "J3": 900.0, "Jm": 2e-6, "Jm_H2": 6e-6, "J1_Wk": 1.2, "J2": 0.004}
    >>> fields = derived_fields({**default, "J1": 1.2}, default, {"J3": 900.0, "Jm": 2.2e-6})
    >>> fields["active_constraints"], fields["feasible"], round(fields["improvement"]["J1"], 6)
    (['J3'], True, -20.0)
    """
    shown = {i: limits.get(i) for i in _PAPER_INDICES}
    for name in ("Jm_H2", *RIDE_INDICES):  # shown where constrained
        if name in limits:
            shown[name] = limits[name]
    slacks = {i: limit - values[i] for i, limit in limits.items()}
    return {
        "limits": shown,
        "slacks": slacks,
        "active_constraints": [i for i, s in slacks.items() if s <= ACTIVE_RTOL * limits[i]],
        "feasible": all(s >= 0.0 for s in slacks.values()),
        "improvement": {i: percent_change(values[i], default[i]) for i in INDEX_NAMES},
    }


def _record(
    problem: Problem,
    design: Design,
    indices: Indices,
    search: _Search,
    choice: tuple[str | None, float | None, float],
    run: tuple[str, Budget, int, int, int, float],
) -> OptimisationRecord:
    """The record of an optimisation: its problem, reported design and indices, choice and run."""
    fallback, found, disagreement = choice
    method, budget, seed, start_points, global_evaluations, wall_time_s = run
    values = indices.as_dict()
    derived = derived_fields(values, search.default, search.limits)
    absorbers = design.as_record()
    return {
        "objective": problem.objective,
        "relaxation": problem.relaxation,
        "strut": absorbers["strut"],
        "stator_bush": absorbers["stator_bush"],
        "rotor_bush": absorbers["rotor_bush"],
        "J1": values["J1"],
        "J3": values["J3"],
        "Jm": values["Jm"],
        "Jm_H2": values["Jm_H2"],
        "J1_Wk": values["J1_Wk"],
        "J2": values["J2"],
        "default": dict(search.default),
        "limits": derived["limits"],
        "slacks": derived["slacks"],
        "active_constraints": derived["active_constraints"],
        "feasible": derived["feasible"],
        "improvement": derived["improvement"],
        "variables": list(problem.variables),
        "fallback": fallback,
        "search_best": found,
        "crosscheck_rel_diff": disagreement,
        "crosscheck_ok": bool(disagreement <= CROSSCHECK_RTOL),
        "method": method,
        "budget": budget.as_dict(),
        "seed": seed,
        "start_points": start_points,
        "evaluations": search.evaluations,
        "global_evaluations": global_evaluations,
        "wall_time_s": wall_time_s,
        "params": problem.params.as_dict(),
        "road": {"speed": problem.road.speed, "kappa": problem.road.kappa},
        "bounds": problem.bounds.as_dict(),
        "schema": SCHEMA_VERSION,
    }


def optimise(
    problem: Problem,
    method: str = "fast",
    budget: Budget | None = None,
    seed: int = 0,
    *,
    start_points: Iterable[Mapping[str, float]] | None = None,
) -> OptimisationResult:
    """Minimise ``problem.objective`` subject to its constraints.

    Parameters
    ----------
    problem : Problem
        What to optimise.
    method : {"fast", "paper"}
        ``"fast"``: differential evolution + SLSQP; ``"paper"``: particle
        swarm + pattern search + Nelder-Mead (see the module docstring).
    budget : Budget, optional
        Effort; :data:`DEFAULT_BUDGETS` of the method by default.
    seed : int
        Seed of every random choice; equal inputs give equal results.
    start_points : iterable of mapping, optional
        Start points placed in the initial population: ``{"slot.symbol":
        value}`` in SI units, possibly partial (missing values are taken
        from the regular initial sample), clipped into the bounds.

    Returns
    -------
    OptimisationResult
        The best design found that meets every constraint in an
        independent re-evaluation, or the default design if none did.

    Raises
    ------
    ValueError
        For an unknown method, a bad budget or seed, or a bad start point.
    """
    if not isinstance(problem, Problem):
        raise ValueError(f"problem must be an iwmlib.optimise.Problem, got {problem!r}")
    _check_method(method)
    budget = DEFAULT_BUDGETS[method] if budget is None else budget
    if not isinstance(budget, Budget):
        raise ValueError(f"budget must be an iwmlib.optimise.Budget, got {budget!r}")
    seed = check_seed(seed)
    start_points = _check_start_points(problem, start_points)
    started = time.perf_counter()
    with _thread_pools().limit(limits=1):
        search = _Search(problem)
        global_evaluations = _METHODS[method](search, budget, int(seed), start_points)
        design, indices, disagreement, fallback, found = _choose(problem, search)
    run = (method, budget, int(seed), len(start_points), global_evaluations, time.perf_counter() - started)
    record = _record(problem, design, indices, search, (fallback, found, disagreement), run)
    if not record["crosscheck_ok"]:
        warnings.warn(
            f"polynomial and state-space evaluations of the optimum disagree by {disagreement:.2g} (relative)",
            RuntimeWarning,
            stacklevel=2,
        )
    return OptimisationResult(record=record, design=design)
