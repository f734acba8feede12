"""The two search methods, ``"fast"`` and ``"paper"``, and their fixed settings.

``"fast"``: differential evolution (scipy's, its draws compiled:
:mod:`iwmlib.optimise.evolution`), then an SLSQP polish with batched
central-difference gradients; ``"paper"``: particle swarm, pattern
search (pymoo), then Nelder-Mead (scipy). Both run on a ``_Search`` and
share the local stage's budget between the best distinct candidates.
:func:`algorithm_settings` are their fixed settings, part of every cache
key with :data:`SCHEMA_VERSION`.
"""

from __future__ import annotations

from typing import cast

import numpy as np

from .problem import Budget
from .search import FEASIBILITY_MARGIN, _BudgetExhausted, _Search

__all__ = [
    "SCHEMA_VERSION",
    "algorithm_settings",
]

#: Version of the optimiser and its record format; part of every cache key.
SCHEMA_VERSION = "iwm-optimise-4"

#: Margin of the constraints in the SLSQP polish (it may end a little
#: outside its own constraints; this keeps it inside the candidates' margin).
_SEARCH_MARGIN = 1e-9

_FD_STEP = 1e-6  # central differences in log10 space

_PS_INIT_DELTA = 0.05  # first pattern-search step, fraction of each log10 range

_SIMPLEX_STEP = 0.05  # Nelder-Mead initial simplex edge [log10]


def _distinct_best(X: np.ndarray, scores: np.ndarray, count: int, min_distance: float = 0.05) -> list[np.ndarray]:
    """Up to ``count`` best rows of X, each at least ``min_distance`` (log10) from the others."""
    chosen: list[np.ndarray] = []
    for i in np.argsort(scores, kind="stable"):
        if all(np.max(np.abs(X[i] - x)) >= min_distance for x in chosen):
            chosen.append(X[i].copy())
        if len(chosen) == count:
            break
    return chosen


def _run_local(search: _Search, starts: list[np.ndarray], total: int, local) -> None:
    """Run ``local(search, x0)`` from each start, sharing ``total`` evaluations."""
    first = search.evaluations
    for i, x0 in enumerate(starts):
        share = (total - (search.evaluations - first)) // (len(starts) - i)
        if share < 2 * search.dim + 2:
            continue
        search.limit_evaluations = search.evaluations + share
        try:
            local(search, x0)
        except _BudgetExhausted:
            pass
        finally:
            search.limit_evaluations = None


def _slsqp(search: _Search, x0: np.ndarray) -> None:
    """SLSQP from x0; gradients by central differences, one batch per gradient.

    Values are evaluated alone (line-search points need no gradient); the
    2 n_vars perturbed points of a gradient are evaluated as one batch when
    SLSQP asks for it.
    """
    import scipy.optimize

    dim, h = search.dim, _FD_STEP
    values: dict[bytes, tuple] = {}
    gradients: dict[bytes, tuple] = {}

    def value(x):
        key = np.asarray(x, dtype=float).tobytes()
        if key not in values:
            obj, cons = search.evaluate(x[None, :])
            values.clear()
            values[key] = (obj[0], cons[0])
        return values[key]

    def gradient(x):
        key = np.asarray(x, dtype=float).tobytes()
        if key not in gradients:
            obj, cons = search.evaluate(np.vstack([x + h * np.eye(dim), x - h * np.eye(dim)]))
            gradients.clear()
            gradients[key] = ((obj[:dim] - obj[dim:]) / (2 * h), (cons[:dim] - cons[dim:]).T / (2 * h))
        return gradients[key]

    constraints = []
    if search.limits:
        constraints.append(
            {
                "type": "ineq",
                "fun": lambda x: -(value(x)[1] + _SEARCH_MARGIN),
                "jac": lambda x: -gradient(x)[1],
            }
        )
    scipy.optimize.minimize(
        lambda x: value(x)[0],
        x0,
        jac=lambda x: gradient(x)[0],
        method="SLSQP",
        bounds=search.bounds,
        constraints=constraints,
        options={"maxiter": 1000, "ftol": 1e-12},
    )


#: Settings of scipy's differential evolution in the ``fast`` method.
_DE_OPTIONS = {"strategy": "randtobest1bin", "mutation": (0.5, 1.0), "recombination": 0.7, "tol": 0.0, "atol": 1e-10}


def _fast(search: _Search, budget: Budget, seed: int, start_points: list[dict[str, float]]) -> int:
    """Differential evolution, then SLSQP from the best distinct members; returns the global stage's evaluations."""
    rng = np.random.default_rng(seed)
    size = max(5, budget.population * search.dim)
    from scipy.stats import qmc  # here, not at import: a chapter that reads results needs neither

    from .evolution import differential_evolution

    unit = qmc.LatinHypercube(d=search.dim, rng=rng).random(size)
    lhs = search.bounds[:, 0] + unit * (search.bounds[:, 1] - search.bounds[:, 0])
    init = search.start_points(start_points, lhs)
    result = differential_evolution(
        lambda xt: search.score(xt.T),
        search.bounds,
        maxiter=budget.generations,
        init=init,
        rng=rng,
        polish=False,
        vectorized=True,
        updating="deferred",
        **_DE_OPTIONS,
    )
    global_evaluations = search.evaluations
    starts = _distinct_best(result.population, result.population_energies, budget.local_starts)
    _run_local(search, starts, budget.local_evaluations, _slsqp)
    return global_evaluations


