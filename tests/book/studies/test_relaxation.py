"""iwmlib.book.studies.relaxation: the relaxation study's figure, drawn from the quick studies' records."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from iwmlib.book import plots  # noqa: E402
from iwmlib.book.studies import relaxation  # noqa: E402


def test_plots_re_exports_it():
    assert plots.plot_relaxation is relaxation.plot_relaxation


def test_the_figure_draws_from_the_quick_studys_records(quick_studies):
    _, records = quick_studies
    fig = relaxation.plot_relaxation(records["relaxation"], {"J1": -10.0, "J3": None})
    try:
        assert len([ax for ax in fig.axes if ax.get_title()]) == 2  # the panels (not colour bars)
    finally:
        plt.close(fig)
