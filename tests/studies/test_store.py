"""iwmlib.studies.store: stored runs keyed by their inputs, never overwritten by other inputs."""

import functools

import pytest

from iwmlib.optimise import Budget, Problem, optimise
from iwmlib.studies.store import list_runs, read_run, run_key, run_path, write_run

INPUTS = {"profile": "quick", "seed": 0}


@functools.cache
def _strut_record(j1: float = 1.25) -> dict:
    """A record of the ``strut`` study (a small real optimisation, labelled), its J1 set to ``j1`` [m/s^2]."""
    budget = Budget(population=4, generations=2, local_evaluations=20, local_starts=1)
    record = optimise(Problem("J1", {"strut": "III-3"}), budget=budget).record
    labels = {"study": "strut", "case": "H=III-3", "group": "strut", "stage": "full", "profile": "quick"}
    return {**labels, **record, "key": "0" * 24, "warnings": [], "J1": j1}


@pytest.fixture
def records():
    return [_strut_record()]


def test_round_trip_and_key(tmp_path, records):
    path = write_run(tmp_path, "strut", INPUTS, records)
    assert path == run_path(tmp_path, "strut", run_key(INPUTS))
    assert read_run(tmp_path, "strut", INPUTS) == records


def test_other_inputs_are_stored_beside(tmp_path, records):
    write_run(tmp_path, "strut", INPUTS, records)
    other = dict(INPUTS, seed=1)
    write_run(tmp_path, "strut", other, [_strut_record(2.0)])
    assert read_run(tmp_path, "strut", INPUTS) == records
    runs = list_runs(tmp_path)
    assert len(runs) == 2 and {r.study for r in runs} == {"strut"}
    assert read_run(tmp_path, "strut", {"profile": "full", "seed": 0}) is None


def test_an_unchanged_run_is_not_rewritten(tmp_path, records):
    path = write_run(tmp_path, "strut", INPUTS, records)
    before = path.stat().st_mtime_ns
    write_run(tmp_path, "strut", INPUTS, records)
    assert path.stat().st_mtime_ns == before
