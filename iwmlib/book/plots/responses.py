"""Frequency responses.

:func:`frequency_responses` computes the gains from road displacement to
body acceleration, tyre load and gap deformation, and
:func:`plot_frequency_responses` draws them on log axes.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from ...model import Design, LumpedModel
from ...realisation import state_space

__all__ = ["RESPONSE_LABELS", "frequency_responses", "plot_frequency_responses"]


#: Label and unit of each output's gain from road displacement.
RESPONSE_LABELS: dict[str, tuple[str, str]] = {
    "acceleration": ("body acceleration / road displacement", r"$|s^2 x_2 / x_0|$ [(m/s$^2$)/m]"),
    "tyre_force": ("tyre load / road displacement", r"$|k_1(x_1 - x_0) / x_0|$ [N/m]"),
    "gap": ("gap deformation / road displacement", r"$|(x_{33} - x_{32}) / x_0|$ [m/m]"),
}


def frequency_responses(model: LumpedModel, design: Design | None = None, f_hz=None) -> dict[str, np.ndarray]:
    """Gains from road displacement x0 to each output at frequencies ``f_hz`` [Hz].

    Returns
    -------
    dict
        ``{"f": f_hz, "acceleration": |a/x0| [(m/s^2)/m], "tyre_force": [N/m],
        "gap": [m/m] (models with a motor only)}``.
    """
    f_hz = np.logspace(-1, 2.5, 600) if f_hz is None else np.asarray(f_hz, dtype=float)
    ss = state_space(model, design or Design())
    omega = 2 * np.pi * f_hz
    # state space input is road velocity w = s x0: output / x0 = (output / w) * j omega
    resp = ss.frequency_response(omega) * (1j * omega)[None, :]
    out = {"f": f_hz}
    for name, row in zip(ss.outputs, resp):
        out[name] = np.abs(row)
    return out


def plot_frequency_responses(
    curves: Mapping[str, Mapping[str, np.ndarray]],
    outputs: Sequence[str] = ("acceleration", "tyre_force", "gap"),
    *,
    band_hz: float | None = 25.0,
    figsize=None,
    styles: Mapping[str, Mapping] | None = None,
):
    """Plot gains (from :func:`frequency_responses`) of several models or designs.

    Parameters
    ----------
    curves : mapping of str to dict
        Legend label to the output of :func:`frequency_responses`.
    outputs : sequence of str
        Which outputs, one panel each (a curve without an output is skipped).
    band_hz : float, optional
        Shade the band above this frequency (outside the Jm sum, 25 Hz).

    Returns
    -------
    matplotlib Figure
    """
    import matplotlib.pyplot as plt

    n = len(outputs)
    ncols = 2 if n > 2 else n  # three panels: a 2 x 2 grid, the legend in the fourth
    nrows = -(-n // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=figsize or (4.6 * ncols, 3.5 * nrows), squeeze=False)
    flat = list(axes.flat)
    for ax in flat[n:]:
        ax.set_axis_off()
    for ax, output in zip(flat, outputs):
        title, ylabel = RESPONSE_LABELS[output]
        for i, (label, data) in enumerate(curves.items()):
            if output in data:  # one colour per curve in every panel, even where one is missing
                style = {"color": f"C{i}", **dict((styles or {}).get(label, {}))}
                ax.loglog(data["f"], data[output], label=label, **style)
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
        if band_hz:
            ax.axvspan(band_hz, ax.get_xlim()[1], color="0.9", zorder=0)
    handles, labels = [], []
    for ax in flat[:n]:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    if len(flat) > n:
        flat[n].legend(handles, labels, loc="center", frameon=False, fontsize=11)
        fig.tight_layout()
    else:
        fig.legend(
            handles, labels, loc="lower center", ncol=min(len(labels), 4), frameon=False, bbox_to_anchor=(0.5, -0.02)
        )
        fig.tight_layout(rect=(0, 0.08, 1, 1))
    return fig
