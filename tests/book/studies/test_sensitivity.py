"""iwmlib.book.studies.sensitivity: the sensitivity study's figure, drawn from the quick studies' records."""

import matplotlib
import pytest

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


def test_the_worst_cases_and_their_glues(quick_studies, tmp_path):
    from iwmlib.book.run import Run
    from iwmlib.quantities import INDICES

    _, records = quick_studies
    cases = {rec["case"]: rec for rec in records["sensitivity"]}
    run = Run(results_dir=tmp_path)
    glued = {g.name: g for g in sensitivity.setting_glues(cases, 0.2)}
    assert glued["span_text"].value == "±20 %"
    glued = {g.name: g for g in sensitivity.worst_case_glues(cases, True, run)}
    assert len(glued) == 4 * 5 + 3
    rec = cases["G-Jm"]
    assert glued["worst_G_Jm"].value == pytest.approx(1e6 * rec["worst"], rel=1e-15)  # Jm shown in µm
    assert glued["worst_G_Jm"].unit == INDICES["Jm"].display_unit
    assert glued["paper_vs_default_strut_J1"].value == run.paper_text("sensitivity.strut-J1")
    other = {g.name: g.value for g in sensitivity.worst_case_glues(cases, False, run)}
    assert other["paper_vs_default_strut_J1"] == sensitivity.NOT_COMPARABLE
    table = sensitivity.worst_case_table(cases, ["c", "b"], 0.2, False, run)
    assert len(table.rows) == 12 and table.caption.startswith("Worst case of ±20 % ")
    assert "its values are not shown" in table.note
