"""iwmlib.book.studies.passive_bound: the passive bound study's figure, drawn from the quick studies' records."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from iwmlib.book import plots  # noqa: E402
from iwmlib.book.studies import passive_bound  # noqa: E402


def test_plots_re_exports_it():
    assert plots.plot_bound_admittances is passive_bound.plot_bound_admittances


def test_the_figure_draws_from_the_quick_studys_records(quick):
    _, records = quick
    fig = passive_bound.plot_bound_admittances(records["passive_bound"])
    try:
        assert len([ax for ax in fig.axes if ax.get_title()]) == sum(
            len(rec["locations"]) for rec in records["passive_bound"]
        )  # the panels (not colour bars)
    finally:
        plt.close(fig)
