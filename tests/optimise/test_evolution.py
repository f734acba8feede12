"""iwmlib.optimise.evolution: scipy's differential evolution with compiled draws gives scipy's result, bit for bit."""

import numpy as np
import pytest
import scipy.optimize

from iwmlib.optimise import Problem, _Search
from iwmlib.optimise.evolution import _draw_samples, differential_evolution
from iwmlib.optimise.methods import _DE_OPTIONS


def _rosenbrock(x):
    return np.sum(100.0 * (x[1:] - x[:-1] ** 2) ** 2 + (1.0 - x[:-1]) ** 2, axis=0)


def _both(func, bounds, size, generations, seed, **extra):
    """The two results from the same seeded generator and initial population."""
    results = []
    for solve in (scipy.optimize.differential_evolution, differential_evolution):
        rng = np.random.default_rng(seed)
        init = bounds[:, 0] + rng.random((size, len(bounds))) * (bounds[:, 1] - bounds[:, 0])
        options = {"maxiter": generations, "init": init, "rng": rng, "polish": False, "vectorized": True}
        results.append((solve(func, bounds, updating="deferred", **{**_DE_OPTIONS, **options, **extra}), rng))
    return results


@pytest.mark.parametrize(("dim", "size", "seed"), [(1, 5, 0), (2, 6, 1), (3, 45, 2), (9, 135, 3), (5, 7, 4)])
def test_same_population_energies_and_draws_as_scipy(dim, size, seed):
    bounds = np.tile([-2.0, 2.0], (dim, 1))
    (ref, ref_rng), (new, new_rng) = _both(_rosenbrock, bounds, size, 60, seed)
    assert np.array_equal(new.population, ref.population)
    assert np.array_equal(new.population_energies, ref.population_energies)
    assert np.array_equal(new.x, ref.x) and new.fun == ref.fun and new.nfev == ref.nfev and new.nit == ref.nit
    assert new_rng.random() == ref_rng.random()  # the generator is left where scipy leaves it


def test_same_result_as_scipy_on_a_search_of_the_model():
    search = _Search(Problem("J1", {"strut": "III-5", "stator_bush": "III-2"}))
    (ref, _), (new, _) = _both(lambda xt: search.score(xt.T), search.bounds, 6 * search.dim, 25, 7)
    assert np.array_equal(new.population, ref.population) and np.array_equal(new.x, ref.x)


def test_other_strategies_run_scipys_own_code():
    bounds = np.tile([-2.0, 2.0], (3, 1))
    (ref, _), (new, _) = _both(_rosenbrock, bounds, 12, 30, 5, strategy="best1bin")
    assert np.array_equal(new.population, ref.population)


def test_samples_are_distinct_partners_other_than_the_candidate():
    rng = np.random.default_rng(0)
    index = np.arange(20)
    samples = _draw_samples(rng, index, np.arange(20), 5)
    assert samples.shape == (20, 5)
    assert all(len(set(row)) == 5 and c not in row for c, row in enumerate(samples.tolist()))
    assert sorted(index.tolist()) == list(range(20))  # shuffled in place, still a permutation
    assert _draw_samples(rng, np.arange(5), np.arange(5), 5).shape == (5, 4)  # a population of 5: four partners
