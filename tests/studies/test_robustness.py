"""The robustness study: vehicles drawn around the reconstructed Table 1, the headline optima re-found for each."""

import math

import numpy as np
import pytest
from study_runs import LAYOUTS, quick_run, without_times

import iwmlib.studies.engine as engine
from iwmlib.cli import main
from iwmlib.indices import evaluate
from iwmlib.model import iwm_model
from iwmlib.optimise import FEASIBILITY_MARGIN, default_design_indices, design_from_record
from iwmlib.paper import PAPER_DEFAULT, matches_benchmark, round_significant
from iwmlib.parameters import RECONSTRUCTED, TABLE1_PROVENANCE, UNSPRUNG_MASSES, VehicleParameters, draw_vehicles
from iwmlib.studies import result_path, run_study, summarise
from iwmlib.studies.profiles import ROBUSTNESS_SETTINGS
from iwmlib.studies.records import (
    ROBUST_HEADLINES,
    ROBUST_SAMPLES,
    best_pair,
    robust_correlations,
    robust_distribution,
    robust_distributions,
    robust_headline_records,
    robust_pair_changes,
    robust_pair_margins,
    robust_shortlist_check,
)

QUICK = ROBUSTNESS_SETTINGS["quick"]
BASE = VehicleParameters()
STATED = [name for name, source in TABLE1_PROVENANCE.items() if source == "stated"]


@pytest.fixture(scope="module")
def robust(tmp_path_factory):
    """The robustness study (and its dependencies), quick profile, into a temporary results directory."""
    results = tmp_path_factory.mktemp("results")
    return results, quick_run("robustness", results), quick_run("bushes", results)


# --------------------------------------------------------------------------
# the draws


@pytest.mark.parametrize("total", ["kept", "free"])
def test_draws_are_reproducible_and_keep_the_stated_values(total):
    span = 0.15
    draws = draw_vehicles(40, span, seed=3, unsprung_total=total)
    again = draw_vehicles(40, span, seed=3, unsprung_total=total)
    assert [d.params for d in draws] == [d.params for d in again]
    assert [d.params for d in draw_vehicles(10, span, seed=3, unsprung_total=total)] == [d.params for d in draws[:10]]
    assert [d.params for d in draw_vehicles(10, span, seed=4, unsprung_total=total)] != [d.params for d in draws[:10]]
    assert [d.index for d in draws] == list(range(1, 41))
    for d in draws:
        for name in STATED:
            assert getattr(d.params, name) == getattr(BASE, name), name
        assert set(d.factors) == set(RECONSTRUCTED)
        assert all(1 - span <= f <= 1 + span for f in d.factors.values())
        for name in RECONSTRUCTED:
            ratio = getattr(d.params, name) / getattr(BASE, name)
            if name in UNSPRUNG_MASSES and total == "kept":
                assert (1 - span) / (1 + span) <= ratio <= (1 + span) / (1 - span)
            else:
                assert ratio == pytest.approx(d.factors[name], rel=1e-12)
    totals = np.array([d.params.unsprung_mass for d in draws])
    if total == "kept":
        np.testing.assert_allclose(totals, BASE.unsprung_mass, rtol=1e-12)
    else:
        assert np.ptp(totals) > 1.0  # the total varies with the draw


def test_draws_are_log_uniform_over_the_span():
    factors = np.array([list(d.factors.values()) for d in draw_vehicles(4000, 0.15, seed=0)])
    logs = np.log(factors)
    assert logs.min() >= math.log(0.85) and logs.max() <= math.log(1.15)
    # uniform in log: the mean is the middle of the log interval, the quartiles a quarter in
    middle = 0.5 * (math.log(0.85) + math.log(1.15))
    assert abs(logs.mean() - middle) < 0.005
    assert np.quantile(logs, 0.25) == pytest.approx(middle - 0.25 * math.log(1.15 / 0.85), abs=0.01)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"count": 0}, "count of vehicles must be a positive integer"),
        ({"count": 2, "span": -0.1}, "span must be a number with 0 < span < 1"),
        ({"count": 2, "span": 1.0}, "span must be a number with 0 < span < 1"),
        ({"count": 2, "seed": -1}, "seed must be a non-negative integer"),
        ({"count": 2, "unsprung_total": "kg"}, "unsprung_total must be one of kept, free"),
    ],
)
def test_bad_draws_are_refused(kwargs, message):
    with pytest.raises(ValueError, match=message):
        draw_vehicles(**kwargs)


