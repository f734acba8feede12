"""The paper's optimisation studies (Secs. 3-5), cached, resumable and parallel.

=============  ==========================================================  ==========
study          what                                                        paper
=============  ==========================================================  ==========
``bushes``     minimise Jm over the bushes (J1, J3 constrained): damper    Sec. 3.1,
               bushes (G only, Y only, both), every layout for G alone     Tables 2-3
               and Y alone, and every (G, Y) pair
``jm_all``     the three best bush pairs, each with every strut layout,    Sec. 3.2,
               all parameters at once, for Jm                              Table 4
``strut``      every strut layout, damper bushes, for J1 and for J3        Sec. 4.1,
                                                                           Table 5
``relaxation`` the best strut layout for J1 and for J3, the Jm limit       Sec. 4.2,
               raised 0 %, 5 %, ..., 100 %, and removed                    Figure 5
``all``        strut and both bushes at once, for J1 and for J3            Sec. 4.3,
                                                                           Table 6
``sensitivity`` damping and inertance of the best designs varied +-20 %    Sec. 5,
               on a grid, stiffness fixed                                  Figs. 6-7
=============  ==========================================================  ==========

Where a study has many layout combinations (the bush pairs of ``bushes``,
the strut-and-bush triples of ``all``), every combination is first
*screened* with a small budget and the best few are *refined* with the full
budget (``all`` has a ``shortlist`` stage in between, which takes every
combination that screened close to the best); every stage is recorded
(``stage``), so no combination is skipped unseen. Later studies start some
members of their initial populations from earlier optima (recorded as
``start_points``): e.g. ``all`` starts from the ``strut`` optimum of its
strut layout combined with the ``bushes`` optimum of its bush pair.

Each optimisation is cached under ``<results_dir>/cache/<key>.json``, the
key a hash of all its inputs (vehicle, road, bounds, base design, layouts,
objective, relaxation, method, budget, seed, start points and
:data:`iwmlib.optimise.SCHEMA_VERSION`); a rerun computes only what is not
cached, so an interrupted study resumes. Independent optimisations run in
parallel with :class:`joblib.Parallel` (any joblib backend, e.g. Dask or
Ray, can be activated around :func:`run_study`). Each study's records are
written atomically to ``<results_dir>/<study>.json``.
"""

from __future__ import annotations

import argparse
import os
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping, Sequence

import numpy as np

from .cache import JsonCache, atomic_write_json, cache_key, read_json
from .model import SLOT_SYMBOLS, SLOTS, Design, iwm_model
from .networks import LAYOUTS
from .optimise import (
    METHODS,
    Budget,
    Problem,
    algorithm_settings,
    design_from_record,
    optimise,
    seed_from_record,
)
from .paper import PAPER_RESULTS
from .parameters import Road, VehicleParameters

__all__ = [
    "STUDIES",
    "PROFILES",
    "PROFILE_SETTINGS",
    "Profile",
    "Stage",
    "run_study",
    "load_study",
    "best",
    "summarise",
]

#: Study names, in dependency order.
STUDIES: tuple[str, ...] = ("bushes", "jm_all", "strut", "relaxation", "all", "sensitivity")
#: Profiles: ``quick`` (tests, CI) and ``full`` (the book).
PROFILES: tuple[str, ...] = ("quick", "full")

_BUSHES = ("stator_bush", "rotor_bush")
_INERTER_LAYOUTS = tuple(name for name in LAYOUTS if name != "I-1")


