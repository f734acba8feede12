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
