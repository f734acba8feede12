"""The task engine of the studies: optimisations cached by their inputs, run in parallel.

Each optimisation of a study is a :class:`Task`; its record is cached under
``<results_dir>/cache/<key>.json``, the key a hash of all its inputs (vehicle,
road, bounds, base design, layouts, objective, relaxation, method, budget,
seed, start points and the optimiser's fixed settings), so a rerun computes
only what is missing and an interrupted study resumes. A cached record is
used only after it is checked against what was asked (:func:`cache_problem`):
its stored key, schema, problem and settings must match and its indices must
be those of its design; otherwise it is recomputed, and reported once.
Workers only compute; the parent process writes the cache, so the workers
of a Dask cluster (:mod:`~iwmlib.studies.cluster`) need no shared file
system for a run to cache and resume.
"""

from __future__ import annotations

import contextlib
import json
import math
import warnings
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, cast

from ..cache import JsonCache, cache_key
from ..indices import IllConditionedWarning, evaluate
from ..model import Design, DesignRecord, iwm_model
from ..optimise.methods import SCHEMA_VERSION, algorithm_settings
from ..optimise.problem import INDEX_NAMES, Budget, Problem, problem_limits
from ..optimise.space import design_from_record, start_point_from_record
from ..optimise.verify import CROSSCHECK_RTOL, crosscheck, derived_fields, optimise
from ..optimise.warm import compile_loops
from ..parameters import VehicleParameters
from ..road import Road
from ..typecheck import check_type, type_problems
from .cluster import dask_backend
from .ledger import content_digest, record_verified, verified_digest
from .profiles import PROFILE_SETTINGS, ROBUSTNESS_SETTINGS, Profile, Stage
from .schema import SolvedRecord, StudyRecord, WarningRecord, index_value

__all__ = [
    "Task",
    "Context",
    "CacheMismatchWarning",
    "cache_problem",
    "run_inputs",
    "staged",
    "start_point",
    "default_record",
]

#: Relative tolerance of the check that a cached record's indices are those of its design.
CACHE_RTOL = 1e-9


#: Cache entries verified (or written) in this process: key -> SHA-256 of the file's content then.
_VERIFIED: dict[str, str] = {}


_DEFAULTS: dict[str, dict[str, float]] = {}


def _default_indices(problem: Problem) -> dict[str, float]:
    """Indices J1, J3, Jm of a problem's base design [SI] (computed once per vehicle, road and base)."""
    key = cache_key([problem.base.as_record(), problem.params.as_dict(), [problem.road.speed, problem.road.kappa]])
    if key not in _DEFAULTS:
        values = evaluate(problem.base, iwm_model(problem.params), problem.road).as_dict()
        _DEFAULTS[key] = {name: value for name, value in values.items() if name in ("J1", "J3", "Jm")}
    return _DEFAULTS[key]


class CacheMismatchWarning(UserWarning):
    """Cached results did not match what was asked and were recomputed."""


@dataclass(frozen=True)
class Task:
    """One optimisation of a study: labels for its record and its inputs.

    Parameters
    ----------
    labels : dict
        Fields that label the study record (e.g. ``case``, ``group``,
        ``stage``); not part of the cache key.
    problem : Problem
        What to optimise (:class:`~iwmlib.optimise.Problem`).
    method : {"fast", "paper"}
        Optimisation method of :func:`~iwmlib.optimise.optimise`.
    budget : Budget
        Effort of the optimisation.
    seed : int
        Seed of the optimisation.
    start_points : tuple of dict, default ()
        Start points ``{"slot.symbol": value}`` in SI units (k [N/m], c
        [N s/m], b [kg]), possibly partial.
    """

    labels: dict
    problem: Problem
    method: str
    budget: Budget
    seed: int
    start_points: tuple = ()

    @property
    def key(self) -> str:
        """Cache key: a hash of every input of the optimisation."""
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

    def solve(self) -> SolvedRecord:
        """Run the optimisation; the record (with its ``key``, and no ``warnings`` yet: :func:`_solve` adds them)."""
        record = optimise(self.problem, self.method, self.budget, self.seed, start_points=self.start_points).record
        return {**record, "key": self.key, "warnings": []}


