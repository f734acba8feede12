"""The ``relaxation`` study (Sec. 4.2, Figure 5): the Jm limit raised.

The best strut layout of ``strut`` for J1 and for J3, the Jm limit raised 0 %, 5 %, ..., 100 %, and removed
(the profile's ``relaxations``).
"""

from __future__ import annotations

from collections.abc import Sequence

from .common import Dependency, Study
from .engine import Context, start_point
from .records import GROUP_RELAXATION, STAGE_FULL, best, case_label, relaxation_curve
from .schema import StudyRecord
from .summary import summary_row

__all__ = ["STUDY", "run_relaxation", "summarise_relaxation"]


def run_relaxation(ctx: Context, dependency: Dependency) -> list[StudyRecord]:
    """The ``relaxation`` study's records (see the module docstring).

    Parameters
    ----------
    ctx : Context
        The run (:class:`~iwmlib.studies.engine.Context`): vehicle, road,
        method, seed, layouts, options, cache and workers.
    dependency : callable
        ``dependency(name) -> records``: the records of study ``name`` with
        the same inputs (the catalogue runs or reads them); here ``strut``.

    Returns
    -------
    list of dict
        One record per objective (J1, J3) and relaxation.
    """
    strut = dependency("strut")
    tasks = []
    for objective in ("J1", "J3"):
        start = best(strut, objective=objective)
        lay = {"strut": start["strut"]["layout"]}
        for relaxation in ctx.profile.relaxations:
            problem = ctx.problem(objective, lay, relaxation)
            labels = {"case": case_label(lay), "group": GROUP_RELAXATION, "stage": STAGE_FULL}
            tasks.append(ctx.task(labels, problem, ctx.profile.budget, [start_point(problem, [start])]))
    return ctx.run(tasks, "Jm relaxation")


def summarise_relaxation(records: Sequence[StudyRecord]) -> list[dict]:
    """Every point of the two relaxation curves.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``relaxation`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    list of dict
        Summary rows (:func:`summary_row`).
    """
    rows = []
    for objective in ("J1", "J3"):
        for rec in relaxation_curve(records, objective):
            relax = rec["relaxation"]
            label = "removed" if relax is None else f"{100 * relax:.0f} %"
            paper = f"relaxation.{objective}" if relax is None else None
            rows.append(summary_row(f"{objective}, Jm limit {label}", rec, paper))
    return rows


#: The study's entry of :data:`~iwmlib.studies.catalogue.CATALOGUE`.
STUDY = Study(
    "relaxation", run_relaxation, summarise_relaxation, "Jm limit relaxed (Sec. 4.2, Fig. 5)", depends=("strut",)
)
