"""iwmlib.book.plots.models: the schematics of the lumped-mass models."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402
from matplotlib.patches import FancyBboxPatch  # noqa: E402

import iwmlib as iwm  # noqa: E402
from iwmlib.book.plots import draw_model, models_figure  # noqa: E402


@pytest.mark.parametrize("make", [iwm.iwm_model, iwm.three_mass_model, iwm.quarter_car_model])
def test_every_mass_is_drawn_as_a_box(make):
    model = make()
    ax = draw_model(model)
    try:
        boxes = [p for p in ax.patches if isinstance(p, FancyBboxPatch)]
        assert len(boxes) == len(model.node_names)
    finally:
        plt.close(ax.figure)


def test_models_side_by_side_one_panel_each():
    fig = models_figure({"five": iwm.iwm_model(), "quarter": iwm.quarter_car_model()})
    try:
        assert len(fig.axes) == 2
    finally:
        plt.close(fig)