def _ignore_interrupts() -> None:
    """Initializer of joblib's worker processes: a Ctrl-C is the parent's to handle.

    A terminal's Ctrl-C reaches every process of its group; the parent stops
    the run (and the workers) and reports it in one line, where a worker
    interrupted between two tasks would print a traceback of its own.
    """
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _solve(i: int, task: Task) -> tuple[int, SolvedRecord]:
    """Optimise task number ``i`` (runs in a worker); returns (i, record).

    Warnings are not printed (a worker's stderr would end up in a chapter of
    the book and the build log) but kept in the record, merged by category
    (:func:`merge_warnings`): ``record["warnings"]``.
    """
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        record = task.solve()
    record["warnings"] = merge_warnings([], caught)
    return i, record


def merge_warnings(merged: list[WarningRecord], caught: Iterable) -> list[WarningRecord]:
    """Warnings (``warnings.WarningMessage`` or their merged records) merged into ``merged``, by category.

    Each entry is ``{"category", "message" (the first one), "count", "bound"}``;
    ``count`` adds the designs an :class:`~iwmlib.indices.IllConditionedWarning`
    counts (1 for other warnings) and ``bound`` is the largest error bound
    it reports (None for others).

    Examples
    --------
    >>> merge_warnings([], [{"category": "RuntimeWarning", "message": "m", "count": 2, "bound": None}])
    [{'category': 'RuntimeWarning', 'message': 'm', 'count': 2, 'bound': None}]
    """
    by_category = {entry["category"]: entry for entry in merged}
    for item in caught:
        if isinstance(item, Mapping):
            category, message, count, bound = item["category"], item["message"], item["count"], item.get("bound")
        else:
            warning = item.message
            category = type(warning).__name__ if isinstance(warning, Warning) else item.category.__name__
            message, count = str(warning), getattr(warning, "count", 1)
            bound = getattr(warning, "bound", None)
        entry = by_category.get(category)
        if entry is None:
            entry = by_category[category] = {"category": category, "message": message, "count": 0, "bound": None}
            merged.append(entry)
        entry["count"] += int(count)
        if bound is not None and math.isfinite(bound):
            entry["bound"] = bound if entry["bound"] is None else max(entry["bound"], bound)
    return merged


def one_line_warning(message, category, filename, lineno, line=None) -> str:
    """A :func:`warnings.formatwarning` that prints ``Category: message``, without the file path."""
    return f"{category.__name__}: {message}\n"


def _solve_on_cluster(i: int, task: Task) -> tuple[int, SolvedRecord]:
    """:func:`_solve` on a Dask worker: BLAS and OpenMP held to one thread for the worker's whole process.

    A worker runs several tasks in threads of one process; the thread-pool
    limit that :func:`~iwmlib.optimise.optimise` sets and restores is
    process-wide, so one task's restore would otherwise let another's
    linear algebra run multi-threaded, and round differently from a joblib
    run.
    """
    from threadpoolctl import threadpool_limits

    threadpool_limits(1)  # not restored: the worker only runs optimisations
    return _solve(i, task)


def _close(a: Any, b: Any) -> bool:
    if not isinstance(a, (int, float)) or not isinstance(b, (int, float)):
        return False
    if math.isinf(a) or math.isinf(b):
        return a == b
    return math.isclose(a, b, rel_tol=CACHE_RTOL, abs_tol=0.0)


