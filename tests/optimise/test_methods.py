"""iwmlib.optimise.methods: the fixed settings of the methods and their shared helpers."""

import json

import numpy as np

from iwmlib.optimise import Problem
from iwmlib.optimise.methods import SCHEMA_VERSION, _distinct_best, _initial_simplex, algorithm_settings
from iwmlib.optimise.search import FEASIBILITY_MARGIN, _Search


def test_settings_are_json_ready_and_carry_the_schema():
    settings = algorithm_settings()
    assert settings["schema"] == SCHEMA_VERSION and settings["feasibility_margin"] == FEASIBILITY_MARGIN
    assert settings["differential_evolution"]["mutation"] == [0.5, 1.0]
    assert json.loads(json.dumps(settings)) == settings


def test_local_starts_are_distinct_and_best_first():
    X = np.array([[0.0, 0.0], [0.01, 0.0], [1.0, 1.0], [2.0, 2.0]])
    chosen = _distinct_best(X, np.array([1.0, 0.5, 3.0, 2.0]), 3)
    assert [x.tolist() for x in chosen] == [[0.01, 0.0], [2.0, 2.0], [1.0, 1.0]]


def test_initial_simplex_points_inwards_and_stays_in_the_bounds():
    search = _Search(Problem("J1", {"strut": "III-2"}))
    lo, hi = search.bounds[:, 0], search.bounds[:, 1]
    simplex = _initial_simplex(search, lo.copy(), 0.05)
    assert simplex.shape == (search.dim + 1, search.dim)
    assert np.all(simplex >= lo) and np.all(simplex <= hi)
    assert np.allclose(np.diag(simplex[1:] - lo), 0.05)
