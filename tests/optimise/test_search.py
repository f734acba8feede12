"""iwmlib.optimise.search: every point of every search space is scored, never raises (issue 15, the full-profile crash).

The search of a biquadratic location maps a quantity at its lower bound to
exactly 0; with a2, a0 and e all there the admittance is Y = 0, which is no
absorber, and the batch evaluator's validation raised inside a study's
worker. Here every search kind of the full profile's problems is probed at
random points, at corner points (every coordinate at its lower or upper
bound, or free, in every combination for small spaces and in random
subsets for large ones), and just outside the bounds (where the SLSQP
polish takes its finite differences).
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from iwmlib.networks import BIQUADRATIC, LAYOUTS
from iwmlib.optimise import _FD_STEP, _INFEASIBLE, Problem, _Search
from iwmlib.quantities import SLOTS
from iwmlib.studies.records import BOUND_PROBLEMS, BUSHES

#: The problem classes of the full profile's studies, by their constraint sets.
_CLASSES = {
    "Jm, J1 and J3 held (bushes, jm_all, robustness)": ("Jm", {}),
    "J1, J3 and Jm held (strut, all, passive_bound)": ("J1", {}),
    "J3, Jm relaxed 50 % (relaxation)": ("J3", {"relaxation": 0.5}),
    "J1, Jm free (relaxation)": ("J1", {"relaxation": None}),
    "Jm_H2, Jm free (fullband)": ("Jm_H2", {"relaxation": None}),
    "Jm, Jm_H2 held (fullband)": ("Jm", {"jm_h2_relaxation": 0.0}),
    "J1 with Jm at 0.3 of its default (pareto)": ("J1", {"limit_factors": {"Jm": 0.3}}),
}


def _search_kinds() -> dict[str, dict[str, str]]:
    kinds = {f"{slot} {name}": {slot: name} for slot in SLOTS for name in LAYOUTS}
    kinds["bushes III-2, III-4"] = {"stator_bush": "III-2", "rotor_bush": "III-4"}
    kinds["all III-8, III-1, III-5"] = {"strut": "III-8", "stator_bush": "III-1", "rotor_bush": "III-5"}
    for name, (_, slots, _) in BOUND_PROBLEMS.items():
        kinds[f"biquadratic {name}"] = {slot: BIQUADRATIC for slot in slots}
    kinds["biquadratic strut, damper bushes at III-3"] = {"strut": BIQUADRATIC, **dict.fromkeys(BUSHES, "III-3")}
    return kinds


def _probe_points(bounds: np.ndarray, rng: np.random.Generator, count: int = 64) -> np.ndarray:
    """Random points, corners (every subset of coordinates at a bound), and points just outside the bounds."""
    low, high = bounds[:, 0], bounds[:, 1]
    dim = len(bounds)
    free = low + rng.random((count, dim)) * (high - low)
    if dim <= 6:  # every combination of low / high / free per coordinate
        choice = np.array(list(itertools.product((0, 1, 2), repeat=dim)))
    else:
        choice = rng.integers(0, 3, size=(3**6, dim))
        choice[:dim] = 0  # one coordinate free, the others at their lower bounds ...
        choice[np.arange(dim), np.arange(dim)] = 2
        choice[dim] = 0  # ... and every one at its lower, then its upper bound
        choice[dim + 1] = 1
    inner = low + rng.random(choice.shape) * (high - low)
    corners = np.where(choice == 0, low, np.where(choice == 1, high, inner))
    outside = np.concatenate([corners[:count] - _FD_STEP, corners[:count] + _FD_STEP])
    return np.concatenate([free, corners, outside])


@pytest.mark.parametrize("kind", list(_search_kinds()))
def test_every_point_scores(kind):
    layouts = _search_kinds()[kind]
    rng = np.random.default_rng(abs(hash(kind)) % 2**32)
    for objective, extra in _CLASSES.values():
        problem = Problem(objective, layouts, **extra)
        search = _Search(problem)
        X = _probe_points(search.bounds, rng)
        scores = search.score(X)  # must not raise
        assert scores.shape == (len(X),)
        assert np.all(np.isfinite(scores))
        assert search.evaluations == len(X)


def test_zero_admittance_is_infeasible_not_an_error():
    """The root cause: a2, a0 and e at their lower bounds are Y = 0, scored infeasible."""
    problem = Problem("Jm", {slot: BIQUADRATIC for slot in BUSHES})
    search = _Search(problem)
    x = search.bounds[:, 1].copy()
    names = problem.variables
    for sym in ("a2", "a0", "e"):
        x[names.index(f"stator_bush.{sym}")] = search.bounds[names.index(f"stator_bush.{sym}"), 0]
    values = search.element_values(x[None, :])
    assert not search.evaluator.admissible(values)[0]
    obj, cons = search.evaluate(x[None, :])
    assert obj[0] == _INFEASIBLE
    assert search.score(x[None, :])[0] > _INFEASIBLE
