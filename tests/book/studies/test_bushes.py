"""iwmlib.book.studies.bushes: Tables 2 and 3 of chapter 2 and their glued values, from the quick study's records."""

import pytest

from iwmlib.book.run import Run
from iwmlib.book.studies import bushes as page
from iwmlib.paper import PAPER_RESULTS
from iwmlib.studies.bushes import bush_optima


@pytest.fixture(scope="module")
def optima(quick_studies):
    _, records = quick_studies
    return bush_optima(records["bushes"])


def test_table_2_against_the_paper(optima, tmp_path):
    run = Run(results_dir=tmp_path)
    rows = page.damper_table(optima, run).rows
    assert len(rows) == 3 and rows[2][1] == f"{PAPER_RESULTS['bushes.damper_both']['change_percent']:g}".replace(
        "-", "−"
    )
    glued = {g.name: g.value for g in page.damper_glues(optima, run)}
    g, y = optima["damper_g"]["improvement"]["Jm"], optima["damper_y"]["improvement"]["Jm"]
    assert glued["damper_single_change"] == min(g, y)
    other = Run(results_dir=tmp_path, speed_kmh=90.0)  # not the paper's run: its values do not apply
    assert page.damper_table(optima, other).rows[2][1] == "not reported"


def test_table_3_and_its_glues(optima, tmp_path):
    run = Run(results_dir=tmp_path)
    rows = page.inerter_table(optima, run).rows
    assert len(rows) == 4 and "inerter bush" in rows[2][0]
    glued = {g.name: g for g in page.inerter_glues(optima, run)}
    pair = optima["pair"]
    assert glued["pair_Jm"].value == pytest.approx(1e6 * pair["Jm"], rel=1e-15)
    assert glued["pair_layouts"].value == f"G = {pair['stator_bush']['layout']}, Y = {pair['rotor_bush']['layout']}"
    assert glued["single_g_k"].unit == "N/m" and glued["pair_change"].kind == "optimum"


def test_the_design_tables(quick_studies, optima):
    _, records = quick_studies
    assert len(page.damper_designs_table(optima).rows) == 3
    table = page.inerter_designs_table(optima)
    assert [row[0] for row in table.rows] == ["best $G$ alone", "best $Y$ alone", "best pair"]
    assert len(page.all_bushes_table(records["bushes"]).rows) == len(records["bushes"])


def test_figure_4s_designs_simulated_and_their_rms(optima):
    import iwmlib as iwm
    from iwmlib.road import Road, random_road
    from iwmlib.simulate import simulate

    designs = page.fig4_designs(optima)
    assert list(designs) == ["default dampers", "best damper bushes", "best inerter bushes"]
    model, road = iwm.iwm_model(), Road()
    responses = page.simulate_fig4(designs, model, road, 4.0, 2000.0, 3)
    rms = page.gap_rms(responses)
    profile = random_road(road, duration=4.0, fs=2000.0, seed=3)  # a second, direct simulation
    direct = simulate(designs["best inerter bushes"], model, profile)
    gap = direct.outputs["gap"][direct.t >= 2.0]
    assert rms["best inerter bushes"] == pytest.approx(1e6 * float((gap**2).mean() ** 0.5), rel=1e-6)
    glued = {g.name: g for g in page.rms_glues(rms, 4.0)}
    assert glued["rms_inerter"].unit == "µm" and glued["rms_inerter"].kind == "design"
    assert glued["duration"].value == 4.0