def test_eq7_check_at_two_significant_digits():
    assert round_significant(928.537, 2) == 930 and round_significant(2.26487e-6, 2) == pytest.approx(2.3e-6)
    assert round_significant(1.47332, 2) == 1.5 and round_significant(0.0, 2) == 0.0
    assert matches_benchmark(default_design_indices().as_dict())
    assert matches_benchmark(PAPER_DEFAULT)
    assert not matches_benchmark({**PAPER_DEFAULT, "J3": 936.0})
    assert not matches_benchmark(default_design_indices(BASE.with_overrides({"k1": 300e3})).as_dict())
    with pytest.raises(ValueError, match="digits must be a positive integer"):
        round_significant(1.0, 0)


# --------------------------------------------------------------------------
# the study


def test_every_vehicle_has_every_headline(robust):
    _, records, _ = robust
    by_draw = robust_headline_records(records)
    draws = {rec["draw"]: rec["sample"] for rec in records}
    assert [d for d, s in draws.items() if s == "nominal"] == [0]
    assert sum(s == "random" for s in draws.values()) == QUICK.vehicles
    assert sum(s == "eq7" for s in draws.values()) == QUICK.consistent
    assert set(draws.values()) <= set(ROBUST_SAMPLES)
    assert set(by_draw) == set(draws)
    for recs in by_draw.values():
        assert set(recs) == set(ROBUST_HEADLINES)
    pairs = [r for r in records if r["headline"] == "best bush pair, Jm"]
    per_draw = len(LAYOUTS) ** 2 - 1
    assert sum(r["stage"] == "screen" for r in pairs) == per_draw * len(draws)
    assert sum(r["stage"] == "refine" for r in pairs) <= QUICK.refine_pairs * len(draws)
    for objective in ("J1", "J3"):
        mine = [r for r in records if r["headline"] == f"all parameters, {objective}"]
        assert sum(r["stage"] == "full" for r in mine) == len(draws)
        refined = [r for r in mine if r["stage"] == "refine"]
        assert len(refined) == QUICK.all_refine  # the vehicles with the smallest gains, again
        gains = sorted((r["improvement"][objective] for r in mine if r["stage"] == "full"), reverse=True)
        first = {r["draw"]: r["improvement"][objective] for r in mine if r["stage"] == "full"}
        assert sorted((first[r["draw"]] for r in refined), reverse=True) == gains[: QUICK.all_refine]


def test_records_are_the_drawn_vehicles_with_their_eq7_flag(robust):
    _, records, _ = robust
    drawn = {d.index: d for d in draw_vehicles(QUICK.vehicles, QUICK.span, 0)}
    flags = {}
    for rec in records:
        assert {"study", "case", "group", "stage", "headline", "draw", "sample", "eq7_consistent", "key"} <= set(rec)
        assert rec["study"] == "robustness" and rec["span"] == QUICK.span and rec["unsprung_total"] == "kept"
        params = VehicleParameters(**rec["params"])
        if rec["draw"] == 0:
            assert params == BASE and rec["factors"] == {}
        elif rec["sample"] == "random":
            assert params == drawn[rec["draw"]].params and rec["factors"] == drawn[rec["draw"]].factors
        else:
            assert rec["eq7_consistent"] and rec["draw"] > QUICK.vehicles
        assert params.unsprung_mass == pytest.approx(BASE.unsprung_mass, rel=1e-12)
        flags.setdefault(rec["draw"], set()).add(rec["eq7_consistent"])
        if len(flags[rec["draw"]]) == 1 and rec["stage"] == "screen":
            assert rec["eq7_consistent"] == matches_benchmark(rec["default"])
    assert all(len(f) == 1 for f in flags.values())  # one flag per vehicle
    assert flags[0] == {True}  # the reconstructed Table 1 reproduces Eq. 7


