"""The studies: records, caching, resuming, parallel runs, errors and the CLI."""

import json

import pytest
from study_runs import LAYOUTS, quick_run, without_times

import iwmlib.studies.engine as engine
from iwmlib.cli import main
from iwmlib.optimise import design_from_record
from iwmlib.studies import (
    PROFILE_SETTINGS,
    PROFILES,
    STUDIES,
    best,
    load_study,
    result_path,
    run_inputs,
    run_study,
    summarise,
)

QUICK = PROFILE_SETTINGS["quick"]


def test_every_study_writes_its_records(quick_studies):
    results, records = quick_studies
    assert STUDIES == (
        "bushes",
        "jm_all",
        "strut",
        "relaxation",
        "all",
        "sensitivity",
        "fullband",
        "pareto",
        "passive_bound",
        "robustness",
        "practical",
    )
    assert PROFILES == ("quick", "full")
    for name in STUDIES:
        # the run of these inputs (tests/studies/test_sensitivity.py stores other runs of sensitivity beside it)
        path = result_path(name, "quick", results_dir=results, layouts=LAYOUTS)
        stored = json.loads(path.read_text(), parse_constant=lambda c, p=path: pytest.fail(f"{p} has {c}"))
        assert stored["schema"] == "iwm-study-1" and stored["study"] == name and stored["key"] == path.stem
        loaded = stored["records"]
        assert loaded == load_study(name, "quick", results_dir=results, layouts=LAYOUTS) == records[name]
        assert all(rec["study"] == name and rec["profile"] == "quick" for rec in loaded)
    assert (results / "cache").is_dir()


def test_optimisation_records_are_feasible_and_complete(quick_studies):
    _, records = quick_studies
    for name in ("bushes", "jm_all", "strut", "relaxation", "all", "fullband"):  # pareto: see test_pareto_study
        for rec in records[name]:
            assert rec["feasible"] and all(s >= 0 for s in rec["slacks"].values()), rec["case"]
            for slot in ("strut", "stator_bush", "rotor_bush"):
                assert set(rec[slot]) - {"layout"} <= {"k", "c", "b"}
            assert {"case", "group", "stage", "key", "J1", "J3", "Jm", "Jm_H2", "relaxation"} <= set(rec)


def test_later_studies_start_from_earlier_optima(quick_studies):
    _, records = quick_studies
    pair = min((r for r in records["bushes"] if r["group"] == "pair"), key=lambda r: r["Jm"])
    assert best(records["jm_all"], objective="Jm")["Jm"] <= pair["Jm"]
    for objective in ("J1", "J3"):
        strut = best(records["strut"], objective=objective)
        relaxed = [r for r in records["relaxation"] if r["objective"] == objective]
        assert [r["relaxation"] for r in relaxed] == list(QUICK.relaxations)
        # relaxation 0 restarts from the strut optimum through log10 space (its values may move by one
        # unit in the last place), so "no worse" holds up to rounding
        assert all(r[objective] <= strut[objective] * (1 + 1e-12) for r in relaxed)
        assert {r["strut"]["layout"] for r in relaxed} == {strut["strut"]["layout"]}


def test_stage_selection():
    from iwmlib.studies import Stage
    from iwmlib.studies.engine import _selected

    recs = [{"objective": "J3", "J3": v} for v in (10.0, 9.0, 9.02, 9.5, 9.04, 12.0)]
    budget = QUICK.budget
    assert _selected(recs, Stage("refine", budget, keep=2)) == [1, 2]
    assert _selected(recs, Stage("shortlist", budget, keep=1, tolerance=0.005)) == [1, 2, 4]
    assert _selected(recs, Stage("shortlist", budget, keep=1, tolerance=0.005, cap=2)) == [1, 2]
    assert _selected(recs, Stage("shortlist", budget, keep=4, tolerance=0.005)) == [1, 2, 4, 3]
    assert _selected([], Stage("refine", budget, keep=3)) == []
    for bad in ({"keep": 0}, {"cap": 2.5}, {"tolerance": -1.0}, {"budget": 3}):
        with pytest.raises(ValueError, match="stage 'x'"):
            Stage("x", **{"budget": budget, **bad})


def test_a_run_spec_is_what_the_run_functions_build(tmp_path):
    import dataclasses

    from iwmlib.studies import RunSpec
    from iwmlib.studies.store import run_key, run_path

    spec = RunSpec("sensitivity", results_dir=tmp_path, layouts=LAYOUTS)
    ctx = spec.context()
    assert ctx.options == {"elements": ["c", "b"], "span": QUICK.spread, "grid": QUICK.grid} and ctx.layouts == LAYOUTS
    assert run_path(tmp_path, "sensitivity", run_key(run_inputs(ctx))) == result_path(
        "sensitivity", results_dir=tmp_path, layouts=LAYOUTS
    )
    with pytest.raises(dataclasses.FrozenInstanceError):
        spec.seed = 1
    dependency = RunSpec.dependency(ctx, "all")
    assert (dependency.name, dependency.options, dependency.layouts, dependency.seed) == ("all", None, LAYOUTS, 0)
    assert dependency.context().options == {}
    with pytest.raises(ValueError, match="unknown study 'nope'"):
        RunSpec("nope").context()
    assert not any(tmp_path.iterdir())


def test_study_without_options_refuses_them(tmp_path):
    with pytest.raises(ValueError, match="study 'strut' takes no options"):
        run_study("strut", results_dir=tmp_path, progress=False, options={"span": 0.1})


