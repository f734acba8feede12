"""iwmlib.book.studies.all: Table 6 of chapter 6 and its glued values, from the quick studies' records."""

import pytest

from iwmlib.book.run import Run
from iwmlib.book.studies import all as page


@pytest.fixture(scope="module")
def studies(quick_studies):
    _, records = quick_studies
    return records


def test_the_optima_are_the_lowest_feasible_records(studies):
    optima = page.all_optima(studies["all"])
    for obj in ("J1", "J3"):
        direct = min(r[obj] for r in studies["all"] if r["objective"] == obj and r["feasible"])
        assert optima[obj][obj] == direct


def test_table_6_and_its_glues(studies, tmp_path):
    optima = page.all_optima(studies["all"])
    run = Run(results_dir=tmp_path)
    table = page.all_table(optima, studies["strut"], studies["relaxation"], run)
    assert 6 <= len(table.rows) <= 8  # a row more per objective where the relaxation study removed the Jm limit
    strut_best = [  # the strut study's best per objective, found directly: the table reads the same rows from them
        min((r for r in studies["strut"] if r["objective"] == obj and r["feasible"]), key=lambda r: r[obj])
        for obj in ("J1", "J3")
    ]
    assert page.all_table(optima, strut_best, studies["relaxation"], run).rows == table.rows
    glued = {g.name: g for g in page.all_glues(optima, run)}
    assert len(glued) == 12
    assert glued["best_J1"].value == optima["J1"]["J1"] and glued["best_J1"].unit == "m/s^2"
    assert glued["jm_change_J3"].value == optima["J3"]["improvement"]["Jm"]
    assert glued["layouts_J1"].value.startswith("H: ")
    assert len(page.all_designs_table(optima).rows) == 2


def test_the_combination_tables_list_at_most_eight(studies):
    tables = page.combination_tables(studies["all"])
    assert len(tables) == 2
    for obj, table in zip(("J1", "J3"), tables):
        assert len(table.rows) == min(8, sum(r["objective"] == obj for r in studies["all"]))
