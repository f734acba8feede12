"""The ``bushes`` study (Sec. 3.1, Tables 2-3): minimise Jm over the bushes, J1 and J3 constrained.

Damper bushes (G only, Y only, both), every layout for G alone and for Y alone, and every (G, Y) pair
(screened with a small budget, the best few refined; :func:`~iwmlib.studies.common.bush_records`).
"""

from __future__ import annotations

from collections.abc import Sequence

from .common import Dependency, Study, bush_records
from .engine import Context
from .records import BUSHES, best_damper, best_pair, best_single
from .schema import StudyRecord
from .summary import summary_row

__all__ = ["STUDY", "run_bushes", "summarise_bushes"]


def run_bushes(ctx: Context, dependency: Dependency) -> list[StudyRecord]:
    """The ``bushes`` study's records (see the module docstring).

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
        The damper, single-bush and bush-pair records.
    """
    return bush_records(ctx, lambda lay: ctx.problem("Jm", lay))


def _maybe(query, *args) -> dict | None:
    try:
        return query(*args)
    except ValueError:
        return None


def summarise_bushes(records: Sequence[StudyRecord]) -> list[dict]:
    """Damper bushes (each, both), the best inerter bush alone at G and at Y, the best pair.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``bushes`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    list of dict
        Summary rows (:func:`summary_row`).
    """
    rows = []
    for label, slots, paper in (
        ("damper G", ("stator_bush",), "bushes.damper_single"),
        ("damper Y", ("rotor_bush",), "bushes.damper_single"),
        ("damper G+Y", BUSHES, "bushes.damper_both"),
    ):
        rec = _maybe(best_damper, records, slots)
        if rec:
            rows.append(summary_row(label, rec, paper))
    for label, slot in (("best inerter G", "stator_bush"), ("best inerter Y", "rotor_bush")):
        rec = _maybe(best_single, records, slot)
        if rec:
            rows.append(summary_row(label, rec, "bushes.inerter_single"))
    rec = _maybe(best_pair, records)
    if rec:
        rows.append(summary_row("best bush pair", rec, "bushes.inerter_best"))
    return rows


#: The study's entry of :data:`~iwmlib.studies.catalogue.CATALOGUE`.
STUDY = Study("bushes", run_bushes, summarise_bushes, "bushes for Jm (Sec. 3.1, Tables 2-3)")


__all__ += ["bush_optima"]


def bush_optima(records: Sequence[dict]) -> dict[str, dict]:
    """The optima of the ``bushes`` study that chapter 2 reports (Tables 2 and 3).

    Parameters
    ----------
    records : sequence of dict
        Records of the ``bushes`` study (:func:`iwmlib.studies.run_study`).

    Returns
    -------
    dict
        ``damper_g``, ``damper_y``, ``damper_both``: the best damper at the
        stator bush G, at the rotor bush Y, at both (:func:`best_damper`);
        ``single_g``, ``single_y``: the best inerter-integrated bush at G
        alone, at Y alone (:func:`best_single`); ``pair``: the best pair of
        bush layouts (:func:`best_pair`).

    Raises
    ------
    ValueError
        If one of them has no feasible record.
    """
    return {
        "damper_g": best_damper(records, ["stator_bush"]),
        "damper_y": best_damper(records, ["rotor_bush"]),
        "damper_both": best_damper(records, ["stator_bush", "rotor_bush"]),
        "single_g": best_single(records, "stator_bush"),
        "single_y": best_single(records, "rotor_bush"),
        "pair": best_pair(records),
    }
