"""iwmlib.studies.schema: every study's records conform to its declared type, on the way out and in."""

import json
import subprocess
import sys
import textwrap

import pytest

from iwmlib.studies import CATALOGUE, STUDIES, run_inputs
from iwmlib.studies.catalogue import RunSpec
from iwmlib.studies.schema import (
    RECORD_SCHEMA,
    RECORD_TYPES,
    StudyRecord,
    absorber_at,
    from_json,
    index_value,
    record_type,
    to_json,
)
from iwmlib.studies.store import read_run, run_path, write_run
from iwmlib.typecheck import type_problems


def test_every_study_of_the_catalogue_declares_its_record_type():
    assert set(RECORD_TYPES) == set(CATALOGUE)
    with pytest.raises(ValueError, match="no record type is declared for study 'nope'"):
        record_type("nope")


@pytest.mark.parametrize("name", STUDIES)
def test_the_records_of_every_study_conform_to_its_type(quick_studies, name):
    """What each study computes, and what its stored file holds, is exactly its declared type."""
    results, records = quick_studies
    assert records[name], name
    for i, record in enumerate(records[name]):
        assert type_problems(record, record_type(name), f"{name} record {i}") == []
    stored = json.loads(next((results / name).glob("*.json")).read_text())
    assert stored["schema"] == RECORD_SCHEMA
    assert from_json(name, stored["records"]) == stored["records"]


def test_a_record_with_a_misspelt_key_is_never_written(quick_studies, tmp_path):
    _, records = quick_studies
    record = dict(records["bushes"][0])
    record["improvment"] = record.pop("improvement")
    with pytest.raises(ValueError, match=r"record 0: missing key 'improvement'.*unknown key 'improvment'"):
        to_json("bushes", [record])
    with pytest.raises(ValueError, match="does not conform"):
        write_run(tmp_path, "bushes", {"x": 1}, [record])
    assert not list(tmp_path.rglob("*.json"))


def test_a_stored_run_whose_records_do_not_conform_is_not_used(quick_studies, tmp_path):
    _, records = quick_studies
    spec = RunSpec("strut", "quick", results_dir=tmp_path, layouts=("I-1", "III-3"), n_jobs=1, progress=False)
    inputs = run_inputs(spec.context())
    path = write_run(tmp_path, "strut", inputs, records["strut"])
    assert read_run(tmp_path, "strut", inputs) == json.loads(path.read_text())["records"]
    content = json.loads(path.read_text())
    content["records"][1]["J1"] = "1.47"  # a hand-edited file: the number became a string
    path.write_text(json.dumps(content))
    with pytest.warns(RuntimeWarning, match=r"is not used: strut from JSON: record 1 .*\['J1'\]: expected float"):
        assert read_run(tmp_path, "strut", inputs) is None
    assert path == run_path(tmp_path, "strut", content["key"])


def test_from_json_wants_a_list():
    with pytest.raises(ValueError, match="the records must be a list, got dict"):
        from_json("bushes", {"records": []})


def test_dynamic_keys_read_the_index_and_the_absorber():
    record = {"objective": "Jm", "Jm": 2.5e-7, "strut": {"layout": "III-3", "k": 1e4, "c": 900.0, "b": 20.0}}
    assert index_value(record, record["objective"]) == 2.5e-7
    assert absorber_at(record, "strut")["layout"] == "III-3"


def test_the_type_checker_rejects_a_misspelt_record_key(tmp_path):
    """The schema has teeth in the type checker too: a misspelt key in code reading a record fails mypy."""
    pytest.importorskip("mypy")
    snippet = tmp_path / "reader.py"
    snippet.write_text(
        textwrap.dedent(
            """
            from iwmlib.studies.schema import StudyRecord


            def gain(record: StudyRecord) -> float:
                return record["improvement"]["Jm"]


            def typo(record: StudyRecord) -> float:
                return record["improvment"]["Jm"]
            """
        )
    )
    command = [sys.executable, "-m", "mypy", "--follow-imports=silent", "--ignore-missing-imports"]
    command += ["--cache-dir", str(tmp_path / "cache"), str(snippet)]
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    assert result.returncode == 1, result.stdout + result.stderr
    errors = [line for line in result.stdout.splitlines() if ": error:" in line]
    assert len(errors) == 1 and 'has no key "improvment"' in errors[0] and "reader.py:10:" in errors[0], result.stdout


def test_a_study_record_is_an_optimisation_record_with_its_labels_key_and_warnings():
    from iwmlib.optimise.record import OptimisationRecord

    added = set(StudyRecord.__annotations__) - set(OptimisationRecord.__annotations__)
    assert added == {"study", "case", "group", "stage", "profile", "key", "warnings"}