@dataclass(frozen=True)
class Stage:
    """One stage of a study with many layout combinations.

    The first stage optimises every combination; each later stage takes,
    per objective, the best ``keep`` of the previous stage, and also every
    one whose objective is within ``tolerance`` (relative) of the best of
    the previous stage, at most ``cap`` in all; it starts from their
    previous optima.

    Parameters
    ----------
    name : str
        Stage label of the records (``"screen"``, ``"shortlist"``, ``"refine"``).
    budget : Budget
        Budget of each optimisation of the stage.
    keep : int, optional
        Best combinations taken from the previous stage (None: all; the first stage).
    tolerance : float
        Also take those within this relative distance of the best (0.005 = 0.5 %).
    cap : int, optional
        At most this many per objective.
    """

    name: str
    budget: Budget
    keep: int | None = None
    tolerance: float = 0.0
    cap: int | None = None

    def __post_init__(self) -> None:
        if not isinstance(self.budget, Budget):
            raise ValueError(f"stage {self.name!r}: budget must be a Budget, got {self.budget!r}")
        for name in ("keep", "cap"):
            value = getattr(self, name)
            if value is not None and (isinstance(value, bool) or not isinstance(value, int) or value < 1):
                raise ValueError(f"stage {self.name!r}: {name} must be a positive integer or None, got {value!r}")
        if not (isinstance(self.tolerance, (int, float)) and 0.0 <= self.tolerance < float("inf")):
            raise ValueError(f"stage {self.name!r}: tolerance must be a finite number >= 0, got {self.tolerance!r}")


@dataclass(frozen=True)
class Profile:
    """Budgets and layout subsets of a profile.

    Parameters
    ----------
    layouts : tuple of str
        Layouts tried at each location.
    budget : Budget
        Budget of a full optimisation (the studies without stages).
    pair_stages : tuple of Stage
        Stages of the bush pairs of ``bushes``.
    all_stages : tuple of Stage
        Stages of the strut-and-bushes combinations of ``all``.
    relaxations : tuple of float or None
        Jm relaxations of the ``relaxation`` study (None: constraint removed).
    grid : int
        Grid points per axis of the ``sensitivity`` study.
    spread : float
        Relative variation of damping and inertance in ``sensitivity`` (0.2 = +-20 %).
    """

    layouts: tuple[str, ...]
    budget: Budget
    pair_stages: tuple[Stage, ...]
    all_stages: tuple[Stage, ...]
    relaxations: tuple
    grid: int
    spread: float = 0.2


_QUICK_BUDGET = Budget(population=6, generations=25, local_evaluations=300, local_starts=1)
_FULL_BUDGET = Budget(population=15, generations=150, local_evaluations=3000, local_starts=2)

#: Settings of each profile.
PROFILE_SETTINGS: dict[str, Profile] = {
    "quick": Profile(
        layouts=("I-1", "III-3", "III-4"),
        budget=_QUICK_BUDGET,
        pair_stages=(
            Stage("screen", Budget(population=4, generations=8, local_evaluations=100, local_starts=1)),
            Stage("refine", _QUICK_BUDGET, keep=1),
        ),
        all_stages=(
            Stage("screen", Budget(population=3, generations=4, local_evaluations=100, local_starts=1)),
            Stage("refine", _QUICK_BUDGET, keep=1),
        ),
        relaxations=(0.0, 0.5, 1.0, None),
        grid=5,
    ),
    "full": Profile(
        layouts=tuple(LAYOUTS),
        budget=_FULL_BUDGET,
        pair_stages=(
            Stage("screen", Budget(population=6, generations=25, local_evaluations=600, local_starts=2)),
            Stage("refine", _FULL_BUDGET, keep=8),
        ),
        all_stages=(
            Stage("screen", Budget(population=3, generations=8, local_evaluations=600, local_starts=2)),
            # J3 of the best strut with any bush pair screens within ~0.2 %: keep that whole band
            Stage("shortlist", Budget(population=8, generations=60, local_evaluations=3000, local_starts=2),
                  keep=8, tolerance=0.005, cap=96),
            Stage("refine", _FULL_BUDGET, keep=8),
        ),
        relaxations=tuple(round(0.05 * i, 2) for i in range(21)) + (None,),
        grid=21,
    ),
}


# --------------------------------------------------------------------------
# tasks and their execution


@dataclass(frozen=True)
class _Task:
    """One optimisation of a study: labels for its record and its inputs."""

    labels: dict
    problem: Problem
    method: str
    budget: Budget
    seed: int
    start_points: tuple = ()

    @property
    def key(self) -> str:
        return cache_key(
            {
                "algorithm": algorithm_settings(),
                "problem": self.problem.as_dict(),
                "method": self.method,
                "budget": self.budget.as_dict(),
                "seed": self.seed,
                "start_points": [dict(sorted(p.items())) for p in self.start_points],
            }
        )


