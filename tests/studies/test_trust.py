"""A stored run is read as it is only while the code, its file and the cache files it read are unchanged."""

from __future__ import annotations

import dataclasses
import json
import shutil
import warnings
from pathlib import Path

import pytest
from study_runs import quick_run, without_times

from iwmlib.indices import IllConditionedWarning
from iwmlib.studies import CATALOGUE, STUDIES, trust


def _refusing(monkeypatch, names=STUDIES):
    """Make every study in ``names`` fail if it actually runs; returns the list of those that tried."""
    tried = []
    for name in names:
        study = CATALOGUE[name]

        def refuse(ctx, dependency, name=name):
            tried.append(name)
            raise AssertionError(f"{name} ran")

        monkeypatch.setitem(CATALOGUE, name, dataclasses.replace(study, run=refuse))
    return tried


def _copy(results, tmp_path):
    target = tmp_path / "results"
    shutil.copytree(results, target)
    return target


@pytest.mark.parametrize("name", STUDIES)
def test_a_second_run_reads_the_stored_run_and_returns_the_same_records(quick_studies, monkeypatch, name):
    results, records = quick_studies
    _refusing(monkeypatch)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        again = quick_run(name, results)
    assert again == records[name]
    assert [w for w in caught if not issubclass(w.category, IllConditionedWarning)] == []


def test_another_code_runs_the_study_again(quick_studies, tmp_path, monkeypatch):
    results = _copy(quick_studies[0], tmp_path)
    monkeypatch.setattr(trust, "code_fingerprint", lambda: "another code")
    tried = _refusing(monkeypatch, ["strut"])
    with pytest.raises(AssertionError, match="strut ran"):
        quick_run("strut", results)
    assert tried == ["strut"]


def test_an_edited_run_file_or_cache_file_runs_the_study_again(quick_studies, tmp_path, monkeypatch):
    results = _copy(quick_studies[0], tmp_path)
    (run_file,) = (results / "strut").glob("*.json")
    data = json.loads(run_file.read_text())
    data["records"][0]["J1"] *= 0.5
    run_file.write_text(json.dumps(data))
    tried = _refusing(monkeypatch, ["strut"])
    with pytest.raises(AssertionError, match="strut ran"):
        quick_run("strut", results)
    shutil.copy(quick_studies[0] / "strut" / run_file.name, run_file)  # the run file as written
    (trusted,) = (results / "cache" / "runs" / "strut").glob("*.json")
    used = sorted(json.loads(trusted.read_text())["cache"])
    target = results / "cache" / f"{used[0]}.json"
    target.write_text(target.read_text() + " ")  # same record, other bytes
    with pytest.raises(AssertionError, match="strut ran"):
        quick_run("strut", results)
    assert tried == ["strut", "strut"]


def test_what_a_run_noted_is_said_again_by_a_read(quick_studies, tmp_path, monkeypatch):
    results = _copy(quick_studies[0], tmp_path)
    for path in (results / "cache" / "runs" / "strut").glob("*.json"):
        path.unlink()  # so that strut runs
    study = CATALOGUE["strut"]

    def noting(ctx, dependency):
        ctx.noted.append(IllConditionedWarning("a lightly damped design", 3, 2e-9))
        return study.run(ctx, dependency)

    monkeypatch.setitem(CATALOGUE, "strut", dataclasses.replace(study, run=noting))
    said = []
    for _ in range(2):  # the run, then a read of it
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            records = quick_run("strut", results)
        said.append([(w.category, w.message.count, w.message.bound) for w in caught])
        monkeypatch.setitem(CATALOGUE, "strut", dataclasses.replace(study, run=_refusing_run))
    assert said[0] == said[1] == [(IllConditionedWarning, 3, 2e-9)]
    assert without_times(records) == without_times(quick_studies[1]["strut"])


def _refusing_run(ctx, dependency):
    raise AssertionError("the study ran")


def test_the_fingerprint_sees_the_studies_code_but_not_the_books(tmp_path, monkeypatch):
    package = tmp_path / "iwmlib"
    shutil.copytree(Path(trust.__file__).parents[1], package, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(trust, "__file__", str(package / "studies" / "trust.py"))

    def fingerprint():
        trust.code_fingerprint.cache_clear()
        return trust.code_fingerprint()

    before = fingerprint()
    (package / "book" / "run.py").write_text((package / "book" / "run.py").read_text() + "\n# a page's code\n")
    assert fingerprint() == before
    (package / "studies" / "strut.py").write_text((package / "studies" / "strut.py").read_text() + "\n# a study\n")
    assert fingerprint() != before
    trust.code_fingerprint.cache_clear()
