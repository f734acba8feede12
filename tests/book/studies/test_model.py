"""iwmlib.book.studies.model: the tables of the model chapter (Table 1, Eq. 7, the three models)."""

import pytest

import iwmlib as iwm
from iwmlib.book.studies import model as page
from iwmlib.paper import PAPER_DEFAULT
from iwmlib.parameters import VehicleParameters


@pytest.fixture(scope="module")
def indices():
    road = iwm.Road.from_kmh(60.0, 5e-7)
    models = page.three_models(VehicleParameters())
    return {title: iwm.evaluate(iwm.Design(), model, road) for title, model in models.items()}


def test_the_three_models_have_their_masses():
    models = page.three_models(VehicleParameters())
    assert list(models) == ["(a) quarter car", "(b) three-mass IWM", "(c) five-mass IWM"]
    assert [m.mass_matrix.shape[0] for m in models.values()] == [2, 3, 5]


def test_eq7_table_shows_the_paper_only_where_it_applies(indices):
    bench = indices["(c) five-mass IWM"]
    shown = page.eq7_table(bench).rows
    assert shown[0][1] == f"{PAPER_DEFAULT['J1']:g}" and len(shown) == 4
    assert [row[1] for row in page.eq7_table(bench, applies=False).rows] == ["not reported"] * 4


def test_the_benchmark_glues(indices):
    bench = indices["(c) five-mass IWM"]
    glued = {g.name: g for g in page.benchmark_glues(bench, bench, 60.0, 5e-7, "quick")}
    assert glued["bench_Jm"].value == pytest.approx(1e6 * bench.Jm, rel=1e-15) and glued["bench_Jm"].unit == "µm"
    assert glued["method_gap"].value == 0.0 and glued["method_gap"].kind == "error"  # the same route twice
    assert glued["kappa"].number == 5e-7 and glued["paper_J3"].value == PAPER_DEFAULT["J3"]


def test_the_models_compared(indices):
    glued = {g.name: g.value for g in page.model_glues(indices)}
    assert glued["ratio_Jm"] == indices["(b) three-mass IWM"].Jm / indices["(c) five-mass IWM"].Jm
    rows = page.model_table(indices).rows
    assert rows[0][3] == "no motor gap" and rows[0][4] == "–"  # the quarter car has no motor gap
    table1 = page.table1(VehicleParameters(), {"m2": 380.0})
    assert "Overridden in this run: m2." in table1.note


def test_the_models_responses_on_the_chapters_grid():
    from iwmlib.book.plots import frequency_responses

    models = page.three_models(VehicleParameters())
    curves = page.model_responses(models)
    assert list(curves) == list(models)
    f = curves[next(iter(models))]["f"]
    assert len(f) == 700 and f[0] == pytest.approx(0.1) and f[-1] == pytest.approx(300.0)
    title, model = next(iter(models.items()))
    direct = frequency_responses(model, iwm.Design(), [1.0, 10.0])  # a second, direct computation
    again = page.model_responses({title: model}, [1.0, 10.0])[title]
    assert again["acceleration"] == pytest.approx(direct["acceleration"], rel=1e-15)


def test_the_method_table_with_and_without_recorded_measurements(tmp_path):
    import json

    from iwmlib.book import measurements

    empty = page.method_table(tmp_path)
    assert empty.rows == [] and "run make bench-methods" in empty.note
    (tmp_path / "benchmarks" / "results").mkdir(parents=True)
    report = {
        "profile": "full",
        "method": "fast",
        "commit": "0123456789abcdef",
        "studies": {"bushes": {"wall_s": 5.0, "summary": [{"label": "x", "case": "c", "index": "Jm", "value": 1e-7,
                                                             "change_percent": -80.0}]}},
    }  # fmt: skip
    (tmp_path / measurements.METHOD_REPORTS["fast"]).write_text(json.dumps(report), encoding="utf-8")
    table = page.method_table(tmp_path)
    assert len(table.rows) == 1 and "0123456789" in table.note and table.caption.startswith("The paper's cascade")
