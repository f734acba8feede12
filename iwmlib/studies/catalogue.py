"""The registry of the studies (:data:`CATALOGUE`) and the run API (:func:`run_study`, :func:`load_study`).

The studies (the table in :mod:`iwmlib.studies`) are modules of their own
(:mod:`~iwmlib.studies.bushes`, :mod:`~iwmlib.studies.strut`, ...: the run
function, option checks, queries, summary function and ``STUDY`` entry of
one study), each one line of :data:`CATALOGUE`. A run is specified by a
:class:`RunSpec`, which :func:`run_study`, :func:`load_study` and
:func:`result_path` build from their arguments; a run's dependencies are run
first with the same inputs (from the cache where possible).

Each optimisation is cached and verified by :mod:`iwmlib.studies.engine`;
a study's records are stored by :mod:`iwmlib.studies.store` under a key of
all the run's inputs, so runs with other inputs never replace each other.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .._validation import check_jobs, check_seed
from ..optimise import METHODS
from ..parameters import VehicleParameters
from ..road import Road
from . import all as all_parameters
from . import bushes, fullband, jm_all, pareto, passive_bound, practical, relaxation, robustness, sensitivity, strut
from .cluster import check_dask, dask_from_env
from .common import PARETO_FREE, Study  # noqa: F401 (PARETO_FREE: imported from here by benchmarks)
from .engine import Context, run_inputs
from .profiles import PROFILE_SETTINGS, PROFILES, Profile, check_layouts
from .schema import AnyRecord
from .store import read_run, run_key, run_path
from .trust import run_or_read

__all__ = [
    "Study",
    "CATALOGUE",
    "STUDIES",
    "PAPER_STUDIES",
    "RunSpec",
    "study_closure",
    "run_inputs",
    "run_study",
    "load_study",
    "result_path",
    "summarise",
]

#: The studies, in dependency order: one module each (its ``STUDY``), one line here.
CATALOGUE: dict[str, Study] = {
    study.name: study
    for study in (
        bushes.STUDY,
        jm_all.STUDY,
        strut.STUDY,
        relaxation.STUDY,
        all_parameters.STUDY,
        sensitivity.STUDY,
        fullband.STUDY,
        pareto.STUDY,
        passive_bound.STUDY,
        robustness.STUDY,
        practical.STUDY,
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


@dataclass(frozen=True)
class RunSpec:
    """One run of a study: its inputs, where it is stored and how it runs.

    :func:`run_study`, :func:`load_study` and :func:`result_path` take these
    as arguments and build the spec; a run's dependencies are the same spec
    for another study, its options at their defaults.

    Attributes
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
        Where the run's file (``<study>/<key>.json``) and ``cache/`` are written.
    layouts : sequence of str, optional
        Override of the profile's layout subset (for every location, and
        for the studies this one depends on).
    options : mapping, optional
        The study's own options, in the run key (its dependencies run with
        theirs at their defaults); checked by the study's module, e.g.
        :func:`~iwmlib.studies.sensitivity.check_sensitivity_options`.
    dask : str or distributed.Client, optional
        Run the optimisations on a Dask cluster, not joblib's processes:
        ``"local"``, ``"tcp://HOST:PORT"`` or a client (see
        :mod:`~iwmlib.studies.cluster`); by default ``IWM_DASK`` (unset: joblib).
        The records do not depend on where they were computed.
    n_jobs : int, optional
        Parallel workers (joblib); all CPUs by default, 1 runs in-process.
    progress : bool, default True
        Show progress bars (tqdm).

    Examples
    --------
    >>> RunSpec("sensitivity", "full").context().options
    {'elements': ['c', 'b'], 'span': 0.2, 'grid': 21}
    """

    name: str
    profile: str = "quick"
    params: VehicleParameters | None = None
    road: Road | None = None
    method: str | None = None
    seed: int = 0
    results_dir: str | os.PathLike = "results"
    layouts: Sequence[str] | None = None
    options: Mapping | None = None
    dask: Any = None
    n_jobs: int | None = None
    progress: bool = True

    def context(self) -> Context:
        """The run's :class:`~iwmlib.studies.engine.Context`, every input checked (ValueError) and resolved."""
        _check_name(self.name)
        if self.profile not in PROFILES:
            raise ValueError(f"unknown profile {self.profile!r}; use one of: {', '.join(PROFILES)}")
        method = "fast" if self.method is None else self.method
        if method not in METHODS:
            raise ValueError(f"unknown method {method!r}; use one of: {', '.join(METHODS)}")
        if self.params is not None and not isinstance(self.params, VehicleParameters):
            raise ValueError(f"params must be a VehicleParameters, got {type(self.params).__name__}")
        if self.road is not None and not isinstance(self.road, Road):
            raise ValueError(f"road must be a Road, got {type(self.road).__name__}")
        profile = PROFILE_SETTINGS[self.profile]
        return Context(
            name=self.name,
            profile_name=self.profile,
            params=self.params or VehicleParameters(),
            road=self.road or Road(),
            method=method,
            seed=check_seed(self.seed),
            n_jobs=check_jobs(self.n_jobs),
            results_dir=Path(self.results_dir),
            progress=self.progress,
            layouts=check_layouts(self.layouts, profile),
            options=_check_options(self.name, self.options, profile, self.params),
            dask=dask_from_env() if self.dask is None else check_dask(self.dask),
        )

    @classmethod
    def dependency(cls, ctx: Context, name: str) -> RunSpec:
        """The spec of study ``name`` with the (resolved) inputs of the run ``ctx``, its options at their defaults."""
        inputs = (ctx.profile_name, ctx.params, ctx.road, ctx.method, ctx.seed, ctx.results_dir, ctx.layouts)
        return cls(name, *inputs, dask=ctx.dask, n_jobs=ctx.n_jobs, progress=ctx.progress)


