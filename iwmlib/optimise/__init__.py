"""Constrained optimisation of absorber element values (paper Sec. 2.4).

A :class:`Problem` minimises one index (J1, J3 or Jm) over the element
values of the absorbers at chosen locations, each with a chosen layout,
subject to the other two indices staying at or below their default values
(Eq. 7, computed for the problem's vehicle and road). The Jm limit may be
raised by a fraction (``relaxation``) or removed (``relaxation=None``).

* Element values are searched in log10 space between :class:`Bounds`.
* The parallel springs k2, k31, k32 are not variables (static stiffness is
  unchanged); layouts III-1 and III-8, whose spring is in parallel with the
  whole network, have that spring fixed to 0 (removed).
* Two methods share one interface (:func:`~iwmlib.optimise.optimise`):

  ``"paper"``
      the paper's cascade: particle swarm (pymoo PSO) from log-spaced
      initial particles, then pattern search (pymoo Hooke-Jeeves), then
      Nelder-Mead (scipy);
  ``"fast"``
      differential evolution (scipy, vectorised over the population)
      followed by an SLSQP polish with batched central-difference
      gradients, from the best few distinct members.

* Constraints are handled by feasibility rules (Deb 2000): a feasible point
  scores its objective, an infeasible one a constant larger than any
  feasible score plus its violation, so every feasible point beats every
  infeasible one. Every evaluated point within the bounds that meets the
  constraints (with a margin of :data:`FEASIBILITY_MARGIN` in log10) is a
  candidate; the best one is the result.
* The result is evaluated again, independently of the optimiser, with
  :func:`iwmlib.evaluate` (``method="polynomial"``, a fresh evaluator) and
  cross-checked with the state-space route. A point that fails a limit in
  that re-evaluation is never reported; if no candidate passes, or the best
  one is worse than the default design, the default design (always
  feasible, no improvement) is reported and the record says so
  (``fallback: "default"``; ``search_best`` keeps the search's own best).
"""

from .methods import _FD_STEP, SCHEMA_VERSION, algorithm_settings
from .problem import (
    BIQUADRATIC_BOUNDS,
    BIQUADRATIC_VARIABLES,
    DEFAULT_BUDGETS,
    INDEX_NAMES,
    METHODS,
    OBJECTIVES,
    SEARCH_FALLBACK,
    Bounds,
    Budget,
    Problem,
    default_design_indices,
    problem_limits,
)
from .search import _INFEASIBLE, FEASIBILITY_MARGIN, _Search
from .space import (
    biquadratic_at_bounds,
    biquadratic_start_point,
    biquadratic_values,
    design_from_record,
    start_point_from_record,
)
from .verify import (
    ACTIVE_RTOL,
    CROSSCHECK_RTOL,
    OptimisationResult,
    _design_of,
    _verify,
    crosscheck,
    derived_fields,
    optimise,
)

__all__ = [
    "OBJECTIVES",
    "METHODS",
    "INDEX_NAMES",
    "SCHEMA_VERSION",
    "FEASIBILITY_MARGIN",
    "CROSSCHECK_RTOL",
    "Bounds",
    "Budget",
    "DEFAULT_BUDGETS",
    "Problem",
    "OptimisationResult",
    "optimise",
    "algorithm_settings",
    "default_design_indices",
    "design_from_record",
    "problem_limits",
    "derived_fields",
    "crosscheck",
    "start_point_from_record",
    "BIQUADRATIC_VARIABLES",
    "BIQUADRATIC_BOUNDS",
    "biquadratic_values",
    "biquadratic_start_point",
    "biquadratic_at_bounds",
]

#: Names re-exported besides the public API: the module-level constants and the private helpers that tests,
#: benchmarks and scripts import from ``iwmlib.optimise`` (each defined in one module of the package).
_REEXPORTED = (ACTIVE_RTOL, SEARCH_FALLBACK, _FD_STEP, _INFEASIBLE, _Search, _design_of, _verify)
