"""Figures of the ``passive_bound`` study (chapter 12): admittances of the bounds and of the best layouts.

Re-exported by :mod:`iwmlib.book.plots` (``plots.plot_bound_admittances``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ...model import Design
from ...quantities import SLOT_SYMBOLS

__all__ = ["plot_bound_admittances"]


def _absorber_admittance(entry: Mapping, s: np.ndarray) -> np.ndarray:
    """Y(s) [N s/m] of an absorber record (a layout or a biquadratic)."""
    from ...optimise import design_from_record

    record = {**Design().as_record(), "strut": dict(entry)}
    return design_from_record(record)["strut"].admittance(s)


def plot_bound_admittances(records: Sequence[Mapping], f_hz=None, ncols: int = 3, figsize=None):
    """|Y(j w)| of each location of each ``passive_bound`` record: the bound against the best layout.

    Parameters
    ----------
    records : sequence of dict
        Records of the ``passive_bound`` study.
    f_hz : array, optional
        Frequencies [Hz]; 0.1 to 100 Hz by default (the grey band is the 0-25 Hz band of Jm).
    """
    import matplotlib.pyplot as plt

    f_hz = np.logspace(-1, 2, 400) if f_hz is None else np.asarray(f_hz, dtype=float)
    s = 2j * np.pi * f_hz
    panels = [(rec, slot) for rec in records for slot in rec["locations"]]
    nrows = -(-len(panels) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=figsize or (3.6 * ncols, 2.7 * nrows), squeeze=False)
    for ax, (rec, slot) in zip(axes.flat, panels):
        layout = rec["best_layout_design"][slot]
        ax.axvspan(f_hz[0], 25.0, color="0.93", zorder=0)
        ax.loglog(
            f_hz, np.abs(_absorber_admittance(layout, s)), "--", color="C0", label=f"best layout: {layout['layout']}"
        )
        ax.loglog(f_hz, np.abs(_absorber_admittance(rec[slot], s)), "-", color="C3", label="PR biquadratic bound")
        ax.set_title(f"{rec['problem']}: {SLOT_SYMBOLS[slot]}", fontsize=10)
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel("|Y(jω)| [N s/m]")
        ax.legend(fontsize=7, loc="best")
    for ax in list(axes.flat)[len(panels) :]:
        ax.set_visible(False)
    fig.tight_layout()
    return fig
