"""The ``jm_all`` study (Sec. 3.2, Table 4): all parameters at once, for Jm.

The three best bush pairs of ``bushes``, each with every strut layout.
"""

from __future__ import annotations

from collections.abc import Sequence

from .common import Dependency, Study, all_parameter_records
from .engine import Context
from .records import find_best
from .schema import StudyRecord
from .summary import summary_row

__all__ = ["STUDY", "run_jm_all", "summarise_jm_all"]


def run_jm_all(ctx: Context, dependency: Dependency) -> list[StudyRecord]:
    """The ``jm_all`` study's records (see the module docstring).

    Parameters
    ----------
    ctx : Context
        The run (:class:`~iwmlib.studies.engine.Context`): vehicle, road,
        method, seed, layouts, options, cache and workers.
    dependency : callable
        ``dependency(name) -> records``: the records of study ``name`` with
        the same inputs (the catalogue runs or reads them); here ``bushes``.

    Returns
    -------
    list of dict
        One record per bush-pair rank and strut layout.
    """
    return all_parameter_records(ctx, dependency("bushes"), lambda lay: ctx.problem("Jm", lay))


def summarise_jm_all(records: Sequence[StudyRecord]) -> list[dict]:
    """The best all-parameter design for Jm.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``jm_all`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    list of dict
        Summary rows (:func:`summary_row`).
    """
    rec = find_best(records, objective="Jm")
    return [summary_row("all parameters", rec, "jm_all.best")] if rec else []


#: The study's entry of :data:`~iwmlib.studies.catalogue.CATALOGUE`.
STUDY = Study("jm_all", run_jm_all, summarise_jm_all, "all parameters for Jm (Sec. 3.2, Table 4)", depends=("bushes",))