def _run(spec: RunSpec) -> tuple[Sequence[AnyRecord], dict[str, str]]:
    """Run (or resume, or read: :func:`~iwmlib.studies.trust.run_or_read`) the run ``spec``, and store it.

    Returns the records and the cache files read (key -> SHA-256).
    """
    ctx = spec.context()
    ctx.results_dir.mkdir(parents=True, exist_ok=True)  # a path that cannot be a directory fails here, not later
    return run_or_read(ctx, CATALOGUE[spec.name].run, lambda name: _run(RunSpec.dependency(ctx, name)))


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
) -> list[AnyRecord]:
    """Run (or resume, or read from the cache) one study.

    Parameters
    ----------
    name : str
        One of :data:`STUDIES`.
    profile, params, road, method, seed, n_jobs, results_dir, progress, layouts, options, dask
        The run, as the attributes of :class:`RunSpec`: profile, vehicle
        [kg, N/m], road, optimiser method and seed, workers, results
        directory, progress bars, layouts, the study's own options (in the
        run key) and a Dask cluster (``IWM_DASK`` by default).

    Returns
    -------
    list of dict
        The study's records, of its record type
        (:data:`~iwmlib.studies.schema.RECORD_TYPES`:
        :class:`~iwmlib.studies.schema.StudyRecord` or an extension of it,
        :class:`~iwmlib.studies.schema.SensitivityRecord` for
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
    inputs: dict[str, Any] = dict(
        params=params, road=road, method=method, seed=seed, results_dir=results_dir, layouts=layouts
    )
    spec = RunSpec(name, profile, **inputs, options=options, dask=dask, n_jobs=n_jobs, progress=progress)
    return list(_run(spec)[0])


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
) -> list[AnyRecord]:
    """Records of the stored run of a study with exactly these inputs (see :func:`run_study`).

    Nothing is computed: the run must have been stored by :func:`run_study`.

    Parameters
    ----------
    name : str
        One of :data:`STUDIES`.
    profile, params, road, method, seed, results_dir, layouts, options
        The run's inputs as given to :func:`run_study` (:class:`RunSpec`).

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
    spec = RunSpec(name, profile, params, road, method, seed, results_dir, layouts, options, n_jobs=1, progress=False)
    ctx = spec.context()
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
    profile, params, road, method, seed, results_dir, layouts, options
        The run's inputs as given to :func:`run_study` (:class:`RunSpec`).

    Returns
    -------
    Path
        The path (the file need not exist).

    Raises
    ------
    ValueError
        For an unknown study or bad inputs.
    """
    spec = RunSpec(name, profile, params, road, method, seed, results_dir, layouts, options, n_jobs=1, progress=False)
    ctx = spec.context()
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
