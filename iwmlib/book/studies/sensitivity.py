"""Figures of the ``sensitivity`` study (chapter 7): the paper's Figures 6 and 7.

Re-exported by :mod:`iwmlib.book.plots` (``plots.sensitivity_panels``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ...quantities import ELEMENT_NAMES, INDICES, SLOT_SYMBOLS

__all__ = ["plot_sensitivity", "sensitivity_panels"]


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
