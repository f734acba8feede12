"""iwmlib.optimise.scoring: the compiled pass gives what the numpy formulation it replaced gives."""

import numpy as np
import pytest

from iwmlib.optimise.scoring import scored
from iwmlib.optimise.search import _INFEASIBLE, FEASIBILITY_MARGIN


def _by_numpy(obj, cons, X, low, high):
    """The numpy steps of ``_Search.evaluate`` before the compiled pass: substitutions, then the best row."""
    obj = np.where(np.isfinite(obj), obj, _INFEASIBLE)
    cons = np.where(np.isfinite(cons), cons, _INFEASIBLE)
    ok = ((X >= low) & (X <= high)).all(axis=1)
    ok &= (cons <= -FEASIBILITY_MARGIN).all(axis=1) & (obj < _INFEASIBLE)
    best = int(np.flatnonzero(ok)[np.argmin(obj[ok])]) if ok.any() else -1
    return obj, cons, best


@pytest.mark.parametrize("constraints", [0, 1, 3])
def test_scored_matches_the_numpy_steps_on_hostile_batches(constraints):
    rng = np.random.default_rng(constraints)
    low, high = np.array([-1.0, 0.0, 2.0]), np.array([1.0, 3.0, 5.0])
    for rows in (1, 2, 7, 40):
        for _ in range(50):
            X = rng.uniform(low - 0.5, high + 0.5, (rows, 3))  # some rows outside the bounds
            X[rng.random(X.shape) < 0.05] = np.nan
            X[rng.random(X.shape) < 0.1] = low[1]  # at a bound
            obj = np.round(rng.normal(0.0, 1.0, rows), 1)  # ties
            obj[rng.random(rows) < 0.1] = rng.choice([np.inf, -np.inf, np.nan])
            cons = rng.normal(-0.5, 0.6, (rows, constraints))
            cons[rng.random(cons.shape) < 0.1] = rng.choice([np.inf, np.nan, -FEASIBILITY_MARGIN, 0.0])
            want = _by_numpy(obj, cons, X, low, high)
            got_obj, got_cons = obj.copy(), cons.copy()
            best = scored(got_obj, got_cons, np.ascontiguousarray(X), low, high, FEASIBILITY_MARGIN, _INFEASIBLE)
            assert best == want[2]
            assert np.array_equal(got_obj, want[0]) and np.array_equal(got_cons, want[1])


def test_scored_finds_none_when_nothing_is_feasible():
    obj = np.array([0.0, -1.0])
    cons = np.array([[0.5], [np.nan]])
    X = np.zeros((2, 1))
    assert scored(obj, cons, X, np.array([-1.0]), np.array([1.0]), FEASIBILITY_MARGIN, _INFEASIBLE) == -1
    assert cons[1, 0] == _INFEASIBLE
