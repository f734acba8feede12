"""Results are never lost or corrupted: runs keyed by inputs, a cache that verifies what it reads,
atomic chapters, and one-line errors for input and path problems."""

import json
import shutil
import warnings
from pathlib import Path

import pytest
from study_runs import LAYOUTS, quick_run, without_times

import iwmlib.studies.engine as engine
import iwmlib.studies.store as store
from iwmlib.cli import main
from iwmlib.road import Road
from iwmlib.studies import CacheMismatchWarning, list_runs, load_study


def _snapshot(directory: Path) -> dict[str, bytes]:
    return {str(p.relative_to(directory)): p.read_bytes() for p in sorted(directory.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def strut_run(tmp_path_factory):
    """The strut study, quick profile, into a fresh results directory; (results_dir, records)."""
    results = tmp_path_factory.mktemp("results")
    return results, quick_run("strut", results)


def _copy(results: Path, tmp_path: Path) -> Path:
    target = tmp_path / "results"
    shutil.copytree(results, target)
    return target


def test_a_rerun_with_other_inputs_adds_beside_the_old_results(strut_run, tmp_path):
    results = _copy(strut_run[0], tmp_path)
    before = _snapshot(results)
    other = quick_run("strut", results, road=Road.from_kmh(90.0))
    after = _snapshot(results)
    assert all(after[name] == content for name, content in before.items())  # every old file byte-identical
    assert len(list((results / "strut").glob("*.json"))) == 2
    assert load_study("strut", results_dir=results, layouts=LAYOUTS) == strut_run[1]
    assert load_study("strut", results_dir=results, layouts=LAYOUTS, road=Road.from_kmh(90.0)) == other
    speeds = sorted(round(run.inputs["road"]["speed"] * 3.6) for run in list_runs(results))
    assert speeds == [60, 90]


def test_a_rerun_with_the_same_inputs_writes_nothing(strut_run, tmp_path, monkeypatch):
    results = _copy(strut_run[0], tmp_path)

    def refuse(*args, **kwargs):
        raise PermissionError(13, "Permission denied", str(results))

    monkeypatch.setattr(store, "atomic_write_json", refuse)  # a read-only results directory
    monkeypatch.setattr(engine.JsonCache, "put", refuse)
    assert quick_run("strut", results) == strut_run[1]


def _cache_files(results: Path) -> list[Path]:
    return sorted((results / "cache").glob("*.json"))


def test_a_swapped_cache_file_is_recomputed_not_used(strut_run, tmp_path):
    results = _copy(strut_run[0], tmp_path)
    first, second = _cache_files(results)[:2]
    shutil.copy(second, first)
    with pytest.warns(CacheMismatchWarning, match="did not match what was asked"):
        again = quick_run("strut", results)
    assert without_times(again) == without_times(strut_run[1])


@pytest.mark.parametrize(
    "edit",
    [
        lambda rec: {**rec, "Jm": rec["Jm"] / 2},
        lambda rec: {**rec, "J1": rec["J1"] * 0.9, "feasible": True},
        lambda rec: {**rec, "strut": {**rec["strut"], "c": rec["strut"].get("c", 1.0) * 2}},
        lambda rec: {**rec, "schema": "iwm-optimise-0"},
        lambda rec: [],
        lambda rec: "a string",
        lambda rec: {**rec, "strut": "I-1"},
    ],
    ids=["halved-Jm", "lower-J1", "edited-design", "old-schema", "list", "string", "broken-design"],
)
def test_an_edited_cache_file_is_recomputed_not_used(strut_run, tmp_path, edit):
    results = _copy(strut_run[0], tmp_path)
    target = _cache_files(results)[0]
    target.write_text(json.dumps(edit(json.loads(target.read_text()))))
    with pytest.warns(CacheMismatchWarning):
        again = quick_run("strut", results)
    assert without_times(again) == without_times(strut_run[1])
    with warnings.catch_warnings():
        warnings.simplefilter("error", CacheMismatchWarning)
        assert without_times(quick_run("strut", results)) == without_times(strut_run[1])  # repaired: no second report


def test_a_stored_run_with_another_header_is_not_read(strut_run, tmp_path):
    results = _copy(strut_run[0], tmp_path)
    (path,) = (results / "strut").glob("*.json")
    data = json.loads(path.read_text())
    data["inputs"]["seed"] = 7
    path.write_text(json.dumps(data))
    with pytest.raises(FileNotFoundError, match="no stored run"):
        load_study("strut", results_dir=results, layouts=LAYOUTS)


def test_cli_results_lists_the_stored_runs(strut_run, capsys):
    assert main(["results", "--results-dir", str(strut_run[0])]) == 0
    out = capsys.readouterr().out
    assert out.count("\n") == 1 and out.startswith("strut") and "V=60 km/h" in out and "quick" in out


# --------------------------------------------------------------------------
# one-line errors


def _one_line_error(capsys, argv, status=2):
    code = main(argv)
    out, err = capsys.readouterr()
    assert code == status, err
    assert err.startswith("iwm: ") and err.count("\n") == 1, err
    return err


@pytest.mark.parametrize(
    "argv, message",
    [
        (
            ["indices", "--strut", "I-1:c=1e-300", "--stator-bush", "I-1:c=1e-300", "--rotor-bush", "I-1:c=1e-300"],
            "c = 1e-300 is outside",
        ),
        (["indices", "--strut", "III-7:k=1e-300,c=1e-300,b=1e-300"], "k = 1e-300 is outside"),
        (["indices", "--strut", "I-1:c=1e300"], "c = 1e+300 is outside"),
        (["indices", "--param", "m33=1e-300"], "m33 = 1e-300 kg is outside"),
        (["indices", "--param", "m2=400", "--param", "m2=380"], "parameter 'm2' is given twice"),
        (["indices", "--speed-kmh", "-60"], "speed_kmh must be positive"),
        (["optimise", "strut", "--param", "m33=1e-300", "--no-progress"], "m33 = 1e-300 kg is outside"),
        (["optimise", "strut", "--seed", "-1", "--no-progress"], "seed must be a non-negative integer"),
    ],
)
def test_bad_input_is_one_line(capsys, tmp_path, argv, message):
    if argv[0] == "optimise":
        argv = [*argv, "--results-dir", str(tmp_path)]
    assert message in _one_line_error(capsys, argv)


def test_a_repeated_option_is_refused(capsys):
    assert main(["indices", "--strut", "I-1:c=1", "--strut", "I-1:c=2"]) == 2
    assert "--strut is given twice" in capsys.readouterr().err


def test_paths_that_cannot_be_used_are_one_line(capsys):
    err = _one_line_error(capsys, ["optimise", "strut", "--results-dir", "/dev/null/x", "--no-progress", "--jobs", "1"])
    assert "/dev/null" in err
    err = _one_line_error(capsys, ["reproduce", "--only", "model", "--no-build", "--book-dir", "/dev/null/x"])
    assert "/dev/null" in err


def test_ctrl_c_is_one_line_and_says_what_is_cached(capsys, tmp_path, monkeypatch):
    def interrupted(*args, **kwargs):
        (tmp_path / "cache").mkdir(exist_ok=True)
        (tmp_path / "cache" / "abc.json").write_text("{}")
        raise KeyboardInterrupt

    monkeypatch.setattr("iwmlib.studies.run_study", interrupted)
    err = _one_line_error(capsys, ["optimise", "strut", "--results-dir", str(tmp_path), "--no-progress"], status=130)
    assert "interrupted; 1 results cached, rerun to resume" in err


def test_bugs_still_raise(monkeypatch):
    def bug(*args, **kwargs):
        raise ValueError("a bug inside the library")

    monkeypatch.setattr("iwmlib.indices.evaluate", bug)
    with pytest.raises(ValueError, match="a bug inside"):
        main(["indices"])


def test_no_feasible_optimum_says_so(capsys, tmp_path, monkeypatch):
    monkeypatch.setattr("iwmlib.studies.run_study", lambda *a, **k: [])
    code = main(["optimise", "strut", "--results-dir", str(tmp_path), "--no-progress"])
    assert code == 0 and "no feasible optimum" in capsys.readouterr().out


# --------------------------------------------------------------------------
# atomic chapters


def _tiny_notebook(path: Path) -> None:
    import nbformat

    nb = nbformat.v4.new_notebook()
    params = nbformat.v4.new_code_cell("speed_kmh = 60.0")
    params.metadata["tags"] = ["parameters"]
    nb.cells = [params, nbformat.v4.new_code_cell("assert speed_kmh > 0, 'speed must be positive'\nprint(speed_kmh)")]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    path.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, str(path))


def test_a_failed_rerun_keeps_the_good_chapter(tmp_path):
    from iwmlib.book.chapters import Chapter
    from iwmlib.book.pipeline import ChapterFailed, execute_chapter

    chapter = Chapter("tiny", "99_tiny", "a tiny chapter")
    _tiny_notebook(tmp_path / "notebooks" / chapter.filename)
    output = tmp_path / "book" / "chapters" / chapter.filename
    quiet = dict(root=tmp_path, timeout=120, log=lambda *_: None)
    execute_chapter(chapter, output, {"speed_kmh": 90.0}, **quiet)
    good = output.read_bytes()
    assert b"90.0" in good
    with pytest.raises(
        ChapterFailed, match=r"99_tiny failed: AssertionError: speed must be positive; the previous chapter"
    ):
        execute_chapter(chapter, output, {"speed_kmh": -60.0}, **quiet)
    assert output.read_bytes() == good
    failed = output.parent / ".failed" / chapter.filename
    assert failed.is_file() and b"-60.0" in failed.read_bytes()
    assert sorted(p.name for p in output.parent.iterdir()) == [".failed", chapter.filename]  # no stray temporary file


def test_a_cached_default_fallback_is_accepted(strut_run):
    """A record that reports the default design (no candidate held the constraints) is a valid cache entry."""
    from iwmlib import Design, evaluate
    from iwmlib.studies.engine import _default_indices, cache_problem
    from iwmlib.studies.schema import SolvedRecord

    results, records = strut_run
    record = next(r for r in records if r["case"] == "H=III-3")
    task = _task_of(record)
    cached = {k: v for k, v in record.items() if k in SolvedRecord.__annotations__}  # as the cache holds it: no labels
    fallback = {**cached, **Design().as_record(), **evaluate(Design()).as_dict(), "fallback": "default"}
    assert cache_problem(fallback, task, record["key"], _default_indices(task.problem)) is None
    moved = {**fallback, "strut": {"layout": "I-1", "c": 4000.0}}
    assert "default design" in cache_problem(moved, task, record["key"], _default_indices(task.problem))


def _task_of(record):
    from iwmlib.optimise import Budget, Problem
    from iwmlib.parameters import VehicleParameters
    from iwmlib.studies.engine import Task

    problem = Problem(
        record["objective"],
        {"strut": record["strut"]["layout"]},
        record["relaxation"],
        VehicleParameters(**record["params"]),
        Road(**record["road"]),
    )
    return Task({}, problem, record["method"], Budget(**record["budget"]), record["seed"])


def test_a_failed_chapter_is_one_line_exit_1(capsys, monkeypatch):
    from iwmlib.book import pipeline

    def failed(**kwargs):
        raise pipeline.ChapterFailed("04_strut_optimisation failed: ValueError: speed_kmh must be positive")

    monkeypatch.setattr(pipeline, "reproduce", failed)
    err = _one_line_error(capsys, ["reproduce", "--only", "strut", "--no-build", "-p", "speed_kmh=-60"], status=1)
    assert "speed_kmh must be positive" in err


def test_a_repeated_notebook_parameter_is_refused(capsys):
    err = _one_line_error(capsys, ["reproduce", "--only", "strut", "-p", "speed_kmh=90", "-p", "speed_kmh=80"])
    assert "parameter 'speed_kmh' is given twice" in err


def test_ctrl_c_during_a_parallel_run_is_one_line(tmp_path):
    """A real SIGINT while joblib's workers optimise: exit 130, one line on stderr, nothing after it.

    (An interrupted run used to print a KeyError about joblib's memory-mapping
    folder after its exit line; the tasks are passed without memory mapping.)
    """
    import os
    import signal
    import subprocess
    import sys
    import time

    command = [sys.executable, "-m", "iwmlib", "optimise", "all", "--results-dir", str(tmp_path)]
    command += ["--no-progress", "--jobs", "2"]
    # as at a terminal, where SIGINT is not ignored: a shell ignores it in a background job, a child inherits
    # that, and Python then installs no KeyboardInterrupt handler; a handled signal is reset on exec instead
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        process = subprocess.Popen(
            command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
        )
    finally:
        signal.signal(signal.SIGINT, previous)
    deadline = time.monotonic() + 60
    while not any((tmp_path / "cache").glob("*.json")) and time.monotonic() < deadline:  # workers are running
        time.sleep(0.2)
    os.killpg(process.pid, signal.SIGINT)  # as a terminal's Ctrl-C: the parent and its workers
    out, err = process.communicate(timeout=60)
    assert process.returncode == 130, (process.returncode, err)
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("iwm: interrupted"), err
    assert os.path.isdir(tmp_path / "cache")
