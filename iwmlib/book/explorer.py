"""The interactive explorer of chapter 9: layout menus and sliders, indices and response figures.

:func:`explorer_figure` draws the gains and road PSDs of a design against
the default design and tabulates its indices; :func:`explorer` builds the
ipywidgets controls that redraw them (live in Jupyter; a saved state in the
static book).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..indices import evaluate
from ..model import Design, LumpedModel
from ..networks import LAYOUTS, absorber, removable_symbols, symbols
from ..quantities import INDICES, OUTPUTS, SLOT_SYMBOLS, SLOTS
from ..road import Road
from ..spectra import analytic_psd
from .plots.responses import RESPONSE_LABELS, frequency_responses
from .tables import Table, difference, fmt

__all__ = ["SLIDER_RANGES", "explorer_figure", "design_from_controls", "explorer"]

#: Slider range and start value of each element: stiffness [N/m], damping [N s/m], inertance [kg].
SLIDER_RANGES: dict[str, tuple[float, float, float]] = {
    "k": (1e3, 1e7, 1e5),
    "c": (10.0, 1e5, 1e3),
    "b": (0.1, 1e4, 10.0),
}

#: Frequencies of the explorer's figures [Hz].
FREQUENCIES = np.logspace(-1, np.log10(300.0), 400)


def explorer_figure(design: Design, model: LumpedModel, road: Road, f: np.ndarray = FREQUENCIES):
    """Gains (left) and road PSDs (right) of ``design`` against the default design, and its indices.

    Returns
    -------
    (Figure, Table)
    """
    import matplotlib.pyplot as plt

    ind = evaluate(design, model, road)
    ref = evaluate(Design(), model, road)
    rows = []
    for key in ("J1", "J3", "Jm"):
        quantity = INDICES[key]
        value, base = getattr(ind, key), getattr(ref, key)
        rows.append(
            [
                f"${quantity.tex}$ {quantity.label.split(',')[0]} [{quantity.display_unit}]",
                fmt(quantity.display(base)),
                fmt(quantity.display(value)),
                difference(base, value),
            ]
        )
    table = Table(["index", "default design", "this design", "change"], rows, align="lrrr")
    fig, axes = plt.subplots(3, 2, figsize=(9.5, 9.6))
    gains_new = frequency_responses(model, design, f)
    gains_ref = frequency_responses(model, Design(), f)
    psd_new = analytic_psd(design, model, road, f)
    psd_ref = analytic_psd(Design(), model, road, f)
    for j, key in enumerate(("acceleration", "tyre_force", "gap")):
        title, ylabel = RESPONSE_LABELS[key]
        ax = axes[j, 0]
        ax.loglog(f, gains_ref[key], "--", color="0.5", label="default design")
        ax.loglog(f, gains_new[key], color="C0", label="this design")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
        output = OUTPUTS[key]
        ax = axes[j, 1]
        ax.loglog(f, psd_ref[key] * output.scale**2, "--", color="0.5")
        ax.loglog(f, psd_new[key] * output.scale**2, color="C0")
        ax.set_ylabel(f"PSD [{output.display_unit}²/Hz]")
        ax.set_title(f"PSD of the {output.label} on the road")
        ax.grid(True, which="both", alpha=0.3)
        for ax in axes[j, :]:
            ax.set_xlabel("frequency [Hz]")
            ax.axvspan(25.0, f[-1], color="0.92", zorder=0)
    axes[0, 0].legend(loc="lower right")
    fig.tight_layout()
    return fig, table


def design_from_controls(state: dict[str, Any]) -> Design:
    """The design of the controls' state (``<slot>_layout``, ``<slot>_<symbol>``); parallel springs fixed to 0."""
    absorbers = {}
    for slot in SLOTS:
        name = state[f"{slot}_layout"]
        values = {sym: state[f"{slot}_{sym}"] for sym in symbols(LAYOUTS[name])}
        for sym in removable_symbols(LAYOUTS[name]):
            values[sym] = 0.0  # a spring parallel to the whole network would change the static stiffness
        absorbers[slot] = absorber(name, **values)
    return Design(**absorbers)


def explorer(initial: Design, model: LumpedModel, road: Road):
    """The explorer's ipywidgets: a layout menu and k, c, b sliders per location, speed and roughness."""
    import ipywidgets as widgets
    import matplotlib.pyplot as plt

    def slot_controls(slot, ab):
        menu = widgets.Dropdown(
            options=list(LAYOUTS),
            value=ab.name,
            description=f"{SLOT_SYMBOLS[slot]}(s)",
            layout=widgets.Layout(width="170px"),
        )
        sliders = {}
        for sym, (lo, hi, start) in SLIDER_RANGES.items():
            value = float(ab.values.get(sym, start)) or start
            sliders[sym] = widgets.FloatLogSlider(
                value=min(max(value, lo), hi),
                base=10,
                min=np.log10(lo),
                max=np.log10(hi),
                step=0.01,
                description=sym,
                readout_format=".3g",
                continuous_update=False,
                layout=widgets.Layout(width="330px"),
            )
        return menu, sliders

    controls = {slot: slot_controls(slot, initial[slot]) for slot in SLOTS}
    speed = widgets.FloatSlider(
        value=road.speed_kmh, min=10, max=150, step=5, description="V [km/h]", continuous_update=False
    )
    rough = widgets.FloatLogSlider(
        value=road.kappa,
        base=10,
        min=-8,
        max=-5,
        step=0.05,
        description="κ",
        readout_format=".2g",
        continuous_update=False,
    )

    inputs = {"speed_kmh": speed, "kappa": rough}
    for slot, (menu, sliders) in controls.items():
        inputs[f"{slot}_layout"] = menu
        for sym, slider in sliders.items():
            inputs[f"{slot}_{sym}"] = slider
    out = widgets.Output()

    def update(change=None):
        state = {name: control.value for name, control in inputs.items()}
        for slot in SLOTS:
            tree = LAYOUTS[state[f"{slot}_layout"]]
            needed, fixed = symbols(tree), removable_symbols(tree)
            for sym, slider in controls[slot][1].items():
                slider.disabled = sym not in needed or sym in fixed
        fig, table = explorer_figure(
            design_from_controls(state), model, Road.from_kmh(state["speed_kmh"], state["kappa"])
        )
        # written into the output widget's state, not captured from the kernel's output: executing the
        # notebook (papermill, nbclient) then never routes cell output into a widget, which can hang it
        out.outputs = ()
        out.append_display_data(table)
        out.append_display_data(fig)
        plt.close(fig)

    for control in inputs.values():
        control.observe(update, names="value")
    update()
    columns = [widgets.VBox([menu, *sliders.values()]) for menu, sliders in controls.values()]
    return widgets.VBox(
        [widgets.HBox(columns, layout=widgets.Layout(flex_flow="row wrap")), widgets.HBox([speed, rough]), out]
    )
