"""iwmlib.book.studies.sensitivity: the sensitivity study's figure, drawn from the quick studies' records."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from iwmlib.book import plots  # noqa: E402
from iwmlib.book.studies import sensitivity  # noqa: E402


def test_plots_re_exports_it():
    assert plots.plot_sensitivity is sensitivity.plot_sensitivity
    assert plots.sensitivity_panels is sensitivity.sensitivity_panels


def test_the_figure_draws_from_the_quick_studys_records(quick_studies):
    _, records = quick_studies
    fig = sensitivity.sensitivity_panels({rec["case"]: rec for rec in records["sensitivity"]}, ["strut-J1", "strut-J3"])
    try:
        assert len([ax for ax in fig.axes if ax.get_title()]) == 2  # the panels (not colour bars)
    finally:
        plt.close(fig)
