"""Compile the loops an optimisation runs, once, before worker processes start.

The batch evaluator's and the differential evolution's loops are compiled
by Numba on first use and kept in its cache on disk. In a fresh checkout
that cache is empty, and every worker process of a study would compile the
same loops at the same time (about 20 s of CPU each, on a machine with as
many cores as workers). :func:`compile_loops` runs one tiny optimisation in
this process first, so the workers find every loop in the cache and only
load it; with the cache filled it costs the loading and a few milliseconds.
"""

from __future__ import annotations

from functools import lru_cache

__all__ = ["compile_loops"]


@lru_cache(maxsize=1)
def compile_loops() -> None:
    """Compile (or load from Numba's cache) the loops of an optimisation, once per process.

    Two tiny optimisations of a damper in the strut: Jm with the paper's
    limits (the search's compiled evaluation of J1, J3 and Jm,
    :func:`~iwmlib.indices.kernels.search_indices`), and J1 with the strut
    deflection (J2) held too (the search's short path with the ride
    indices' weighted H2 norm), so that these, the independent
    re-evaluation (error bounds, the state-space cross-check) and the
    differential evolution's draws all run. A damper has no lightly damped
    mode, so nothing warns.

    Examples
    --------
    >>> compile_loops()  # the second call does nothing
    """
    from .problem import Budget, Problem
    from .verify import optimise

    budget = Budget(population=2, generations=2, local_evaluations=20, local_starts=1)
    optimise(Problem("Jm", {"strut": "I-1"}), budget=budget)
    optimise(Problem("J1", {"strut": "I-1"}, limit_factors={"J2": 10.0}), budget=budget)
