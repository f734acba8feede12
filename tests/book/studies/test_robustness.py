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


def _vehicle(draw, sample, eq7, m1, j1):
    return {
        "draw": draw,
        "sample": sample,
        "eq7_consistent": eq7,
        "params": {name: (m1 if name == "m1" else 1.0) for name in robustness.RECONSTRUCTED},
        "default": {"J1": j1, "J3": 900.0, "Jm": 2.3e-6},
        "span": 0.15,
        "unsprung_total": "kept",
    }


VEHICLES = [
    _vehicle(0, "nominal", True, 40.0, 1.5),
    _vehicle(1, "random", False, 38.0, 1.4),
    _vehicle(2, "random", True, 43.0, 1.6),
    _vehicle(3, "random", False, 41.0, 1.3),
    _vehicle(5, "eq7", True, 39.5, 1.51),
    _vehicle(7, "eq7", True, 42.5, 1.49),
]


def test_the_vehicles_glued_and_tabled():
    glued = {g.name: g.value for g in robustness.vehicle_glues(VEHICLES, 4, 140.0)}
    assert glued["span_pct"] == 15.0 and "140 kg" in glued["total_text"]
    assert (glued["n_random"], glued["n_random_eq7"], glued["n_extra_eq7"]) == (3, 1, 2)
    assert glued["n_candidates"] == 7 - 3  # draws 4 to 7 of the stream after the three random ones
    assert glued["n_vehicles"] == 6 and glued["draw_seed_used"] == 4
    rows = robustness.vehicle_table(VEHICLES, _Base()).rows
    assert rows[0][0].startswith("m1:") and rows[0][1:] == ["40", "38 – 43", "39.5 – 42.5"]  # by hand: min, max
    j1 = [row for row in rows if "J_1" in row[0]][0]
    assert j1[1:] == ["1.5", "1.3 – 1.6", "1.49 – 1.51"]


class _Base:
    def __getattr__(self, name):
        return 40.0 if name == "m1" else 1.0


def test_the_drivers_and_the_correlation_table():
    from iwmlib.studies.records import ROBUST_HEADLINES

    nan = float("nan")
    corr = {h: {n: (-0.9 if n == "k1" else 0.1) for n in robustness.RECONSTRUCTED} for h in ROBUST_HEADLINES}
    corr["all parameters, J3"] = {n: nan for n in robustness.RECONSTRUCTED}
    glued = {g.name: g.value for g in robustness.driver_glues(corr)}
    assert glued["damper_driver"] == "k1" and glued["damper_driver_rho"] == -0.9
    assert glued["j3_driver"] == robustness.RECONSTRUCTED[0]
    table = robustness.correlation_table(corr)
    assert table.rows[0][1 + list(robustness.RECONSTRUCTED).index("k1")] == "−0.90"
    assert table.rows[-1][1:] == ["–"] * len(robustness.RECONSTRUCTED)


def test_the_headline_table_states_each_spread_with_true_minus_signs():
    dist = {"n": 3, "median": -85.3, "q1": -86.1, "q3": -84.2, "min": -88.0, "max": -80.1}
    distributions = [{"headline": "damper bushes, Jm", "index": "Jm", "nominal": -82.5, "random": dist, "eq7": {}}]
    table = robustness.robustness_table(distributions, {"damper bushes, Jm": -82.4}, {"damper bushes, Jm": None})
    (row,) = table.rows
    assert row[4] == "−85.3 % [−86.1, −84.2] (−88.0 … −80.1), n = 3"
    assert row[5] == "– (no draw)"
    assert "-" not in row[4]


def test_the_options_given_and_the_base_vehicles_headlines(quick_studies):
    from iwmlib.paper import PAPER_RESULTS

    assert robustness.study_options(3, None, 0.1, 1, "free") == {
        "vehicles": 3,
        "span": 0.1,
        "draw_seed": 1,
        "unsprung_total": "free",
    }
    _, records = quick_studies
    base_records, base, paper = robustness.headline_bases(
        records["bushes"], records["all"], lambda name: PAPER_RESULTS[name]["change_percent"]
    )
    assert list(base_records) == list(robustness.HEADLINE_KEYS)
    pair = min((r for r in records["bushes"] if r["group"] == "pair" and r["feasible"]), key=lambda r: r["Jm"])
    assert base_records["best bush pair, Jm"]["Jm"] == pair["Jm"]  # a second, direct search
    assert base["best bush pair, Jm"] == pair["improvement"]["Jm"]
    j3 = min(r["J3"] for r in records["all"] if r["objective"] == "J3" and r["feasible"])
    assert base_records["all parameters, J3"]["J3"] == j3
    assert paper["damper bushes, Jm"] == -82.5


def test_the_protocol_glues_read_the_profiles_settings(quick_studies):
    from iwmlib.studies.profiles import ROBUSTNESS_SETTINGS

    _, records = quick_studies
    base_records, _, _ = robustness.headline_bases(records["bushes"], records["all"], lambda name: None)
    glued = {g.name: g.value for g in robustness.protocol_glues(records["robustness"], "quick", base_records)}
    assert glued["n_refined"] == ROBUSTNESS_SETTINGS["quick"].refine_pairs
    assert glued["n_records"] == len(records["robustness"])
    assert glued["j1_layouts"] == base_records["all parameters, J1"]["case"]


def test_table_13_2_has_the_chapters_caption_and_note():
    table = robustness.headline_table([], {}, {}, "Quick profile.")
    assert table.caption.startswith("Table 13.2.") and table.note.startswith("Quick profile. Changes against")