def _solve(i: int, task: _Task, key: str, cache_dir: str) -> tuple[int, dict]:
    """Optimise task number ``i`` and cache its record (runs in a worker); returns (i, record)."""
    record = optimise(task.problem, task.method, task.budget, task.seed, seeds=task.start_points).record
    record["key"] = key
    JsonCache(cache_dir).put(key, record)
    return i, record


@dataclass
class _Context:
    """Inputs shared by the optimisations of one run of a study."""

    name: str
    profile_name: str
    params: VehicleParameters
    road: Road
    method: str
    seed: int
    n_jobs: int
    results_dir: Path
    progress: bool
    layouts: tuple[str, ...]
    profile: Profile = field(init=False)

    def __post_init__(self) -> None:
        self.profile = PROFILE_SETTINGS[self.profile_name]

    @property
    def cache(self) -> JsonCache:
        return JsonCache(self.results_dir / "cache")

    def problem(self, objective: str, layouts: Mapping[str, str], relaxation: float | None = 0.0) -> Problem:
        return Problem(objective, dict(layouts), relaxation, self.params, self.road)

    def task(self, labels: dict, problem: Problem, budget: Budget, start_points: Iterable[Mapping] = ()) -> _Task:
        points = tuple(dict(p) for p in start_points if p)
        return _Task(labels, problem, self.method, budget, self.seed, points)

    def dependency(self, name: str) -> list[dict]:
        """Records of study ``name`` with this run's inputs (from the cache where possible)."""
        return run_study(
            name,
            self.profile_name,
            params=self.params,
            road=self.road,
            method=self.method,
            seed=self.seed,
            n_jobs=self.n_jobs,
            results_dir=self.results_dir,
            progress=self.progress,
            layouts=self.layouts,
        )

    def run(self, tasks: Sequence[_Task], stage: str) -> list[dict]:
        """Records of ``tasks`` (cached ones read, the rest optimised in parallel)."""
        from joblib import Parallel, delayed
        from tqdm.auto import tqdm

        keys = [task.key for task in tasks]
        records: list[dict | None] = [self.cache.get(key) for key in keys]
        todo = [i for i, rec in enumerate(records) if rec is None]
        cache_dir = str(self.results_dir / "cache")
        with tqdm(
            total=len(tasks), initial=len(tasks) - len(todo), desc=f"{self.name}: {stage}", disable=not self.progress,
            unit="opt", leave=False,
        ) as bar:
            if len(todo) <= 1 or self.n_jobs == 1:
                results = (_solve(i, tasks[i], keys[i], cache_dir) for i in todo)
            else:
                parallel = Parallel(n_jobs=self.n_jobs, return_as="generator_unordered")
                results = parallel(delayed(_solve)(i, tasks[i], keys[i], cache_dir) for i in todo)
            for i, record in results:
                records[i] = record
                bar.update()
        return [_labelled(task.labels, rec, self) for task, rec in zip(tasks, records)]


def _labelled(labels: Mapping, record: Mapping, ctx: _Context) -> dict:
    return {"study": ctx.name, **labels, "profile": ctx.profile_name, **record}


def _case(layouts: Mapping[str, str]) -> str:
    """``"H=III-2, G=I-1, Y=III-5"`` for the variable locations."""
    return ", ".join(f"{SLOT_SYMBOLS[slot]}={layouts[slot]}" for slot in SLOTS if slot in layouts)


def _start_point(problem: Problem, records: Iterable[Mapping | None]) -> dict[str, float]:
    """One start point taking each variable from the first record that has it."""
    point: dict[str, float] = {}
    for record in records:
        if record:
            for name, value in seed_from_record(record, problem).items():
                point.setdefault(name, value)
    return point


def _default_record() -> dict:
    return Design().as_record()


def _selected(records: Sequence[dict], stage: Stage) -> list[int]:
    """Indices of the records (of one objective) that enter ``stage``."""
    order = sorted(range(len(records)), key=lambda i: records[i][records[i]["objective"]])
    if not order:
        return []
    best_value = records[order[0]][records[order[0]]["objective"]]
    chosen = [
        i
        for rank, i in enumerate(order)
        if rank < (stage.keep or 0) or records[i][records[i]["objective"]] <= best_value * (1.0 + stage.tolerance)
    ]
    return chosen[: stage.cap] if stage.cap is not None else chosen


