"""Mechanical network diagrams.

* :func:`draw_network` draws any series/parallel tree of springs, dampers and
  inerters (:mod:`iwmlib.networks`) as a mechanical network diagram:
  springs as zigzags, dampers as dashpots, inerters as the flywheel-in-a-box
  symbol. The layout is computed recursively from the tree, so any tree can
  be drawn, not just the named layouts.
* :func:`draw_layouts` draws a grid of named layouts (the project's version
  of the paper's lost Figure 2).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from ...networks import LAYOUT_DESCRIPTIONS, LAYOUTS, Damper, Inerter, Network, Parallel, Series, Spring

__all__ = ["Block", "network_size", "draw_network", "draw_layouts"]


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
