"""iwmlib.book.studies.pareto: the pareto study's figure, drawn from the quick studies' records."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from iwmlib.book import plots  # noqa: E402
from iwmlib.book.studies import pareto  # noqa: E402
from iwmlib.studies.records import PARETO_ALL, PARETO_FRONTS, PARETO_STRUT  # noqa: E402


def test_plots_re_exports_it():
    assert plots.plot_pareto_fronts is pareto.plot_pareto_fronts


def test_the_figure_draws_from_the_quick_studys_records(quick):
    _, records = quick
    fig = pareto.plot_pareto_fronts(records["pareto"], PARETO_FRONTS, [PARETO_ALL, PARETO_STRUT])
    try:
        assert len([ax for ax in fig.axes if ax.get_title()]) == 2 * len(PARETO_FRONTS)  # the panels (not colour bars)
    finally:
        plt.close(fig)