def _staged(ctx: _Context, specs: Sequence[tuple[dict, Problem, list]], stages: Sequence[Stage]) -> list[dict]:
    """Optimise every (labels, problem, start points) in ``stages`` (screen, ..., refine).

    The first stage optimises every combination; each later one the
    selection of :func:`_selected` among the previous stage's records (per
    objective), starting from their previous optimum. Returns the records
    of every stage, stage after stage.
    """
    first, *later = stages
    current = list(range(len(specs)))
    previous = ctx.run([ctx.task({**labels, "stage": first.name}, p, first.budget, pts) for labels, p, pts in specs], first.name)
    records = list(previous)
    for stage in later:
        chosen: list[int] = []
        for objective in dict.fromkeys(specs[i][1].objective for i in current):
            mine = [k for k, i in enumerate(current) if specs[i][1].objective == objective]
            chosen += [mine[k] for k in _selected([previous[k] for k in mine], stage)]
        tasks = []
        for k in chosen:
            labels, problem, points = specs[current[k]]
            start = [seed_from_record(previous[k], problem), *points]
            tasks.append(ctx.task({**labels, "stage": stage.name}, problem, stage.budget, start))
        current = [current[k] for k in chosen]
        previous = ctx.run(tasks, stage.name)
        records += previous
    return records


# --------------------------------------------------------------------------
# the studies


def _study_bushes(ctx: _Context) -> list[dict]:
    layouts = ctx.layouts
    default = _default_record()
    full = []
    for group, slots in (("damper", ("stator_bush",)), ("damper", ("rotor_bush",)), ("damper", _BUSHES)):
        lay = {slot: "I-1" for slot in slots}
        problem = ctx.problem("Jm", lay)
        full.append(ctx.task({"case": _case(lay), "group": group, "stage": "full"}, problem, ctx.profile.budget, [_start_point(problem, [default])]))
    for slot in _BUSHES:
        for name in layouts:
            if name != "I-1":
                lay = {slot: name}
                full.append(ctx.task({"case": _case(lay), "group": "single", "stage": "full"}, ctx.problem("Jm", lay), ctx.profile.budget))
    records = ctx.run(full, "damper and single bushes")
    by_case = {rec["case"]: rec for rec in records}
    specs = []
    for g in layouts:
        for y in layouts:
            if (g, y) == ("I-1", "I-1"):
                continue  # the damper pair above
            lay = {"stator_bush": g, "rotor_bush": y}
            problem = ctx.problem("Jm", lay)
            singles = [by_case.get(_case({"stator_bush": g})), by_case.get(_case({"rotor_bush": y})), by_case.get(_case({slot: "I-1" for slot in _BUSHES}))]
            specs.append(({"case": _case(lay), "group": "pair"}, problem, [_start_point(problem, singles)]))
    return records + _staged(ctx, specs, ctx.profile.pair_stages)


def _best_by_pair(records: Iterable[dict], group: str | None = None) -> dict[tuple[str, str], dict]:
    """Lowest-Jm feasible record of each (G, Y) layout pair of the bushes study."""
    found: dict[tuple[str, str], dict] = {}
    for rec in records:
        if rec["feasible"] and (group is None or rec.get("group") == group):
            pair = (rec["stator_bush"]["layout"], rec["rotor_bush"]["layout"])
            if pair not in found or rec["Jm"] < found[pair]["Jm"]:
                found[pair] = rec
    return found


def _study_jm_all(ctx: _Context) -> list[dict]:
    pairs = sorted(_best_by_pair(ctx.dependency("bushes"), "pair").values(), key=lambda rec: rec["Jm"])[:3]
    default = _default_record()
    tasks = []
    for rank, pair in enumerate(pairs, start=1):
        for strut in ctx.layouts:
            lay = {"strut": strut, "stator_bush": pair["stator_bush"]["layout"], "rotor_bush": pair["rotor_bush"]["layout"]}
            problem = ctx.problem("Jm", lay)
            labels = {"case": _case(lay), "group": f"pair {rank}", "stage": "full"}
            tasks.append(ctx.task(labels, problem, ctx.profile.budget, [_start_point(problem, [pair, default])]))
    return ctx.run(tasks, "all parameters")