def test_cached_study_is_not_recomputed(quick_studies, monkeypatch):
    results, records = quick_studies

    def fail(*args, **kwargs):
        raise AssertionError("a cached optimisation was recomputed")

    monkeypatch.setattr(engine, "optimise", fail)
    assert quick_run("all", results) == records["all"]  # also re-reads bushes and strut


def test_interrupted_study_resumes(quick_studies, tmp_path, monkeypatch):
    _, records = quick_studies
    real = engine.optimise
    calls = []

    def interrupted(*args, **kwargs):
        if len(calls) == 3:
            raise KeyboardInterrupt
        calls.append(1)
        return real(*args, **kwargs)

    monkeypatch.setattr(engine, "optimise", interrupted)
    with pytest.raises(KeyboardInterrupt):
        quick_run("strut", tmp_path)
    assert len(list((tmp_path / "cache").glob("*.json"))) == 3
    assert not (tmp_path / "strut").exists()

    def counted(*args, **kwargs):
        calls.append(1)
        return real(*args, **kwargs)

    calls.clear()
    monkeypatch.setattr(engine, "optimise", counted)
    resumed = quick_run("strut", tmp_path)
    assert len(calls) == len(resumed) - 3
    assert without_times(resumed) == without_times(records["strut"])


def test_parallel_run_matches_serial(quick_studies, tmp_path):
    _, records = quick_studies
    assert without_times(quick_run("strut", tmp_path, n_jobs=2)) == without_times(records["strut"])


def test_other_inputs_are_other_cache_entries(quick_studies, tmp_path):
    from iwmlib import VehicleParameters

    recs = quick_run("strut", tmp_path, layouts=("I-1",), params=VehicleParameters(m2=400.0), seed=1)
    assert all(rec["params"]["m2"] == 400.0 and rec["seed"] == 1 for rec in recs)
    assert {rec["key"] for rec in recs}.isdisjoint({rec["key"] for rec in quick_studies[1]["strut"]})


@pytest.mark.parametrize(
    "name, kwargs, message",
    [
        ("bush", {}, "unknown study 'bush'; known: bushes, jm_all"),
        ("strut", {"profile": "medium"}, "unknown profile 'medium'"),
        ("strut", {"method": "slow"}, "unknown method 'slow'"),
        ("strut", {"layouts": ("III-9",)}, "unknown layout 'III-9'"),
        ("strut", {"layouts": ()}, "at least one layout"),
        ("strut", {"layouts": "III-2"}, "sequence of layout names"),
        ("strut", {"n_jobs": 0}, "n_jobs must be a positive integer"),
        ("strut", {"seed": -2}, "seed must be a non-negative integer"),
    ],
)
def test_bad_study_inputs(tmp_path, name, kwargs, message):
    with pytest.raises(ValueError, match=message):
        run_study(name, results_dir=tmp_path, progress=False, **kwargs)
    assert not any(tmp_path.iterdir())


def test_load_study_errors(tmp_path):
    with pytest.raises(ValueError, match="unknown study"):
        load_study("everything", results_dir=tmp_path)
    with pytest.raises(FileNotFoundError, match="no stored run of study 'strut' with these inputs"):
        load_study("strut", results_dir=tmp_path)


def test_best(quick_studies):
    _, records = quick_studies
    strut = records["strut"]
    with pytest.raises(ValueError, match="pass objective="):
        best(strut)
    with pytest.raises(ValueError, match="no feasible record"):
        best(strut, objective="Jm")
    j1 = best(strut, objective="J1")
    assert j1["J1"] == min(r["J1"] for r in strut if r["objective"] == "J1")
    damper = best(strut, objective="J1", where={"case": "H=I-1"})
    assert damper == best(strut, objective="J1", where=lambda r: r["case"] == "H=I-1")
    assert damper["improvement"]["J1"] == pytest.approx(0.0, abs=1e-6)
    assert design_from_record(j1).strut.name == j1["strut"]["layout"]


def test_summaries(quick_studies):
    _, records = quick_studies
    for name in STUDIES:
        rows = summarise(name, records[name])
        assert rows and all(
            {"label", "index", "value", "default", "change_percent", "paper_percent"} <= set(r) for r in rows
        )
    assert any(r["paper_percent"] == -82.5 for r in summarise("bushes", records["bushes"]))


def test_cli_optimise(tmp_path, capsys):
    code = main(["optimise", "strut", "--results-dir", str(tmp_path), "--no-progress", "--jobs", "1"])
    out, err = capsys.readouterr()
    assert code == 0, err
    assert "best strut, J1" in out and "damper strut, J3" in out and len(list((tmp_path / "strut").glob("*.json"))) == 1


@pytest.mark.parametrize(
    "argv, message",
    [
        (["optimise", "everything"], "unknown study 'everything'"),
        (["optimise", "strut", "--param", "m9=3"], "unknown vehicle parameter 'm9'"),
        (["optimise", "strut", "--kappa", "-1"], "kappa must be positive"),
        (["optimise", "strut", "--jobs", "0"], "n_jobs must be a positive integer"),
        (["optimise", "sensitivity", "-o", "span=2"], "span must be a number with 0 < span < 1"),
        (["optimise", "sensitivity", "-o", "elements=[k,x]"], "elements must be one or two of k, c, b"),
        (["optimise", "strut", "-o", "span=0.1"], "study 'strut' takes no options"),
    ],
)
def test_cli_bad_input(tmp_path, capsys, argv, message):
    code = main([*argv, "--results-dir", str(tmp_path), "--no-progress"])
    out, err = capsys.readouterr()
    assert code == 2 and out == "" and err.count("\n") == 1
    assert err.startswith("iwm: error:") and message in err
