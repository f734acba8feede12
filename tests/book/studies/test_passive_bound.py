"""iwmlib.book.studies.passive_bound: the passive bound study's figure, drawn from the quick studies' records."""

import matplotlib
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from iwmlib.book import plots  # noqa: E402
from iwmlib.book.studies import passive_bound  # noqa: E402


def test_plots_re_exports_it():
    assert plots.plot_bound_admittances is passive_bound.plot_bound_admittances


def test_the_figure_draws_from_the_quick_studys_records(quick_studies):
    _, records = quick_studies
    fig = passive_bound.plot_bound_admittances(records["passive_bound"])
    try:
        assert len([ax for ax in fig.axes if ax.get_title()]) == sum(
            len(rec["locations"]) for rec in records["passive_bound"]
        )  # the panels (not colour bars)
    finally:
        plt.close(fig)


def test_the_glues_and_tables_of_each_bound(quick_studies):
    from iwmlib.studies.records import BOUND_PROBLEMS, bound_records

    _, records = quick_studies
    bounds = bound_records(records["passive_bound"])
    glued = {g.name: g for g in passive_bound.bound_glues(bounds)}
    assert len(glued) == 12 * len(BOUND_PROBLEMS) + 6  # every name once
    gaps = {name: rec["gap_percent"] for name, rec in bounds.items()}
    assert glued["largest_gap"].value == min(gaps.values()) and glued["smallest_gap"].value == max(gaps.values())
    assert glued["largest_gap_problem"].value == min(gaps, key=gaps.get)
    for name, rec in bounds.items():
        key = passive_bound.problem_key(name)
        default = rec["default"][rec["objective"]]
        assert glued[f"{key}_bound_change"].value == pytest.approx(100 * (rec["bound"] / default - 1), rel=1e-12)
        assert glued[f"{key}_bound"].kind == "optimum" and glued[f"{key}_gap"].unit == "%"
    locations = sum(len(rec["locations"]) for rec in bounds.values())
    assert len(passive_bound.bound_table(bounds).rows) == len(BOUND_PROBLEMS)
    assert len(passive_bound.coefficient_table(bounds).rows) == locations
    assert len(passive_bound.realisation_table(bounds).rows) == locations
    realised = {g.name: g.value for g in passive_bound.realisation_glues(bounds)}
    assert realised["realisation_count"] == locations
    assert realised["realised_count"] == sum(
        "error" not in rec["realisation"][slot] for rec in bounds.values() for slot in rec["locations"]
    )