def _study_strut(ctx: _Context) -> list[dict]:
    default = _default_record()
    tasks = []
    for objective in ("J1", "J3"):
        for strut in ctx.layouts:
            problem = ctx.problem(objective, {"strut": strut})
            labels = {"case": _case({"strut": strut}), "group": "strut", "stage": "full"}
            tasks.append(ctx.task(labels, problem, ctx.profile.budget, [_start_point(problem, [default])]))
    return ctx.run(tasks, "strut layouts")


def _study_relaxation(ctx: _Context) -> list[dict]:
    strut = ctx.dependency("strut")
    tasks = []
    for objective in ("J1", "J3"):
        start = best(strut, objective=objective)
        lay = {"strut": start["strut"]["layout"]}
        for relaxation in ctx.profile.relaxations:
            problem = ctx.problem(objective, lay, relaxation)
            labels = {"case": _case(lay), "group": "relaxation", "stage": "full"}
            tasks.append(ctx.task(labels, problem, ctx.profile.budget, [_start_point(problem, [start])]))
    return ctx.run(tasks, "Jm relaxation")


def _study_all(ctx: _Context) -> list[dict]:
    pair_best = _best_by_pair(ctx.dependency("bushes"))
    strut = ctx.dependency("strut")
    strut_best = {(rec["objective"], rec["strut"]["layout"]): rec for rec in strut}
    default = _default_record()
    specs = []
    for objective in ("J1", "J3"):
        for h in ctx.layouts:
            for g in ctx.layouts:
                for y in ctx.layouts:
                    lay = {"strut": h, "stator_bush": g, "rotor_bush": y}
                    problem = ctx.problem(objective, lay)
                    sources = [strut_best.get((objective, h)), pair_best.get((g, y)), default]
                    specs.append(({"case": _case(lay), "group": "all"}, problem, [_start_point(problem, sources)]))
    return _staged(ctx, specs, ctx.profile.all_stages)


def _factors(profile: Profile) -> list[float]:
    return [float(f) for f in np.linspace(1.0 - profile.spread, 1.0 + profile.spread, profile.grid)]


def _sensitivity_case(ctx: _Context, case: str, record: dict, slot: str, index: str) -> dict:
    """Vary damping and inertance of ``slot`` of ``record``'s design on the grid."""
    from .batch import BatchEvaluator

    design = design_from_record(record)
    absorber = design[slot]
    factors = _factors(ctx.profile)
    damping = factors if "c" in absorber.values else [1.0]
    inertance = factors if "b" in absorber.values else [1.0]
    evaluator = BatchEvaluator(iwm_model(ctx.params), {slot: absorber.name}, ctx.road, base=design)
    rows = []
    for fc in damping:
        for fb in inertance:
            values = dict(absorber.values)
            if "c" in values:
                values["c"] *= fc
            if "b" in values:
                values["b"] *= fb
            rows.append([values[name.split(".")[1]] for name in evaluator.parameter_names])
    result = evaluator(np.array(rows))
    shape = (len(damping), len(inertance))
    grids = {name: getattr(result, name).reshape(shape).tolist() for name in ("J1", "J3", "Jm")}
    grid = np.array(grids[index])
    default = record["default"][index]
    worst = float(grid.max())
    optimum = float(record[index])
    where = np.unravel_index(int(grid.argmax()), shape)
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
        "factors": factors,
        "damping_factors": damping,
        "inertance_factors": inertance,
        "grid": grids[index],
        "grids": grids,
        "optimum": optimum,
        "default": default,
        "worst": worst,
        "worst_factors": {"damping": damping[where[0]], "inertance": inertance[where[1]]},
        "worst_change_percent": 100.0 * (worst / optimum - 1.0),
        "improvement_vs_default_percent": 100.0 * (worst / default - 1.0),
        "optimum_improvement_percent": 100.0 * (optimum / default - 1.0),
        "limits": record["limits"],
        "worst_constraint_ratio": {
            name: float(np.max(np.array(grids[name])) / limit) for name, limit in record["limits"].items() if limit
        },
    }