def test_each_vehicle_is_held_to_its_own_default_indices(robust):
    _, records, _ = robust
    defaults = {}
    for rec in records:
        params = VehicleParameters(**rec["params"])
        key = tuple(sorted(rec["params"].items()))
        if key not in defaults:
            defaults[key] = default_design_indices(params).as_dict()
        own = defaults[key]
        for name, limit in rec["limits"].items():
            if limit is not None:
                assert limit == pytest.approx(own[name], rel=1e-12), name
        assert rec["default"]["J1"] == pytest.approx(own["J1"], rel=1e-12)
        indices = evaluate(design_from_record(rec), iwm_model(params)).as_dict()
        assert rec["feasible"] and rec["crosscheck_ok"]
        for name, limit in rec["limits"].items():
            if limit is not None:
                assert indices[name] <= limit * (1 + FEASIBILITY_MARGIN), (rec["draw"], rec["case"], name)
        assert rec[rec["objective"]] == pytest.approx(indices[rec["objective"]], rel=1e-9)
        assert rec["improvement"][rec["objective"]] <= 1e-9  # never worse than the default design
    drawn_defaults = {k for k in defaults if dict(k) != BASE.as_dict()}
    assert len(drawn_defaults) == QUICK.vehicles + QUICK.consistent  # every drawn vehicle has its own limits


def test_distributions_summary_and_pair_changes(robust):
    _, records, bushes = robust
    dists = robust_distributions(records)
    assert [d["headline"] for d in dists] == list(ROBUST_HEADLINES)
    for d in dists:
        assert d["random"]["n"] == QUICK.vehicles and d["eq7"]["n"] >= QUICK.consistent
        assert d["random"]["min"] <= d["random"]["q1"] <= d["random"]["median"] <= d["random"]["q3"]
        assert d["random"]["q3"] <= d["random"]["max"] <= 0.0 and d["nominal"] <= 0.0
    reference = best_pair(bushes)
    pair = (reference["stator_bush"]["layout"], reference["rotor_bush"]["layout"])
    changes = robust_pair_changes(records, pair)
    assert changes["draws"] == QUICK.vehicles + QUICK.consistent
    assert 0 <= changes["changed"] <= changes["draws"] and sum(changes["winners"].values()) == changes["draws"]
    assert 0 <= changes["eq7_changed"] <= changes["eq7_draws"] >= QUICK.consistent
    rows = summarise("robustness", records)
    assert {r["label"] for r in rows} >= {f"{h}, base vehicle" for h in ROBUST_HEADLINES}
    assert any(r["paper_percent"] == -82.5 for r in rows)
    assert robust_distribution([]) == {"n": 0, "min": None, "q1": None, "median": None, "q3": None, "max": None}
    assert robust_distribution([3.0, 1.0, 2.0])["median"] == 2.0


def test_a_rerun_reads_the_cache_and_options_enter_the_key(robust, monkeypatch):
    results, records, _ = robust

    def refuse(self):
        raise AssertionError("nothing should be optimised again")

    monkeypatch.setattr(engine.Task, "solve", refuse)
    assert without_times(quick_run("robustness", results)) == without_times(records)
    paths = {
        result_path("robustness", results_dir=results, layouts=LAYOUTS, options=opts)
        for opts in (None, {"span": 0.1}, {"vehicles": 5}, {"unsprung_total": "free"}, {"draw_seed": 1})
    }
    assert len(paths) == 5


@pytest.mark.parametrize(
    "options, message",
    [
        ({"vehicles": 0}, "vehicles must be an integer from 1 to 1000"),
        ({"vehicles": 2.5}, "vehicles must be an integer from 1 to 1000"),
        ({"consistent": -1}, "consistent must be an integer from 0 to 1000"),
        ({"span": -0.15}, "span must be a number with 0 < span < 1"),
        ({"span": 1.5}, "span must be a number with 0 < span < 1"),
        ({"draw_seed": -2}, "draw_seed must be a non-negative integer"),
        ({"unsprung_total": "renormalised"}, "unsprung_total must be one of kept, free"),
        ({"grid": 5}, "unknown option 'grid' of study 'robustness'"),
    ],
)
def test_bad_options_are_refused_before_any_work(tmp_path, options, message):
    with pytest.raises(ValueError, match=message):
        run_study("robustness", results_dir=tmp_path, options=options, progress=False)
    assert not any(tmp_path.iterdir())


