"""Matplotlib helpers for the notebooks and the book.

* :func:`draw_network` draws any series/parallel tree of springs, dampers and
  inerters (:mod:`iwmlib.networks`) as a mechanical network diagram:
  springs as zigzags, dampers as dashpots, inerters as the flywheel-in-a-box
  symbol. The layout is computed recursively from the tree, so any tree can
  be drawn, not just the named layouts.
* :func:`draw_layouts` draws a grid of named layouts (the project's version
  of the paper's lost Figure 2).
* :func:`draw_model` draws the lumped-mass models (the paper's Figures 1 and
  3): masses as boxes, fixed springs, bearings and the absorber slots.
* :func:`frequency_responses` computes the gains from road displacement to
  body acceleration, tyre load and gap deformation, and
  :func:`plot_frequency_responses` draws them on log axes.

Everything here only draws; the numbers come from the rest of ``iwmlib``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..model import Design, LumpedModel
from ..networks import LAYOUT_DESCRIPTIONS, LAYOUTS, Damper, Inerter, Network, Parallel, Series, Spring
from ..quantities import OUTPUTS, SLOT_SYMBOLS
from ..realisation import state_space
from .studies.pareto import plot_pareto_fronts
from .studies.passive_bound import plot_bound_admittances
from .studies.relaxation import plot_relaxation
from .studies.robustness import plot_robustness
from .studies.sensitivity import plot_sensitivity, sensitivity_panels

if TYPE_CHECKING:  # pragma: no cover - for type checkers
    from ..simulate import Response

__all__ = [
    "use_book_style",
    "Block",
    "network_size",
    "draw_network",
    "draw_layouts",
    "draw_model",
    "frequency_responses",
    "plot_frequency_responses",
    "RESPONSE_LABELS",
    "design_label",
    "plot_relaxation",
    "plot_sensitivity",
    "sensitivity_panels",
    "plot_pareto_fronts",
    "plot_bound_admittances",
    "plot_robustness",
    "plot_simulated_psds",
]


def use_book_style() -> None:
    """Matplotlib settings for the book: readable fonts, crisp PNGs, light grids."""
    import matplotlib as mpl

    mpl.rcParams.update(
        {
            "figure.dpi": 110,
            "savefig.dpi": 110,
            "font.size": 11,
            "axes.titlesize": 11,
            "axes.labelsize": 11,
            "legend.fontsize": 9.5,
            "xtick.labelsize": 10,
            "ytick.labelsize": 10,
            "axes.grid": False,
            "figure.constrained_layout.use": False,
        }
    )
    try:
        from matplotlib_inline.backend_inline import set_matplotlib_formats

        set_matplotlib_formats("png")
    except Exception:  # pragma: no cover - outside IPython
        pass


# geometry of one element along its axis (length 1) and across it
_ELEMENT_LENGTH = 1.0
_ELEMENT_WIDTH = 0.5
_GAP = 0.35  # lead between parallel bus bars and a branch
_LINE = dict(color="black", lw=1.4, solid_capstyle="round")


@dataclass(frozen=True)
class Block:
    """A labelled box standing for a whole network (e.g. ``H(s)``) in a drawing."""

    label: str
    kind = "block"


# --------------------------------------------------------------------------
# network layout: size along the axis (u) and across it (v)


def network_size(tree) -> tuple[float, float]:
    """(length along the terminals, width across) of the drawing of ``tree``.

    Elements are 1 long and 0.5 wide; series connections add their lengths,
    parallel ones stack their widths and add two short leads.
    """
    if isinstance(tree, (Spring, Damper, Inerter, Block)):
        return _ELEMENT_LENGTH, _ELEMENT_WIDTH
    sizes = [network_size(child) for child in tree.children]
    if isinstance(tree, Series):
        return sum(s[0] for s in sizes), max(s[1] for s in sizes)
    if isinstance(tree, Parallel):
        return max(s[0] for s in sizes) + 2 * _GAP, sum(s[1] for s in sizes) + 0.4 * (len(sizes) - 1)
    raise TypeError(f"not a network: {tree!r}")


class _Frame:
    """Maps local (u along, v across) coordinates to the axes."""

    def __init__(self, ax, origin, vertical: bool, scale: float = 1.0):
        self.ax, self.origin, self.vertical, self.scale = ax, np.asarray(origin, float), vertical, scale

    def xy(self, u, v):
        u = np.asarray(u, float) * self.scale
        v = np.asarray(v, float) * self.scale
        if self.vertical:  # u goes up, v goes to the right
            return self.origin[0] + v, self.origin[1] + u
        return self.origin[0] + u, self.origin[1] + v

    def line(self, us, vs, **kw):
        x, y = self.xy(us, vs)
        style = dict(_LINE)
        style.update(kw)
        self.ax.plot(x, y, **style)

    def fill(self, us, vs, **kw):
        x, y = self.xy(us, vs)
        self.ax.fill(x, y, **kw)

    def text(self, u, v, s, **kw):
        x, y = self.xy(u, v)
        self.ax.text(x, y, s, **kw)


def _label_for(element, labels: Mapping[str, str] | None) -> str:
    if isinstance(element, Block):
        return element.label
    if labels and element.symbol in labels:
        return labels[element.symbol]
    return f"${element.symbol[0]}" + (f"_{{{element.symbol[1:]}}}$" if len(element.symbol) > 1 else "$")


def _draw_element(fr: _Frame, element, u0: float, length: float, v: float, labels, fontsize: float) -> None:
    """Draw one element centred in [u0, u0 + length] on the line v."""
    mid = u0 + length / 2
    a, d = mid - 0.5, mid + 0.5  # the element occupies [a, d], leads elsewhere
    fr.line([u0, a + 0.15], [v, v])
    fr.line([d - 0.15, u0 + length], [v, v])
    h = 0.16  # half-width of the symbol across the axis
    label = _label_for(element, labels)
    if isinstance(element, Spring):
        n = 6
        us = np.linspace(a + 0.15, d - 0.15, 2 * n + 1)
        vs = v + h * np.array([0] + [(-1) ** i for i in range(2 * n - 1)] + [0])
        fr.line(us, vs)
    elif isinstance(element, Damper):
        # cylinder open towards the left, piston plate on a rod from the left
        cy0, cy1 = a + 0.35, d - 0.15
        fr.line([cy0, cy1, cy1, cy0], [v + h, v + h, v - h, v - h])
        fr.line([cy1, cy1], [v - h, v + h])
        piston = cy0 + 0.18
        fr.line([a + 0.15, piston], [v, v])
        fr.line([piston, piston], [v - 0.75 * h, v + 0.75 * h], lw=2.4)
    elif isinstance(element, Inerter):
        # a closed box (housing) with a flywheel disc driven by a rod
        bx0, bx1 = a + 0.3, d - 0.15
        fr.line([bx0, bx1, bx1, bx0, bx0], [v + h, v + h, v - h, v - h, v + h])
        fr.line([a + 0.15, bx0], [v, v])
        fr.line([bx0, bx1 - 0.18], [v, v], lw=1.0)
        w0, w1 = bx1 - 0.2, bx1 - 0.08
        fr.fill([w0, w1, w1, w0], [v + 0.8 * h, v + 0.8 * h, v - 0.8 * h, v - 0.8 * h], color="0.25")
    elif isinstance(element, Block):
        bx0, bx1 = a + 0.15, d - 0.15
        hb = 0.2
        fr.fill([bx0, bx1, bx1, bx0], [v + hb, v + hb, v - hb, v - hb], color="#fbe3c0")
        fr.line([bx0, bx1, bx1, bx0, bx0], [v + hb, v + hb, v - hb, v - hb, v + hb], lw=1.2)
        # label outside the box: left of it when vertical, below it otherwise
        if fr.vertical:
            if v < 0:
                fr.text(mid, v - hb - 0.08, label, ha="right", va="center", fontsize=fontsize)
            else:
                fr.text(mid, v + hb + 0.08, label, ha="left", va="center", fontsize=fontsize)
        else:
            fr.text(mid, v - hb - 0.06, label, ha="center", va="top", fontsize=fontsize)
        return
    # label beside the symbol (to the right when drawn vertically, above otherwise)
    off = h + 0.06
    if fr.vertical:  # the label goes to the outer side of the branch
        if v < 0:
            fr.text(mid, v - off, label, ha="right", va="center", fontsize=fontsize)
        else:
            fr.text(mid, v + off, label, ha="left", va="center", fontsize=fontsize)
    else:
        fr.text(mid, v + off, label, ha="center", va="bottom", fontsize=fontsize)


def _draw(fr: _Frame, tree, u0: float, length: float, v: float, labels, fontsize: float) -> None:
    if isinstance(tree, (Spring, Damper, Inerter, Block)):
        _draw_element(fr, tree, u0, length, v, labels, fontsize)
        return
    sizes = [network_size(child) for child in tree.children]
    if isinstance(tree, Series):
        natural = sum(s[0] for s in sizes)
        extra = (length - natural) / len(sizes)
        u = u0
        for child, (cl, _) in zip(tree.children, sizes):
            _draw(fr, child, u, cl + extra, v, labels, fontsize)
            u += cl + extra
        return
    # parallel: bus bars at u0 + lead and u0 + length - lead
    total = sum(s[1] for s in sizes) + 0.4 * (len(sizes) - 1)
    top = v + total / 2
    centres = []
    for _, cw in sizes:
        centres.append(top - cw / 2)
        top -= cw + 0.4
    left, right = u0 + _GAP * 0.5, u0 + length - _GAP * 0.5
    fr.line([u0, left], [v, v])
    fr.line([right, u0 + length], [v, v])
    fr.line([left, left], [centres[0], centres[-1]])
    fr.line([right, right], [centres[0], centres[-1]])
    for child, vc in zip(tree.children, centres):
        _draw(fr, child, left, right - left, vc, labels, fontsize)


def draw_network(
    tree: Network,
    ax=None,
    *,
    origin=(0.0, 0.0),
    length: float | None = None,
    vertical: bool = False,
    labels: Mapping[str, str] | None = None,
    fontsize: float = 11,
    terminals: bool = True,
    scale: float = 1.0,
):
    """Draw a network of springs, dampers and inerters.

    Parameters
    ----------
    tree : Network
        A tree of :class:`~iwmlib.networks.Spring`, ``Damper``, ``Inerter``,
        ``Series`` and ``Parallel`` (and :class:`Block` boxes).
    ax : matplotlib Axes, optional
        Where to draw; a new figure if None.
    origin : (float, float)
        Position of the first terminal.
    length : float, optional
        Distance between the terminals (at least the natural length).
    vertical : bool
        Draw upwards from ``origin`` instead of to the right.
    labels : mapping, optional
        Text for each element symbol (default: the symbol in math type).
    terminals : bool
        Mark the two terminals with small circles.
    scale : float
        Size multiplier.

    Returns
    -------
    matplotlib Axes
    """
    import matplotlib.pyplot as plt

    if ax is None:
        natural, width = network_size(tree)
        fig, ax = plt.subplots(figsize=(1.4 * natural + 0.6, 1.4 * width + 0.6))
        ax.set_axis_off()
        ax.set_aspect("equal")
    natural, _ = network_size(tree)
    length = max(length or natural, natural)
    fr = _Frame(ax, origin, vertical, scale)
    _draw(fr, tree, 0.0, length, 0.0, labels, fontsize)
    if terminals:
        for u in (0.0, length):
            x, y = fr.xy(u, 0.0)
            ax.plot([x], [y], "o", ms=4, mfc="white", mec="black", zorder=3)
    ax.autoscale_view()
    return ax


def draw_layouts(names: Sequence[str] | None = None, ncols: int = 3, *, figsize=None, fontsize: float = 13):
    """Draw named layouts as network diagrams in a grid (the paper's Figure 2).

    Parameters
    ----------
    names : sequence of str, optional
        Layout names (default: all of :data:`~iwmlib.networks.LAYOUTS`).
    ncols : int
        Number of columns.

    Returns
    -------
    matplotlib Figure
    """
    import matplotlib.pyplot as plt

    names = list(names or LAYOUTS)
    nrows = -(-len(names) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=figsize or (2.75 * ncols, 1.85 * nrows), squeeze=False)
    for ax in axes.flat:
        ax.set_axis_off()
    half = max(network_size(LAYOUTS[name])[1] for name in names) / 2 + 0.3
    for ax, name in zip(axes.flat, names):
        draw_network(LAYOUTS[name], ax, length=3.4, fontsize=fontsize)
        ax.set_xlim(-0.3, 3.7)
        ax.set_ylim(-half, half + 0.15)
        ax.set_aspect("equal")
        ax.set_title(f"{name}:  {LAYOUT_DESCRIPTIONS[name]}", fontsize=fontsize)
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------
# lumped-mass models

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


# --------------------------------------------------------------------------
# frequency responses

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


# --------------------------------------------------------------------------
# small text helpers


def design_label(record_or_design) -> str:
    """Short text ``H: III-4, G: I-1, Y: III-2`` of a design or a study record."""
    parts = []
    for slot in ("strut", "stator_bush", "rotor_bush"):
        if isinstance(record_or_design, Design):
            name = record_or_design[slot].name
        else:
            name = (record_or_design.get(slot) or {}).get("layout", "I-1")
        parts.append(f"{SLOT_SYMBOLS[slot]}: {name}")
    return ", ".join(parts)


# --------------------------------------------------------------------------
# time histories and PSDs (Figure 4 and the road-simulation chapter)


def plot_simulated_psds(
    responses: Mapping[str, Response],
    designs: Mapping[str, Design],
    model: LumpedModel,
    road,
    output: str,
    fs: float,
    skip: float = 2.0,
    f_grid=None,
    f_range: tuple[float, float] = (0.2, 200.0),
):
    """:func:`plot_response_comparison` with the PSDs: Welch estimates of the simulated ``output`` against the
    analytic PSDs of its designs, with confidence bands (:func:`iwmlib.spectra.psd_comparison`).

    Parameters
    ----------
    responses : mapping of str to :class:`iwmlib.simulate.Response`
        Legend label to response (all to the same road profile).
    designs : mapping of str to Design
        The design behind each response (same labels).
    model : LumpedModel
        The vehicle model.
    road : Road
        Speed [m/s] and roughness [m^3/cycle] of the simulated road.
    output : {"gap", "acceleration", "tyre_force"}
        The output shown.
    fs : float
        Sample rate of the simulation [Hz].
    skip : float
        Start-up transient left out of the estimates [s].
    f_grid : array_like, optional
        Frequencies of the analytic curves [Hz] (see :func:`iwmlib.spectra.psd_comparison`).
    f_range : (float, float)
        Frequency span shown [Hz].
    """
    from ..spectra import psd_comparison

    psds = psd_comparison(responses, designs, model, road, output, fs, skip=skip, f_grid=f_grid)
    return plot_response_comparison(
        responses,
        output,
        psd_estimates=psds["estimates"],
        psd_analytic=psds["analytic"],
        psd_bands=psds["bands"],
        f_range=f_range,
    )


def plot_response_comparison(
    responses: Mapping[str, Response],
    output: str = "gap",
    *,
    psd_estimates: Mapping[str, tuple] | None = None,
    psd_analytic: Mapping[str, tuple] | None = None,
    psd_bands: Mapping[str, tuple] | None = None,
    t_window: tuple[float, float] | None = None,
    f_range: tuple[float, float] = (0.2, 200.0),
    band_hz: float | None = 25.0,
    show_road: bool = True,
    figsize=None,
):
    """Time history, PSD and road profile of several designs (the paper's Figure 4).

    Parameters
    ----------
    responses : mapping of str to :class:`iwmlib.simulate.Response`
        Legend label to response (all to the same road profile).
    output : {"gap", "acceleration", "tyre_force"}
    psd_estimates : mapping of str to (f, P), optional
        Welch estimates per label [Hz, unit²/Hz] (SI units).
    psd_analytic : mapping of str to (f, P), optional
        Analytic PSDs per label, drawn dashed.
    psd_bands : mapping of str to (f, lower, upper), optional
        Confidence bands of the estimates, shaded.
    t_window : (float, float), optional
        Time span shown [s] (default: 5 s after the first 2 s).
    show_road : bool
        Add a third panel with the road displacement.

    Returns
    -------
    matplotlib Figure
    """
    import matplotlib.pyplot as plt

    name, factor, unit = OUTPUTS[output].label, OUTPUTS[output].scale, OUTPUTS[output].display_unit
    fig = plt.figure(figsize=figsize or (10.0, 7.2))
    grid = fig.add_gridspec(2, 2 if show_road else 1, height_ratios=(1.0, 1.25))
    axes = [fig.add_subplot(grid[0, :]), fig.add_subplot(grid[1, 0])]
    if show_road:
        axes.append(fig.add_subplot(grid[1, 1]))
    first = next(iter(responses.values()))
    t = first.t
    t0, t1 = t_window or (min(2.0, t[-1] / 2), min(5.0, t[-1]))
    keep = (t >= t0) & (t <= t1)
    colours = {}
    for label, resp in responses.items():
        y = resp.outputs[output] * factor
        (line,) = axes[0].plot(t[keep], y[keep], lw=0.9, label=label)
        colours[label] = line.get_color()
    axes[0].set_xlabel("time [s]")
    axes[0].set_ylabel(f"{name} [{unit}]")
    axes[0].set_title(f"(a) {name}, time history")
    axes[0].grid(True, alpha=0.3)
    ax = axes[1]
    for label, (f, P) in (psd_estimates or {}).items():
        ok = (f >= f_range[0]) & (f <= f_range[1])
        ax.loglog(f[ok], P[ok] * factor**2, lw=0.9, color=colours.get(label), label=f"{label} (Welch)")
    for label, (f, lo, hi) in (psd_bands or {}).items():
        ok = (f >= f_range[0]) & (f <= f_range[1])
        ax.fill_between(f[ok], lo[ok] * factor**2, hi[ok] * factor**2, color=colours.get(label), alpha=0.15, lw=0)
    for label, (f, P) in (psd_analytic or {}).items():
        ok = (f >= f_range[0]) & (f <= f_range[1])
        ax.loglog(f[ok], P[ok] * factor**2, "--", lw=1.2, color="black" if label not in colours else colours[label])
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(f"PSD of {name} [{unit}²/Hz]")
    ax.set_title("(b) power spectral density")
    ax.grid(True, which="both", alpha=0.3)
    if band_hz:
        ax.axvspan(band_hz, f_range[1], color="0.92", zorder=0)
    ax.set_xlim(*f_range)
    if show_road:
        road = first.road_profile
        axes[2].plot(road.t[keep], road.displacement[keep] * 1e3, color="0.3", lw=0.9)
        axes[2].set_xlabel("time [s]")
        axes[2].set_ylabel("road displacement $x_0$ [mm]")
        speed = road.road.speed if road.road is not None else None
        title = "(c) road profile" + (f" at {speed * 3.6:g} km/h" if speed else "")
        axes[2].set_title(title)
        axes[2].grid(True, alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    axes[0].legend(handles, labels, loc="upper right", ncol=min(len(labels), 4), fontsize=9, framealpha=0.9)
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------
# figures of the chapters (those of one study each: :mod:`iwmlib.book.studies`, re-exported above)


def plot_gap_psds(
    designs: Mapping[str, Design],
    model: LumpedModel,
    road,
    band_hz: float = 25.0,
    f_hz=None,
    figsize=(7.5, 4.2),
):
    """One-sided analytic PSDs of the gap deformation of several designs, with the Jm band marked.

    Parameters
    ----------
    designs : mapping of str to Design
        Label -> design.
    model : LumpedModel
    road : Road
        Speed [m/s] and roughness [m^3/cycle].
    band_hz : float
        Upper end of the Jm band [Hz] (25 Hz in the paper); drawn as a line.
    f_hz : array_like, optional
        Frequencies [Hz]; 0.1-1000 Hz, log-spaced, by default.

    Returns
    -------
    matplotlib Figure
        Gap PSD [µm²/Hz] against frequency [Hz], log-log.
    """
    import matplotlib.pyplot as plt

    from ..spectra import analytic_psd

    f = np.geomspace(0.1, 1000.0, 3000) if f_hz is None else np.asarray(f_hz, dtype=float)
    fig, ax = plt.subplots(figsize=figsize)
    for label, design in designs.items():
        ax.loglog(f, analytic_psd(design, model, road, f)["gap"] * 1e12, label=label)
    ax.axvline(band_hz, color="0.4", ls="--", lw=1)
    ax.text(
        band_hz * 1.08,
        0.97,
        f"{band_hz:g} Hz: end of the $J_m$ band",
        transform=ax.get_xaxis_transform(),
        va="top",
        fontsize=8,
        color="0.3",
    )
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("gap deformation PSD [µm²/Hz]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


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