def cache_problem(record: Any, task: Task, key: str, default: Mapping[str, float]) -> str | None:
    """Why a cached ``record`` cannot stand for ``task`` (None if it can).

    Checks that it conforms to its type (:class:`~iwmlib.studies.schema.SolvedRecord`), the stored key
    and schema, the problem, method, budget and seed,
    that the design has the task's layouts, that its indices are those of
    its design (re-evaluated, to :data:`CACHE_RTOL`), that the default
    indices are those of the base design and that a feasible record holds
    its limits.

    Parameters
    ----------
    record : object
        The cached content, a record of :meth:`Task.solve` as read from
        ``<results_dir>/cache/<key>.json`` (anything else is refused).
    task : Task
        The optimisation asked for.
    key : str
        Its cache key (:attr:`Task.key`).
    default : mapping of str to float
        Indices J1 [m/s^2], J3 [N] and Jm [m] of the task's base design,
        which the record's ``default`` must match.

    Returns
    -------
    str or None
        The first reason found, in words; None if the record can be used.
    """
    if not isinstance(record, dict):
        return f"not a record ({type(record).__name__})"
    problems = type_problems(record, SolvedRecord, "the record")
    if problems:
        return f"it does not conform to its type ({problems[0]})"
    problem = task.problem
    expected = {
        "key": key,
        "schema": SCHEMA_VERSION,
        "objective": problem.objective,
        "relaxation": problem.relaxation,
        "method": task.method,
        "seed": task.seed,
        "budget": task.budget.as_dict(),
        "params": problem.params.as_dict(),
        "road": {"speed": problem.road.speed, "kappa": problem.road.kappa},
        "variables": list(problem.variables),
    }
    for name, value in expected.items():
        if record.get(name) != value:
            return f"stored {name} differs from the one asked"
    try:
        design = design_from_record(record)
    except (KeyError, TypeError, ValueError) as exc:
        return f"its design cannot be read ({exc})"
    if record.get("fallback") == "default":  # no candidate held the constraints: the default design is reported
        if design.as_record() != Design().as_record():
            return "it reports the default design but holds another"
    else:
        for slot, layout in problem.network_layouts.items():
            if design[slot].name != layout:
                return f"its {slot} is not a {layout}"
    noted: list[Warning] = []  # the record keeps what its computation warned about
    indices = evaluate(design, iwm_model(problem.params), problem.road, noted=noted).as_dict()
    for warning in noted:
        if not isinstance(warning, IllConditionedWarning):
            warnings.warn(warning, stacklevel=2)
    for name, value in indices.items():
        if value is not None and not _close(record.get(name), value):
            return f"its {name} is not that of its design"
    for name, value in default.items():
        if not _close((record.get("default") or {}).get(name), value):
            return f"its default {name} is not that of the base design"
    if record.get("bounds") != problem.bounds.as_dict():
        return "its search bounds are not those asked"
    if not _plausible_evaluations(record, task):
        return "its evaluation counts are not those of an optimisation with this budget"
    return None


def _plausible_evaluations(record: Mapping, task: Task) -> bool:
    """Whether ``evaluations`` and ``global_evaluations`` can be those of ``task``'s budget (integers, ordered)."""
    total, first = record.get("evaluations"), record.get("global_evaluations")
    if not all(isinstance(v, int) and not isinstance(v, bool) for v in (total, first)):
        return False
    budget, dim = task.budget, len(task.problem.variables)
    size = max(5, budget.population * dim)
    most = size * (budget.generations + 2) + budget.local_evaluations + 4 * dim + 2
    return 1 <= cast(int, first) <= cast(int, total) <= most  # integers: checked above


#: Fields of a record that follow from its design and its problem (recomputed on every read, never trusted).
DERIVED_FIELDS: tuple[str, ...] = (
    "limits",
    "slacks",
    "active_constraints",
    "feasible",
    "improvement",
    "crosscheck_rel_diff",
    "crosscheck_ok",
)


def rederived(record: SolvedRecord, task: Task) -> SolvedRecord:
    """``record`` with its :data:`DERIVED_FIELDS` recomputed from its (verified) indices, design and problem.

    The limits from the default indices and the problem, slacks, active
    constraints, feasibility and percent changes from the indices, and the
    cross-check by the state-space route again. Call it after
    :func:`cache_problem` accepted the record.
    """
    problem = task.problem
    limits = problem_limits(problem, record["default"])
    values = {i: index_value(record, i) for i in INDEX_NAMES}
    out = cast(SolvedRecord, {**record, **derived_fields(values, record["default"], limits)})
    disagreement = crosscheck(problem, design_from_record(record), values)
    out["crosscheck_rel_diff"] = disagreement
    out["crosscheck_ok"] = bool(disagreement <= CROSSCHECK_RTOL)
    return out


