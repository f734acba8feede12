"""iwmlib.studies.catalogue: the registry of studies and their dependencies."""

import pytest

from iwmlib.studies import CATALOGUE, STUDIES, run_study
from iwmlib.studies.catalogue import study_closure


def test_dependencies_are_registered_and_acyclic():
    order = study_closure(STUDIES)
    assert set(order) == set(CATALOGUE)
    for name in order:  # every study after what it reads
        assert all(order.index(dep) < order.index(name) for dep in CATALOGUE[name].depends), name


def test_the_closure_of_a_study_is_what_it_reads():
    assert study_closure(["robustness"]) == ("bushes", "strut", "all", "robustness")
    assert study_closure(["bushes"]) == ("bushes",)


def test_every_study_says_what_it_does():
    for name, study in CATALOGUE.items():
        assert study.name == name and study.description and callable(study.run) and callable(study.summary)


def test_an_unknown_study_is_refused():
    with pytest.raises(ValueError, match="unknown study"):
        run_study("nope", profile="quick")


def test_the_catalogue_stays_a_registry():
    """The registry and the run API only (issue 18): a study's algorithm belongs to its own module."""
    from pathlib import Path

    import iwmlib.studies.catalogue as catalogue

    assert len(Path(catalogue.__file__).read_text(encoding="utf-8").splitlines()) <= 400
