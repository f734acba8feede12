"""Figures and tables of the ``pareto`` study (chapter 11): the fronts and their knees, and what the chapter glues
of them.

The figure is re-exported by :mod:`iwmlib.book.plots` (``plots.plot_pareto_fronts``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from ...quantities import INDICES
from ...studies.records import PARETO_ALL, PARETO_FRONTS, PARETO_STRUT, best, pareto_front
from ..links import ExplorerLink
from ..numbers import Glue
from ..tables import Table, design_text, fmt, percent

__all__ = ["plot_pareto_fronts", "knee_table", "front_optima", "front_glues"]

#: The design sets of the fronts and their short names in the glue names.
DESIGN_SETS = {PARETO_ALL: "all", PARETO_STRUT: "strut"}


def plot_pareto_fronts(
    records: Sequence[Mapping],
    fronts: Mapping[str, tuple[str, str, str]],
    design_sets: Sequence[str],
    optima: Mapping[str, Sequence[tuple[str, Mapping]]] | None = None,
    relaxation: Sequence[Mapping] = (),
    figsize=None,
):
    """The fronts of the ``pareto`` study, one panel per design set and front.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``pareto`` study.
    fronts : mapping
        Front name -> (minimised index, epsilon index, held index)
        (:data:`iwmlib.studies.records.PARETO_FRONTS`).
    design_sets : sequence of str
        Rows of panels (``"all parameters"``, ``"strut"``).
    optima : mapping of str to list of (label, record), optional
        Single-objective optima drawn on each row's panels (by design set).
    relaxation : sequence of dict
        Records of the ``relaxation`` study (the paper's Figure 5 points),
        drawn on the strut panels whose axes they share.

    Returns
    -------
    matplotlib Figure
        Nondominated designs joined by a line, dominated ones in grey, the knee starred.
    """
    import matplotlib.pyplot as plt

    optima = optima or {}
    nrows, ncols = len(design_sets), len(fronts)
    fig, axes = plt.subplots(nrows, ncols, figsize=figsize or (4.2 * ncols, 3.6 * nrows), squeeze=False)
    markers = "osD^v"
    for r, design_set in enumerate(design_sets):
        for c, (front, (x, y, held)) in enumerate(fronts.items()):
            ax = axes[r][c]
            qx, qy = INDICES[x], INDICES[y]
            mine = [rec for rec in records if rec.get("front") == front and rec.get("design_set") == design_set]
            top = sorted((rec for rec in mine if rec["nondominated"]), key=lambda rec: rec[x])
            rest = [rec for rec in mine if not rec["nondominated"] and rec["feasible"]]
            ax.plot(
                [qx.display(q[x]) for q in rest], [qy.display(q[y]) for q in rest], ".", color="0.7", label="dominated"
            )
            ax.plot(
                [qx.display(q[x]) for q in top],
                [qy.display(q[y]) for q in top],
                "o-",
                ms=3.5,
                lw=1.2,
                label=f"front ({len(top)} designs)",
            )
            for q in top:
                if q["knee"]:
                    ax.plot(qx.display(q[x]), qy.display(q[y]), "*", ms=14, color="tab:red", label="knee")
            if design_set == "strut":
                curve = [q for q in relaxation if q.get("objective") == x and "Jm" == y]
                if curve:
                    ax.plot(
                        [qx.display(q[x]) for q in curve],
                        [qy.display(q[y]) for q in curve],
                        "x",
                        color="k",
                        ms=6,
                        label="paper's relaxation (Fig. 5)",
                    )
            for (label, rec), marker in zip(optima.get(design_set, ()), markers):
                ax.plot(qx.display(rec[x]), qy.display(rec[y]), marker, mfc="none", ms=9, mew=1.5, label=label)
            if mine:
                d = mine[0]["default"]
                ax.plot(qx.display(d[x]), qy.display(d[y]), "P", color="0.3", ms=8, label="default")
            ax.set_xlabel(f"${qx.tex}$ [{qx.display_unit}]")
            ax.set_ylabel(f"${qy.tex}$ [{qy.display_unit}]")
            if y == "Jm":
                ax.set_yscale("log")
            ax.set_title(f"{design_set}: {front}, ${INDICES[held].tex}$ held", fontsize=10)
            ax.legend(fontsize=6.5)
    fig.tight_layout()
    return fig


def knee_table(records: Sequence[Mapping], caption: str = "", note: str = "") -> Table:
    """The knee design of each front of the ``pareto`` study: its two indices, their changes, the design."""
    header = ["design set", "front", "held", "knee: minimised index", "knee: constrained index", "design"]
    rows = []
    for rec in records:
        if not rec.get("knee"):
            continue
        x, y, held = rec["minimised"], rec["epsilon_index"], rec["held"]
        cells = [
            f"${INDICES[i].tex}$ = {fmt(INDICES[i].display(rec[i]))} {INDICES[i].display_unit} "
            f"({percent(rec['improvement'][i])})"
            for i in (x, y)
        ]
        rows.append([rec["design_set"], rec["front"], f"${INDICES[held].tex}$", *cells, design_text(rec)])
    return Table(header, rows, caption, note, "llllll")


def front_optima(every: Sequence[Mapping], strut: Sequence[Mapping]) -> dict[str, list[tuple[str, Mapping]]]:
    """The single-objective optima the fronts' figure marks: the J1 and J3 optima of every parameter (chapter 6)
    and of the strut alone (chapter 4), design set -> (label, record) pairs.

    Parameters
    ----------
    every, strut : sequence of dict
        The records of the ``all`` and ``strut`` studies.
    """
    return {
        PARETO_ALL: [(f"{i} optimum (Ch. 6)", best(every, objective=i)) for i in ("J1", "J3")],
        PARETO_STRUT: [(f"{i} optimum (Ch. 4)", best(strut, objective=i)) for i in ("J1", "J3")],
    }


def front_glues(records: Sequence[Mapping]) -> list[Glue]:
    """What chapter 11 glues of each front (``<set>_<front>_...``, e.g. ``all_J1_Jm_n``): its size, the best change
    [%] of each index at its two ends and the other index's change there, its knee (link and both changes [%]);
    then the smallest and largest front size.

    Parameters
    ----------
    records : sequence of dict
        The records of the ``pareto`` study.
    """
    glues, sizes = [], []
    for design_set, short in DESIGN_SETS.items():
        for front, (x, y, _) in PARETO_FRONTS.items():
            top = pareto_front(records, front, design_set)
            sizes.append(len(top))
            key = f"{short}_{front.replace('-', '_')}"
            at_knee = next(r for r in top if r["knee"])
            glues += [
                Glue(f"{key}_n", len(top), kind="design"),
                Glue(f"{key}_x_best", top[0]["improvement"][x], "%", "optimum"),
                Glue(f"{key}_y_best", top[-1]["improvement"][y], "%", "optimum"),
                Glue(f"{key}_y_at_x_best", top[0]["improvement"][y], "%", "design"),
                Glue(f"{key}_x_at_y_best", top[-1]["improvement"][x], "%", "design"),
                Glue(f"{key}_knee_explorer", ExplorerLink(at_knee)),
                Glue(f"{key}_knee_x", at_knee["improvement"][x], "%", "design"),
                Glue(f"{key}_knee_y", at_knee["improvement"][y], "%", "design"),
            ]
    return glues + [
        Glue("front_min_size", min(sizes), kind="design"),
        Glue("front_max_size", max(sizes), kind="design"),
    ]
