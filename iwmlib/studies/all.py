"""The ``all`` study (Sec. 4.3, Table 6): strut and both bushes at once, for J1 and for J3.

Every strut-and-bush triple is screened, a shortlist of those close to the best optimised again and the
best few refined (the profile's ``all_stages``); each starts from the ``strut`` optimum of its strut
layout and the ``bushes`` optimum of its bush pair.
"""

from __future__ import annotations

from collections.abc import Sequence

from .common import Dependency, Study
from .engine import Context, default_record, staged, start_point
from .records import GROUP_ALL, best_by_pair, case_label, find_best
from .schema import StudyRecord
from .summary import summary_row

__all__ = ["STUDY", "run_all", "summarise_all"]


def run_all(ctx: Context, dependency: Dependency) -> list[StudyRecord]:
    """The ``all`` study's records (see the module docstring).

    Parameters
    ----------
    ctx : Context
        The run (:class:`~iwmlib.studies.engine.Context`): vehicle, road,
        method, seed, layouts, options, cache and workers.
    dependency : callable
        ``dependency(name) -> records``: the records of study ``name`` with
        the same inputs (the catalogue runs or reads them); here ``bushes``, ``strut``.

    Returns
    -------
    list of dict
        The staged records of every objective and layout triple.
    """
    pair_best = best_by_pair(dependency("bushes"))
    strut = dependency("strut")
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


def summarise_all(records: Sequence[StudyRecord]) -> list[dict]:
    """The best all-parameter design for J1 and for J3.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``all`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    list of dict
        Summary rows (:func:`summary_row`).
    """
    rows = []
    for objective in ("J1", "J3"):
        rec = find_best(records, objective=objective)
        if rec:
            rows.append(summary_row(f"all parameters, {objective}", rec, f"all.{objective}"))
    return rows


#: The study's entry of :data:`~iwmlib.studies.catalogue.CATALOGUE`.
STUDY = Study(
    "all",
    run_all,
    summarise_all,
    "all parameters for J1 and J3 (Sec. 4.3, Table 6)",
    depends=("bushes", "strut"),
)
