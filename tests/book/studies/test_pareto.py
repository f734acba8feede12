"""iwmlib.book.studies.pareto: the pareto study's figure, drawn from the quick studies' records."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

from iwmlib.book import plots  # noqa: E402
from iwmlib.book.studies import pareto  # noqa: E402
from iwmlib.studies.records import PARETO_ALL, PARETO_FRONTS, PARETO_STRUT  # noqa: E402


def test_plots_re_exports_it():
    assert plots.plot_pareto_fronts is pareto.plot_pareto_fronts


def test_the_figure_draws_from_the_quick_studys_records(quick_studies):
    _, records = quick_studies
    fig = pareto.plot_pareto_fronts(records["pareto"], PARETO_FRONTS, [PARETO_ALL, PARETO_STRUT])
    try:
        assert len([ax for ax in fig.axes if ax.get_title()]) == 2 * len(PARETO_FRONTS)  # the panels (not colour bars)
    finally:
        plt.close(fig)


def test_the_knee_table_has_one_row_per_knee():
    from iwmlib.book.studies.pareto import knee_table

    base = {
        "strut": {"layout": "III-4", "k": 2.7e4, "c": 2400.0, "b": 230.0},
        "stator_bush": {"layout": "I-1", "c": 1000.0},
        "rotor_bush": {"layout": "I-1", "c": 1000.0},
        "variables": ["strut.k", "strut.c", "strut.b"],
        "minimised": "J1",
        "epsilon_index": "Jm",
        "held": "J3",
        "design_set": "strut",
        "front": "J1-Jm",
        "J1": 1.2,
        "Jm": 3e-6,
        "improvement": {"J1": -18.6, "Jm": 32.5},
    }
    records = [{**base, "knee": False}, {**base, "knee": True}, {**base, "knee": False, "J1": 1.3}]
    table = knee_table(records)
    assert len(table.rows) == 1
    assert table.rows[0][:3] == ["strut", "J1-Jm", "$J_3$"]
    assert "−18.6" in table.rows[0][3] or "-18.6" in table.rows[0][3]


def test_the_glues_of_each_front(quick_studies):
    from iwmlib.studies.records import pareto_front

    _, records = quick_studies
    glued = {g.name: g for g in pareto.front_glues(records["pareto"])}
    assert len(glued) == 2 * len(PARETO_FRONTS) * 8 + 2
    top = pareto_front(records["pareto"], "J1-Jm", PARETO_ALL)
    assert glued["all_J1_Jm_n"].value == len(top)
    assert glued["all_J1_Jm_x_best"].value == min(r["improvement"]["J1"] for r in top)  # the J1 end of the front
    assert glued["all_J1_Jm_y_best"].value == min(r["improvement"]["Jm"] for r in top)  # the Jm end
    sizes = [len(pareto_front(records["pareto"], f, s)) for s in (PARETO_ALL, PARETO_STRUT) for f in PARETO_FRONTS]
    assert (glued["front_min_size"].value, glued["front_max_size"].value) == (min(sizes), max(sizes))
    optima = pareto.front_optima(records["all"], records["strut"])
    assert [label for label, _ in optima[PARETO_STRUT]] == ["J1 optimum (Ch. 4)", "J3 optimum (Ch. 4)"]
    assert optima[PARETO_ALL][0][1]["J1"] == min(
        r["J1"] for r in records["all"] if r["objective"] == "J1" and r["feasible"]
    )
