"""The hostile inputs of issue 19: each case right, or refused with one line and exit 2.

(The classes they stand for are covered too: stability decided exactly where
a float test is unsure, a cache that recomputes what it derives, study options
checked where they are parsed; the input space as a whole in
tests/test_cli_properties.py.)
"""

from __future__ import annotations

import json
import math
import shutil
import warnings

import numpy as np
import pytest
from study_runs import LAYOUTS, quick_run, without_times

import iwmlib as iwm
from iwmlib.cli import main
from iwmlib.indices import StateSpaceAccuracyWarning
from iwmlib.networks import symbols
from iwmlib.studies import CacheMismatchWarning


def _indices(capsys, *args):
    code = main(["indices", "--json", *args])
    out, err = capsys.readouterr()
    return code, (json.loads(out) if out else None), err


def _one_line(capsys, argv):
    code = main(argv)
    out, err = capsys.readouterr()
    assert code == 2 and out == "" and err.startswith("iwm: error:") and err.count("\n") == 1, (code, out, err)
    return err


# ---------------------------------------------------------------- wrong answers


@pytest.mark.parametrize("method", ["exact", "polynomial", "state-space"])
def test_a_passive_design_inside_the_ranges_is_stable_on_every_route(capsys, method):
    code, values, err = _indices(capsys, "--strut", "III-2:k=1e12,c=1e-6,b=1e12", "--method", method)
    assert code == 0 and values["J1"] == pytest.approx(17.17852942645749, rel=1e-9), err


@pytest.mark.parametrize(
    "spec", ["biquadratic:num=1/0/1,den=1/0/1", "biquadratic:num=1e300/1e300/1e300,den=1e300/1e300/1e300"]
)
@pytest.mark.parametrize("method", ["exact", "polynomial", "state-space"])
def test_a_biquadratic_that_is_one_is_the_damper_c_1(capsys, spec, method):
    _, damper, _ = _indices(capsys, "--strut", "I-1:c=1")
    code, values, err = _indices(capsys, "--strut", spec, "--method", method)
    assert code == 0 and "warning: overflow" not in err
    for key in damper:
        assert values[key] == pytest.approx(damper[key], rel=1e-9)


def test_the_state_space_route_never_calls_a_passive_design_unstable_silently():
    """Random inerter designs over the optimiser's bounds: inf only with a warning, otherwise the exact values."""
    rng = np.random.default_rng(19)
    model, road = iwm.iwm_model(), iwm.Road()
    names = [n for n in LAYOUTS if n != "I-1"]
    spans = {"k": (2, 8), "c": (1, 6), "b": (-1, 5)}
    for _ in range(120):
        chosen = {slot: str(rng.choice(names)) for slot in iwm.SLOTS}
        design = iwm.Design(
            **{
                slot: iwm.absorber(name, **{sym: 10 ** rng.uniform(*spans[sym]) for sym in symbols(iwm.LAYOUTS[name])})
                for slot, name in chosen.items()
            }
        )
        exact = iwm.evaluate(design, model, road, method="exact")
        assert all(math.isfinite(v) for v in exact.as_dict().values())
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            other = iwm.evaluate(design, model, road, method="state-space")
        vouched = not any(issubclass(w.category, StateSpaceAccuracyWarning) for w in caught)
        if vouched:
            assert all(math.isfinite(v) for v in other.as_dict().values()), design


def test_the_positive_real_test_has_no_hidden_slack(capsys):
    err = _one_line(capsys, ["indices", "--strut", "biquadratic:num=1/0.999999996/1,den=1/1/4"])
    assert "not positive real" in err


# ---------------------------------------------------------------- the cache


@pytest.fixture(scope="module")
def strut_run(tmp_path_factory):
    results = tmp_path_factory.mktemp("results")
    return results, quick_run("strut", results)


def _copy(results, tmp_path):
    target = tmp_path / "results"
    shutil.copytree(results, target, ignore=shutil.ignore_patterns("verified"))  # no ledger: every read verifies
    return target


@pytest.mark.parametrize(
    "edit",
    [
        lambda r: {**r, "improvement": {**r["improvement"], r["objective"]: -99.0}},
        lambda r: {**r, "feasible": not r["feasible"]},
        lambda r: {**r, "active_constraints": ["J1", "J3", "Jm"]},
        lambda r: {**r, "limits": {k: (v * 2 if v else v) for k, v in r["limits"].items()}},
        lambda r: {**r, "crosscheck_ok": not r["crosscheck_ok"]},
        lambda r: {**r, "bounds": {**r["bounds"], "k": [1.0, 2.0]}},
        lambda r: {**r, "evaluations": 10**9},
    ],
    ids=["improvement", "feasible", "active", "limits", "crosscheck", "bounds", "evaluations"],
)
def test_the_cache_serves_no_field_it_has_not_checked(strut_run, tmp_path, edit):
    results = _copy(strut_run[0], tmp_path)
    target = sorted((results / "cache").glob("*.json"))[0]
    target.write_text(json.dumps(edit(json.loads(target.read_text()))))
    with pytest.warns(CacheMismatchWarning):
        again = quick_run("strut", results)
    assert without_times(again) == without_times(strut_run[1])