def _study_sensitivity(ctx: _Context) -> list[dict]:
    every = ctx.dependency("all")
    bushes = ctx.dependency("bushes")
    records = [
        _sensitivity_case(ctx, "strut-J1", best(every, objective="J1"), "strut", "J1"),
        _sensitivity_case(ctx, "strut-J3", best(every, objective="J3"), "strut", "J3"),
    ]
    top = best(bushes, objective="Jm")
    for case, slot in (("G-Jm", "stator_bush"), ("Y-Jm", "rotor_bush")):
        records.append(_sensitivity_case(ctx, case, top, slot, "Jm"))
    return records


_STUDY_FUNCTIONS: dict[str, Callable[[_Context], list[dict]]] = {
    "bushes": _study_bushes,
    "jm_all": _study_jm_all,
    "strut": _study_strut,
    "relaxation": _study_relaxation,
    "all": _study_all,
    "sensitivity": _study_sensitivity,
}


# --------------------------------------------------------------------------
# public interface


def _check_name(name: str) -> None:
    if name not in STUDIES:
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


def _check_jobs(n_jobs: int | None) -> int:
    if n_jobs is None:
        return os.cpu_count() or 1
    if isinstance(n_jobs, bool) or not isinstance(n_jobs, int) or n_jobs == 0 or n_jobs < -1:
        raise ValueError(f"n_jobs must be a positive integer or -1 (all CPUs), got {n_jobs!r}")
    return n_jobs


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
) -> list[dict]:
    """Run (or resume, or read from the cache) one study.

    Parameters
    ----------
    name : str
        One of :data:`STUDIES`.
    profile : {"quick", "full"}
        Budgets and layout subsets (:data:`PROFILE_SETTINGS`).
    params : VehicleParameters, optional
        Vehicle; the reconstructed Table 1 by default.
    road : Road, optional
        Speed [m/s] and roughness [m^3/cycle]; 60 km/h, 5e-7 by default.
    method : {"fast", "paper"}, optional
        Optimisation method (``"fast"`` by default).
    seed : int
        Seed of every optimisation of the study.
    n_jobs : int, optional
        Parallel workers (joblib); all CPUs by default, 1 runs in-process.
    results_dir : str or path
        Where ``<study>.json`` and ``cache/`` are written.
    progress : bool
        Show progress bars (tqdm).
    layouts : sequence of str, optional
        Override of the profile's layout subset (for every location, and
        for the studies this one depends on).

    Returns
    -------
    list of dict
        The study's records (see :func:`iwmlib.optimise.optimise` for the
        keys of an optimisation record; ``study``, ``case``, ``group``,
        ``stage``, ``profile`` and ``key`` are added). Sensitivity records
        hold the grids instead (``case``, ``factors``, ``damping_factors``,
        ``inertance_factors``, ``grid``, ``optimum``, ``worst``,
        ``worst_change_percent``, ``improvement_vs_default_percent``, ...).

    Raises
    ------
    ValueError
        For an unknown study, profile, method or layout, or a bad seed or
        number of jobs.
    """
    _check_name(name)
    if profile not in PROFILES:
        raise ValueError(f"unknown profile {profile!r}; use one of: {', '.join(PROFILES)}")
    method = "fast" if method is None else method
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; use one of: {', '.join(METHODS)}")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    settings = PROFILE_SETTINGS[profile]
    ctx = _Context(
        name=name,
        profile_name=profile,
        params=params or VehicleParameters(),
        road=road or Road(),
        method=method,
        seed=seed,
        n_jobs=_check_jobs(n_jobs),
        results_dir=Path(results_dir),
        progress=progress,
        layouts=_check_layouts(layouts, settings),
    )
    records = _STUDY_FUNCTIONS[name](ctx)
    atomic_write_json(ctx.results_dir / f"{name}.json", records)
    return records


def load_study(name: str, results_dir: str | os.PathLike = "results") -> list[dict]:
    """Records of a study written by :func:`run_study`.

    Raises
    ------
    ValueError
        For an unknown study name.
    FileNotFoundError
        If the study has not been run into ``results_dir``.
    """
    _check_name(name)
    path = Path(results_dir) / f"{name}.json"
    records = read_json(path)
    if records is None:
        raise FileNotFoundError(f"no results for study {name!r} in {path} (run it with run_study({name!r}))")
    return records


