"""Figures of the ``sensitivity`` study (chapter 7): the paper's Figures 6 and 7; the worst cases against the
paper's, and what the chapter glues of them.

The figures are re-exported by :mod:`iwmlib.book.plots` (``plots.sensitivity_panels``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ...paper import PAPER_RESULTS
from ...quantities import ELEMENT_NAMES, INDICES, SLOT_SYMBOLS
from ..links import ExplorerLink
from ..numbers import Glue
from ..tables import Row, Table, comparison_table

__all__ = ["plot_sensitivity", "sensitivity_panels", "setting_glues", "worst_case_glues", "worst_case_table"]

#: The designs the study varies (its cases) and how the chapter names them.
CASE_NAMES = {
    "strut-J1": "strut, best $J_1$ design",
    "strut-J3": "strut, best $J_3$ design",
    "G-Jm": "stator bush $G$, best $J_m$ design",
    "Y-Jm": "rotor bush $Y$, best $J_m$ design",
}

#: What the chapter glues when the paper's numbers do not apply.
NOT_COMPARABLE = "not comparable with this run's elements and span"


def _axis_element(record: Mapping, axis: int) -> str | None:
    """The element varied along grid axis ``axis`` (0 rows, 1 columns), or None."""
    elements = list(record.get("elements", ["c", "b"])) + [None]
    return elements[axis]


def plot_sensitivity(record: Mapping, ax=None, *, unit_scale: float = 1.0, unit: str = "", title: str = ""):
    """Contours of an index over the factors of two elements (the paper's Figures 6 and 7).

    Parameters
    ----------
    record : dict
        A record of the ``sensitivity`` study (rows: ``elements[0]``,
        columns: ``elements[1]``).
    ax : matplotlib Axes, optional
    unit_scale, unit : float, str
        Display scale and unit of the index (e.g. 1e6, "µm" for Jm).

    Returns
    -------
    matplotlib Axes
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(4.8, 3.9))
    grid = np.asarray(record["grid"], dtype=float) * unit_scale
    rows = 100 * (np.asarray(record["row_factors"]) - 1)
    cols = 100 * (np.asarray(record["column_factors"]) - 1)
    labels = [f"{ELEMENT_NAMES.get(_axis_element(record, i) or '', '-')} change [%]" for i in (0, 1)]
    sym = f"$J_{record['index'][1:]}$"
    if grid.shape[0] > 1 and grid.shape[1] > 1:
        cs = ax.contourf(cols, rows, grid, levels=14, cmap="viridis")
        lines = ax.contour(cols, rows, grid, levels=7, colors="white", linewidths=0.6)
        ax.clabel(lines, fontsize=7, fmt="%.4g")
        bar = ax.figure.colorbar(cs, ax=ax)
        bar.set_label(f"{sym} [{unit}]")
        ax.set_xlabel(labels[1])
        ax.set_ylabel(labels[0])
    else:  # one element only (or the absorber lacks the other): a line
        x, y, label = (cols, grid[0], labels[1]) if grid.shape[0] == 1 else (rows, grid[:, 0], labels[0])
        ax.plot(x, y, "o-")
        ax.set_xlabel(label)
        ax.set_ylabel(f"{sym} [{unit}]")
        ax.plot([0], [record["optimum"] * unit_scale], "x", color="red", ms=10, mew=2.5, label="optimum")
        ax.set_title(title)
        return ax
    ax.plot([0], [0], "x", color="red", ms=10, mew=2.5, label="optimum")
    ax.set_title(title)
    return ax


def sensitivity_panels(records: Mapping[str, Mapping], cases: Sequence[str], letters: str = "ab"):
    """Figures 6 and 7: :func:`plot_sensitivity` of each case of the sensitivity study, side by side.

    Parameters
    ----------
    records : mapping of case to record
        Records of the ``sensitivity`` study by their ``case``.
    cases : sequence of str
        The cases to draw (e.g. ``["strut-J1", "strut-J3"]``).
    letters : str
        Panel letters.
    """
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(cases), figsize=(4.6 * len(cases), 3.9))
    for ax, case, letter in zip(np.atleast_1d(axes), cases, letters):
        rec = records[case]
        quantity = INDICES[rec["index"]]
        slot = rec["slot"]
        varied = (
            " and ".join(
                ELEMENT_NAMES[element] for element, factors in rec["element_factors"].items() if len(factors) > 1
            )
            or "nothing varied"
        )
        title = f"({letter}) ${quantity.tex}$: {varied} of ${SLOT_SYMBOLS[slot]}$ ({rec[slot]['layout']})"
        plot_sensitivity(rec, ax, unit_scale=quantity.scale, unit=quantity.display_unit, title=title)
    fig.tight_layout()
    return fig


