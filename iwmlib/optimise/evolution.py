"""scipy's differential evolution, its sample draws compiled and its acceptance vectorised: the same result.

In its vectorised, deferred form, scipy's solver draws each member's five
distinct partners in a Python loop, one shuffle of the member indices
each (``DifferentialEvolutionSolver._select_samples``). For the small
populations of a search here that loop costs about as much as evaluating
the population. :func:`differential_evolution` runs scipy's own solver,
with that loop replaced by one compiled (Numba) loop that makes numpy's
draws from the same bit generator (its own C functions, on its own
state), so every population, energy and result is bit for bit scipy's
(``tests/optimise/test_evolution.py`` compares them). The loop takes the
bit generator's functions, not the ``Generator``: Numba compiles a loop
over a ``Generator`` in about 35 s, which every fresh clone would pay.
"""

from __future__ import annotations

from functools import lru_cache

import numba
import numpy as np

__all__ = ["differential_evolution"]

#: The strategy whose mutation is compiled; any other runs scipy's own code.
COMPILED_STRATEGY = "randtobest1bin"


@numba.njit(cache=True, nogil=True)
def _interval(next32, next64, state, bound):  # pragma: no cover - compiled
    """A uniform integer in [0, bound], drawn as numpy's ``random_interval`` draws it (masked rejection)."""
    if bound == 0:
        return 0
    mask = np.uint64(bound)
    for shift in (1, 2, 4, 8, 16, 32):
        mask |= mask >> np.uint64(shift)
    if bound <= 0xFFFFFFFF:
        while True:
            value = np.uint64(next32(state)) & mask
            if value <= np.uint64(bound):
                return np.int64(value)
    while True:
        value = np.uint64(next64(state)) & mask
        if value <= np.uint64(bound):
            return np.int64(value)


@numba.njit(cache=True, nogil=True)
def _draw_with(next32, next64, state, index, candidates, number):  # pragma: no cover - compiled
    """:func:`_draw_samples` on the bit generator's own functions and state."""
    top = min(number + 1, index.shape[0])
    width = min(number, index.shape[0] - 1)
    out = np.empty((candidates.shape[0], width), dtype=np.int64)
    for row in range(candidates.shape[0]):
        for i in range(index.shape[0] - 1, 0, -1):  # numpy's Generator.shuffle: Fisher-Yates from the top
            j = _interval(next32, next64, state, i)
            swap = index[i]
            index[i] = index[j]
            index[j] = swap
        kept = 0
        for j in range(top):
            if index[j] != candidates[row] and kept < width:
                out[row, kept] = index[j]
                kept += 1
    return out


def _draw_samples(rng: np.random.Generator, index: np.ndarray, candidates: np.ndarray, number: int) -> np.ndarray:
    """Each candidate's ``number`` partners, drawn as scipy's ``_select_samples`` draws them.

    For each candidate in turn: shuffle ``index`` in place (numpy's
    ``Generator.shuffle``: Fisher-Yates from the top, each swap partner
    drawn by masked rejection from the generator's 32-bit outputs), then
    keep the first ``number`` of its first ``number + 1`` entries that are
    not the candidate. The compiled loop calls the bit generator's own C
    functions on its own state, so ``index`` and ``rng`` end where scipy's
    loop leaves them.

    Parameters
    ----------
    rng : numpy.random.Generator
        The solver's generator.
    index : ndarray of int64
        The member indices, shuffled in place.
    candidates : ndarray of int64
        The members that get partners.
    number : int
        Partners per candidate (fewer if the population is smaller).

    Returns
    -------
    ndarray of int64, shape (len(candidates), min(number, len(index) - 1))
    """
    bits = rng.bit_generator.ctypes
    return _draw_with(bits.next_uint32, bits.next_uint64, bits.state_address, index, candidates, number)


@lru_cache(maxsize=1)
def _solver_class():
    """scipy's solver with the sample loop of the compiled strategy replaced (built on first use)."""
    from scipy._lib._util import rng_integers
    from scipy.optimize._differentialevolution import DifferentialEvolutionSolver

    class CompiledDrawsSolver(DifferentialEvolutionSolver):
        """scipy 1.17's solver: ``_mutate_many`` for ``randtobest1bin`` with its sample loop compiled, and
        ``__next__`` with its acceptance vectorised where that is exact."""

        def _mutate_many(self, candidates):
            rng = self.random_number_generator
            if self.strategy != COMPILED_STRATEGY or not isinstance(rng, np.random.Generator):
                return super()._mutate_many(candidates)
            count = len(candidates)
            trial = np.copy(self.population[candidates])
            samples = _draw_samples(rng, self._random_population_index, np.asarray(candidates, dtype=np.int64), 5)
            bprime = self.mutation_func(samples)
            fill_point = rng_integers(rng, self.parameter_count, size=count)
            crossovers = rng.uniform(size=(count, self.parameter_count)) < self.cross_over_probability
            rows = np.arange(count)
            crossovers[rows, fill_point[rows]] = True
            return np.where(crossovers, bprime, trial)

        def __next__(self):
            """One generation of scipy 1.17's deferred form, its acceptance vectorised where that is exact.

            Without constraints every member and trial is feasible, so scipy's
            per-member ``_accept_trial`` is ``energy_trial <= energy_orig``:
            compared here for the whole population at once. Any other case
            runs scipy's own generation.
            """
            if self._updating != "deferred" or self._wrapped_constraints or not np.all(self.feasible):
                return super().__next__()
            if np.all(np.isinf(self.population_energies)):  # the first generation: scipy's own start
                return super().__next__()
            if self.dither is not None:
                self.scale = self.random_number_generator.uniform(self.dither[0], self.dither[1])
            if self._nfev >= self.maxfun:
                raise StopIteration
            trial_pop = self._mutate_many(np.arange(self.num_population_members))
            self._ensure_constraint(trial_pop)
            trial_energies = self._calculate_population_energies(trial_pop)
            accepted = trial_energies <= self.population_energies
            self.population = np.where(accepted[:, np.newaxis], trial_pop, self.population)
            self.population_energies = np.where(accepted, trial_energies, self.population_energies)
            self._promote_lowest_energy()
            return self.x, self.population_energies[0]

    return CompiledDrawsSolver


def differential_evolution(func, bounds, **options):
    """``scipy.optimize.differential_evolution(func, bounds, **options)``, its sample draws compiled.

    Parameters
    ----------
    func : callable
        The objective, as for scipy (vectorised: ``func(x)`` with ``x`` of
        shape (dim, S) returns S values).
    bounds : array_like, shape (dim, 2)
        Lower and upper bound of each variable (in the units of ``func``'s
        arguments; log10 of element values in a search).
    **options
        scipy's keyword options (``strategy``, ``maxiter``, ``init``,
        ``rng``, ``vectorized``, ``updating``, ...). Only the strategy
        ``"randtobest1bin"`` with a ``numpy.random.Generator`` has its draws
        compiled; every other case is scipy's code unchanged.

    Returns
    -------
    scipy.optimize.OptimizeResult
        As scipy returns it (``x``, ``fun``, ``population``,
        ``population_energies``, ``nfev``, ...).

    Examples
    --------
    >>> res = differential_evolution(lambda x: (x**2).sum(axis=0), [(-1, 1)] * 2, maxiter=20,
    ...     strategy="randtobest1bin", rng=np.random.default_rng(0), vectorized=True,
    ...     updating="deferred", polish=False)
    >>> bool(res.fun < 1e-3)
    True
    """
    with _solver_class()(func, bounds, **options) as solver:
        return solver.solve()