def best(
    records: Iterable[Mapping],
    objective: str | None = None,
    where: Callable[[Mapping], bool] | Mapping[str, Any] | None = None,
) -> dict:
    """The feasible record with the lowest objective value.

    Parameters
    ----------
    records : iterable of dict
        Optimisation records (e.g. of :func:`run_study`).
    objective : {"J1", "J3", "Jm"}, optional
        Only records minimising this index; required if the records mix
        objectives.
    where : callable or mapping, optional
        Further filter: a predicate on a record, or ``{key: value}`` pairs
        a record must match (e.g. ``{"group": "pair", "stage": "refine"}``).

    Raises
    ------
    ValueError
        If no record matches, or the objectives are mixed and none is given.
    """
    if callable(where):
        keep = where
    else:
        pairs = dict(where or {})
        keep = lambda rec: all(rec.get(k) == v for k, v in pairs.items())  # noqa: E731
    candidates = [
        rec
        for rec in records
        if "objective" in rec and rec.get("feasible") and (objective is None or rec["objective"] == objective) and keep(rec)
    ]
    if not candidates:
        raise ValueError(f"no feasible record matches objective={objective!r}, where={where!r}")
    objectives = {rec["objective"] for rec in candidates}
    if len(objectives) > 1:
        raise ValueError(f"records minimise different indices ({', '.join(sorted(objectives))}); pass objective=")
    return dict(min(candidates, key=lambda rec: rec[rec["objective"]]))


# --------------------------------------------------------------------------
# summary table


def _row(label: str, record: Mapping, paper: str | None = None, index: str | None = None) -> dict:
    index = index or record["objective"]
    entry = PAPER_RESULTS.get(paper) if paper else None
    return {
        "label": label,
        "case": record.get("case"),
        "index": index,
        "value": record[index],
        "default": record["default"][index],
        "change_percent": record["improvement"][index],
        "paper_percent": entry["change_percent"] if entry else None,
        "active": ",".join(record.get("active_constraints", [])) or "-",
    }


def summarise(name: str, records: Sequence[Mapping]) -> list[dict]:
    """Rows of the best results of a study against the default and the paper.

    Each row: ``label``, ``case``, ``index``, ``value`` (SI), ``default``,
    ``change_percent``, ``paper_percent`` (None where the paper gives no
    number) and ``active`` (active constraints).
    """
    _check_name(name)
    rows: list[dict] = []
    pick = lambda **kw: _safe_best(records, **kw)  # noqa: E731
    if name == "bushes":
        for label, case, paper in (
            ("damper G", _case({"stator_bush": "I-1"}), "bushes.damper_single"),
            ("damper Y", _case({"rotor_bush": "I-1"}), "bushes.damper_single"),
            ("damper G+Y", _case({s: "I-1" for s in _BUSHES}), "bushes.damper_both"),
        ):
            rec = pick(objective="Jm", where={"case": case})
            if rec:
                rows.append(_row(label, rec, paper))
        for label, slot in (("best inerter G", "stator_bush"), ("best inerter Y", "rotor_bush")):
            rec = pick(objective="Jm", where=lambda r, s=slot: r.get("group") == "single" and r["variables"][0].startswith(s))
            if rec:
                rows.append(_row(label, rec, "bushes.inerter_single"))
        rec = pick(objective="Jm", where={"group": "pair"})
        if rec:
            rows.append(_row("best bush pair", rec, "bushes.inerter_best"))
    elif name == "jm_all":
        rec = pick(objective="Jm")
        if rec:
            rows.append(_row("all parameters", rec, "jm_all.best"))
    elif name == "strut":
        for objective in ("J1", "J3"):
            rec = pick(objective=objective, where={"case": _case({"strut": "I-1"})})
            if rec:
                rows.append(_row(f"damper strut, {objective}", rec, "strut.damper"))
            rec = pick(objective=objective)
            if rec:
                rows.append(_row(f"best strut, {objective}", rec, f"strut.{objective}"))
    elif name == "relaxation":
        for objective in ("J1", "J3"):
            for rec in records:
                if rec.get("objective") == objective:
                    relax = rec["relaxation"]
                    label = "removed" if relax is None else f"{100 * relax:.0f} %"
                    paper = f"relaxation.{objective}" if relax is None else None
                    rows.append(_row(f"{objective}, Jm limit {label}", rec, paper))
    elif name == "all":
        for objective in ("J1", "J3"):
            rec = pick(objective=objective)
            if rec:
                rows.append(_row(f"all parameters, {objective}", rec, f"all.{objective}"))
    else:
        for rec in records:
            entry = PAPER_RESULTS.get(f"sensitivity.{rec['case']}")
            rows.append(
                {
                    "label": f"{rec['case']} worst of +-{100 * (rec['factors'][-1] - 1):.0f} %",
                    "case": rec["source_case"],
                    "index": rec["index"],
                    "value": rec["worst"],
                    "default": rec["default"],
                    "change_percent": rec["improvement_vs_default_percent"],
                    "paper_percent": entry["change_percent"] if entry else None,
                    "active": f"{rec['worst_change_percent']:+.2f} % vs optimum",
                }
            )
    return rows


