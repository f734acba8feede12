"""iwmlib.studies.store: stored runs keyed by their inputs, never overwritten by other inputs."""

from iwmlib.studies.store import list_runs, read_run, run_key, run_path, write_run

INPUTS = {"profile": "quick", "seed": 0}
RECORDS = [{"J1": 1.25, "objective": "J1"}]


def test_round_trip_and_key(tmp_path):
    path = write_run(tmp_path, "strut", INPUTS, RECORDS)
    assert path == run_path(tmp_path, "strut", run_key(INPUTS))
    assert read_run(tmp_path, "strut", INPUTS) == RECORDS


def test_other_inputs_are_stored_beside(tmp_path):
    write_run(tmp_path, "strut", INPUTS, RECORDS)
    other = dict(INPUTS, seed=1)
    write_run(tmp_path, "strut", other, [{"J1": 2.0}])
    assert read_run(tmp_path, "strut", INPUTS) == RECORDS
    runs = list_runs(tmp_path)
    assert len(runs) == 2 and {r.study for r in runs} == {"strut"}
    assert read_run(tmp_path, "strut", {"profile": "full", "seed": 0}) is None


def test_an_unchanged_run_is_not_rewritten(tmp_path):
    path = write_run(tmp_path, "strut", INPUTS, RECORDS)
    before = path.stat().st_mtime_ns
    write_run(tmp_path, "strut", INPUTS, RECORDS)
    assert path.stat().st_mtime_ns == before