def test_cli_bad_option_is_one_line(tmp_path, capsys):
    code = main(["optimise", "robustness", "-o", "vehicles=0", "--results-dir", str(tmp_path), "--no-progress"])
    _, err = capsys.readouterr()
    assert code == 2 and "vehicles must be an integer from 1 to 1000" in err and len(err.strip().splitlines()) == 1


def test_drawn_vehicles_screen_the_base_vehicles_shortlist(robust, monkeypatch):
    import dataclasses

    results, records, bushes = robust
    short = dataclasses.replace(QUICK, shortlist=1, full_screen_draws=1)
    monkeypatch.setitem(ROBUSTNESS_SETTINGS, "quick", short)
    recs = quick_run("robustness", results)
    screens = [r for r in recs if r["headline"] == "best bush pair, Jm" and r["stage"] == "screen"]
    per_draw = len(LAYOUTS) ** 2 - 1
    for draw in {r["draw"] for r in recs}:
        mine = [r for r in screens if r["draw"] == draw]
        every = draw in (0, 1)  # the base vehicle and the first random draw screen every pair
        assert len(mine) == (per_draw if every else 1) and all(r["every_pair"] == every for r in mine)
        if not every:
            assert [r["base_rank"] for r in mine] == [1]
    ranks = sorted(r["base_rank"] for r in screens if r["draw"] == 0)
    assert ranks == list(range(1, per_draw + 1))
    top = [r for r in screens if r["draw"] == 0 and r["base_rank"] == 1][0]
    assert top["case"] == best_pair(bushes)["case"]
    check = robust_shortlist_check(recs)
    assert set(check["ranks"]) == {1} and 1 <= check["worst"] <= per_draw


def _synthetic(draw, headline, change, pair=("I-1", "I-1"), sample="random", **params):
    index = ROBUST_HEADLINES[headline][1]
    return {
        "headline": headline,
        "draw": draw,
        "sample": sample,
        "feasible": True,
        "eq7_consistent": False,
        index: 1.0 + change / 100,
        "improvement": {index: change},
        "stator_bush": {"layout": pair[0]},
        "rotor_bush": {"layout": pair[1]},
        "params": {"m1": 60.0, "k1": 4e5, **params},
    }


def test_pair_margins_and_rank_correlations_of_synthetic_records():
    pair = "best bush pair, Jm"
    records = [
        _synthetic(1, pair, -99.0, ("III-4", "III-3")),
        _synthetic(1, pair, -98.5, ("III-5", "III-3")),
        _synthetic(1, pair, -98.9, ("III-4", "III-3")),  # a worse record of the same pair does not count
        _synthetic(2, pair, -97.0, ("III-6", "III-7")),
    ]
    assert robust_pair_margins(records) == {1: pytest.approx(0.5)}  # draw 2 has a single pair
    changes = robust_pair_changes(records, ("III-4", "III-3"))
    assert changes["draws"] == 2 and changes["changed"] == 1
    assert changes["winners"] == {"G=III-4, Y=III-3": 1, "G=III-6, Y=III-7": 1}
    j1 = "all parameters, J1"
    records = [_synthetic(d, j1, -10.0 - d, k1=4e5 * (1 + 0.01 * d), m1=60.0) for d in range(1, 6)]
    corr = robust_correlations(records, ["k1", "m1"])[j1]
    assert corr["k1"] == pytest.approx(-1.0) and math.isnan(corr["m1"])  # m1 does not vary


# --------------------------------------------------------------------------
# the comfort option


def test_robustness_with_the_weighted_comfort_index(tmp_path):
    records = quick_run("robustness", tmp_path, options={"comfort": "J1_Wk", "vehicles": 1, "consistent": 0})
    comfort = [r for r in records if r["headline"] == "all parameters, J1"]
    assert comfort and {r["objective"] for r in comfort} == {"J1_Wk"}
    assert {r["objective"] for r in records if r["headline"] == "all parameters, J3"} == {"J3"}