def _log_spaced_particles(search: _Search, size: int, rng: np.random.Generator) -> np.ndarray:
    """Particles on ``size`` log-spaced levels per variable, levels shuffled per variable."""
    levels = (np.arange(size) + 0.5) / size
    unit = np.column_stack([rng.permutation(levels) for _ in range(search.dim)])
    return search.bounds[:, 0] + unit * (search.bounds[:, 1] - search.bounds[:, 0])


def _pymoo_problem(search: _Search):
    from pymoo.core.problem import Problem as PymooProblem

    class _Scored(PymooProblem):
        def __init__(self):
            super().__init__(n_var=search.dim, n_obj=1, xl=search.bounds[:, 0], xu=search.bounds[:, 1])

        def _evaluate(self, X, out, *args, **kwargs):
            out["F"] = search.score(X)[:, None]

    return _Scored()


def _seeded_pattern_search(**kwargs):
    """pymoo's Hooke-Jeeves pattern search with its exploration order seeded.

    pymoo 0.6.2 draws the order of the exploration moves from an unseeded
    generator; this subclass passes the algorithm's own (seeded) one.
    """
    from pymoo.algorithms.soo.nonconvex import pattern
    from pymoo.core.population import Population
    from pymoo.core.replacement import is_better

    class SeededPatternSearch(pattern.PatternSearch):
        def _next(self):
            if not is_better(self._explr, self._center):
                self.n_not_improved += 1
                self._rho = self.init_rho**self.n_not_improved
                self._explr = yield from pattern.exploration_move(
                    self.problem, self._center, self._sign, self._delta, self._rho, random_state=self.random_state
                )
            else:
                self._direction = self._explr.X - self._center.X
                self._center = self._explr
                self._trial = yield pattern.pattern_move(self.problem, self._center, self._direction, self.step_size)
                self._sign = pattern.calc_sign(self._direction)
                self._explr = yield from pattern.exploration_move(
                    self.problem, self._trial, self._sign, self._delta, self._rho, random_state=self.random_state
                )
            self.pop = Population.create(self._center, self._explr)

    return SeededPatternSearch(**kwargs)


def _paper(search: _Search, budget: Budget, seed: int, start_points: list[dict[str, float]]) -> int:
    """Particle swarm, then pattern search, then Nelder-Mead (the paper's cascade); returns the swarm's evaluations."""
    import scipy.optimize
    from pymoo.algorithms.soo.nonconvex.pso import PSO
    from pymoo.optimize import minimize as pymoo_minimize

    rng = np.random.default_rng(seed)
    size = max(5, budget.population * search.dim)
    init = search.start_points(start_points, _log_spaced_particles(search, size, rng))
    problem = _pymoo_problem(search)
    swarm = pymoo_minimize(
        problem, PSO(pop_size=size, sampling=init), ("n_gen", budget.generations), seed=seed, verbose=False
    )
    global_evaluations = search.evaluations
    bests = swarm.algorithm.pop  # personal bests
    starts = _distinct_best(bests.get("X"), bests.get("F")[:, 0], budget.local_starts)
    local_seed = int(rng.integers(2**31))

    def cascade(search: _Search, x0: np.ndarray) -> None:
        remaining = cast(int, search.limit_evaluations) - search.evaluations  # set by _run_local
        search.limit_evaluations = search.evaluations + remaining // 2
        try:
            found = pymoo_minimize(
                problem,
                _seeded_pattern_search(x0=x0[None, :], init_delta=_PS_INIT_DELTA),
                ("n_evals", max(1, remaining // 2 - 1)),
                seed=local_seed,
                verbose=False,
            )
            if found.X is not None:
                x0 = np.asarray(found.X, dtype=float)
        except _BudgetExhausted:
            pass
        search.limit_evaluations = search.evaluations + (remaining - remaining // 2)
        simplex = _initial_simplex(search, x0, _SIMPLEX_STEP)
        scipy.optimize.minimize(
            lambda x: float(search.score(x[None, :])[0]),
            x0,
            method="Nelder-Mead",
            bounds=search.bounds,
            options={
                "maxfev": max(1, search.limit_evaluations - search.evaluations - 1),
                "xatol": 1e-9,
                "fatol": 1e-13,
                "initial_simplex": simplex,
                "adaptive": search.dim > 3,
            },
        )

    _run_local(search, starts, budget.local_evaluations, cascade)
    return global_evaluations


def _initial_simplex(search: _Search, x0: np.ndarray, step: float) -> np.ndarray:
    """x0 and one vertex per variable, ``step`` (log10) towards the interior."""
    simplex = np.tile(x0, (search.dim + 1, 1))
    middle = search.bounds.mean(axis=1)
    for i in range(search.dim):
        simplex[i + 1, i] += step if x0[i] <= middle[i] else -step
    return search.clip(simplex)


_METHODS = {"fast": _fast, "paper": _paper}


def algorithm_settings() -> dict:
    """Fixed settings of the methods (part of every cache key, with :data:`SCHEMA_VERSION`)."""
    return {
        "schema": SCHEMA_VERSION,
        "differential_evolution": {k: list(v) if isinstance(v, tuple) else v for k, v in _DE_OPTIONS.items()},
        "feasibility_margin": FEASIBILITY_MARGIN,
        "search_margin": _SEARCH_MARGIN,
        "fd_step": _FD_STEP,
        "pattern_search_init_delta": _PS_INIT_DELTA,
        "simplex_step": _SIMPLEX_STEP,
    }
