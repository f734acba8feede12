"""The ``passive_bound`` study (quick profile): the bounds, their constraints, realisations and cache."""

import pytest
from study_runs import LAYOUTS, quick_run

import iwmlib.studies.engine as engine
from iwmlib import evaluate, iwm_model
from iwmlib.networks import (
    BIQUADRATIC,
)
from iwmlib.networks import (
    LAYOUTS as ALL_LAYOUTS,
)
from iwmlib.optimise import (
    design_from_record,
)
from iwmlib.studies import run_study
from iwmlib.studies.records import BOUND_PROBLEMS, bound_layout_record, bound_record
from iwmlib.synthesis import REALISATION_RTOL, realise


@pytest.fixture(scope="module")
def bound(tmp_path_factory):
    results = tmp_path_factory.mktemp("results")
    records = quick_run("passive_bound", results)
    sources = {name: quick_run(name, results) for name in ("bushes", "strut", "all")}
    return results, records, sources


def test_bound_records_are_well_formed(bound):
    _, records, _ = bound
    assert [rec["problem"] for rec in records] == list(BOUND_PROBLEMS)
    keys = {"objective", "locations", "bound", "best_layout", "best_layout_case", "gap_percent", "realisation"}
    keys |= {"bound_source", "search_value", "realised_design", "realised_value", "zeroed", "key", "crosscheck_ok"}
    for rec in records:
        assert keys <= set(rec), sorted(keys - set(rec))
        objective, slots, _ = BOUND_PROBLEMS[rec["problem"]]
        assert rec["objective"] == objective and rec["locations"] == list(slots)
        assert rec["bound"] == rec[objective] and rec["feasible"] and rec["fallback"] is None
        for slot in slots:
            assert rec[slot]["layout"] == BIQUADRATIC and set(rec[slot]) == {"layout", "num", "den"}
        assert bound_record(records, rec["problem"])["key"] == rec["key"]


def test_bound_holds_the_constraints_and_is_never_worse_than_the_best_layout(bound):
    _, records, sources = bound
    model = iwm_model()
    for rec in records:
        objective, slots, study = BOUND_PROBLEMS[rec["problem"]]
        indices = evaluate(design_from_record(rec), model).as_dict()
        assert indices[objective] == pytest.approx(rec["bound"], rel=1e-12)
        for name, limit in rec["limits"].items():
            if limit is not None:
                assert indices[name] <= limit, (rec["problem"], name)
        layout = bound_layout_record(sources[study], objective, slots)
        assert rec["best_layout"] == layout[objective] and rec["best_layout_case"] == layout["case"]
        # the layout optimum converted exactly is a candidate: never worse, up to the rounding of the conversion
        assert rec["bound"] <= rec["best_layout"] * (1 + 1e-12) and rec["gap_percent"] <= 1e-10
        assert rec["layout_check_rel_diff"] < 1e-10


def test_bound_realisations_have_the_bound_admittance(bound):
    _, records, _ = bound
    for rec in records:
        assert rec["realised_value"] <= rec["bound"] * (1 + 1e-7)
        for slot in rec["locations"]:
            realised = rec["realisation"][slot]
            assert "error" not in realised, realised
            coefficients = rec["realised_design"][slot]
            r = realise(coefficients["num"], coefficients["den"])
            assert r.as_record() == {k: v for k, v in realised.items() if k != "nearest_layout"}
            assert realised["max_rel_error"] <= REALISATION_RTOL
            near = realised["nearest_layout"]
            assert near is None or near["layout"] in ALL_LAYOUTS and near["max_rel_diff"] >= 0
            assert realised["elements"] <= 9


def test_bound_study_is_cached(bound, monkeypatch):
    results, records, _ = bound

    def fail(*args, **kwargs):
        raise AssertionError("a cached optimisation was recomputed")

    monkeypatch.setattr(engine, "optimise", fail)
    again = quick_run("passive_bound", results)
    assert [{k: v for k, v in r.items() if k != "wall_time_s"} for r in again] == [
        {k: v for k, v in r.items() if k != "wall_time_s"} for r in records
    ]
    assert LAYOUTS == ("I-1", "III-3")


def test_passive_bound_takes_no_options(tmp_path):
    with pytest.raises(ValueError, match="study 'passive_bound' takes no options"):
        run_study("passive_bound", results_dir=tmp_path, progress=False, options={"degree": 3})
    assert not any(tmp_path.iterdir())


def test_a_rescored_record_takes_every_index_of_its_new_design(bound):
    """Where the converted layout optimum becomes the bound, none of the search design's indices is left behind."""
    from iwmlib.optimise import INDEX_NAMES
    from iwmlib.studies.passive_bound import _as_biquadratic, _rescored

    _, records, _ = bound
    record = records[0]
    objective, slots, _ = BOUND_PROBLEMS[record["problem"]]
    converted = _as_biquadratic(record["best_layout_design"] | {"strut": record["strut"]}, slots)
    indices = evaluate(converted).as_dict()
    rescored = _rescored(record, converted, indices)
    for name in INDEX_NAMES:
        assert rescored[name] == indices[name], name
        assert rescored["improvement"][name] == pytest.approx(100.0 * (indices[name] / record["default"][name] - 1.0))
    assert rescored["feasible"] == all(indices[i] <= v for i, v in record["limits"].items() if v is not None)
