"""Tables of the ``strut`` study (chapter 4, Table 5): the damper strut and the best strut layout for J1 and for J3
against the paper, every layout's optimum, and what the chapter glues of them.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

from ...paper import PAPER_RESULTS
from ...studies.records import best, case_label
from ..links import ExplorerLink
from ..numbers import Glue
from ..tables import Row, Table, comparison_table, results_table

if TYPE_CHECKING:  # pragma: no cover
    from ..run import Run

__all__ = ["strut_optima", "strut_glues", "strut_table", "strut_designs_table", "layout_tables"]

#: The strut's objectives, in the order of the chapter.
OBJECTIVES = ("J1", "J3")


def strut_optima(records: Sequence[Mapping]) -> tuple[dict[str, Mapping], dict[str, Mapping]]:
    """The best strut of any layout and the best damper strut (I-1), for J1 and for J3.

    Parameters
    ----------
    records : sequence of dict
        The records of the ``strut`` study.

    Returns
    -------
    best, damper : dict
        Objective (``"J1"``, ``"J3"``) -> its record.
    """
    damper = {"case": case_label({"strut": "I-1"})}
    return (
        {obj: best(records, objective=obj) for obj in OBJECTIVES},
        {obj: best(records, objective=obj, where=damper) for obj in OBJECTIVES},
    )


def strut_glues(best: Mapping[str, Mapping], damper: Mapping[str, Mapping]) -> list[Glue]:
    """What chapter 4 glues, per objective: the change [%] with the best strut, its link and layout, the change
    [%] with the damper strut and the best strut's active constraints.

    Parameters
    ----------
    best, damper : mapping
        Objective -> the best strut's record, and the damper strut's (:func:`strut_optima`).
    """
    glues = []
    for obj in OBJECTIVES:
        glues += [
            Glue(f"best_{obj}_change", best[obj]["improvement"][obj], "%", "optimum"),
            Glue(f"best_{obj}_explorer", ExplorerLink(best[obj])),
            Glue(f"best_{obj}_layout", best[obj]["strut"]["layout"], kind="design"),
            Glue(f"damper_{obj}_change", damper[obj]["improvement"][obj], "%", "optimum"),
            Glue(f"active_{obj}", ", ".join(best[obj]["active_constraints"]) or "none", kind="design"),
        ]
    return glues


def strut_table(best: Mapping[str, Mapping], damper: Mapping[str, Mapping], run: Run) -> Table:
    """Table 5: the change of J1 and of J3 [%] with the damper strut and with the best strut against the paper's,
    and the change of Jm [%] with the best strut for each.

    Parameters
    ----------
    best, damper : mapping
        Objective -> the best strut's record, and the damper strut's (:func:`strut_optima`).
    run : Run
        The chapter's run (the paper's values where they apply, and its note).
    """
    rows = []
    for obj in OBJECTIVES:
        sym = f"$J_{obj[1:]}$"
        layout = best[obj]["strut"]["layout"]
        rows += [
            Row(f"change of {sym}, damper strut (I-1)", run.paper("strut.damper"), damper[obj]["improvement"][obj],
                "%", percent=True),
            Row(f"change of {sym}, best strut ({layout})", run.paper(f"strut.{obj}"), best[obj]["improvement"][obj],
                "%", percent=True),
            Row(f"change of $J_m$ with the best strut for {sym}", None, best[obj]["improvement"]["Jm"], "%",
                percent=True),
        ]  # fmt: skip
    note = (
        run.paper_note
        + " The paper reports no numbers for the strut alone, only: J1: "
        + PAPER_RESULTS["strut.J1"]["note"]
        + "; J3: "
        + PAPER_RESULTS["strut.J3"]["note"]
        + ". Its layout numbers need not match this project's."
    )
    return comparison_table(rows, caption="Table 5. The strut optimised for $J_1$ and for $J_3$", note=note)


def strut_designs_table(best: Mapping[str, Mapping], damper: Mapping[str, Mapping]) -> Table:
    """Table 5's designs: the damper strut and the best strut for J1, then for J3.

    Parameters
    ----------
    best, damper : mapping
        Objective -> the best strut's record, and the damper strut's (:func:`strut_optima`).
    """
    return results_table(
        [damper["J1"], best["J1"], damper["J3"], best["J3"]],
        labels=["damper strut, $J_1$", "best strut, $J_1$", "damper strut, $J_3$", "best strut, $J_3$"],
        slots=["strut"],
        caption="Table 5, designs",
    )


def layout_tables(records: Sequence[Mapping]) -> list[Table]:
    """Every strut layout's optimum for J1, then for J3, each table best first.

    Parameters
    ----------
    records : sequence of dict
        The records of the ``strut`` study.
    """
    return [
        results_table(
            sorted((r for r in records if r["objective"] == obj), key=lambda r: r[obj]),
            slots=["strut"],
            show_case=False,
            caption=f"Every strut layout, optimised for $J_{obj[1:]}$",
        )
        for obj in OBJECTIVES
    ]
