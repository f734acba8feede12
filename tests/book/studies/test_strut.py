"""iwmlib.book.studies.strut: Table 5 of chapter 4 and its glued values, from the quick study's records."""

import pytest

from iwmlib.book.run import Run
from iwmlib.book.studies import strut as page


@pytest.fixture(scope="module")
def records(quick_studies):
    _, studies = quick_studies
    return studies["strut"]


def test_the_optima_are_the_lowest_feasible_records(records):
    best, damper = page.strut_optima(records)
    for obj in ("J1", "J3"):
        feasible = [r for r in records if r["objective"] == obj and r["feasible"]]
        assert best[obj][obj] == min(r[obj] for r in feasible)  # a second, direct search
        assert damper[obj][obj] == min(r[obj] for r in feasible if r["strut"]["layout"] == "I-1")


def test_table_5_and_its_glues(records, tmp_path):
    best, damper = page.strut_optima(records)
    run = Run(results_dir=tmp_path)
    table = page.strut_table(best, damper, run)
    assert len(table.rows) == 6 and best["J3"]["strut"]["layout"] in table.rows[4][0]
    glued = {g.name: g for g in page.strut_glues(best, damper)}
    assert len(glued) == 10
    assert glued["damper_J1_change"].value == damper["J1"]["improvement"]["J1"]
    assert glued["best_J3_change"].unit == "%" and glued["best_J3_change"].kind == "optimum"
    assert glued["active_J1"].value == (", ".join(best["J1"]["active_constraints"]) or "none")
    assert len(page.strut_designs_table(best, damper).rows) == 4


def test_one_layout_table_per_objective_best_first(records):
    j1, j3 = page.layout_tables(records)
    assert len(j1.rows) == sum(r["objective"] == "J1" for r in records)
    assert len(j3.rows) == sum(r["objective"] == "J3" for r in records)
    assert "$J_3$" in j3.caption
