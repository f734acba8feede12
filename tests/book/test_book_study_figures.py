"""The figures of one study each (:mod:`iwmlib.book.studies`), drawn from the quick studies' records."""

import matplotlib
import pytest

from iwmlib.book import plots
from iwmlib.book.studies import passive_bound, pareto, relaxation, robustness, sensitivity
from iwmlib.studies.records import PARETO_ALL, PARETO_FRONTS, PARETO_STRUT

matplotlib.use("Agg")


def test_plots_re_exports_the_study_figures():
    assert plots.plot_relaxation is relaxation.plot_relaxation
    assert plots.plot_sensitivity is sensitivity.plot_sensitivity
    assert plots.sensitivity_panels is sensitivity.sensitivity_panels
    assert plots.plot_pareto_fronts is pareto.plot_pareto_fronts
    assert plots.plot_bound_admittances is passive_bound.plot_bound_admittances
    assert plots.plot_robustness is robustness.plot_robustness


@pytest.mark.parametrize("name", ["relaxation", "sensitivity", "pareto", "passive_bound", "robustness"])
def test_each_study_figure_draws(quick, name):
    import matplotlib.pyplot as plt

    _, records = quick
    recs = records[name]
    if name == "relaxation":
        fig = relaxation.plot_relaxation(recs, {"J1": -10.0, "J3": None})
        expected = 2
    elif name == "sensitivity":
        fig = sensitivity.sensitivity_panels({rec["case"]: rec for rec in recs}, ["strut-J1", "strut-J3"])
        expected = 2
    elif name == "pareto":
        fig = pareto.plot_pareto_fronts(recs, PARETO_FRONTS, [PARETO_ALL, PARETO_STRUT])
        expected = 2 * len(PARETO_FRONTS)
    elif name == "passive_bound":
        fig = passive_bound.plot_bound_admittances(recs)
        expected = sum(len(rec["locations"]) for rec in recs)
    else:
        dists = [{"headline": "damper bushes, Jm", "index": "Jm"}]
        changes = {"damper bushes, Jm": {"all draws": [-80.0, -82.0], "Eq. 7-consistent": []}}
        fig = robustness.plot_robustness(dists, changes, {"damper bushes, Jm": -82.5}, {})
        expected = 1
    try:
        assert len([ax for ax in fig.axes if ax.get_title()]) == expected  # the panels (not colour bars)
    finally:
        plt.close(fig)