def _safe_best(records, **kwargs):
    try:
        return best(records, **kwargs)
    except ValueError:
        return None


_UNITS = {"J1": ("m/s^2", 1.0), "J3": ("N", 1.0), "Jm": ("um", 1e6), "Jm_H2": ("um", 1e6)}


def format_summary(name: str, records: Sequence[Mapping]) -> str:
    """:func:`summarise` as a fixed-width text table."""
    rows = summarise(name, records)
    lines = [f"{'result':<30} {'layouts':<28} {'index':<5} {'value':>11} {'default':>11} {'change':>9} {'paper':>8}  active"]
    for row in rows:
        unit, scale = _UNITS[row["index"]]
        paper = "" if row["paper_percent"] is None else f"{row['paper_percent']:+.1f}%"
        lines.append(
            f"{row['label']:<30} {row['case'] or '':<28} {row['index']:<5} {row['value'] * scale:>11.5g} "
            f"{row['default'] * scale:>11.5g} {row['change_percent']:>+8.2f}% {paper:>8}  {row['active']}"
        )
    return "\n".join(lines)


# --------------------------------------------------------------------------
# command line: iwm optimise STUDY


def _cmd_optimise(args: argparse.Namespace) -> int:
    from .cli import parse_assignments

    params = VehicleParameters().with_overrides(parse_assignments(args.param))
    road = Road.from_kmh(args.speed_kmh, args.kappa)
    started = time.perf_counter()
    records = run_study(
        args.study,
        args.profile,
        params=params,
        road=road,
        method=args.method,
        seed=args.seed,
        n_jobs=args.jobs,
        results_dir=args.results_dir,
        progress=not args.no_progress,
    )
    path = Path(args.results_dir) / f"{args.study}.json"
    print(f"study {args.study} ({args.profile} profile, method {args.method or 'fast'}): {len(records)} records -> {path}"
          f" in {time.perf_counter() - started:.1f} s")
    print(format_summary(args.study, records))
    return 0


def _setup_optimise(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "optimise",
        help="run one of the paper's optimisation studies",
        description="Run (or resume from the cache) one optimisation study and print its best results. "
        f"Studies: {', '.join(STUDIES)}.",
    )
    p.add_argument("study", metavar="STUDY", help=f"one of: {', '.join(STUDIES)}")
    p.add_argument("--profile", choices=PROFILES, default="quick", help="budgets and layouts (default quick)")
    p.add_argument("--method", choices=METHODS, default=None, help="optimiser (default fast)")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.add_argument("--jobs", type=int, default=None, help="parallel workers (default: all CPUs)")
    p.add_argument("--results-dir", default="results", help="where results and the cache go (default results)")
    from .cli import _add_vehicle_options

    _add_vehicle_options(p, with_model=False)
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    p.set_defaults(func=_cmd_optimise)


def _register() -> None:
    from . import cli

    cli.SUBCOMMANDS.setdefault("optimise", _setup_optimise)


_register()