def _same_derived(stored: Mapping, recomputed: Mapping) -> list[str]:
    """The derived fields whose stored value is not the recomputed one (the cross-check by its verdict)."""
    changed = []
    for name in DERIVED_FIELDS:
        if name == "crosscheck_rel_diff":
            continue  # a float from another route: its verdict, crosscheck_ok, is compared
        if stored.get(name) != recomputed.get(name):
            changed.append(name)
    return changed


@dataclass
class Context:
    """Inputs shared by the optimisations of one run of a study.

    Attributes
    ----------
    name : str
        The study.
    profile_name : str
        ``"quick"`` or ``"full"``.
    params : VehicleParameters
        Vehicle [kg, N/m].
    road : Road
        Speed [m/s] and roughness [m^3/cycle].
    method : str
        Optimiser method.
    seed : int
        Seed of every optimisation.
    n_jobs : int
        Parallel workers (joblib); 1 runs in-process (ignored with ``dask``).
    results_dir : Path
        Where the cache is.
    progress : bool
        Show progress bars.
    layouts : tuple of str
        Layouts tried at each location.
    options : dict
        The study's own options, checked and resolved (see
        :func:`iwmlib.studies.run_study`); empty for most studies.
    dask : str or distributed.Client, optional
        Run the optimisations on this Dask cluster (``"local"``, an address
        such as ``"tcp://HOST:PORT"``, or a client; see
        :mod:`~iwmlib.studies.cluster`) instead of joblib's processes.
    noted : list
        What the study's own computations (outside the optimisations)
        warned about, as warning instances in order: the study passes it
        on (``evaluate(..., noted=ctx.noted)``), and the run keeps it with
        its stored records (:func:`iwmlib.studies.run_study`).
    """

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
    options: dict = field(default_factory=dict)
    dask: Any = None
    profile: Profile = field(init=False)
    recomputed: list = field(init=False, default_factory=list)
    verified: dict = field(init=False, default_factory=dict)
    noted: list = field(init=False, default_factory=list)

    def __post_init__(self) -> None:
        self.profile = PROFILE_SETTINGS[self.profile_name]

    @property
    def cache(self) -> JsonCache:
        """The optimisation cache, ``<results_dir>/cache``."""
        return JsonCache(self.results_dir / "cache")

    def problem(self, objective: str, layouts: Mapping[str, str], relaxation: float | None = 0.0) -> Problem:
        """A problem of this run's vehicle and road."""
        return Problem(objective, dict(layouts), relaxation, self.params, self.road)

    def task(self, labels: dict, problem: Problem, budget: Budget, start_points: Iterable[Mapping] = ()) -> Task:
        """A task of this run's method and seed."""
        points = tuple(dict(p) for p in start_points if p)
        return Task(labels, problem, self.method, budget, self.seed, points)

    def _checked(self, task: Task, key: str) -> SolvedRecord | None:
        """The cached record of ``task`` if it passes :func:`cache_problem`, else None (reported).

        A record whose exact content was verified before (in this process,
        or by another of the same results directory: the ledger of
        :mod:`iwmlib.studies.ledger`, a SHA-256 of the file) is used as it
        is. Otherwise it is checked against what was asked, its indices
        re-evaluated from its design, and every derived field recomputed
        (:func:`rederived`); where only those differ, the corrected record
        replaces the file (reported). A file that cannot be read as a
        record (empty, truncated, binary, not JSON) is reported and its
        optimisation run again.
        """
        path = self.cache.path(key)
        try:
            raw = path.read_bytes()
        except FileNotFoundError:
            return None
        except OSError as exc:
            self.recomputed.append((path, f"it cannot be read ({exc.strerror or exc})"))
            return None
        digest = content_digest(raw)
        if _VERIFIED.get(key) == digest or verified_digest(self.cache.directory, key) == digest:
            _VERIFIED[key] = self.verified[key] = digest
            return json.loads(raw)
        try:
            record = json.loads(raw.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError):
            self.recomputed.append((path, "it is not a JSON record (empty, truncated or not text)"))
            return None
        reason = cache_problem(record, task, key, _default_indices(task.problem))
        if reason is not None:
            self.recomputed.append((path, reason))
            return None
        corrected = rederived(record, task)
        changed = _same_derived(record, corrected)
        if changed:
            self.recomputed.append((path, f"its {', '.join(changed)} did not follow from its design (recomputed)"))
            self.cache.put(key, corrected)
            raw = path.read_bytes()
        _VERIFIED[key] = self.verified[key] = content_digest(raw)
        return corrected

    def run(self, tasks: Sequence[Task], stage: str) -> list[StudyRecord]:
        """Records of ``tasks`` (verified cached ones read, the rest optimised in parallel)."""
        from joblib import Parallel, delayed, parallel_config
        from tqdm.auto import tqdm

        keys = [task.key for task in tasks]
        records: list[SolvedRecord | None] = [self._checked(task, key) for task, key in zip(tasks, keys)]
        todo = [i for i, rec in enumerate(records) if rec is None]
        with tqdm(
            total=len(tasks),
            initial=len(tasks) - len(todo),
            desc=f"{self.name}: {stage}",
            disable=not self.progress,
            unit="opt",
            leave=False,
        ) as bar:
            with contextlib.ExitStack() as stack:
                if todo and self.dask is not None:  # the cluster sets the worker count
                    stack.enter_context(dask_backend(self.dask))
                    results = Parallel(n_jobs=-1, return_as="generator_unordered")(
                        delayed(_solve_on_cluster)(i, tasks[i]) for i in todo
                    )
                elif len(todo) <= 1 or self.n_jobs == 1:
                    results = (_solve(i, tasks[i]) for i in todo)
                else:
                    compile_loops()  # here, once: else each new worker compiles the same loops (a fresh checkout)
                    # no memory-mapped arguments (the tasks are small): no temporary folder to clean up on Ctrl-C;
                    # workers that leave a Ctrl-C to this process
                    stack.enter_context(parallel_config(backend="loky", initializer=_ignore_interrupts))
                    parallel = Parallel(n_jobs=self.n_jobs, return_as="generator_unordered", max_nbytes=None)
                    results = parallel(delayed(_solve)(i, tasks[i]) for i in todo)
                for i, record in results:
                    check_type(record, SolvedRecord, f"the record of {self.name} task {i}")  # as read back
                    path = self.cache.put(keys[i], record)  # the parent writes: workers need no shared file system
                    _VERIFIED[keys[i]] = self.verified[keys[i]] = content_digest(path.read_bytes())
                    records[i] = record
                    bar.update()
        return [self.labelled(task.labels, cast(SolvedRecord, rec)) for task, rec in zip(tasks, records)]  # all filled

    def labelled(self, labels: Mapping[str, Any], record: Mapping[str, Any]) -> StudyRecord:
        """A study record: study name, labels and profile, then the optimisation record.

        ``labels`` are the study's own (``case``, ``group``, ``stage`` and
        those of its record type, :mod:`iwmlib.studies.schema`); the record
        is checked against its study's type when it is stored
        (:func:`iwmlib.studies.schema.to_json`).
        """
        return cast(StudyRecord, {"study": self.name, **labels, "profile": self.profile_name, **record})

    def record_ledger(self) -> None:
        """Add what this run verified or wrote to the results directory's ledger (:mod:`~iwmlib.studies.ledger`)."""
        record_verified(self.cache.directory, self.verified)

    def report_recomputed(self) -> None:
        """Warn once if cached records were recomputed because they did not match."""
        if self.recomputed:
            path, reason = self.recomputed[0]
            more = f" (and {len(self.recomputed) - 1} more)" if len(self.recomputed) > 1 else ""
            warnings.warn(
                f"{len(self.recomputed)} cached result(s) of study {self.name!r} did not match what was asked "
                f"and were recomputed: {path.name}: {reason}{more}",
                CacheMismatchWarning,
                stacklevel=3,
            )
            self.recomputed.clear()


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


