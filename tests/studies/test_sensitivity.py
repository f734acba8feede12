"""The ``sensitivity`` study (quick profile): the grids around the best designs and its options."""

import numpy as np
import pytest
from study_runs import LAYOUTS, quick_run

from iwmlib.studies import PROFILE_SETTINGS, best, load_study, run_study

QUICK = PROFILE_SETTINGS["quick"]


def _check_grid(rec, span, grid_points):
    n_r, n_c = len(rec["row_factors"]), len(rec["column_factors"])
    assert np.shape(rec["grid"]) == (n_r, n_c) and rec["factors"] == pytest.approx(
        np.linspace(1 - span, 1 + span, grid_points)
    )
    assert rec["span"] == span and 1.0 in rec["factors"]
    grid = np.array(rec["grid"])
    centre = grid[rec["row_factors"].index(1.0), rec["column_factors"].index(1.0)]
    assert centre == pytest.approx(rec["optimum"], rel=1e-9)
    assert rec["worst"] == grid.max() >= rec["optimum"]
    assert rec["worst_change_percent"] == pytest.approx(100 * (rec["worst"] / rec["optimum"] - 1))
    assert rec["improvement_vs_default_percent"] == pytest.approx(100 * (rec["worst"] / rec["default"] - 1))
    assert set(rec["element_factors"]) == set(rec["elements"]) == set(rec["worst_factors"])


def test_sensitivity_grids(quick_studies):
    _, records = quick_studies
    recs = records["sensitivity"]
    assert [r["case"] for r in recs] == ["strut-J1", "strut-J3", "G-Jm", "Y-Jm"]
    for rec in recs:
        assert rec["elements"] == ["c", "b"]
        _check_grid(rec, 0.2, QUICK.grid)
    source = best(records["all"], objective="J1")
    assert recs[0]["strut"] == source["strut"] and recs[0]["optimum"] == source["J1"]


def test_sensitivity_of_other_elements_and_span(quick_studies):
    results, records = quick_studies
    recs = quick_run("sensitivity", results, options={"elements": ["k", "c"], "span": 0.5, "grid": 3})
    for rec, old in zip(recs, records["sensitivity"]):
        assert rec["elements"] == ["k", "c"] and rec["optimum"] == old["optimum"]
        _check_grid(rec, 0.5, 3)
        # the rows vary the stiffness (where the layout has a spring), the columns the damping
        assert rec["row_factors"] == ([0.5, 1.0, 1.5] if "k" in rec[rec["slot"]] else [1.0])
    one = quick_run("sensitivity", results, options={"elements": "b", "span": 0.1})
    assert all(rec["column_factors"] == [1.0] and rec["elements"] == ["b"] for rec in one)
    # each set of options is its own stored run; the default one is untouched
    assert len(list((results / "sensitivity").glob("*.json"))) == 3
    assert load_study("sensitivity", "quick", results_dir=results, layouts=LAYOUTS) == records["sensitivity"]
    assert (
        load_study("sensitivity", "quick", results_dir=results, layouts=LAYOUTS, options={"span": 0.2})
        == (records["sensitivity"])
    )


@pytest.mark.parametrize(
    "options, message",
    [
        ({"elements": ["x"]}, "elements must be one or two of k, c, b"),
        ({"elements": ["k", "c", "b"]}, "elements must be one or two"),
        ({"span": 1.0}, "span must be a number with 0 < span < 1"),
        ({"grid": 4}, "grid must be an odd integer"),
        ({"spread": 0.1}, "unknown option 'spread' of study 'sensitivity'"),
    ],
)
def test_bad_sensitivity_options(tmp_path, options, message):
    with pytest.raises(ValueError, match=message):
        run_study("sensitivity", results_dir=tmp_path, progress=False, options=options)
    assert not any(tmp_path.iterdir())
