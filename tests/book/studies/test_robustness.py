"""iwmlib.book.studies.robustness: the robustness study's figure, drawn from the quick studies' records."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from iwmlib.book import plots  # noqa: E402
from iwmlib.book.studies import robustness  # noqa: E402


def test_plots_re_exports_it():
    assert plots.plot_robustness is robustness.plot_robustness


def test_the_box_plot_has_a_panel_per_headline():
    dists = [{"headline": "damper bushes, Jm", "index": "Jm"}]
    changes = {"damper bushes, Jm": {"all draws": [-80.0, -82.0], "Eq. 7-consistent": []}}
    fig = robustness.plot_robustness(dists, changes, {"damper bushes, Jm": -82.5}, {})
    try:
        assert len([ax for ax in fig.axes if ax.get_title()]) == 1
    finally:
        plt.close(fig)