@pytest.mark.parametrize("content", [b"", b'{"key": "tru', b"\x00\x01\x02\xff", b"not json at all"])
def test_unreadable_cache_files_are_reported(strut_run, tmp_path, content):
    results = _copy(strut_run[0], tmp_path)
    target = sorted((results / "cache").glob("*.json"))[0]
    target.write_bytes(content)
    with pytest.warns(CacheMismatchWarning, match="not a JSON record"):
        again = quick_run("strut", results)
    assert without_times(again) == without_times(strut_run[1])


def test_a_verified_file_is_read_without_re_evaluation_only_while_unchanged(strut_run, tmp_path, monkeypatch):
    """The ledger: a second process trusts a file's bytes only if their digest is the one verified."""
    import iwmlib.studies.engine as engine
    import iwmlib.studies.trust as trust

    monkeypatch.setattr(trust, "read_trusted", lambda *args: None)  # the ledger alone: every run runs
    results = _copy(strut_run[0], tmp_path)
    quick_run("strut", results)  # verifies every file and writes the ledger
    assert list((results / "cache" / "verified").glob("*.json"))
    engine._VERIFIED.clear()  # as another process would start
    calls = []
    monkeypatch.setattr(engine, "cache_problem", lambda *a: calls.append(a) or None)
    quick_run("strut", results)
    assert calls == []
    target = sorted((results / "cache").glob("*.json"))[0]
    target.write_text(target.read_text().replace('"seed": 0', '"seed": 0 '))  # same record, other bytes
    engine._VERIFIED.clear()
    quick_run("strut", results)
    assert len(calls) == 1


# ---------------------------------------------------------------- options and paths


@pytest.mark.parametrize(
    "argv",
    [
        ["optimise", "sensitivity", "-o", "span=0.3", "-o", "span=0.4"],
        ["optimise", "robustness", "-o", "vehicles=1", "-o", "vehicles=2"],
        ["optimise", "sensitivity", "-o", "elements=[[k]]"],
        ["optimise", "sensitivity", "-o", "grid=100001"],
        ["optimise", "robustness", "-o", "span=0.999999"],
        ["optimise", "robustness", "--param", "k31=1", "-o", "span=0.5"],
        ["optimise", "robustness", "-o", "vehicles=100000"],
        ["optimise", "strut", "--dask", "inproc://nothing"],
        ["indices", "--strut", "biquadratic:num=0/1e300/0,den=0/1/0"],
        ["indices", "--kappa", "-inf"],
    ],
)
def test_refused_in_one_line(capsys, tmp_path, argv):
    _one_line(capsys, [*argv, *(["--results-dir", str(tmp_path)] if argv[0] == "optimise" else [])])


def test_results_of_a_file_is_refused(capsys, tmp_path):
    path = tmp_path / "a-file"
    path.write_text("x")
    assert "not a directory" in _one_line(capsys, ["results", "--results-dir", str(path)])


@pytest.mark.parametrize("name", ["data.js", "explorer-bundle.json", "data.txt"])
def test_export_explorer_never_writes_over_its_own_scripts(capsys, tmp_path, name):
    _one_line(capsys, ["export-explorer", str(tmp_path / name)])
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    "parameter", ["method=bogus", "speed_kmh=-5", "params={m2: -1}", "kappa=.nan", "seed=-1", "layouts=[III-9]"]
)
def test_bad_chapter_values_are_refused_before_anything_runs(capsys, tmp_path, parameter):
    err = _one_line(
        capsys,
        [
            "reproduce",
            "--only",
            "model",
            "-p",
            parameter,
            "--no-build",
            "--results-dir",
            str(tmp_path / "r"),
            "--book-dir",
            str(tmp_path / "book"),
        ],
    )
    assert "01_model_and_benchmark" in err
    assert not (tmp_path / "book" / "book" / "chapters" / "01_model_and_benchmark.ipynb").exists()


def test_no_front_point_is_worse_than_a_neighbour_that_holds_its_limits(tmp_path):
    from iwmlib.studies import run_study

    records = run_study("pareto", "quick", progress=False, results_dir=tmp_path)
    for rec in records:
        if rec.get("end") is not None:
            continue
        limits = {k: v for k, v in rec["limits"].items() if v is not None}
        x = rec["minimised"]
        mine = rec[x] if rec["feasible"] and rec["fallback"] is None else math.inf
        same = [r for r in records if r["design_set"] == rec["design_set"] and r["front"] == rec["front"]]
        better = [
            r
            for r in same
            if r is not rec
            and r["feasible"]
            and r["fallback"] is None
            and all(r[k] <= v for k, v in limits.items())
            and r[x] < mine * (1 - 1e-6)
        ]
        assert not better, (rec["front"], rec[x], [r[x] for r in better])
