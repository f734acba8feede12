"""Schematics of the lumped-mass models.

* :func:`draw_model` draws the lumped-mass models (the paper's Figures 1 and
  3): masses as boxes, fixed springs, bearings and the absorber slots.
* :func:`model_figure` and :func:`models_figure` put one or several of them in a figure.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ...model import LumpedModel
from ...networks import Network, Parallel, Spring
from ...quantities import SLOT_SYMBOLS
from .schematics import _LINE, Block, draw_network, network_size

__all__ = ["draw_model", "model_figure", "models_figure"]


# (x, y) of each mass centre, per model name
_MODEL_GEOMETRY = {
    "iwm": {"m2": (0.0, 7.9), "m31": (0.0, 5.9), "m32": (-2.7, 4.2), "m33": (-2.7, 2.2), "m1": (0.0, 0.45)},
    "three-mass": {"m2": (0.0, 4.85), "m31+m32": (0.0, 2.65), "m1+m33": (0.0, 0.45)},
    "quarter-car": {"m2": (0.0, 2.65), "unsprung": (0.0, 0.45)},
}
#: Column (x) of the element of each link, by the pair of masses it joins.
_LINK_COLUMN = {
    frozenset({"m32", "m31"}): -2.7,
    frozenset({"m33", "m1"}): -2.7,
}
_MASS_LABEL = {
    "m1": "$m_1$ tyre, rim",
    "m2": "$m_2$ body",
    "m31": "$m_{31}$ hub",
    "m32": "$m_{32}$ stator",
    "m33": "$m_{33}$ rotor",
    "m1+m33": "$m_1{+}m_{33}$ wheel, rotor",
    "m31+m32": "$m_{31}{+}m_{32}$ hub, stator",
    "unsprung": "$m_1{+}m_{31}{+}m_{32}{+}m_{33}$",
}
_SPRING_NAMES = {
    frozenset({"m2", "m31"}): "k_2",
    frozenset({"m31", "m32"}): "k_{31}",
    frozenset({"m33", "m1"}): "k_{32}",
    frozenset({"m1", "m31"}): "k_{41}",
    frozenset({"m32", "m33"}): "k_{42}",
    frozenset({"m1+m33", "m31+m32"}): "k_{41}{+}k_{42}",
    frozenset({"m2", "m31+m32"}): "k_2",
    frozenset({"m2", "unsprung"}): "k_2",
}
_BOX_W, _BOX_H = 2.3, 0.7


def draw_model(model: LumpedModel, ax=None, *, title: str | None = None, fontsize: float = 10, ylim=(-1.3, 9.0)):
    """Schematic of a lumped-mass model: masses, springs, bearings and absorber slots.

    The absorber network in a slot is drawn as a box labelled ``H(s)``,
    ``G(s)`` or ``Y(s)``, in parallel with the fixed spring of that link.

    Parameters
    ----------
    model : LumpedModel
        One of :func:`~iwmlib.model.iwm_model`, ``three_mass_model``,
        ``quarter_car_model``.
    ax : matplotlib Axes, optional
    ylim : (float, float)
        Vertical extent; the default fits the five-mass model, so that
        models drawn side by side share one scale.

    Returns
    -------
    matplotlib Axes
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyBboxPatch

    if model.name not in _MODEL_GEOMETRY:
        raise ValueError(f"no drawing geometry for model {model.name!r}")
    geo = _MODEL_GEOMETRY[model.name]
    if ax is None:
        _, ax = plt.subplots(figsize=(4.4, 5.4))
    ax.set_axis_off()
    ax.set_aspect("equal")
    for name in model.node_names:
        x, y = geo[name]
        ax.add_patch(
            FancyBboxPatch(
                (x - _BOX_W / 2, y - _BOX_H / 2),
                _BOX_W,
                _BOX_H,
                boxstyle="round,pad=0.02",
                fc="#dfe8f3",
                ec="black",
                lw=1.2,
                zorder=2,
            )
        )
        label = _MASS_LABEL.get(name, name)
        size = fontsize - 1 if len(label) < 24 else fontsize - 2.5
        ax.text(x, y, label, ha="center", va="center", fontsize=size, zorder=3)

    def attach(name, x_col, upward):
        """y where a vertical element at x_col meets the mass box (drawing a side wire if needed)."""
        xb, yb = geo[name]
        if abs(x_col - xb) < _BOX_W / 2:
            return yb + (_BOX_H / 2 if upward else -_BOX_H / 2)
        side = xb + np.sign(x_col - xb) * _BOX_W / 2
        ax.plot([side, x_col], [yb, yb], **_LINE)
        return yb

    for link in model.links:
        na, nb = model.node_names[link.a], model.node_names[link.b]
        lower, upper = sorted((na, nb), key=lambda n: geo[n][1])
        pair = frozenset((na, nb))
        x_col = _LINK_COLUMN.get(pair, geo[lower][0])
        y0 = attach(lower, x_col, upward=True)
        y1 = attach(upper, x_col, upward=False)
        spring = _SPRING_NAMES.get(pair, "k")
        tree: Network
        if link.slot:
            block = Block(f"${SLOT_SYMBOLS[link.slot]}(s)$")
            tree = Parallel(block, Spring(spring))  # type: ignore[arg-type]  # the Block is drawn, standing for H(s)
        else:
            tree = Spring(spring)
        natural = network_size(tree)[0]
        scale = min(1.0, (y1 - y0) / natural)
        draw_network(
            tree,
            ax,
            origin=(x_col, y0),
            length=(y1 - y0) / scale,
            vertical=True,
            labels={spring: f"${spring}$"},
            fontsize=fontsize,
            terminals=False,
            scale=scale,
        )
    # tyre spring to the road
    xt, yt = geo[model.node_names[model.tyre_node]]
    y_road = yt - _BOX_H / 2 - 1.0
    draw_network(
        Spring("k1"),
        ax,
        origin=(xt, y_road),
        length=1.0,
        vertical=True,
        labels={"k1": "$k_1$"},
        fontsize=fontsize,
        terminals=False,
    )
    ax.plot([xt - 1.0, xt + 1.0], [y_road, y_road], color="black", lw=1.2)
    for xh in np.linspace(xt - 0.95, xt + 0.9, 10):
        ax.plot([xh, xh - 0.15], [y_road, y_road - 0.15], color="black", lw=0.8)
    ax.text(xt + 1.1, y_road, "road $x_0$", va="center", fontsize=fontsize - 1)
    if title:
        top = max(y for _, y in geo.values()) + _BOX_H / 2 + 0.35
        ax.text(0.0 if model.name != "iwm" else -1.3, top, title, ha="center", va="bottom", fontsize=fontsize + 1)
    ax.set_xlim(-4.1, 2.4)
    ax.set_ylim(*ylim)
    return ax


def model_figure(model: LumpedModel, figsize=(5.0, 5.6)):
    """A figure with the schematic of one model (:func:`draw_model`)."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=figsize)
    draw_model(model, ax)
    return fig


def models_figure(models: Mapping[str, LumpedModel], figsize=(11.5, 5.2)):
    """Schematics of several models side by side, titled by the keys of ``models``."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(models), figsize=figsize)
    for ax, (title, model) in zip(np.atleast_1d(axes), models.items()):
        draw_model(model, ax, title=title, fontsize=9)
    fig.tight_layout()
    return fig