def setting_glues(records: Mapping[str, Mapping], span: float) -> list[Glue]:
    """The elements the study varied (their names, joined with "and") and its span as text (``±20 %``).

    Parameters
    ----------
    records : mapping
        Case -> its record of the ``sensitivity`` study.
    span : float
        The relative span of each element's factor (0.2: ±20 %).
    """
    varied = " and ".join(ELEMENT_NAMES[e] for e in records["strut-J1"]["elements"])
    return [Glue("varied", varied), Glue("span_text", f"±{100 * span:g} %")]


def worst_case_glues(records: Mapping[str, Mapping], as_paper: bool, run: Any) -> list[Glue]:
    """What chapter 7 glues, per case: the worst index over the grid (display units), its change [%] against the
    optimum and against the default, and the paper's two changes (or a phrase when they do not apply); then the
    links to the varied designs.

    Parameters
    ----------
    records : mapping
        Case -> its record of the ``sensitivity`` study.
    as_paper : bool
        Whether the run varies the paper's elements over the paper's span (then its numbers apply).
    run : Run
        The chapter's run (:class:`iwmlib.book.run.Run`: the paper's values where they apply; typed ``Any``, as
        :mod:`iwmlib.book.plots` imports this module and ``run`` imports ``plots``).
    """
    glues = []
    for case in CASE_NAMES:
        rec, key = records[case], case.replace("-", "_")
        quantity = INDICES[rec["index"]]
        glues += [
            Glue(f"worst_{key}", quantity.display(rec["worst"]), quantity.display_unit, "design"),
            Glue(f"worst_change_{key}", rec["worst_change_percent"], "%", "design"),
            Glue(f"vs_default_{key}", rec["improvement_vs_default_percent"], "%", "design"),
            Glue(
                f"paper_worst_change_{key}",
                run.paper_text(f"sensitivity.{case}", "worst_change_percent") if as_paper else NOT_COMPARABLE,
            ),
            Glue(f"paper_vs_default_{key}", run.paper_text(f"sensitivity.{case}") if as_paper else NOT_COMPARABLE),
        ]
    return glues + [
        Glue("strut_J1_explorer", ExplorerLink(records["strut-J1"])),
        Glue("strut_J3_explorer", ExplorerLink(records["strut-J3"])),
        Glue("bushes_Jm_explorer", ExplorerLink(records["G-Jm"])),  # G-Jm and Y-Jm vary the same design
    ]


def worst_case_table(
    records: Mapping[str, Mapping], elements: Sequence[str], span: float, as_paper: bool, run: Any
) -> Table:
    """The worst case of each varied design: the worst index (display units) and its change [%] against the
    optimum and against the default, with the paper's where they apply.

    Parameters
    ----------
    records : mapping
        Case -> its record of the ``sensitivity`` study.
    elements : sequence of str
        The varied elements (``"c"``, ``"b"``, ``"k"``), for the caption.
    span : float
        The relative span of each element's factor (0.2: ±20 %), for the caption.
    as_paper : bool
        Whether the run varies the paper's elements over the paper's span (then its numbers apply).
    run : Run
        The chapter's run (the paper's values where they apply, and its note).
    """
    rows = []
    for case, name in CASE_NAMES.items():
        rec = records[case]
        quantity = INDICES[rec["index"]]
        sym = f"${quantity.tex}$"

        def paper(key: str = "change_percent", case: str = case):
            return run.paper(f"sensitivity.{case}", key) if as_paper else None

        paper_value = paper("value")
        rows += [
            Row(f"worst {sym}, {name}", None if paper_value is None else quantity.display(paper_value),
                quantity.display(rec["worst"]), quantity.display_unit),
            Row(f"worst {sym} against the optimum, {name}", paper("worst_change_percent"),
                rec["worst_change_percent"], "%", percent=True),
            Row(f"worst {sym} against the default, {name}", paper(), rec["improvement_vs_default_percent"], "%",
                percent=True),
        ]  # fmt: skip
    note = (
        run.paper_note
        + ("" if as_paper else " The paper varies damping and inertance by ±20 %: its values are not shown.")
        + " On the bushes the paper notes: "
        + PAPER_RESULTS["sensitivity.G-Jm"]["note"]
        + "."
    )
    caption = f"Worst case of ±{100 * span:g} % " + " and ".join(ELEMENT_NAMES[e] for e in elements)
    return comparison_table(rows, caption=caption, note=note)
