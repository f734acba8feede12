"""The search's evaluation of points of log10 space: scores under the feasibility rules, the best candidate.

``_Search`` evaluates element values in batches (:class:`~iwmlib.indices.BatchEvaluator`),
scores them by the feasibility rules (Deb 2000) and keeps the best
candidate (a point within the bounds that meets every constraint with a
margin of :data:`FEASIBILITY_MARGIN`); an evaluation past its budget raises
``_BudgetExhausted``. ``_thread_pools`` limits the BLAS threads of an
optimisation.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from functools import lru_cache
from typing import cast

import numpy as np

from ..indices import BatchEvaluator
from ..networks import BIQUADRATIC, BIQUADRATIC_SYMBOLS, layout_tree
from ..quantities import RIDE_INDICES
from .problem import (
    BIQUADRATIC_BOUNDS,
    BIQUADRATIC_VARIABLES,
    INDEX_NAMES,
    SEARCH_FALLBACK,
    Problem,
    _default_indices,
    problem_limits,
)
from .space import biquadratic_values

__all__ = [
    "FEASIBILITY_MARGIN",
]

#: A candidate must satisfy log10(J / limit) <= -FEASIBILITY_MARGIN in the
#: optimiser's own evaluation (a relative margin of about 2.3e-10), so that
#: rounding cannot push it over a limit in the independent re-evaluation.
FEASIBILITY_MARGIN = 1e-10

#: Score offset of infeasible points (log10 units; any feasible score is smaller).
_INFEASIBLE = 1e3


@lru_cache(maxsize=1)
def _thread_pools():
    """threadpoolctl's controller of the BLAS libraries loaded with this module (numpy's and scipy's).

    Made once: making one inspects every library of the process (about 2 ms,
    the time of a short optimisation of a screening stage); the libraries an
    optimisation uses are those this module's imports loaded.
    """
    from threadpoolctl import ThreadpoolController

    return ThreadpoolController()


class _BudgetExhausted(Exception):
    pass


class _Search:
    """Evaluation of points of log10 space, constraint scores and the best candidate."""

    def __init__(self, problem: Problem) -> None:
        self.problem = problem
        model = problem.model()
        self.with_jm_h2 = "Jm_H2" in (problem.objective, *problem.constraints)
        self.with_ride = bool(set(RIDE_INDICES) & {problem.objective, *problem.constraints})
        layouts = {slot: layout_tree(name) for slot, name in problem.network_layouts.items()}
        self.evaluator = BatchEvaluator(
            model,
            layouts,
            problem.road,
            base=problem.base,
            with_jm_h2=self.with_jm_h2,
            fallback=SEARCH_FALLBACK,
            with_ride=self.with_ride,
        )
        self.names = self.evaluator.parameter_names
        variables = problem.variables
        self.columns = [variables.index(n) if n in variables else -1 for n in self.names]
        fixed = problem.fixed  # the values not searched: a removed parallel spring (0), the parasitic elements
        self.fixed_values = np.array([fixed.get(n, 0.0) if c < 0 else 0.0 for n, c in zip(self.names, self.columns)])
        self.bounds = problem.log_bounds()
        self._low, self._high = (np.ascontiguousarray(self.bounds[:, i]) for i in (0, 1))
        from .scoring import scored  # compiled: loaded only by code that optimises

        self._scored = scored
        self.dim = len(variables)
        # element_values: the searched columns (10^x) and the biquadratic slots' columns
        self._searched = np.array([j for j, col in enumerate(self.columns) if col >= 0], dtype=int)
        self._searched_at = np.array([col for col in self.columns if col >= 0], dtype=int)
        self._biquadratic = [
            (
                [
                    (sym, variables.index(f"{slot}.{sym}"), math.log10(BIQUADRATIC_BOUNDS[sym][0]))
                    for sym in BIQUADRATIC_VARIABLES
                ],
                {sym: self.names.index(f"{slot}.{sym}") for sym in BIQUADRATIC_SYMBOLS},
            )
            for slot, name in problem.layouts.items()
            if name == BIQUADRATIC
        ]
        # the indices the batch evaluator computes here (the others are None)
        self._computed = tuple(
            key
            for key in INDEX_NAMES
            if not (key in ("Jm", "Jm_H2") and not self.evaluator.has_gap)
            and not (key == "Jm_H2" and not self.with_jm_h2)
            and not (key in RIDE_INDICES and not self.with_ride)
        )
        self.default = _default_indices(problem.params, problem.road)
        self.limits = problem_limits(problem, self.default)
        self._limit_values = np.array(list(self.limits.values()), dtype=float)
        self.evaluations = 0
        self.limit_evaluations: int | None = None
        self.best_x: np.ndarray | None = None
        self.best_score = math.inf

    # ------------------------------------------------------------------
    def element_values(self, X: np.ndarray) -> np.ndarray:
        """(P, len(names)) element values [SI] of log10 points X (P, dim)."""
        X = np.atleast_2d(X)
        out = np.tile(self.fixed_values, (len(X), 1))
        out[:, self._searched] = 10.0 ** X[:, self._searched_at]
        for searched_at, columns in self._biquadratic:  # a quantity at its lower bound is 0 (a face of the PR set)
            searched = {sym: np.where(X[:, at] <= low, 0.0, 10.0 ** X[:, at]) for sym, at, low in searched_at}
            for sym, value in biquadratic_values(searched).items():
                out[:, columns[sym]] = value
        return out

    def evaluate(self, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Objective log10(J / J_default) and constraint values log10(J_i / limit_i).

        Returns arrays of shape (P,) and (P, n_constraints); non-finite
        indices become large finite numbers. Updates the best candidate.
        """
        X = np.atleast_2d(np.asarray(X, dtype=float))
        if self.limit_evaluations is not None and self.evaluations >= self.limit_evaluations:
            raise _BudgetExhausted
        values = cast(dict[str, np.ndarray], self.indices(self.element_values(X)))  # objective, limits: computed
        self.evaluations += len(X)
        with np.errstate(all="ignore"):
            obj = np.log10(values[self.problem.objective] / self.default[self.problem.objective])
            if self.limits:  # one column per limit, divided by it
                cons = np.log10(np.column_stack([values[i] for i in self.limits]) / self._limit_values)
            else:
                cons = np.zeros((len(X), 0))
        # non-finite values become _INFEASIBLE (in place); the best point within the bounds that meets every
        # constraint by the margin (scoring.scored: what np.where and np.argmin over the feasible rows give)
        best = self._scored(obj, cons, np.ascontiguousarray(X), self._low, self._high, FEASIBILITY_MARGIN, _INFEASIBLE)
        if best >= 0 and obj[best] < self.best_score:
            self.best_score, self.best_x = float(obj[best]), X[best].copy()
        return obj, cons

    def indices(self, values: np.ndarray) -> dict[str, np.ndarray | None]:
        """Indices of element values (P, len(names)) by the batch evaluator; never raises for a point.

        Every point of the search box is scored: a row that is no admissible
        design (:meth:`~iwmlib.indices.BatchEvaluator.admissible`, e.g. a
        biquadratic whose a2, a0 and e all sit at their lower bounds, which
        is Y = 0) gets ``inf`` for every index, so it scores as infeasible.
        A batch must share its zero coefficients (a structural zero changes
        the degree of the polynomials), so the admissible rows are evaluated
        in groups of equal zero pattern (the rows at a lower bound of
        :data:`BIQUADRATIC_BOUNDS`, or a fixed parallel spring).
        """
        admissible, one_pattern = self.evaluator.admissible_pattern(values)
        out: dict[str, np.ndarray | None] = dict.fromkeys(INDEX_NAMES)
        if one_pattern and admissible.all():  # one group: the usual case, evaluated at once
            res = self._evaluated(values)
            out.update((key, getattr(res, key)) for key in self._computed)
            return out
        patterns, group = np.unique(values == 0.0, axis=0, return_inverse=True)
        group = np.where(admissible, group.ravel(), -1)
        groups = [rows for g in range(len(patterns)) if len(rows := np.flatnonzero(group == g))]
        out.update((key, np.full(len(values), np.inf)) for key in self._computed)
        for rows in groups:
            res = self._evaluated(values[rows])
            for key, arr in out.items():
                if arr is not None:
                    arr[rows] = getattr(res, key)
        return out

    def _evaluated(self, values: np.ndarray):
        """The batch evaluator's indices of admissible rows of one zero pattern, its warnings discarded.

        (A design the float route cannot certify is scored as infeasible, and an
        unstable one has infinite indices: what they warned about is not news here.)
        """
        return self.evaluator.evaluate_admissible(values, noted=[])

    def score(self, X: np.ndarray) -> np.ndarray:
        """Feasibility-rule score: objective if feasible, else offset + violation."""
        obj, cons = self.evaluate(X)
        violation = np.sum(np.maximum(0.0, cons + FEASIBILITY_MARGIN), axis=1)
        return np.where(violation > 0.0, _INFEASIBLE + violation, obj)

    def clip(self, X: np.ndarray) -> np.ndarray:
        """Points clipped into the bounds."""
        return np.clip(X, self.bounds[:, 0], self.bounds[:, 1])

    def start_points(self, points: Sequence[Mapping[str, float]], fill: np.ndarray) -> np.ndarray:
        """Replace the first rows of ``fill`` by the (partial) start points, in log10 space."""
        X = np.array(fill, dtype=float)
        variables = self.problem.variables
        for row, point in zip(range(len(X)), points):
            for name, value in point.items():
                X[row, variables.index(name)] = math.log10(value)
        return self.clip(X)