def start_point(problem: Problem, records: Iterable[Mapping | None]) -> dict[str, float]:
    """One start point taking each variable from the first record that has it.

    Parameters
    ----------
    problem : Problem
        The problem to be started.
    records : iterable of mapping or None
        Result records (of :func:`~iwmlib.optimise.optimise` or a study),
        in order of preference; None entries are skipped. Each contributes
        what :func:`~iwmlib.optimise.start_point_from_record` takes from it.

    Returns
    -------
    dict of str to float
        ``{"slot.symbol": value}`` in SI units, possibly partial.

    Examples
    --------
    >>> from iwmlib.optimise import Problem
    >>> first = {"strut": {"layout": "III-2", "c": 3000.0}}
    >>> second = {"strut": {"layout": "III-2", "c": 1.0, "k": 2e4, "b": 150.0}}
    >>> start_point(Problem("J1", {"strut": "III-2"}), [None, first, second])
    {'strut.c': 3000.0, 'strut.k': 20000.0, 'strut.b': 150.0}
    """
    point: dict[str, float] = {}
    for record in records:
        if record:
            for name, value in start_point_from_record(record, problem).items():
                point.setdefault(name, value)
    return point


def default_record() -> DesignRecord:
    """The benchmark design as a record (``{slot: {"layout": ..., symbol: value}}``)."""
    return Design().as_record()


