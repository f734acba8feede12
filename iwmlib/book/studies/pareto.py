"""Figures and tables of the ``pareto`` study (chapter 11): the fronts and their knees.

Re-exported by :mod:`iwmlib.book.plots` (``plots.plot_pareto_fronts``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from ...quantities import INDICES
from ..tables import Table, design_text, fmt, percent

__all__ = ["plot_pareto_fronts", "knee_table"]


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
