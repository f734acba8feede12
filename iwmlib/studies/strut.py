"""The ``strut`` study (Sec. 4.1, Table 5): every strut layout, damper bushes, for J1 and for J3."""

from __future__ import annotations

from collections.abc import Sequence

from .common import Dependency, Study
from .engine import Context, default_record, start_point
from .records import GROUP_STRUT, STAGE_FULL, case_label, find_best
from .schema import StudyRecord
from .summary import summary_row

__all__ = ["STUDY", "run_strut", "summarise_strut"]


def run_strut(ctx: Context, dependency: Dependency) -> list[StudyRecord]:
    """The ``strut`` study's records (see the module docstring).

    Parameters
    ----------
    ctx : Context
        The run (:class:`~iwmlib.studies.engine.Context`): vehicle, road,
        method, seed, layouts, options, cache and workers.
    dependency : callable
        ``dependency(name) -> records``: the records of study ``name`` with
        the same inputs (the catalogue runs or reads them); unused: the study depends on no other.

    Returns
    -------
    list of dict
        One record per objective (J1, J3) and strut layout.
    """
    default = default_record()
    tasks = []
    for objective in ("J1", "J3"):
        for strut in ctx.layouts:
            problem = ctx.problem(objective, {"strut": strut})
            labels = {"case": case_label({"strut": strut}), "group": GROUP_STRUT, "stage": STAGE_FULL}
            tasks.append(ctx.task(labels, problem, ctx.profile.budget, [start_point(problem, [default])]))
    return ctx.run(tasks, "strut layouts")


def summarise_strut(records: Sequence[StudyRecord]) -> list[dict]:
    """The damper strut and the best strut layout, for J1 and for J3.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``strut`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    list of dict
        Summary rows (:func:`summary_row`).
    """
    rows = []
    for objective in ("J1", "J3"):
        rec = find_best(records, objective=objective, where={"case": case_label({"strut": "I-1"})})
        if rec:
            rows.append(summary_row(f"damper strut, {objective}", rec, "strut.damper"))
        rec = find_best(records, objective=objective)
        if rec:
            rows.append(summary_row(f"best strut, {objective}", rec, f"strut.{objective}"))
    return rows


#: The study's entry of :data:`~iwmlib.studies.catalogue.CATALOGUE`.
STUDY = Study("strut", run_strut, summarise_strut, "strut layouts for J1 and J3 (Sec. 4.1, Table 5)")
