"""Tables of the ``bushes`` study (chapter 2, Tables 2 and 3): the damper bushes and the inerter-integrated bushes
against the paper, and what the chapter glues of them.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

from ...paper import PAPER_RESULTS
from ...quantities import INDICES
from ..links import ExplorerLink
from ..numbers import Glue
from ..tables import Row, Table, comparison_table, sci

if TYPE_CHECKING:  # pragma: no cover
    from ..run import Run

__all__ = ["damper_table", "damper_glues", "inerter_table", "inerter_glues"]


def damper_table(optima: Mapping[str, Mapping], run: Run) -> Table:
    """Table 2: the change of Jm [%] with the stator damper, the rotor damper and both, against the paper's.

    Parameters
    ----------
    optima : mapping
        :func:`iwmlib.studies.bushes.bush_optima`.
    run : Run
        The chapter's run (the paper's values where they apply, and its note).
    """
    single, both = run.paper("bushes.damper_single"), run.paper("bushes.damper_both")
    rows = [
        Row(f"change of $J_m$, {what}", paper, optima[key]["improvement"]["Jm"], "%", percent=True)
        for what, paper, key in (
            ("stator damper $G$ only", single, "damper_g"),
            ("rotor damper $Y$ only", single, "damper_y"),
            ("both damper bushes", both, "damper_both"),
        )
    ]
    return comparison_table(
        rows,
        caption="Table 2. Damper bushes optimised for $J_m$ ($J_1$, $J_3$ constrained)",
        note=run.paper_note + " Differences of percentages are in percentage points (pp).",
    )


def damper_glues(optima: Mapping[str, Mapping], run: Run) -> list[Glue]:
    """The change of Jm [%] with both damper bushes (with the paper's, a link, its active constraints) and the
    better single damper's.

    Parameters
    ----------
    optima : mapping
        :func:`iwmlib.studies.bushes.bush_optima`.
    run : Run
        The chapter's run (the paper's values where they apply).
    """
    both, g, y = optima["damper_both"], optima["damper_g"], optima["damper_y"]
    return [
        Glue("damper_both_change", both["improvement"]["Jm"], "%", "optimum"),
        Glue("paper_damper_both", run.paper_text("bushes.damper_both")),
        Glue("damper_single_change", min(g["improvement"]["Jm"], y["improvement"]["Jm"]), "%", "optimum"),
        Glue("damper_both_explorer", ExplorerLink(both)),
        Glue("damper_both_active", ", ".join(both["active_constraints"]) or "none", kind="design"),
    ]


def inerter_table(optima: Mapping[str, Mapping], run: Run) -> Table:
    """Table 3: the change of Jm [%] and Jm [µm] of the best pair of bushes against the paper's, and the change
    with the best inerter-integrated bush at G alone and at Y alone.

    Parameters
    ----------
    optima : mapping
        :func:`iwmlib.studies.bushes.bush_optima`.
    run : Run
        The chapter's run (the paper's values where they apply, and its note).
    """
    pair, jm = optima["pair"], INDICES["Jm"]
    paper_best = run.paper("bushes.inerter_best", "value")
    rows = [
        Row(
            "change of $J_m$, best pair of bushes",
            run.paper("bushes.inerter_best"),
            pair["improvement"]["Jm"],
            "%",
            percent=True,
        ),
        Row(
            "$J_m$, best pair of bushes",
            None if paper_best is None else jm.display(paper_best),
            jm.display(pair["Jm"]),
            jm.display_unit,
        ),
        Row(
            "change of $J_m$, best inerter bush $G$ alone",
            None,
            optima["single_g"]["improvement"]["Jm"],
            "%",
            percent=True,
        ),
        Row(
            "change of $J_m$, best inerter bush $Y$ alone",
            None,
            optima["single_y"]["improvement"]["Jm"],
            "%",
            percent=True,
        ),
    ]
    note = (
        run.paper_note
        + " On a single inerter bush the paper reports: "
        + PAPER_RESULTS["bushes.inerter_single"]["note"]
        + "."
    )
    return comparison_table(rows, caption="Table 3. Inerter-integrated bushes optimised for $J_m$", note=note)


def inerter_glues(optima: Mapping[str, Mapping], run: Run) -> list[Glue]:
    """What chapter 2 glues of the inerter-integrated bushes: links, the changes of Jm [%], the pair's Jm [µm] and
    layouts, and the best single stator bush's layout and stiffness [N/m].

    Parameters
    ----------
    optima : mapping
        :func:`iwmlib.studies.bushes.bush_optima`.
    run : Run
        The chapter's run (the paper's values where they apply).
    """
    pair, single_g, jm = optima["pair"], optima["single_g"], INDICES["Jm"]
    k = single_g["stator_bush"].get("k", float("nan"))
    return [Glue(f"{name}_explorer", ExplorerLink(optima[name])) for name in ("pair", "single_g", "single_y")] + [
        Glue("pair_change", pair["improvement"]["Jm"], "%", "optimum"),
        Glue("paper_pair", run.paper_text("bushes.inerter_best")),
        Glue("pair_Jm", jm.display(pair["Jm"]), jm.display_unit, "optimum"),
        Glue("pair_layouts", f"G = {pair['stator_bush']['layout']}, Y = {pair['rotor_bush']['layout']}", kind="design"),
        Glue("single_g_change", single_g["improvement"]["Jm"], "%", "optimum"),
        Glue("single_y_change", optima["single_y"]["improvement"]["Jm"], "%", "optimum"),
        Glue("single_g_layout", single_g["stator_bush"]["layout"], kind="design"),
        Glue("single_g_k", sci(k), "N/m", "design", number=k),
    ]
