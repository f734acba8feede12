"""Tables of the ``all`` study (chapter 6, Table 6): every parameter optimised for J1 and for J3 against the paper
and against the strut alone, the best combinations, and what the chapter glues of them.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

from ...quantities import INDICES, SLOTS
from ...studies.records import best, relaxation_reach
from ..links import ExplorerLink
from ..numbers import Glue
from ..plots.labels import design_label
from ..tables import Row, Table, comparison_table, results_table

if TYPE_CHECKING:  # pragma: no cover
    from ..run import Run

__all__ = ["all_optima", "all_glues", "all_table", "all_designs_table", "combination_tables"]

#: The objectives of the chapter, in its order.
OBJECTIVES = ("J1", "J3")


def all_optima(records: Sequence[Mapping]) -> dict[str, Mapping]:
    """The best design of every parameter for J1 and for J3.

    Parameters
    ----------
    records : sequence of dict
        The records of the ``all`` study.

    Returns
    -------
    dict
        Objective (``"J1"``, ``"J3"``) -> its record.
    """
    return {obj: best(records, objective=obj) for obj in OBJECTIVES}


def all_glues(optima: Mapping[str, Mapping], run: Run) -> list[Glue]:
    """What chapter 6 glues, per objective: the optimum (in SI units), its change [%], the change of Jm [%] it
    brings, its layouts, its link and the paper's change.

    Parameters
    ----------
    optima : mapping
        Objective -> its best record (:func:`all_optima`).
    run : Run
        The chapter's run (the paper's values where they apply).
    """
    glues = []
    for obj in OBJECTIVES:
        rec = optima[obj]
        glues += [
            Glue(f"best_{obj}", rec[obj], INDICES[obj].unit, "optimum"),
            Glue(f"change_{obj}", rec["improvement"][obj], "%", "optimum"),
            Glue(f"jm_change_{obj}", rec["improvement"]["Jm"], "%", "design"),
            Glue(f"layouts_{obj}", design_label(rec), kind="design"),
            Glue(f"best_{obj}_explorer", ExplorerLink(rec)),
            Glue(f"paper_{obj}", run.paper_text(f"all.{obj}")),
        ]
    return glues


def all_table(
    optima: Mapping[str, Mapping], strut: Sequence[Mapping], relaxation: Sequence[Mapping], run: Run
) -> Table:
    """Table 6: the optimum of J1 and of J3 and its change [%] against the paper's, with the change [%] the strut
    alone reaches (chapter 4) and, where the relaxation study removed it, without the Jm constraint (chapter 5).

    Parameters
    ----------
    optima : mapping
        Objective -> its best record (:func:`all_optima`).
    strut, relaxation : sequence of dict
        The records of the ``strut`` and ``relaxation`` studies.
    run : Run
        The chapter's run (the paper's values where they apply, and its note).
    """
    rows = []
    for obj in OBJECTIVES:
        sym, rec = f"$J_{obj[1:]}$", optima[obj]
        rows.append(
            Row(f"{sym}, all parameters", run.paper(f"all.{obj}", "value"), rec[obj], INDICES[obj].display_unit)
        )
        rows.append(
            Row(f"change of {sym}, all parameters", run.paper(f"all.{obj}"), rec["improvement"][obj], "%", percent=True)
        )
        strut_only = best(strut, objective=obj)
        rows.append(
            Row(f"change of {sym}, strut only (Chapter 4)", None, strut_only["improvement"][obj], "%", percent=True)
        )
        removed = relaxation_reach(relaxation, obj)["removed"]
        if removed:
            rows.append(Row(f"change of {sym}, strut only, Jm constraint removed (Chapter 5)", None,
                            removed["improvement"][obj], "%", percent=True))  # fmt: skip
    return comparison_table(
        rows, caption="Table 6. All parameters optimised for $J_1$ and for $J_3$", note=run.paper_note
    )  # fmt: skip


def all_designs_table(optima: Mapping[str, Mapping]) -> Table:
    """Table 6's designs: the best for J1 and the best for J3, every location.

    Parameters
    ----------
    optima : mapping
        Objective -> its best record (:func:`all_optima`).
    """
    return results_table(
        [optima["J1"], optima["J3"]],
        labels=["best for $J_1$", "best for $J_3$"],
        slots=SLOTS,
        caption="Table 6, designs",
    )


def combination_tables(records: Sequence[Mapping]) -> list[Table]:
    """The best combinations of layouts for J1, then for J3 (up to eight each, best first).

    Parameters
    ----------
    records : sequence of dict
        The records of the ``all`` study.
    """
    return [
        results_table(
            sorted((r for r in records if r["objective"] == obj), key=lambda r: r[obj])[:8],
            slots=SLOTS,
            show_stage=True,
            show_case=False,
            caption=f"Best combinations for $J_{obj[1:]}$ (up to eight)",
        )
        for obj in OBJECTIVES
    ]
