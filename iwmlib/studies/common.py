"""What a study is (:class:`Study`) and the helpers several studies share.

The bush and all-parameter optimisations (:func:`bush_records`,
:func:`all_parameter_records`) serve ``bushes``, ``jm_all`` and
``fullband``; the ``comfort`` option (:func:`check_comfort`,
:data:`PARETO_FREE`) serves ``pareto`` and ``robustness``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from ..optimise import Problem
from ..parameters import VehicleParameters
from .engine import Context, default_record, staged, start_point
from .profiles import Profile
from .records import (
    BUSHES,
    COMFORT_INDICES,
    GROUP_DAMPER,
    GROUP_PAIR,
    GROUP_SINGLE,
    STAGE_FULL,
    best_by_pair,
    case_label,
    pair_rank_group,
)
from .schema import AnyRecord, StudyRecord, index_value

__all__ = ["Study", "Dependency", "PARETO_FREE", "bush_records", "all_parameter_records", "check_comfort"]


#: ``dependency(name) -> records``: the records of another study with the same inputs (given to each
#: study's run function by :func:`iwmlib.studies.catalogue.run_study`).
Dependency = Callable[[str], list[StudyRecord]]


@dataclass(frozen=True)
class Study:
    """One study of the catalogue.

    Attributes
    ----------
    name : str
        Name used by :func:`~iwmlib.studies.catalogue.run_study` and ``iwm optimise``.
    run : callable
        ``run(ctx, dependency) -> records``: the study's run function;
        ``dependency(name)`` gives the records of another study with the same
        inputs (:data:`Dependency`).
    summary : callable
        ``summary(records) -> rows`` (rows of :func:`iwmlib.studies.summary.summary_row`).
    description : str
        What it does, and where in the paper.
    options : callable, optional
        ``options(given, profile, params) -> resolved``: checks the study's own
        options (:func:`~iwmlib.studies.catalogue.run_study`'s ``options``) and fills in their
        defaults; the resolved options enter the run key. None: the study
        takes no options.
    beyond_paper : bool
        True for a study the paper does not make (its chapter is in the
        book's part "Beyond the paper").
    depends : tuple of str
        The studies whose records it reads (run first, with the same inputs).
    """

    name: str
    run: Callable[[Context, Dependency], Sequence[AnyRecord]]
    summary: Callable[[Any], list[dict]]
    description: str
    options: Callable[[Mapping, Profile, VehicleParameters | None], dict] | None = None
    beyond_paper: bool = False
    depends: tuple[str, ...] = ()


#: Limit factor that frees an index in effect (10^6 times its default) in the ``pareto`` study.
PARETO_FREE = 1e6


def bush_records(ctx: Context, problem_of: Callable[[Mapping[str, str]], Problem], what: str = "") -> list[StudyRecord]:
    """Optimise the bushes (damper bushes, single inerter bushes, every pair), problem ``problem_of(layouts)``.

    Parameters
    ----------
    ctx : Context
        The run (:class:`~iwmlib.studies.engine.Context`).
    problem_of : callable
        ``problem_of(layouts) -> Problem`` of a layout at each bush.
    what : str, default ""
        Prefix of the progress bars' descriptions.

    Returns
    -------
    list of dict
        The damper and single-bush records, then the staged records of every pair.
    """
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


def all_parameter_records(
    ctx: Context, bushes: Sequence[StudyRecord], problem_of: Callable[[Mapping[str, str]], Problem], what: str = ""
) -> list[StudyRecord]:
    """Every strut layout with each of the three best bush pairs of ``bushes`` (by their objective).

    Parameters
    ----------
    ctx : Context
        The run (:class:`~iwmlib.studies.engine.Context`).
    bushes : sequence of dict
        Records of the bushes (:func:`bush_records`).
    problem_of : callable
        ``problem_of(layouts) -> Problem`` of a layout at each location.
    what : str, default ""
        Prefix of the progress bar's description.

    Returns
    -------
    list of dict
        One record per bush-pair rank and strut layout.
    """
    objective = problem_of({"strut": "I-1"}).objective
    pairs = sorted(best_by_pair(bushes, GROUP_PAIR, objective).values(), key=lambda rec: index_value(rec, objective))[
        :3
    ]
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


def check_comfort(options: Mapping, study: str, known: Sequence[str] = ()) -> dict:
    """The ``comfort`` option (the comfort index, J1 or J1_Wk): checked; other options must be in ``known``.

    Parameters
    ----------
    options : mapping
        The study's options as given.
    study : str
        The study's name (for the error message).
    known : sequence of str, default ()
        The study's other options.

    Returns
    -------
    dict
        ``{"comfort": index}``, or {} for J1 (the default, so it is not in the run key).

    Raises
    ------
    ValueError
        For an unknown option or comfort index.
    """
    unknown = [key for key in options if key not in ("comfort", *known)]
    if unknown:
        names = ", ".join(("comfort", *known))
        raise ValueError(f"unknown option {unknown[0]!r} of study {study!r}; its options: {names}")
    comfort = options.get("comfort", "J1")
    if comfort not in COMFORT_INDICES:
        raise ValueError(f"comfort must be one of {', '.join(COMFORT_INDICES)}, got {comfort!r}")
    return {"comfort": comfort} if comfort != "J1" else {}