def _selected(records: Sequence[StudyRecord], stage: Stage) -> list[int]:
    """Indices of the records (of one objective) that enter ``stage``."""
    values = [index_value(record, record["objective"]) for record in records]
    order = sorted(range(len(records)), key=lambda i: values[i])
    if not order:
        return []
    best_value = values[order[0]]
    chosen = [
        i
        for rank, i in enumerate(order)
        if rank < (stage.keep or 0) or values[i] <= best_value * (1.0 + stage.tolerance)
    ]
    return chosen[: stage.cap] if stage.cap is not None else chosen


def staged(ctx: Context, specs: Sequence[tuple[dict, Problem, list]], stages: Sequence[Stage]) -> list[StudyRecord]:
    """Optimise every (labels, problem, start points) in ``stages`` (screen, ..., refine).

    The first stage optimises every combination; each later one the
    selection of :func:`_selected` among the previous stage's records (per
    objective), starting from their previous optimum. Returns the records
    of every stage, stage after stage.

    Parameters
    ----------
    ctx : Context
        The run of the study (method, seed, cache, workers).
    specs : sequence of (dict, Problem, list)
        One entry per combination: labels of its records, its problem, and
        start points (``{"slot.symbol": value}``, SI units) for its first
        stage (also tried in the later ones).
    stages : sequence of Stage
        The stages (:class:`~iwmlib.studies.profiles.Stage`), first to
        last; each label's ``stage`` is the stage's name.

    Returns
    -------
    list of dict
        Study records (:meth:`Context.labelled`) of every stage.
    """
    first, *later = stages
    current = list(range(len(specs)))
    previous = ctx.run(
        [ctx.task({**labels, "stage": first.name}, p, first.budget, pts) for labels, p, pts in specs], first.name
    )
    records = list(previous)
    for stage in later:
        chosen: list[int] = []
        for objective in dict.fromkeys(specs[i][1].objective for i in current):
            mine = [k for k, i in enumerate(current) if specs[i][1].objective == objective]
            chosen += [mine[k] for k in _selected([previous[k] for k in mine], stage)]
        tasks = []
        for k in chosen:
            labels, problem, points = specs[current[k]]
            start = [start_point_from_record(previous[k], problem), *points]
            tasks.append(ctx.task({**labels, "stage": stage.name}, problem, stage.budget, start))
        current = [current[k] for k in chosen]
        previous = ctx.run(tasks, stage.name)
        records += previous
    return records
