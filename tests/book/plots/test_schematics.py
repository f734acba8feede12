"""iwmlib.book.plots.schematics: the network diagrams."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from iwmlib.book.plots import draw_layouts  # noqa: E402
from iwmlib.networks import LAYOUTS  # noqa: E402


def test_every_layout_is_drawn():
    fig = draw_layouts()
    try:
        assert len(fig.axes) == len(LAYOUTS)
    finally:
        plt.close(fig)
